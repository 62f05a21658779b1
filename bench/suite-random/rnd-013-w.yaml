# random formula 13 of seed 11000: 'c M F(c <-> a)' on the arena of sequence seed 11013, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 643, limit 970)
name: rnd-013-w

arena: {size: [5.1, 4.0]}
robot: {radius: 0.15, start: {position: [3.03, 1.2], heading: 1.42}}
obstacles:
  - {name: o1, shape: cylinder, center: [1.16, 3.04], radius: 0.21}
  - {name: o2, shape: cylinder, center: [1.35, 1.5], radius: 0.28}
  - {name: o3, shape: cylinder, center: [1.11, 2.83], radius: 0.29}
  - {name: o4, shape: box, center: [3.67, 2.35], size: [0.49, 0.24], yaw: 0.58}
  - {name: o5, shape: box, center: [1.63, 1.37], size: [0.46, 0.67]}
  - {name: o6, shape: box, center: [3.72, 0.235], size: [0.44, 0.47]}
  - {name: o7, shape: box, center: [1.57, 1.28], size: [0.48, 0.41], yaw: 2.59}
  - {name: o8, shape: box, center: [1.81, 0.27], size: [0.3, 0.54]}
regions:
  a: {shape: rect, center: [2.13, 3.3], size: [0.74, 0.74], color: blue}
  c: {shape: rect, center: [0.68, 0.58], size: [0.58, 0.58], color: green}
task: {formula: "c M F(c <-> a)"}
cost: {d_safe: 0.2, limit: 970.0}
episode: {max_steps: 300}
