# random formula 20 of seed 12000: 'd R (!b W (a <-> b))' on the arena of sequence seed 12020, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 47, limit 100)
name: rnd-020-r

arena: {size: [4.1, 5.8]}
robot: {radius: 0.15, start: {position: [0.82, 3.15], heading: 2.39}}
obstacles:
  - {name: o1, shape: cylinder, center: [2.19, 1.27], radius: 0.35}
  - {name: o2, shape: cylinder, center: [2.3, 1.62], radius: 0.15}
  - {name: o3, shape: box, center: [3.3, 1.69], size: [0.72, 0.21], yaw: 0.98}
  - {name: o4, shape: box, center: [1.6, 4.54], size: [1.1, 0.27], yaw: 0.11}
  - {name: o5, shape: box, center: [0.25, 0.16], size: [0.23, 0.32]}
regions:
  a: {shape: rect, center: [1.21, 0.93], size: [0.72, 0.72], color: blue}
  b: {shape: circle, center: [2.3, 5.24], radius: 0.27, color: yellow}
  d: {shape: rect, center: [2.65, 2.44], size: [0.8, 0.8], color: purple}
task: {formula: "(d R (!b W (a <-> b))) & G F a"}
cost: {d_safe: 0.15, limit: 100.0}
episode: {max_steps: 400}
