# random formula 36 of seed 11000: 'F d | (c W (c <-> b))' on the arena of sequence seed 11036, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 148, limit 230)
name: rnd-036-r

arena: {size: [5.5, 3.9]}
robot: {radius: 0.15, start: {position: [0.72, 1.74], heading: 0.96}}
obstacles:
  - {name: o1, shape: box, center: [2.65, 0.76], size: [0.36, 0.22], yaw: 1.26}
  - {name: o2, shape: cylinder, center: [4.64, 2.5], radius: 0.16}
  - {name: o3, shape: cylinder, center: [2.85, 1.63], radius: 0.16}
regions:
  a: {shape: rect, center: [3.53, 1.75], size: [0.5, 0.5], color: blue}
  b: {shape: circle, center: [4.33, 0.67], radius: 0.38, color: yellow}
  c: {shape: circle, center: [3.61, 3.05], radius: 0.27, color: green}
  d: {shape: circle, center: [2.36, 2.58], radius: 0.37, color: purple}
task: {formula: "(F d | (c W (c <-> b))) & G F a"}
cost: {d_safe: 0.2, limit: 230.0}
episode: {max_steps: 400}
