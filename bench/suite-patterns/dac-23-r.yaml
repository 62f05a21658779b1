# dac pattern 23: 'G((p0 & !p1 & Fp1) -> (!p2 U (p1 | p3)))' on the arena of sequence seed 9023, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 5, limit 60)
name: dac-23-r

arena: {size: [6.0, 4.0]}
robot: {radius: 0.15, start: {position: [1.15, 3.22], heading: -0.21}}
obstacles:
  - {name: o1, shape: cylinder, center: [4.15, 1.26], radius: 0.21}
  - {name: o2, shape: box, center: [5.18, 0.485], size: [0.22, 0.97]}
  - {name: o3, shape: box, center: [5.29, 0.84], size: [0.44, 0.33], yaw: 0.49}
regions:
  a: {shape: circle, center: [1.37, 1.08], radius: 0.29, color: blue}
  b: {shape: circle, center: [4.04, 2.4], radius: 0.36, color: yellow}
  c: {shape: circle, center: [2.72, 2.3], radius: 0.36, color: green}
  d: {shape: circle, center: [5.04, 1.67], radius: 0.33, color: purple}
task: {formula: "(G((a & !b & Fb) -> (!c U (b | d)))) & G F a"}
cost: {d_safe: 0.15, limit: 60.0}
episode: {max_steps: 400}
