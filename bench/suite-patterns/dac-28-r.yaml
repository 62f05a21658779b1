# dac pattern 28: 'G((p0 & !p1 & Fp1) -> ((p2 -> (!p1 U (!p1 & p3))) U p1))' on the arena of sequence seed 9028, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 255, limit 390)
name: dac-28-r

arena: {size: [5.3, 4.8]}
robot: {radius: 0.15, start: {position: [0.88, 3.72], heading: -3.11}}
obstacles:
  - {name: o1, shape: box, center: [3.89, 1.6], size: [0.57, 0.29], yaw: 2.37}
  - {name: o2, shape: cylinder, center: [3.92, 1.3], radius: 0.25}
  - {name: o3, shape: cylinder, center: [1.85, 2.31], radius: 0.35}
regions:
  a: {shape: circle, center: [4.32, 2.27], radius: 0.34, color: blue}
  b: {shape: rect, center: [3.4, 3.87], size: [0.56, 0.56], color: yellow}
  c: {shape: rect, center: [1.07, 0.96], size: [0.76, 0.76], color: green}
  d: {shape: rect, center: [2.29, 1.12], size: [0.52, 0.52], color: purple}
task: {formula: "(G((a & !b & Fb) -> ((c -> (!b U (!b & d))) U b))) & G F a"}
cost: {d_safe: 0.25, limit: 390.0}
episode: {max_steps: 400}
