# random formula 19 of seed 12000: '(G c -> (b W b)) M ((d <-> d) W (d M d))' on the arena of sequence seed 12019, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 13, limit 70)
name: rnd-019-r

arena: {size: [4.1, 5.9]}
robot: {radius: 0.15, start: {position: [2.39, 2.55], heading: -2.76}}
obstacles:
  - {name: o1, shape: box, center: [0.505, 4.8], size: [1.01, 0.47]}
  - {name: o2, shape: box, center: [2.43, 1.58], size: [0.32, 0.39], yaw: 3.05}
  - {name: o3, shape: box, center: [1.01, 5.0], size: [0.59, 0.4]}
regions:
  a: {shape: rect, center: [0.9, 1.08], size: [0.56, 0.56], color: blue}
  b: {shape: rect, center: [2.92, 0.68], size: [0.66, 0.66], color: yellow}
  c: {shape: rect, center: [2.17, 5.3], size: [0.68, 0.68], color: green}
  d: {shape: circle, center: [3.58, 5.24], radius: 0.25, color: purple}
task: {formula: "((G c -> (b W b)) M ((d <-> d) W (d M d))) & G F a"}
cost: {d_safe: 0.15, limit: 70.0}
episode: {max_steps: 400}
