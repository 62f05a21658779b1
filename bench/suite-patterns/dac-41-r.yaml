# dac pattern 41: 'Fp0 -> (((p1 & X(!p0 U p2)) -> X(!p0 U (p2 & Fp3))) U p0)' on the arena of sequence seed 9041, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 156, limit 240)
name: dac-41-r

arena: {size: [5.5, 4.0]}
robot: {radius: 0.15, start: {position: [2.93, 1.35], heading: 1.28}}
obstacles:
  - {name: o1, shape: box, center: [0.84, 3.73], size: [0.35, 0.54]}
  - {name: o2, shape: cylinder, center: [0.62, 2.7], radius: 0.19}
  - {name: o3, shape: cylinder, center: [2.74, 2.28], radius: 0.3}
  - {name: o4, shape: box, center: [4.13, 1.78], size: [0.56, 0.32], yaw: 0.39}
  - {name: o5, shape: cylinder, center: [0.91, 1.51], radius: 0.34}
  - {name: o6, shape: box, center: [0.225, 2.62], size: [0.45, 0.32]}
regions:
  a: {shape: circle, center: [4.8, 1.07], radius: 0.34, color: blue}
  b: {shape: circle, center: [4.62, 3.3], radius: 0.35, color: yellow}
  c: {shape: rect, center: [3.04, 3.33], size: [0.72, 0.72], color: green}
  d: {shape: circle, center: [1.82, 2.99], radius: 0.37, color: purple}
task: {formula: "(Fa -> (((b & X(!a U c)) -> X(!a U (c & Fd))) U a)) & G F a"}
cost: {d_safe: 0.2, limit: 240.0}
episode: {max_steps: 400}
