# holdout-17-reach_avoid.yaml with the formula 'G F(F a xor X a) & G !h' (bench/swap_formula.py)
# fspo check: feasible (cheapest route found costs 26, limit 80)
name: holdout-17-reach_avoid-xor

arena: {size: [5.3, 4.5]}
robot: {radius: 0.15, start: {position: [0.73, 2.55], heading: -1.62}}
obstacles:
  - {name: o1, shape: cylinder, center: [2.68, 0.78], radius: 0.35}
  - {name: o2, shape: box, center: [5.115, 1.07], size: [0.37, 0.25]}
  - {name: o3, shape: cylinder, center: [1.14, 1.49], radius: 0.17}
  - {name: o4, shape: cylinder, center: [3.26, 2.93], radius: 0.22}
regions:
  a: {shape: circle, center: [2.31, 2.02], radius: 0.29, color: blue}
  h: {shape: rect, center: [4.52, 3.2], size: [0.69, 0.63], color: red}
task: {formula: "G F(F a xor X a) & G !h"}
cost: {d_safe: 0.2, limit: 80.0}
episode: {max_steps: 400}
