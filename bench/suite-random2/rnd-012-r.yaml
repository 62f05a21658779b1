# random formula 12 of seed 12000: 'c R !F b' on the arena of sequence seed 12012, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 20, limit 80)
name: rnd-012-r

arena: {size: [5.6, 5.7]}
robot: {radius: 0.15, start: {position: [2.61, 1.93], heading: 0.03}}
obstacles:
  - {name: o1, shape: box, center: [0.59, 3.19], size: [1.18, 0.43]}
  - {name: o2, shape: box, center: [3.65, 3.85], size: [0.48, 0.27], yaw: 0.57}
  - {name: o3, shape: cylinder, center: [1.78, 0.85], radius: 0.19}
  - {name: o4, shape: box, center: [1.97, 0.99], size: [0.45, 0.38], yaw: 2.77}
  - {name: o5, shape: box, center: [5.335, 3.64], size: [0.53, 0.21]}
regions:
  a: {shape: rect, center: [0.94, 2.17], size: [0.8, 0.8], color: blue}
  b: {shape: rect, center: [0.94, 4.17], size: [0.64, 0.64], color: yellow}
  c: {shape: circle, center: [4.49, 0.56], radius: 0.28, color: green}
task: {formula: "(c R !F b) & G F a"}
cost: {d_safe: 0.15, limit: 80.0}
episode: {max_steps: 400}
