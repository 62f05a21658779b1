# beem pattern 6: 'G(p0 -> (!p1 U (p1 U (!p1 & (p2 R !p1)))))' on the arena of sequence seed 9006, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 1244, limit 1870)
name: beem-06-w

arena: {size: [4.4, 4.2]}
robot: {radius: 0.15, start: {position: [3.78, 2.12], heading: 1.92}}
obstacles:
  - {name: o1, shape: box, center: [0.28, 2.93], size: [0.56, 0.3]}
  - {name: o2, shape: cylinder, center: [2.24, 2.11], radius: 0.16}
  - {name: o3, shape: box, center: [1.96, 2.87], size: [1.05, 0.29], yaw: 0.19}
  - {name: o4, shape: box, center: [2.4, 1.99], size: [0.44, 0.46], yaw: 1.03}
  - {name: o5, shape: cylinder, center: [3.19, 3.44], radius: 0.18}
  - {name: o6, shape: box, center: [0.46, 1.25], size: [0.92, 0.37]}
  - {name: o7, shape: box, center: [3.86, 0.155], size: [0.25, 0.31]}
regions:
  a: {shape: rect, center: [1.77, 1.13], size: [0.62, 0.62], color: blue}
  b: {shape: rect, center: [2.89, 0.69], size: [0.76, 0.76], color: yellow}
  c: {shape: rect, center: [0.68, 2.1], size: [0.76, 0.76], color: green}
task: {formula: "G(a -> (!b U (b U (!b & (c R !b)))))"}
cost: {d_safe: 0.2, limit: 1870.0}
episode: {max_steps: 400}
