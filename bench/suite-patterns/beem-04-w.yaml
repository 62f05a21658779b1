# beem pattern 4: 'GF(p0 | p1)' on the arena of sequence seed 9004, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 252, limit 380)
name: beem-04-w

arena: {size: [5.3, 3.7]}
robot: {radius: 0.15, start: {position: [1.45, 2.84], heading: -1.15}}
obstacles:
  - {name: o1, shape: box, center: [0.53, 0.19], size: [0.43, 0.38]}
  - {name: o2, shape: cylinder, center: [2.51, 1.91], radius: 0.28}
  - {name: o3, shape: box, center: [2.47, 1.88], size: [0.52, 0.26], yaw: 2.51}
  - {name: o4, shape: box, center: [4.39, 2.09], size: [0.41, 0.42], yaw: 0.6}
regions:
  a: {shape: rect, center: [3.77, 2.78], size: [0.54, 0.54], color: blue}
  b: {shape: circle, center: [0.58, 1.03], radius: 0.33, color: yellow}
task: {formula: "GF(a | b)"}
cost: {d_safe: 0.25, limit: 380.0}
episode: {max_steps: 400}
