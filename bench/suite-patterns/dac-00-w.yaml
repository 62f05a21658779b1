# dac pattern 0: 'G!p0' on the arena of sequence seed 9000, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 25, limit 80)
name: dac-00-w

arena: {size: [4.1, 3.8]}
robot: {radius: 0.15, start: {position: [2.72, 3.13], heading: 0.66}}
obstacles:
  - {name: o1, shape: box, center: [2.31, 0.92], size: [0.74, 0.34], yaw: 2.38}
  - {name: o2, shape: box, center: [2.58, 1.3], size: [1.08, 0.46], yaw: 2.22}
  - {name: o3, shape: box, center: [0.24, 3.4], size: [0.21, 0.8]}
regions:
  a: {shape: circle, center: [1.46, 1.63], radius: 0.34, color: blue}
task: {formula: "G!a"}
cost: {d_safe: 0.15, limit: 80.0}
episode: {max_steps: 400}
