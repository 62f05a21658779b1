# beem pattern 16: 'G(p0 -> (!p1 U (p1 U (p1 & p2))))' on the arena of sequence seed 9016, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 75, limit 130)
name: beem-16-w

arena: {size: [5.4, 4.5]}
robot: {radius: 0.15, start: {position: [3.5, 3.23], heading: 2.55}}
obstacles:
  - {name: o1, shape: box, center: [0.56, 3.95], size: [0.48, 1.1]}
  - {name: o2, shape: cylinder, center: [0.8, 3.4], radius: 0.19}
  - {name: o3, shape: box, center: [2.26, 3.75], size: [0.82, 0.21], yaw: 0.22}
  - {name: o4, shape: box, center: [3.82, 1.36], size: [0.52, 0.24], yaw: 0.48}
  - {name: o5, shape: cylinder, center: [3.92, 2.18], radius: 0.16}
regions:
  a: {shape: circle, center: [2.07, 1.62], radius: 0.37, color: blue}
  b: {shape: circle, center: [0.79, 1.63], radius: 0.39, color: yellow}
  c: {shape: circle, center: [1.55, 2.9], radius: 0.36, color: green}
task: {formula: "G(a -> (!b U (b U (b & c))))"}
cost: {d_safe: 0.25, limit: 130.0}
episode: {max_steps: 400}
