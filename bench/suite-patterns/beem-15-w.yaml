# beem pattern 15: 'G(p0 -> F(p1 & p2))' on the arena of sequence seed 9015, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 244, limit 370)
name: beem-15-w

arena: {size: [5.6, 4.0]}
robot: {radius: 0.15, start: {position: [4.27, 2.06], heading: 1.3}}
obstacles:
  - {name: o1, shape: box, center: [3.09, 3.75], size: [0.4, 0.5]}
  - {name: o2, shape: box, center: [2.21, 2.7], size: [0.5, 0.23], yaw: 2.8}
  - {name: o3, shape: box, center: [2.48, 2.61], size: [0.87, 0.49]}
  - {name: o4, shape: box, center: [3.62, 0.98], size: [1.05, 0.43], yaw: 1.02}
  - {name: o5, shape: cylinder, center: [1.24, 0.72], radius: 0.22}
  - {name: o6, shape: box, center: [3.16, 0.83], size: [0.95, 0.41], yaw: 2.92}
  - {name: o7, shape: cylinder, center: [3.75, 1.04], radius: 0.24}
regions:
  a: {shape: circle, center: [0.87, 2.64], radius: 0.32, color: blue}
  b: {shape: circle, center: [2.03, 1.34], radius: 0.38, color: yellow}
  c: {shape: rect, center: [0.66, 1.46], size: [0.72, 0.72], color: green}
task: {formula: "G(a -> F(b & c))"}
cost: {d_safe: 0.15, limit: 370.0}
episode: {max_steps: 400}
