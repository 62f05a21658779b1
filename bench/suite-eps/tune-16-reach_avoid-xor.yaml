# tune-16-reach_avoid.yaml with the formula 'G F(F a xor X a) & G !h' (bench/swap_formula.py)
# fspo check: feasible (cheapest route found costs 34, limit 90)
name: tune-16-reach_avoid-xor

arena: {size: [5.3, 5.6]}
robot: {radius: 0.15, start: {position: [3.98, 3.0], heading: -3.13}}
obstacles:
  - {name: o1, shape: box, center: [2.79, 3.27], size: [1.09, 0.27], yaw: 0.14}
  - {name: o2, shape: box, center: [0.92, 2.2], size: [0.61, 0.46], yaw: 2.2}
  - {name: o3, shape: cylinder, center: [2.23, 3.3], radius: 0.25}
regions:
  a: {shape: rect, center: [2.99, 4.75], size: [0.66, 0.66], color: blue}
  h: {shape: rect, center: [0.65, 3.82], size: [1.21, 0.58], color: red}
task: {formula: "G F(F a xor X a) & G !h"}
cost: {d_safe: 0.15, limit: 90.0}
episode: {max_steps: 400}
