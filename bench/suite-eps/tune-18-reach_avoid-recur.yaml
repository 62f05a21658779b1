# tune-18-reach_avoid.yaml with the formula 'G F a & F G !b & G !h' (bench/swap_formula.py)
# fspo check: feasible (cheapest route found costs 241, limit 370)
name: tune-18-reach_avoid-recur

arena: {size: [5.2, 5.8]}
robot: {radius: 0.15, start: {position: [2.51, 2.96], heading: 1.36}}
obstacles:
  - {name: o1, shape: box, center: [3.16, 0.77], size: [0.35, 0.29], yaw: 2.04}
  - {name: o2, shape: cylinder, center: [3.94, 4.06], radius: 0.25}
  - {name: o3, shape: box, center: [1.19, 0.245], size: [0.35, 0.49]}
  - {name: o4, shape: box, center: [4.82, 1.33], size: [0.76, 0.24]}
  - {name: o5, shape: cylinder, center: [3.65, 5.03], radius: 0.3}
  - {name: o6, shape: box, center: [2.95, 0.99], size: [0.85, 0.4]}
  - {name: o7, shape: cylinder, center: [1.04, 4.69], radius: 0.24}
regions:
  a: {shape: circle, center: [1.91, 1.11], radius: 0.31, color: blue}
  b: {shape: circle, center: [0.63, 3.89], radius: 0.37, color: yellow}
  h: {shape: rect, center: [3.95, 4.79], size: [0.44, 0.89], color: red}
task: {formula: "G F a & F G !b & G !h"}
cost: {d_safe: 0.2, limit: 370.0}
episode: {max_steps: 400}
