# beem pattern 7: 'G(p0 -> (p1 R !p2))' on the arena of sequence seed 9007, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 176, limit 270)
name: beem-07-r

arena: {size: [5.5, 5.2]}
robot: {radius: 0.15, start: {position: [3.18, 1.64], heading: -1.02}}
obstacles:
  - {name: o1, shape: cylinder, center: [1.38, 4.23], radius: 0.21}
  - {name: o2, shape: cylinder, center: [1.55, 4.02], radius: 0.16}
  - {name: o3, shape: cylinder, center: [2.03, 1.24], radius: 0.24}
  - {name: o4, shape: box, center: [2.33, 4.78], size: [0.28, 0.84]}
  - {name: o5, shape: cylinder, center: [3.18, 3.76], radius: 0.29}
  - {name: o6, shape: box, center: [2.95, 0.275], size: [0.31, 0.55]}
regions:
  a: {shape: rect, center: [0.59, 2.93], size: [0.58, 0.58], color: blue}
  b: {shape: rect, center: [4.73, 3.86], size: [0.7, 0.7], color: yellow}
  c: {shape: rect, center: [0.7, 1.47], size: [0.7, 0.7], color: green}
task: {formula: "(G(a -> (b R !c))) & G F a"}
cost: {d_safe: 0.25, limit: 270.0}
episode: {max_steps: 400}
