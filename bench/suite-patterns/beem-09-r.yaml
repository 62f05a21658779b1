# beem pattern 9: 'G(p0 -> F(p1 | p2))' on the arena of sequence seed 9009, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 19, limit 70)
name: beem-09-r

arena: {size: [4.6, 3.8]}
robot: {radius: 0.15, start: {position: [3.07, 3.09], heading: 2.73}}
obstacles:
  - {name: o1, shape: box, center: [0.96, 1.55], size: [1.09, 0.42], yaw: 2.27}
  - {name: o2, shape: cylinder, center: [1.22, 1.0], radius: 0.28}
  - {name: o3, shape: cylinder, center: [0.94, 1.12], radius: 0.26}
  - {name: o4, shape: box, center: [0.54, 3.56], size: [0.39, 0.48]}
  - {name: o5, shape: cylinder, center: [0.93, 2.06], radius: 0.24}
regions:
  a: {shape: rect, center: [3.63, 1.37], size: [0.78, 0.78], color: blue}
  b: {shape: rect, center: [2.28, 1.06], size: [0.72, 0.72], color: yellow}
  c: {shape: circle, center: [1.44, 2.83], radius: 0.34, color: green}
task: {formula: "(G(a -> F(b | c))) & G F a"}
cost: {d_safe: 0.2, limit: 70.0}
episode: {max_steps: 400}
