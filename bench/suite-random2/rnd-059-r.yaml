# random formula 59 of seed 12000: '(G a | X c) -> b' on the arena of sequence seed 12059, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 145, limit 220)
name: rnd-059-r

arena: {size: [5.9, 5.5]}
robot: {radius: 0.15, start: {position: [4.53, 1.79], heading: -0.35}}
obstacles:
  - {name: o1, shape: box, center: [2.89, 4.91], size: [0.46, 1.18]}
  - {name: o2, shape: cylinder, center: [4.82, 3.51], radius: 0.25}
  - {name: o3, shape: cylinder, center: [5.07, 3.52], radius: 0.26}
  - {name: o4, shape: box, center: [3.12, 4.38], size: [0.37, 0.66]}
  - {name: o5, shape: cylinder, center: [1.1, 3.94], radius: 0.3}
  - {name: o6, shape: box, center: [0.245, 0.75], size: [0.49, 0.44]}
  - {name: o7, shape: box, center: [2.38, 2.14], size: [0.54, 0.31], yaw: 3.04}
  - {name: o8, shape: box, center: [1.4, 3.8], size: [0.73, 0.33]}
  - {name: o9, shape: box, center: [2.94, 4.27], size: [0.31, 1.19]}
  - {name: o10, shape: box, center: [5.74, 4.34], size: [0.32, 0.32]}
  - {name: o11, shape: cylinder, center: [1.47, 0.74], radius: 0.29}
  - {name: o12, shape: box, center: [2.64, 2.32], size: [0.48, 0.9]}
regions:
  a: {shape: rect, center: [1.45, 2.48], size: [0.7, 0.7], color: blue}
  b: {shape: rect, center: [4.33, 4.33], size: [0.72, 0.72], color: yellow}
  c: {shape: rect, center: [0.95, 4.86], size: [0.58, 0.58], color: green}
task: {formula: "((G a | X c) -> b) & G F a"}
cost: {d_safe: 0.2, limit: 220.0}
episode: {max_steps: 400}
