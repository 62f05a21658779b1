# random formula 29 of seed 11000: 'F((b -> d) W (c & a))' on the arena of sequence seed 11029, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 299, limit 450)
name: rnd-029-r

arena: {size: [4.5, 4.9]}
robot: {radius: 0.15, start: {position: [1.31, 4.27], heading: -3.03}}
obstacles:
  - {name: o1, shape: cylinder, center: [2.09, 1.18], radius: 0.24}
  - {name: o2, shape: box, center: [1.15, 3.06], size: [0.66, 0.44], yaw: 3.12}
  - {name: o3, shape: box, center: [2.53, 2.47], size: [0.64, 0.28], yaw: 2.4}
  - {name: o4, shape: box, center: [1.83, 3.55], size: [0.97, 0.45], yaw: 0.61}
regions:
  a: {shape: circle, center: [3.38, 0.67], radius: 0.31, color: blue}
  b: {shape: rect, center: [3.45, 4.34], size: [0.58, 0.58], color: yellow}
  c: {shape: rect, center: [1.44, 0.66], size: [0.68, 0.68], color: green}
  d: {shape: circle, center: [3.73, 2.33], radius: 0.34, color: purple}
task: {formula: "(F((b -> d) W (c & a))) & G F a"}
cost: {d_safe: 0.15, limit: 450.0}
episode: {max_steps: 400}
