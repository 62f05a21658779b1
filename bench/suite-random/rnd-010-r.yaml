# random formula 10 of seed 11000: '((c W c) W F d) -> (a U c)' on the arena of sequence seed 11010, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 1074, limit 1620)
name: rnd-010-r

arena: {size: [5.2, 3.9]}
robot: {radius: 0.15, start: {position: [2.23, 2.8], heading: -0.28}}
obstacles:
  - {name: o1, shape: box, center: [2.37, 1.04], size: [0.77, 0.39], yaw: 0.08}
  - {name: o2, shape: box, center: [4.31, 0.77], size: [0.4, 0.32], yaw: 1.2}
  - {name: o3, shape: box, center: [4.04, 3.685], size: [0.29, 0.43]}
  - {name: o4, shape: box, center: [4.01, 2.1], size: [0.6, 0.24], yaw: 1.32}
  - {name: o5, shape: cylinder, center: [0.82, 1.62], radius: 0.33}
  - {name: o6, shape: cylinder, center: [2.77, 0.92], radius: 0.2}
  - {name: o7, shape: box, center: [1.13, 2.92], size: [0.32, 0.25], yaw: 0.99}
  - {name: o8, shape: box, center: [2.59, 1.1], size: [1.19, 0.44], yaw: 0.87}
regions:
  a: {shape: circle, center: [1.13, 0.72], radius: 0.34, color: blue}
  c: {shape: circle, center: [2.6, 1.95], radius: 0.38, color: green}
  d: {shape: rect, center: [3.62, 1.08], size: [0.68, 0.68], color: purple}
task: {formula: "(((c W c) W F d) -> (a U c)) & G F a"}
cost: {d_safe: 0.2, limit: 1620.0}
episode: {max_steps: 400}
