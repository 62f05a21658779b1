# random formula 14 of seed 11000: 'F(c W d) | ((b W b) <-> d)' on the arena of sequence seed 11014, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 23, limit 80)
name: rnd-014-r

arena: {size: [4.0, 4.9]}
robot: {radius: 0.15, start: {position: [1.7, 1.62], heading: 2.92}}
obstacles:
  - {name: o1, shape: box, center: [1.8, 0.73], size: [0.42, 0.43], yaw: 2.13}
  - {name: o2, shape: box, center: [3.26, 0.99], size: [0.63, 0.34], yaw: 1.22}
  - {name: o3, shape: box, center: [1.4, 4.06], size: [0.9, 0.28], yaw: 0.13}
regions:
  a: {shape: rect, center: [2.89, 3.05], size: [0.6, 0.6], color: blue}
  b: {shape: circle, center: [3.18, 4.2], radius: 0.37, color: yellow}
  c: {shape: circle, center: [0.68, 3.22], radius: 0.3, color: green}
  d: {shape: rect, center: [3.26, 1.96], size: [0.62, 0.62], color: purple}
task: {formula: "(F(c W d) | ((b W b) <-> d)) & G F a"}
cost: {d_safe: 0.2, limit: 80.0}
episode: {max_steps: 400}
