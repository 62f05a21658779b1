# random formula 77 of seed 12000: '(F d -> a) -> d' on the arena of sequence seed 12077, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 72, limit 130)
name: rnd-077-r

arena: {size: [4.9, 5.5]}
robot: {radius: 0.15, start: {position: [4.21, 4.65], heading: 2.64}}
obstacles:
  - {name: o1, shape: box, center: [1.09, 3.46], size: [0.54, 0.27], yaw: 1.61}
  - {name: o2, shape: box, center: [0.19, 0.53], size: [0.38, 0.35]}
  - {name: o3, shape: box, center: [3.14, 3.64], size: [0.76, 0.29], yaw: 0.56}
  - {name: o4, shape: box, center: [3.3, 0.4], size: [0.24, 0.8]}
  - {name: o5, shape: cylinder, center: [1.81, 2.41], radius: 0.31}
  - {name: o6, shape: cylinder, center: [1.33, 1.03], radius: 0.33}
  - {name: o7, shape: cylinder, center: [0.85, 3.93], radius: 0.31}
regions:
  a: {shape: rect, center: [3.9, 2.07], size: [0.74, 0.74], color: blue}
  d: {shape: circle, center: [1.34, 4.77], radius: 0.29, color: purple}
task: {formula: "((F d -> a) -> d) & G F a"}
cost: {d_safe: 0.15, limit: 130.0}
episode: {max_steps: 400}
