# random formula 35 of seed 11000: 'G F(a W d)' on the arena of sequence seed 11035, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 270, limit 410)
name: rnd-035-w

arena: {size: [3.6, 4.9]}
robot: {radius: 0.15, start: {position: [1.67, 2.59], heading: 1.46}}
obstacles:
  - {name: o1, shape: box, center: [2.16, 1.02], size: [1.09, 0.4], yaw: 2.18}
  - {name: o2, shape: box, center: [1.89, 1.58], size: [0.42, 0.54]}
  - {name: o3, shape: box, center: [1.64, 3.53], size: [0.72, 0.29], yaw: 0.39}
regions:
  a: {shape: circle, center: [1.24, 4.16], radius: 0.33, color: blue}
  d: {shape: rect, center: [2.87, 1.48], size: [0.76, 0.76], color: purple}
task: {formula: "G F(a W d)"}
cost: {d_safe: 0.15, limit: 410.0}
episode: {max_steps: 400}
