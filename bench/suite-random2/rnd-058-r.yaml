# random formula 58 of seed 12000: '((a -> b) W a W d) M F !c' on the arena of sequence seed 12058, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 12, limit 70)
name: rnd-058-r

arena: {size: [5.3, 5.5]}
robot: {radius: 0.15, start: {position: [3.43, 4.53], heading: 1.67}}
obstacles:
  - {name: o1, shape: cylinder, center: [3.99, 2.41], radius: 0.3}
  - {name: o2, shape: box, center: [3.34, 3.4], size: [0.48, 0.24], yaw: 0.45}
  - {name: o3, shape: cylinder, center: [3.07, 3.34], radius: 0.35}
  - {name: o4, shape: cylinder, center: [3.4, 3.61], radius: 0.22}
  - {name: o5, shape: box, center: [4.03, 2.04], size: [0.88, 0.35], yaw: 1.81}
regions:
  a: {shape: circle, center: [1.15, 1.06], radius: 0.31, color: blue}
  b: {shape: circle, center: [3.41, 0.68], radius: 0.33, color: yellow}
  c: {shape: rect, center: [1.32, 4.48], size: [0.58, 0.58], color: green}
  d: {shape: circle, center: [1.95, 1.96], radius: 0.38, color: purple}
task: {formula: "(((a -> b) W a W d) M F !c) & G F a"}
cost: {d_safe: 0.15, limit: 70.0}
episode: {max_steps: 400}
