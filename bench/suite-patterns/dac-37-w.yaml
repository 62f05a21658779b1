# dac pattern 37: 'G!p0 | (!p0 U (p0 & (F(p1 & XFp2) -> (!p1 U p3))))' on the arena of sequence seed 9037, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 24, limit 80)
name: dac-37-w

arena: {size: [5.0, 5.4]}
robot: {radius: 0.15, start: {position: [0.61, 2.51], heading: 1.34}}
obstacles:
  - {name: o1, shape: cylinder, center: [3.62, 1.02], radius: 0.35}
  - {name: o2, shape: box, center: [3.27, 0.83], size: [0.47, 0.39]}
  - {name: o3, shape: box, center: [1.8, 4.43], size: [0.96, 0.39], yaw: 0.68}
  - {name: o4, shape: cylinder, center: [2.3, 4.46], radius: 0.31}
  - {name: o5, shape: box, center: [2.59, 1.61], size: [0.44, 0.46], yaw: 0.09}
  - {name: o6, shape: box, center: [3.86, 4.875], size: [0.28, 1.05]}
regions:
  a: {shape: rect, center: [3.5, 2.17], size: [0.66, 0.66], color: blue}
  b: {shape: rect, center: [3.71, 3.48], size: [0.72, 0.72], color: yellow}
  c: {shape: rect, center: [3.2, 4.74], size: [0.54, 0.54], color: green}
  d: {shape: circle, center: [1.17, 0.99], radius: 0.29, color: purple}
task: {formula: "G!a | (!a U (a & (F(b & XFc) -> (!b U d))))"}
cost: {d_safe: 0.2, limit: 80.0}
episode: {max_steps: 400}
