# random formula 41 of seed 11000: '(X a M X b) R F !b' on the arena of sequence seed 11041, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 8, limit 60)
name: rnd-041-r

arena: {size: [4.9, 3.7]}
robot: {radius: 0.15, start: {position: [3.9, 2.19], heading: -1.49}}
obstacles:
  - {name: o1, shape: box, center: [1.89, 0.19], size: [0.42, 0.38]}
  - {name: o2, shape: box, center: [0.99, 2.52], size: [1.13, 0.47], yaw: 1.58}
  - {name: o3, shape: box, center: [1.27, 2.49], size: [0.58, 0.5], yaw: 3.11}
  - {name: o4, shape: box, center: [2.4, 2.75], size: [0.52, 0.27], yaw: 1.77}
regions:
  a: {shape: rect, center: [2.66, 0.7], size: [0.76, 0.76], color: blue}
  b: {shape: rect, center: [0.95, 0.46], size: [0.5, 0.5], color: yellow}
task: {formula: "((X a M X b) R F !b) & G F a"}
cost: {d_safe: 0.15, limit: 60.0}
episode: {max_steps: 400}
