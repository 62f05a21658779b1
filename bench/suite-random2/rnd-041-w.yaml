# random formula 41 of seed 12000: '(F d R (b xor c)) M (a -> c)' on the arena of sequence seed 12041, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 730, limit 1100)
name: rnd-041-w

arena: {size: [5.1, 3.8]}
robot: {radius: 0.15, start: {position: [2.72, 2.53], heading: 2.21}}
obstacles:
  - {name: o1, shape: cylinder, center: [3.95, 2.64], radius: 0.26}
  - {name: o2, shape: box, center: [1.95, 3.13], size: [0.51, 0.25], yaw: 3.13}
  - {name: o3, shape: box, center: [0.22, 2.92], size: [0.44, 0.45]}
  - {name: o4, shape: box, center: [0.37, 2.75], size: [0.74, 0.23]}
  - {name: o5, shape: box, center: [3.51, 1.13], size: [1.01, 0.48], yaw: 0.41}
  - {name: o6, shape: cylinder, center: [4.21, 2.61], radius: 0.19}
  - {name: o7, shape: box, center: [1.7, 1.81], size: [1.08, 0.39], yaw: 1.51}
regions:
  a: {shape: rect, center: [4.57, 1.32], size: [0.56, 0.56], color: blue}
  b: {shape: rect, center: [2.58, 0.6], size: [0.54, 0.54], color: yellow}
  c: {shape: circle, center: [0.81, 1.73], radius: 0.37, color: green}
  d: {shape: rect, center: [1.24, 0.58], size: [0.66, 0.66], color: purple}
task: {formula: "(F d R (b xor c)) M (a -> c)"}
cost: {d_safe: 0.2, limit: 1100.0}
episode: {max_steps: 400}
