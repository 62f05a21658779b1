# dac pattern 27: 'G(p0 -> G(p1 -> Fp2))' on the arena of sequence seed 9027, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 257, limit 390)
name: dac-27-w

arena: {size: [4.1, 4.4]}
robot: {radius: 0.15, start: {position: [1.12, 0.99], heading: -1.16}}
obstacles:
  - {name: o1, shape: box, center: [3.25, 0.89], size: [0.65, 0.43], yaw: 2.7}
  - {name: o2, shape: box, center: [1.48, 1.95], size: [0.47, 0.38], yaw: 0.26}
  - {name: o3, shape: cylinder, center: [2.77, 0.84], radius: 0.33}
  - {name: o4, shape: box, center: [3.15, 2.35], size: [0.41, 0.45], yaw: 1.92}
  - {name: o5, shape: box, center: [2.66, 3.49], size: [0.52, 0.23], yaw: 3.09}
  - {name: o6, shape: cylinder, center: [1.71, 2.19], radius: 0.31}
  - {name: o7, shape: cylinder, center: [2.94, 1.22], radius: 0.21}
regions:
  a: {shape: rect, center: [0.63, 3.24], size: [0.74, 0.74], color: blue}
  b: {shape: circle, center: [1.78, 3.65], radius: 0.27, color: yellow}
  c: {shape: rect, center: [2.05, 2.2], size: [0.74, 0.74], color: green}
task: {formula: "G(a -> G(b -> Fc))"}
cost: {d_safe: 0.15, limit: 390.0}
episode: {max_steps: 400}
