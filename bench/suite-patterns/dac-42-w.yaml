# dac pattern 42: 'G(p0 -> G((p1 & XFp2) -> X(!p2 U (p2 & Fp3))))' on the arena of sequence seed 9042, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 128, limit 200)
name: dac-42-w

arena: {size: [4.6, 5.0]}
robot: {radius: 0.15, start: {position: [2.92, 3.63], heading: -1.0}}
obstacles:
  - {name: o1, shape: box, center: [3.96, 4.675], size: [0.46, 0.65]}
  - {name: o2, shape: box, center: [1.18, 2.91], size: [0.71, 0.41], yaw: 2.71}
  - {name: o3, shape: box, center: [1.15, 1.1], size: [0.81, 0.42], yaw: 2.54}
  - {name: o4, shape: box, center: [0.16, 4.73], size: [0.32, 0.25]}
  - {name: o5, shape: cylinder, center: [2.49, 1.4], radius: 0.2}
  - {name: o6, shape: cylinder, center: [2.44, 2.61], radius: 0.33}
  - {name: o7, shape: cylinder, center: [2.73, 2.33], radius: 0.34}
  - {name: o8, shape: box, center: [4.385, 0.46], size: [0.43, 0.41]}
  - {name: o9, shape: box, center: [3.43, 0.385], size: [0.35, 0.77]}
regions:
  a: {shape: circle, center: [1.17, 4.29], radius: 0.38, color: blue}
  b: {shape: rect, center: [0.7, 2.22], size: [0.64, 0.64], color: yellow}
  c: {shape: circle, center: [2.6, 0.68], radius: 0.28, color: green}
  d: {shape: circle, center: [3.41, 1.74], radius: 0.31, color: purple}
task: {formula: "G(a -> G((b & XFc) -> X(!c U (c & Fd))))"}
cost: {d_safe: 0.15, limit: 200.0}
episode: {max_steps: 400}
