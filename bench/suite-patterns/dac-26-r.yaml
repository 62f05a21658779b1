# dac pattern 26: 'Fp0 -> ((p1 -> (!p0 U (!p0 & p2))) U p0)' on the arena of sequence seed 9026, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 109, limit 170)
name: dac-26-r

arena: {size: [4.2, 4.0]}
robot: {radius: 0.15, start: {position: [2.33, 2.13], heading: -0.84}}
obstacles:
  - {name: o1, shape: box, center: [0.265, 0.35], size: [0.53, 0.3]}
  - {name: o2, shape: box, center: [1.95, 0.43], size: [0.49, 0.86]}
  - {name: o3, shape: cylinder, center: [3.23, 0.64], radius: 0.17}
  - {name: o4, shape: box, center: [1.12, 2.82], size: [1.03, 0.5], yaw: 1.63}
regions:
  a: {shape: rect, center: [0.72, 1.53], size: [0.76, 0.76], color: blue}
  b: {shape: circle, center: [3.39, 3.32], radius: 0.3, color: yellow}
  c: {shape: rect, center: [2.1, 2.0], size: [0.78, 0.78], color: green}
task: {formula: "(Fa -> ((b -> (!a U (!a & c))) U a)) & G F a"}
cost: {d_safe: 0.2, limit: 170.0}
episode: {max_steps: 400}
