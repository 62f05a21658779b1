# dac pattern 20: '!p0 W p1' on the arena of sequence seed 9020, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 46, limit 100)
name: dac-20-r

arena: {size: [4.4, 4.5]}
robot: {radius: 0.15, start: {position: [2.13, 3.19], heading: 2.33}}
obstacles:
  - {name: o1, shape: cylinder, center: [3.27, 1.87], radius: 0.34}
  - {name: o2, shape: box, center: [3.61, 1.8], size: [0.33, 0.23], yaw: 0.87}
  - {name: o3, shape: cylinder, center: [3.42, 1.61], radius: 0.29}
regions:
  a: {shape: circle, center: [1.26, 0.77], radius: 0.3, color: blue}
  b: {shape: rect, center: [0.71, 2.37], size: [0.56, 0.56], color: yellow}
task: {formula: "(!a W b) & G F a"}
cost: {d_safe: 0.25, limit: 100.0}
episode: {max_steps: 400}
