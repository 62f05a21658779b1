# random formula 2 of seed 11000: '(X c & c) -> ((c <-> a) U (a R b))' on the arena of sequence seed 11002, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 599, limit 900)
name: rnd-002-r

arena: {size: [4.9, 3.8]}
robot: {radius: 0.15, start: {position: [1.89, 1.29], heading: -2.25}}
obstacles:
  - {name: o1, shape: cylinder, center: [3.54, 1.56], radius: 0.31}
  - {name: o2, shape: box, center: [3.85, 1.71], size: [0.3, 0.41], yaw: 1.48}
  - {name: o3, shape: box, center: [3.63, 1.59], size: [1.09, 0.3], yaw: 1.35}
  - {name: o4, shape: box, center: [2.47, 2.78], size: [1.16, 0.38], yaw: 2.29}
  - {name: o5, shape: box, center: [0.6, 2.32], size: [1.2, 0.41]}
  - {name: o6, shape: cylinder, center: [2.71, 2.22], radius: 0.23}
  - {name: o7, shape: cylinder, center: [1.2, 2.32], radius: 0.32}
regions:
  a: {shape: rect, center: [3.7, 2.95], size: [0.76, 0.76], color: blue}
  b: {shape: circle, center: [0.56, 3.13], radius: 0.32, color: yellow}
  c: {shape: rect, center: [4.35, 1.03], size: [0.54, 0.54], color: green}
task: {formula: "((X c & c) -> ((c <-> a) U (a R b))) & G F a"}
cost: {d_safe: 0.15, limit: 900.0}
episode: {max_steps: 400}
