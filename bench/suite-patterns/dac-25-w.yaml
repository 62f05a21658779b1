# dac pattern 25: 'G(p0 -> Fp1)' on the arena of sequence seed 9025, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 3, limit 60)
name: dac-25-w

arena: {size: [4.8, 5.1]}
robot: {radius: 0.15, start: {position: [1.24, 3.63], heading: 2.53}}
obstacles:
  - {name: o1, shape: cylinder, center: [2.44, 1.92], radius: 0.35}
  - {name: o2, shape: cylinder, center: [2.79, 1.78], radius: 0.34}
  - {name: o3, shape: box, center: [2.63, 4.27], size: [0.39, 0.31], yaw: 2.86}
regions:
  a: {shape: rect, center: [3.24, 0.57], size: [0.64, 0.64], color: blue}
  b: {shape: circle, center: [1.52, 1.27], radius: 0.35, color: yellow}
task: {formula: "G(a -> Fb)"}
cost: {d_safe: 0.2, limit: 60.0}
episode: {max_steps: 400}
