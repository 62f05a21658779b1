# random formula 2 of seed 12000: 'X(c M a) U X F c' on the arena of sequence seed 12002, attempt 1 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 15, limit 70)
name: rnd-002-w

arena: {size: [4.6, 5.8]}
robot: {radius: 0.15, start: {position: [3.51, 4.8], heading: 2.74}}
obstacles:
  - {name: o1, shape: cylinder, center: [2.05, 3.37], radius: 0.33}
  - {name: o2, shape: box, center: [1.72, 3.47], size: [1.18, 0.41]}
  - {name: o3, shape: box, center: [1.74, 2.07], size: [0.65, 0.46], yaw: 1.01}
regions:
  a: {shape: circle, center: [2.79, 2.23], radius: 0.35, color: blue}
  c: {shape: circle, center: [1.02, 0.92], radius: 0.28, color: green}
task: {formula: "X(c M a) U X F c"}
cost: {d_safe: 0.2, limit: 70.0}
episode: {max_steps: 300}
