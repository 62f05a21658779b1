# dac pattern 47: 'G(p0 -> G(p1 -> (p2 & XFp3)))' on the arena of sequence seed 9047, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 21, limit 80)
name: dac-47-w

arena: {size: [5.8, 5.9]}
robot: {radius: 0.15, start: {position: [3.96, 2.76], heading: -2.99}}
obstacles:
  - {name: o1, shape: box, center: [1.54, 1.08], size: [1.05, 0.28], yaw: 2.24}
  - {name: o2, shape: box, center: [2.6, 3.78], size: [0.99, 0.25], yaw: 1.89}
  - {name: o3, shape: cylinder, center: [4.58, 5.12], radius: 0.24}
  - {name: o4, shape: cylinder, center: [2.97, 0.97], radius: 0.29}
  - {name: o5, shape: box, center: [2.33, 4.24], size: [1.15, 0.26], yaw: 2.3}
  - {name: o6, shape: cylinder, center: [2.48, 3.56], radius: 0.24}
  - {name: o7, shape: box, center: [4.12, 0.4], size: [0.43, 0.8]}
  - {name: o8, shape: box, center: [1.63, 1.42], size: [0.64, 0.44], yaw: 1.41}
  - {name: o9, shape: box, center: [4.34, 5.18], size: [0.34, 0.37]}
  - {name: o10, shape: cylinder, center: [0.86, 2.45], radius: 0.25}
  - {name: o11, shape: box, center: [2.72, 3.47], size: [0.49, 0.84]}
  - {name: o12, shape: cylinder, center: [2.81, 3.83], radius: 0.24}
  - {name: o13, shape: box, center: [1.19, 3.34], size: [0.44, 0.35], yaw: 1.27}
regions:
  a: {shape: rect, center: [1.01, 4.76], size: [0.78, 0.78], color: blue}
  b: {shape: circle, center: [4.97, 1.05], radius: 0.36, color: yellow}
  c: {shape: circle, center: [2.78, 5.09], radius: 0.33, color: green}
  d: {shape: circle, center: [4.85, 4.22], radius: 0.36, color: purple}
task: {formula: "G(a -> G(b -> (c & XFd)))"}
cost: {d_safe: 0.2, limit: 80.0}
episode: {max_steps: 400}
