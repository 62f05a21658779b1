# dac pattern 2: 'G(p0 -> G!p1)' on the arena of sequence seed 9002, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 246, limit 370)
name: dac-02-r

arena: {size: [5.8, 4.3]}
robot: {radius: 0.15, start: {position: [2.98, 2.7], heading: 2.87}}
obstacles:
  - {name: o1, shape: box, center: [4.86, 2.98], size: [0.69, 0.26], yaw: 1.87}
  - {name: o2, shape: cylinder, center: [4.73, 2.61], radius: 0.21}
  - {name: o3, shape: box, center: [4.77, 2.82], size: [0.26, 0.95]}
  - {name: o4, shape: box, center: [2.06, 2.95], size: [0.5, 0.34], yaw: 3.05}
  - {name: o5, shape: box, center: [2.75, 1.47], size: [1.17, 0.45], yaw: 1.96}
  - {name: o6, shape: box, center: [0.48, 2.11], size: [0.96, 0.21]}
regions:
  a: {shape: rect, center: [0.64, 3.41], size: [0.68, 0.68], color: blue}
  b: {shape: circle, center: [4.78, 1.56], radius: 0.33, color: yellow}
task: {formula: "(G(a -> G!b)) & G F a"}
cost: {d_safe: 0.2, limit: 370.0}
episode: {max_steps: 400}
