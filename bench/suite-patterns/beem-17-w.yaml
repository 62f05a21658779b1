# beem pattern 17: 'G(p0 -> (!p1 U (p1 U (!p1 U (p1 U (p1 & p2))))))' on the arena of sequence seed 9017, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 6, limit 60)
name: beem-17-w

arena: {size: [4.9, 4.9]}
robot: {radius: 0.15, start: {position: [1.39, 1.16], heading: 2.26}}
obstacles:
  - {name: o1, shape: box, center: [2.47, 4.05], size: [0.32, 0.27], yaw: 1.45}
  - {name: o2, shape: box, center: [1.35, 2.84], size: [0.32, 0.48], yaw: 2.12}
  - {name: o3, shape: box, center: [2.97, 0.4], size: [0.47, 0.8]}
  - {name: o4, shape: cylinder, center: [2.97, 0.8], radius: 0.29}
  - {name: o5, shape: cylinder, center: [1.64, 2.6], radius: 0.25}
regions:
  a: {shape: rect, center: [4.19, 3.12], size: [0.62, 0.62], color: blue}
  b: {shape: circle, center: [0.93, 3.98], radius: 0.3, color: yellow}
  c: {shape: circle, center: [4.04, 1.9], radius: 0.32, color: green}
task: {formula: "G(a -> (!b U (b U (!b U (b U (b & c))))))"}
cost: {d_safe: 0.2, limit: 60.0}
episode: {max_steps: 400}
