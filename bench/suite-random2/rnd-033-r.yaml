# random formula 33 of seed 12000: '(a & F a) W !X c' on the arena of sequence seed 12033, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 58, limit 110)
name: rnd-033-r

arena: {size: [5.5, 4.8]}
robot: {radius: 0.15, start: {position: [2.94, 3.46], heading: -2.38}}
obstacles:
  - {name: o1, shape: box, center: [1.25, 4.435], size: [0.44, 0.73]}
  - {name: o2, shape: box, center: [4.54, 3.74], size: [0.68, 0.38], yaw: 2.73}
  - {name: o3, shape: box, center: [4.64, 2.69], size: [0.37, 0.36], yaw: 0.2}
  - {name: o4, shape: box, center: [2.13, 0.8], size: [0.32, 0.44], yaw: 1.94}
  - {name: o5, shape: cylinder, center: [2.08, 3.22], radius: 0.25}
  - {name: o6, shape: cylinder, center: [4.48, 0.78], radius: 0.3}
  - {name: o7, shape: box, center: [1.06, 3.94], size: [0.74, 0.43], yaw: 1.17}
  - {name: o8, shape: box, center: [0.74, 1.43], size: [0.48, 0.43], yaw: 2.18}
regions:
  a: {shape: rect, center: [2.99, 0.86], size: [0.5, 0.5], color: blue}
  c: {shape: circle, center: [1.13, 0.54], radius: 0.29, color: green}
task: {formula: "((a & F a) W !X c) & G F a"}
cost: {d_safe: 0.15, limit: 110.0}
episode: {max_steps: 400}
