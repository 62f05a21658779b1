# random formula 33 of seed 11000: '((c M c) U (c W c)) U ((c R b) -> F c)' on the arena of sequence seed 11033, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 169, limit 260)
name: rnd-033-r

arena: {size: [4.9, 5.2]}
robot: {radius: 0.15, start: {position: [3.88, 2.09], heading: -1.27}}
obstacles:
  - {name: o1, shape: box, center: [3.22, 3.78], size: [1.07, 0.27], yaw: 1.23}
  - {name: o2, shape: box, center: [3.22, 4.655], size: [0.34, 1.09]}
  - {name: o3, shape: cylinder, center: [2.82, 3.2], radius: 0.27}
  - {name: o4, shape: box, center: [1.57, 2.5], size: [0.83, 0.25], yaw: 1.33}
  - {name: o5, shape: box, center: [3.06, 4.33], size: [0.62, 0.46], yaw: 0.13}
  - {name: o6, shape: box, center: [0.595, 3.43], size: [1.19, 0.5]}
  - {name: o7, shape: cylinder, center: [4.04, 1.09], radius: 0.35}
  - {name: o8, shape: cylinder, center: [1.79, 4.38], radius: 0.26}
regions:
  a: {shape: rect, center: [4.09, 3.88], size: [0.72, 0.72], color: blue}
  b: {shape: rect, center: [1.32, 0.85], size: [0.64, 0.64], color: yellow}
  c: {shape: rect, center: [2.39, 1.49], size: [0.7, 0.7], color: green}
task: {formula: "(((c M c) U (c W c)) U ((c R b) -> F c)) & G F a"}
cost: {d_safe: 0.15, limit: 260.0}
episode: {max_steps: 400}
