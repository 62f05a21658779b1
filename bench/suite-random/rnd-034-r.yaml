# random formula 34 of seed 11000: '(b xor (c <-> c)) | X !a' on the arena of sequence seed 11034, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 82, limit 140)
name: rnd-034-r

arena: {size: [5.5, 5.1]}
robot: {radius: 0.15, start: {position: [2.37, 1.08], heading: 2.81}}
obstacles:
  - {name: o1, shape: box, center: [0.27, 0.55], size: [0.26, 1.1]}
  - {name: o2, shape: box, center: [2.77, 3.98], size: [0.83, 0.41], yaw: 0.1}
  - {name: o3, shape: box, center: [0.32, 2.74], size: [0.64, 0.41]}
  - {name: o4, shape: box, center: [5.28, 0.52], size: [0.44, 0.22]}
  - {name: o5, shape: cylinder, center: [2.29, 2.81], radius: 0.33}
  - {name: o6, shape: box, center: [3.2, 3.81], size: [0.73, 0.44], yaw: 1.83}
  - {name: o7, shape: box, center: [0.89, 2.64], size: [0.44, 0.4], yaw: 2.37}
  - {name: o8, shape: box, center: [0.93, 4.92], size: [0.34, 0.36]}
regions:
  a: {shape: circle, center: [4.8, 4.31], radius: 0.32, color: blue}
  b: {shape: rect, center: [1.24, 3.52], size: [0.74, 0.74], color: yellow}
  c: {shape: circle, center: [3.98, 3.33], radius: 0.27, color: green}
task: {formula: "((b xor (c <-> c)) | X !a) & G F a"}
cost: {d_safe: 0.25, limit: 140.0}
episode: {max_steps: 400}
