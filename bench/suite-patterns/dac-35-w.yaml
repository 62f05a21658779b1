# dac pattern 35: 'F(p0 & XFp1) -> (!p0 U p2)' on the arena of sequence seed 9035, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 3, limit 60)
name: dac-35-w

arena: {size: [5.2, 3.6]}
robot: {radius: 0.15, start: {position: [3.1, 2.41], heading: 2.96}}
obstacles:
  - {name: o1, shape: box, center: [4.61, 1.62], size: [1.18, 0.35]}
  - {name: o2, shape: box, center: [3.98, 3.41], size: [0.29, 0.38]}
  - {name: o3, shape: cylinder, center: [2.38, 0.74], radius: 0.25}
  - {name: o4, shape: cylinder, center: [0.83, 2.26], radius: 0.17}
regions:
  a: {shape: rect, center: [1.71, 1.52], size: [0.76, 0.76], color: blue}
  b: {shape: circle, center: [0.77, 0.68], radius: 0.37, color: yellow}
  c: {shape: rect, center: [3.25, 0.79], size: [0.68, 0.68], color: green}
task: {formula: "F(a & XFb) -> (!a U c)"}
cost: {d_safe: 0.25, limit: 60.0}
episode: {max_steps: 400}
