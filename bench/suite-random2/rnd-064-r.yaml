# random formula 64 of seed 12000: '((a U a) R (b <-> a)) R F(c -> d)' on the arena of sequence seed 12064, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 40, limit 90)
name: rnd-064-r

arena: {size: [5.9, 5.8]}
robot: {radius: 0.15, start: {position: [4.44, 3.79], heading: -0.06}}
obstacles:
  - {name: o1, shape: box, center: [2.35, 5.465], size: [0.34, 0.67]}
  - {name: o2, shape: box, center: [2.31, 3.65], size: [0.33, 0.25], yaw: 2.37}
  - {name: o3, shape: box, center: [4.01, 5.555], size: [0.46, 0.49]}
  - {name: o4, shape: box, center: [2.88, 1.7], size: [0.87, 0.21], yaw: 0.44}
  - {name: o5, shape: box, center: [2.52, 3.83], size: [0.81, 0.49]}
  - {name: o6, shape: cylinder, center: [4.99, 0.62], radius: 0.16}
  - {name: o7, shape: cylinder, center: [1.54, 2.19], radius: 0.27}
  - {name: o8, shape: box, center: [0.96, 3.04], size: [1.15, 0.24], yaw: 0.77}
regions:
  a: {shape: circle, center: [0.93, 0.99], radius: 0.32, color: blue}
  b: {shape: rect, center: [4.23, 1.28], size: [0.7, 0.7], color: yellow}
  c: {shape: circle, center: [4.84, 5.29], radius: 0.26, color: green}
  d: {shape: circle, center: [1.14, 5.12], radius: 0.38, color: purple}
task: {formula: "(((a U a) R (b <-> a)) R F(c -> d)) & G F a"}
cost: {d_safe: 0.15, limit: 90.0}
episode: {max_steps: 400}
