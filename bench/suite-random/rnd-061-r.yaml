# random formula 61 of seed 11000: 'F(!d xor (d R b))' on the arena of sequence seed 11061, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 338, limit 510)
name: rnd-061-r

arena: {size: [4.3, 3.9]}
robot: {radius: 0.15, start: {position: [3.4, 0.78], heading: 3.06}}
obstacles:
  - {name: o1, shape: box, center: [0.76, 1.65], size: [0.56, 0.49], yaw: 1.7}
  - {name: o2, shape: box, center: [1.04, 1.6], size: [0.46, 0.27]}
  - {name: o3, shape: box, center: [0.81, 1.59], size: [0.59, 0.23], yaw: 1.08}
  - {name: o4, shape: box, center: [3.835, 1.76], size: [0.93, 0.47]}
  - {name: o5, shape: box, center: [2.09, 3.705], size: [0.32, 0.39]}
regions:
  a: {shape: circle, center: [1.71, 0.59], radius: 0.25, color: blue}
  b: {shape: circle, center: [2.36, 2.6], radius: 0.37, color: yellow}
  d: {shape: rect, center: [3.6, 2.93], size: [0.66, 0.66], color: purple}
task: {formula: "(F(!d xor (d R b))) & G F a"}
cost: {d_safe: 0.25, limit: 510.0}
episode: {max_steps: 400}
