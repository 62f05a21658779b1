# dac pattern 10: '!p0 W (p0 W (!p0 W (p0 W G!p0)))' on the arena of sequence seed 9010, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 230, limit 350)
name: dac-10-r

arena: {size: [4.3, 4.9]}
robot: {radius: 0.15, start: {position: [2.99, 1.13], heading: -1.77}}
obstacles:
  - {name: o1, shape: box, center: [1.34, 4.36], size: [0.43, 1.08]}
  - {name: o2, shape: box, center: [3.4, 3.04], size: [0.3, 0.32], yaw: 0.92}
  - {name: o3, shape: box, center: [2.04, 2.56], size: [0.87, 0.35], yaw: 1.19}
  - {name: o4, shape: box, center: [1.23, 1.3], size: [0.8, 0.22], yaw: 2.67}
regions:
  a: {shape: circle, center: [1.18, 2.76], radius: 0.37, color: blue}
task: {formula: "(!a W (a W (!a W (a W G!a)))) & G F a"}
cost: {d_safe: 0.15, limit: 350.0}
episode: {max_steps: 200}
