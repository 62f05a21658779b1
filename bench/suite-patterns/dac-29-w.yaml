# dac pattern 29: 'G((p0 & !p1) -> ((p2 -> (!p1 U (!p1 & p3))) W p1))' on the arena of sequence seed 9029, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 13, limit 70)
name: dac-29-w

arena: {size: [5.4, 4.7]}
robot: {radius: 0.15, start: {position: [4.26, 3.45], heading: -2.21}}
obstacles:
  - {name: o1, shape: box, center: [0.51, 0.26], size: [0.22, 0.52]}
  - {name: o2, shape: box, center: [0.58, 3.35], size: [1.16, 0.28]}
  - {name: o3, shape: box, center: [1.16, 3.37], size: [0.41, 0.25], yaw: 1.14}
regions:
  a: {shape: rect, center: [3.57, 1.92], size: [0.78, 0.78], color: blue}
  b: {shape: rect, center: [2.28, 2.25], size: [0.7, 0.7], color: yellow}
  c: {shape: rect, center: [4.62, 1.14], size: [0.54, 0.54], color: green}
  d: {shape: circle, center: [2.4, 3.97], radius: 0.33, color: purple}
task: {formula: "G((a & !b) -> ((c -> (!b U (!b & d))) W b))"}
cost: {d_safe: 0.25, limit: 70.0}
episode: {max_steps: 400}
