# dac pattern 8: 'G((p0 & !p1) -> (!p1 W (!p1 & p2)))' on the arena of sequence seed 9008, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 514, limit 780)
name: dac-08-r

arena: {size: [4.2, 4.9]}
robot: {radius: 0.15, start: {position: [1.82, 1.34], heading: -1.63}}
obstacles:
  - {name: o1, shape: box, center: [1.61, 2.87], size: [0.58, 0.47], yaw: 1.3}
  - {name: o2, shape: cylinder, center: [2.4, 4.09], radius: 0.34}
  - {name: o3, shape: box, center: [0.255, 4.4], size: [0.51, 0.24]}
  - {name: o4, shape: cylinder, center: [2.57, 4.11], radius: 0.19}
regions:
  a: {shape: rect, center: [1.51, 3.79], size: [0.62, 0.62], color: blue}
  b: {shape: rect, center: [3.28, 4.3], size: [0.54, 0.54], color: yellow}
  c: {shape: circle, center: [2.95, 3.26], radius: 0.32, color: green}
task: {formula: "(G((a & !b) -> (!b W (!b & c)))) & G F a"}
cost: {d_safe: 0.25, limit: 780.0}
episode: {max_steps: 400}
