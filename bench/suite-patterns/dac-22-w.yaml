# dac pattern 22: 'G!p0 | F(p0 & (!p1 W p2))' on the arena of sequence seed 9022, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 790, limit 1190)
name: dac-22-w

arena: {size: [5.6, 4.7]}
robot: {radius: 0.15, start: {position: [2.24, 3.54], heading: -3.09}}
obstacles:
  - {name: o1, shape: box, center: [0.87, 3.9], size: [0.48, 0.28], yaw: 1.05}
  - {name: o2, shape: box, center: [5.29, 2.19], size: [0.62, 0.22]}
  - {name: o3, shape: box, center: [4.28, 0.25], size: [0.34, 0.5]}
  - {name: o4, shape: box, center: [2.94, 1.3], size: [0.55, 0.48], yaw: 0.44}
  - {name: o5, shape: box, center: [2.59, 1.38], size: [0.37, 0.43], yaw: 0.2}
  - {name: o6, shape: box, center: [0.545, 0.72], size: [1.09, 0.26]}
  - {name: o7, shape: cylinder, center: [3.07, 3.18], radius: 0.22}
  - {name: o8, shape: box, center: [3.76, 4.53], size: [0.44, 0.34]}
  - {name: o9, shape: box, center: [1.07, 0.45], size: [0.35, 0.9]}
regions:
  a: {shape: circle, center: [3.81, 1.85], radius: 0.28, color: blue}
  b: {shape: circle, center: [5.1, 0.88], radius: 0.27, color: yellow}
  c: {shape: circle, center: [3.98, 3.33], radius: 0.34, color: green}
task: {formula: "G!a | F(a & (!b W c))"}
cost: {d_safe: 0.25, limit: 1190.0}
episode: {max_steps: 400}
