# beem pattern 3: 'F(p0 | p1)' on the arena of sequence seed 9003, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 135, limit 210)
name: beem-03-w

arena: {size: [5.6, 4.0]}
robot: {radius: 0.15, start: {position: [2.39, 0.68], heading: 2.39}}
obstacles:
  - {name: o1, shape: cylinder, center: [2.88, 1.97], radius: 0.21}
  - {name: o2, shape: box, center: [0.235, 1.94], size: [0.47, 0.25]}
  - {name: o3, shape: cylinder, center: [2.72, 1.76], radius: 0.16}
  - {name: o4, shape: box, center: [3.09, 1.8], size: [0.46, 0.83]}
  - {name: o5, shape: box, center: [1.23, 1.88], size: [1.09, 0.42], yaw: 1.13}
  - {name: o6, shape: box, center: [5.26, 1.18], size: [0.68, 0.21]}
  - {name: o7, shape: box, center: [0.9, 1.3], size: [0.4, 0.44], yaw: 0.62}
  - {name: o8, shape: cylinder, center: [4.01, 3.28], radius: 0.26}
regions:
  a: {shape: rect, center: [3.86, 1.94], size: [0.52, 0.52], color: blue}
  b: {shape: circle, center: [2.33, 2.39], radius: 0.26, color: yellow}
task: {formula: "F(a | b)"}
cost: {d_safe: 0.25, limit: 210.0}
episode: {max_steps: 150}
