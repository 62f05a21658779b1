# random formula 37 of seed 11000: 'G F(a <-> d)' on the arena of sequence seed 11037, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 43, limit 100)
name: rnd-037-r

arena: {size: [5.3, 4.0]}
robot: {radius: 0.15, start: {position: [3.69, 1.84], heading: -2.25}}
obstacles:
  - {name: o1, shape: box, center: [4.895, 0.46], size: [0.81, 0.44]}
  - {name: o2, shape: box, center: [3.5, 0.92], size: [0.58, 0.41], yaw: 1.65}
  - {name: o3, shape: cylinder, center: [0.66, 2.83], radius: 0.22}
  - {name: o4, shape: cylinder, center: [2.35, 1.13], radius: 0.22}
  - {name: o5, shape: box, center: [4.91, 0.62], size: [0.78, 0.42]}
regions:
  a: {shape: rect, center: [1.97, 3.31], size: [0.76, 0.76], color: blue}
  d: {shape: rect, center: [2.02, 2.03], size: [0.58, 0.58], color: purple}
task: {formula: "(G F(a <-> d)) & G F a"}
cost: {d_safe: 0.2, limit: 100.0}
episode: {max_steps: 400}
