# random formula 40 of seed 11000: 'X(b -> a) xor ((c W b) U (d M b))' on the arena of sequence seed 11040, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 234, limit 360)
name: rnd-040-r

arena: {size: [5.9, 5.7]}
robot: {radius: 0.15, start: {position: [4.3, 4.45], heading: -3.14}}
obstacles:
  - {name: o1, shape: box, center: [1.9, 2.93], size: [0.61, 0.23], yaw: 2.66}
  - {name: o2, shape: box, center: [5.575, 0.79], size: [0.65, 0.39]}
  - {name: o3, shape: cylinder, center: [1.35, 0.88], radius: 0.21}
  - {name: o4, shape: cylinder, center: [1.56, 0.73], radius: 0.17}
  - {name: o5, shape: box, center: [3.76, 0.23], size: [0.41, 0.46]}
  - {name: o6, shape: box, center: [3.55, 0.175], size: [0.25, 0.35]}
  - {name: o7, shape: box, center: [5.445, 3.46], size: [0.91, 0.37]}
  - {name: o8, shape: cylinder, center: [2.75, 3.9], radius: 0.33}
  - {name: o9, shape: cylinder, center: [1.58, 3.17], radius: 0.29}
  - {name: o10, shape: cylinder, center: [3.26, 1.71], radius: 0.27}
  - {name: o11, shape: cylinder, center: [4.99, 3.62], radius: 0.33}
  - {name: o12, shape: cylinder, center: [2.21, 1.62], radius: 0.34}
  - {name: o13, shape: cylinder, center: [2.71, 4.35], radius: 0.35}
regions:
  a: {shape: rect, center: [1.23, 3.96], size: [0.62, 0.62], color: blue}
  b: {shape: circle, center: [5.29, 1.6], radius: 0.35, color: yellow}
  c: {shape: rect, center: [3.95, 1.09], size: [0.6, 0.6], color: green}
  d: {shape: circle, center: [4.39, 2.59], radius: 0.33, color: purple}
task: {formula: "(X(b -> a) xor ((c W b) U (d M b))) & G F a"}
cost: {d_safe: 0.15, limit: 360.0}
episode: {max_steps: 400}
