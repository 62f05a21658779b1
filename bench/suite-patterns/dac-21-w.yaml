# dac pattern 21: 'Fp0 -> (!p1 U (p0 | p2))' on the arena of sequence seed 9021, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 13, limit 70)
name: dac-21-w

arena: {size: [5.8, 6.0]}
robot: {radius: 0.15, start: {position: [1.04, 3.29], heading: -1.78}}
obstacles:
  - {name: o1, shape: cylinder, center: [4.71, 4.41], radius: 0.34}
  - {name: o2, shape: box, center: [5.05, 4.43], size: [0.36, 0.45], yaw: 0.07}
  - {name: o3, shape: cylinder, center: [1.5, 2.44], radius: 0.27}
  - {name: o4, shape: cylinder, center: [1.77, 2.37], radius: 0.2}
regions:
  a: {shape: rect, center: [3.01, 2.12], size: [0.62, 0.62], color: blue}
  b: {shape: circle, center: [3.32, 3.81], radius: 0.27, color: yellow}
  c: {shape: rect, center: [4.7, 0.76], size: [0.7, 0.7], color: green}
task: {formula: "Fa -> (!b U (a | c))"}
cost: {d_safe: 0.15, limit: 70.0}
episode: {max_steps: 400}
