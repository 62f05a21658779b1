# random formula 3 of seed 11000: 'F((b & b) R a)' on the arena of sequence seed 11003, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 128, limit 200)
name: rnd-003-w

arena: {size: [5.4, 4.0]}
robot: {radius: 0.15, start: {position: [2.71, 2.94], heading: 2.13}}
obstacles:
  - {name: o1, shape: cylinder, center: [4.44, 1.04], radius: 0.29}
  - {name: o2, shape: box, center: [5.16, 3.06], size: [0.48, 0.21]}
  - {name: o3, shape: box, center: [2.18, 1.11], size: [1.1, 0.23], yaw: 0.07}
  - {name: o4, shape: box, center: [4.48, 2.42], size: [0.51, 0.46], yaw: 2.15}
  - {name: o5, shape: box, center: [1.62, 1.23], size: [0.73, 0.25], yaw: 1.02}
  - {name: o6, shape: cylinder, center: [0.78, 1.69], radius: 0.16}
  - {name: o7, shape: cylinder, center: [0.78, 1.85], radius: 0.23}
regions:
  a: {shape: rect, center: [0.54, 3.29], size: [0.62, 0.62], color: blue}
  b: {shape: circle, center: [3.48, 0.65], radius: 0.38, color: yellow}
task: {formula: "F((b & b) R a)"}
cost: {d_safe: 0.15, limit: 200.0}
episode: {max_steps: 400}
