# random formula 6 of seed 11000: '(X b M (d U a)) -> G F b' on the arena of sequence seed 11006, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 28, limit 80)
name: rnd-006-r

arena: {size: [3.5, 5.2]}
robot: {radius: 0.15, start: {position: [2.73, 3.14], heading: -2.28}}
obstacles:
  - {name: o1, shape: box, center: [1.8, 1.46], size: [0.72, 0.27], yaw: 0.8}
  - {name: o2, shape: box, center: [0.43, 0.38], size: [0.39, 0.76]}
  - {name: o3, shape: cylinder, center: [1.51, 3.6], radius: 0.29}
  - {name: o4, shape: box, center: [1.23, 4.13], size: [0.93, 0.2], yaw: 1.88}
  - {name: o5, shape: box, center: [2.51, 0.415], size: [0.36, 0.83]}
regions:
  a: {shape: circle, center: [1.19, 2.51], radius: 0.39, color: blue}
  b: {shape: rect, center: [2.96, 1.41], size: [0.62, 0.62], color: yellow}
  d: {shape: rect, center: [1.98, 4.59], size: [0.66, 0.66], color: purple}
task: {formula: "((X b M (d U a)) -> G F b) & G F a"}
cost: {d_safe: 0.15, limit: 80.0}
episode: {max_steps: 400}
