# random formula 26 of seed 11000: '((a U d) W b) -> c' on the arena of sequence seed 11026, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 39, limit 90)
name: rnd-026-r

arena: {size: [3.5, 5.7]}
robot: {radius: 0.15, start: {position: [1.45, 3.54], heading: 2.5}}
obstacles:
  - {name: o1, shape: box, center: [0.465, 1.82], size: [0.93, 0.45]}
  - {name: o2, shape: box, center: [1.2, 0.87], size: [0.34, 0.29], yaw: 3.03}
  - {name: o3, shape: box, center: [1.05, 5.295], size: [0.38, 0.81]}
  - {name: o4, shape: cylinder, center: [0.92, 1.74], radius: 0.2}
  - {name: o5, shape: cylinder, center: [0.91, 4.89], radius: 0.25}
  - {name: o6, shape: box, center: [1.39, 0.74], size: [0.83, 0.27]}
regions:
  a: {shape: circle, center: [1.85, 1.6], radius: 0.4, color: blue}
  b: {shape: rect, center: [2.2, 5.09], size: [0.58, 0.58], color: yellow}
  c: {shape: rect, center: [2.83, 0.62], size: [0.66, 0.66], color: green}
  d: {shape: rect, center: [2.96, 2.71], size: [0.54, 0.54], color: purple}
task: {formula: "(((a U d) W b) -> c) & G F a"}
cost: {d_safe: 0.25, limit: 90.0}
episode: {max_steps: 400}
