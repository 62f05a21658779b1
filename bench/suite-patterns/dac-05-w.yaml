# dac pattern 5: 'Fp0' on the arena of sequence seed 9005, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 6, limit 60)
name: dac-05-w

arena: {size: [3.9, 5.2]}
robot: {radius: 0.15, start: {position: [0.86, 2.83], heading: 0.25}}
obstacles:
  - {name: o1, shape: box, center: [1.83, 3.37], size: [0.75, 0.23], yaw: 1.83}
  - {name: o2, shape: cylinder, center: [2.04, 3.29], radius: 0.34}
  - {name: o3, shape: box, center: [0.57, 0.3], size: [0.48, 0.6]}
  - {name: o4, shape: box, center: [2.24, 2.95], size: [0.43, 0.85]}
regions:
  a: {shape: rect, center: [2.62, 0.88], size: [0.62, 0.62], color: blue}
task: {formula: "Fa"}
cost: {d_safe: 0.2, limit: 60.0}
episode: {max_steps: 150}
