# beem pattern 14: 'G((p0 & p1) -> (!p1 R (p0 | !p1)))' on the arena of sequence seed 9014, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 11, limit 70)
name: beem-14-r

arena: {size: [5.8, 4.5]}
robot: {radius: 0.15, start: {position: [3.75, 1.96], heading: 2.31}}
obstacles:
  - {name: o1, shape: box, center: [3.48, 3.31], size: [0.56, 0.2], yaw: 0.47}
  - {name: o2, shape: box, center: [5.42, 4.335], size: [0.33, 0.33]}
  - {name: o3, shape: box, center: [3.25, 3.53], size: [0.62, 0.36], yaw: 2.49}
  - {name: o4, shape: box, center: [0.52, 3.36], size: [1.04, 0.26]}
  - {name: o5, shape: box, center: [3.36, 3.53], size: [1.08, 0.21]}
  - {name: o6, shape: box, center: [2.82, 2.58], size: [0.35, 0.28], yaw: 1.92}
regions:
  a: {shape: rect, center: [1.97, 2.09], size: [0.78, 0.78], color: blue}
  b: {shape: circle, center: [0.88, 1.13], radius: 0.33, color: yellow}
task: {formula: "(G((a & b) -> (!b R (a | !b)))) & G F a"}
cost: {d_safe: 0.15, limit: 70.0}
episode: {max_steps: 400}
