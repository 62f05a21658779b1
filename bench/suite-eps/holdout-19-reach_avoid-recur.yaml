# holdout-19-reach_avoid.yaml with the formula 'G F a & F G !b & G !h' (bench/swap_formula.py)
# fspo check: feasible (cheapest route found costs 1, limit 60)
name: holdout-19-reach_avoid-recur

arena: {size: [5.2, 5.9]}
robot: {radius: 0.15, start: {position: [3.55, 4.02], heading: 2.87}}
obstacles:
  - {name: o1, shape: box, center: [3.48, 5.57], size: [0.44, 0.66]}
  - {name: o2, shape: cylinder, center: [3.67, 1.98], radius: 0.17}
  - {name: o3, shape: cylinder, center: [3.45, 5.24], radius: 0.16}
regions:
  a: {shape: rect, center: [1.98, 3.56], size: [0.68, 0.68], color: blue}
  b: {shape: rect, center: [1.95, 0.76], size: [0.64, 0.64], color: yellow}
  h: {shape: rect, center: [1.74, 2.17], size: [0.37, 0.66], color: red}
task: {formula: "G F a & F G !b & G !h"}
cost: {d_safe: 0.25, limit: 60.0}
episode: {max_steps: 400}
