# random formula 19 of seed 11000: '((c U b) U X c) -> X d' on the arena of sequence seed 11019, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 18, limit 70)
name: rnd-019-r

arena: {size: [5.6, 4.1]}
robot: {radius: 0.15, start: {position: [2.19, 1.7], heading: -1.31}}
obstacles:
  - {name: o1, shape: box, center: [5.0, 3.11], size: [1.2, 0.36]}
  - {name: o2, shape: box, center: [0.325, 2.57], size: [0.65, 0.32]}
  - {name: o3, shape: cylinder, center: [4.27, 2.0], radius: 0.2}
  - {name: o4, shape: box, center: [4.46, 1.8], size: [0.25, 0.68]}
  - {name: o5, shape: box, center: [4.99, 0.235], size: [0.45, 0.47]}
  - {name: o6, shape: box, center: [2.31, 3.95], size: [0.37, 0.3]}
  - {name: o7, shape: cylinder, center: [4.68, 3.31], radius: 0.26}
  - {name: o8, shape: cylinder, center: [1.68, 2.35], radius: 0.19}
regions:
  a: {shape: circle, center: [3.59, 2.9], radius: 0.39, color: blue}
  b: {shape: rect, center: [3.83, 1.08], size: [0.62, 0.62], color: yellow}
  c: {shape: circle, center: [1.42, 3.49], radius: 0.34, color: green}
  d: {shape: circle, center: [0.68, 1.14], radius: 0.34, color: purple}
task: {formula: "(((c U b) U X c) -> X d) & G F a"}
cost: {d_safe: 0.15, limit: 70.0}
episode: {max_steps: 400}
