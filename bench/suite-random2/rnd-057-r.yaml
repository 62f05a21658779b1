# random formula 57 of seed 12000: 'F(d & (c | d))' on the arena of sequence seed 12057, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 877, limit 1320)
name: rnd-057-r

arena: {size: [4.0, 3.8]}
robot: {radius: 0.15, start: {position: [3.39, 2.99], heading: 0.94}}
obstacles:
  - {name: o1, shape: box, center: [1.58, 2.66], size: [0.74, 0.22], yaw: 1.13}
  - {name: o2, shape: box, center: [3.845, 0.46], size: [0.31, 0.46]}
  - {name: o3, shape: box, center: [1.65, 2.28], size: [0.34, 0.95]}
  - {name: o4, shape: box, center: [2.84, 1.99], size: [0.84, 0.24], yaw: 1.57}
  - {name: o5, shape: cylinder, center: [1.48, 2.37], radius: 0.2}
  - {name: o6, shape: box, center: [0.81, 3.575], size: [0.28, 0.45]}
regions:
  a: {shape: rect, center: [0.64, 2.44], size: [0.68, 0.68], color: blue}
  c: {shape: circle, center: [0.84, 0.79], radius: 0.39, color: green}
  d: {shape: rect, center: [2.0, 1.9], size: [0.68, 0.68], color: purple}
task: {formula: "(F(d & (c | d))) & G F a"}
cost: {d_safe: 0.15, limit: 1320.0}
episode: {max_steps: 400}
