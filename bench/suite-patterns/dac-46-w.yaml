# dac pattern 46: 'Fp0 -> ((p1 -> (!p0 U (!p0 & p2 & X(!p0 U p3)))) U p0)' on the arena of sequence seed 9046, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 5, limit 60)
name: dac-46-w

arena: {size: [4.4, 5.2]}
robot: {radius: 0.15, start: {position: [3.25, 2.31], heading: -2.61}}
obstacles:
  - {name: o1, shape: cylinder, center: [1.98, 3.09], radius: 0.17}
  - {name: o2, shape: box, center: [0.74, 4.84], size: [0.22, 0.72]}
  - {name: o3, shape: box, center: [1.91, 2.92], size: [0.6, 0.48], yaw: 0.53}
  - {name: o4, shape: box, center: [1.81, 2.94], size: [0.69, 0.45]}
  - {name: o5, shape: cylinder, center: [1.69, 0.76], radius: 0.29}
  - {name: o6, shape: box, center: [1.72, 0.48], size: [0.32, 0.96]}
  - {name: o7, shape: box, center: [2.49, 4.94], size: [0.36, 0.52]}
  - {name: o8, shape: box, center: [2.39, 4.86], size: [0.34, 0.68]}
  - {name: o9, shape: cylinder, center: [2.15, 3.2], radius: 0.15}
regions:
  a: {shape: rect, center: [3.11, 4.0], size: [0.62, 0.62], color: blue}
  b: {shape: circle, center: [0.86, 1.65], radius: 0.39, color: yellow}
  c: {shape: rect, center: [1.25, 4.06], size: [0.52, 0.52], color: green}
  d: {shape: circle, center: [3.55, 0.56], radius: 0.32, color: purple}
task: {formula: "Fa -> ((b -> (!a U (!a & c & X(!a U d)))) U a)"}
cost: {d_safe: 0.15, limit: 60.0}
episode: {max_steps: 400}
