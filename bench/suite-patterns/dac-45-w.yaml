# dac pattern 45: 'G(p0 -> F(p1 & XFp2))' on the arena of sequence seed 9045, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 555, limit 840)
name: dac-45-w

arena: {size: [4.6, 5.8]}
robot: {radius: 0.15, start: {position: [2.57, 3.88], heading: 1.32}}
obstacles:
  - {name: o1, shape: cylinder, center: [0.82, 2.63], radius: 0.3}
  - {name: o2, shape: box, center: [1.32, 3.9], size: [1.17, 0.5], yaw: 0.11}
  - {name: o3, shape: cylinder, center: [3.24, 1.68], radius: 0.34}
  - {name: o4, shape: cylinder, center: [0.67, 2.82], radius: 0.2}
regions:
  a: {shape: rect, center: [1.84, 1.83], size: [0.74, 0.74], color: blue}
  b: {shape: rect, center: [4.08, 0.91], size: [0.5, 0.5], color: yellow}
  c: {shape: circle, center: [2.66, 0.86], radius: 0.38, color: green}
task: {formula: "G(a -> F(b & XFc))"}
cost: {d_safe: 0.15, limit: 840.0}
episode: {max_steps: 400}
