# random formula 50 of seed 11000: 'F(a xor d xor F d)' on the arena of sequence seed 11050, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 59, limit 110)
name: rnd-050-r

arena: {size: [5.1, 4.3]}
robot: {radius: 0.15, start: {position: [1.13, 3.21], heading: 1.67}}
obstacles:
  - {name: o1, shape: box, center: [1.04, 1.25], size: [0.74, 0.21], yaw: 2.92}
  - {name: o2, shape: box, center: [2.31, 2.08], size: [0.8, 0.49], yaw: 1.91}
  - {name: o3, shape: box, center: [1.95, 2.23], size: [1.15, 0.43], yaw: 1.32}
  - {name: o4, shape: cylinder, center: [3.67, 2.08], radius: 0.34}
  - {name: o5, shape: cylinder, center: [4.09, 1.83], radius: 0.29}
  - {name: o6, shape: box, center: [0.255, 2.17], size: [0.51, 0.48]}
  - {name: o7, shape: box, center: [0.34, 1.09], size: [0.68, 0.27]}
  - {name: o8, shape: box, center: [4.22, 2.08], size: [0.81, 0.39], yaw: 1.3}
regions:
  a: {shape: rect, center: [2.89, 3.05], size: [0.58, 0.58], color: blue}
  d: {shape: rect, center: [4.33, 0.95], size: [0.7, 0.7], color: purple}
task: {formula: "(F(a xor d xor F d)) & G F a"}
cost: {d_safe: 0.15, limit: 110.0}
episode: {max_steps: 400}
