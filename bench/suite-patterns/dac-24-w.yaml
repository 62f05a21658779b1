# dac pattern 24: 'G((p0 & !p1) -> (!p2 W (p1 | p3)))' on the arena of sequence seed 9024, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 9, limit 60)
name: dac-24-w

arena: {size: [5.5, 5.1]}
robot: {radius: 0.15, start: {position: [3.0, 3.58], heading: 0.67}}
obstacles:
  - {name: o1, shape: box, center: [1.23, 1.94], size: [1.19, 0.44], yaw: 0.26}
  - {name: o2, shape: box, center: [1.15, 2.31], size: [1.16, 0.31]}
  - {name: o3, shape: box, center: [3.83, 2.18], size: [0.32, 0.31], yaw: 3.08}
  - {name: o4, shape: cylinder, center: [4.45, 1.33], radius: 0.27}
  - {name: o5, shape: cylinder, center: [4.16, 4.24], radius: 0.16}
  - {name: o6, shape: box, center: [1.19, 0.515], size: [0.26, 1.03]}
  - {name: o7, shape: box, center: [1.66, 3.69], size: [0.77, 0.46], yaw: 1.35}
  - {name: o8, shape: cylinder, center: [4.32, 4.17], radius: 0.22}
  - {name: o9, shape: cylinder, center: [2.81, 1.26], radius: 0.17}
  - {name: o10, shape: box, center: [2.75, 1.09], size: [0.79, 0.35]}
regions:
  a: {shape: circle, center: [0.69, 3.24], radius: 0.4, color: blue}
  b: {shape: rect, center: [4.7, 2.49], size: [0.74, 0.74], color: yellow}
  c: {shape: circle, center: [1.83, 1.25], radius: 0.26, color: green}
  d: {shape: rect, center: [3.21, 1.86], size: [0.52, 0.52], color: purple}
task: {formula: "G((a & !b) -> (!c W (b | d)))"}
cost: {d_safe: 0.25, limit: 60.0}
episode: {max_steps: 400}
