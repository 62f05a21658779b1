# beem pattern 18: 'GFp0 -> GFp1' on the arena of sequence seed 9018, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 1014, limit 1530)
name: beem-18-w

arena: {size: [5.3, 3.5]}
robot: {radius: 0.15, start: {position: [3.82, 0.64], heading: 0.11}}
obstacles:
  - {name: o1, shape: cylinder, center: [3.76, 2.38], radius: 0.28}
  - {name: o2, shape: box, center: [0.465, 2.16], size: [0.93, 0.33]}
  - {name: o3, shape: box, center: [3.64, 2.66], size: [0.68, 0.42], yaw: 0.06}
  - {name: o4, shape: box, center: [1.29, 0.325], size: [0.21, 0.65]}
  - {name: o5, shape: box, center: [3.29, 2.51], size: [0.44, 0.77]}
regions:
  a: {shape: rect, center: [2.05, 1.35], size: [0.62, 0.62], color: blue}
  b: {shape: circle, center: [1.91, 2.79], radius: 0.37, color: yellow}
task: {formula: "GFa -> GFb"}
cost: {d_safe: 0.2, limit: 1530.0}
episode: {max_steps: 400}
