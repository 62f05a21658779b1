# random formula 4 of seed 12000: 'X d -> (b xor (c xor a))' on the arena of sequence seed 12004, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 17, limit 70)
name: rnd-004-r

arena: {size: [4.5, 5.7]}
robot: {radius: 0.15, start: {position: [1.57, 4.63], heading: 2.18}}
obstacles:
  - {name: o1, shape: cylinder, center: [2.47, 4.44], radius: 0.23}
  - {name: o2, shape: cylinder, center: [2.14, 1.34], radius: 0.27}
  - {name: o3, shape: box, center: [4.265, 3.2], size: [0.47, 0.35]}
  - {name: o4, shape: box, center: [0.95, 0.3], size: [0.49, 0.6]}
  - {name: o5, shape: box, center: [2.76, 4.16], size: [1.14, 0.22], yaw: 2.95}
  - {name: o6, shape: box, center: [4.005, 3.32], size: [0.99, 0.2]}
regions:
  a: {shape: rect, center: [1.65, 2.73], size: [0.68, 0.68], color: blue}
  b: {shape: rect, center: [0.87, 1.75], size: [0.76, 0.76], color: yellow}
  c: {shape: rect, center: [3.18, 0.66], size: [0.76, 0.76], color: green}
  d: {shape: rect, center: [3.37, 2.54], size: [0.7, 0.7], color: purple}
task: {formula: "(X d -> (b xor (c xor a))) & G F a"}
cost: {d_safe: 0.2, limit: 70.0}
episode: {max_steps: 400}
