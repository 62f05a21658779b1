# random formula 57 of seed 11000: '(d -> b) <-> (b | b) <-> (b & b)' on the arena of sequence seed 11057, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 5, limit 60)
name: rnd-057-r

arena: {size: [5.0, 5.6]}
robot: {radius: 0.15, start: {position: [2.18, 4.83], heading: 2.02}}
obstacles:
  - {name: o1, shape: box, center: [4.42, 5.14], size: [0.28, 0.92]}
  - {name: o2, shape: box, center: [4.28, 4.89], size: [0.33, 0.49]}
  - {name: o3, shape: box, center: [0.415, 4.31], size: [0.83, 0.46]}
  - {name: o4, shape: box, center: [0.48, 1.8], size: [0.96, 0.21]}
  - {name: o5, shape: cylinder, center: [4.19, 4.64], radius: 0.18}
regions:
  a: {shape: rect, center: [3.08, 3.2], size: [0.76, 0.76], color: blue}
  b: {shape: rect, center: [4.4, 2.86], size: [0.68, 0.68], color: yellow}
  d: {shape: rect, center: [1.0, 3.42], size: [0.78, 0.78], color: purple}
task: {formula: "((d -> b) <-> (b | b) <-> (b & b)) & G F a"}
cost: {d_safe: 0.15, limit: 60.0}
episode: {max_steps: 400}
