# beem pattern 19: 'GF(p0 | p1) & GF(p1 | p2)' on the arena of sequence seed 9019, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 150, limit 230)
name: beem-19-r

arena: {size: [5.7, 4.3]}
robot: {radius: 0.15, start: {position: [2.31, 1.42], heading: -2.57}}
obstacles:
  - {name: o1, shape: box, center: [3.04, 2.18], size: [0.6, 0.44], yaw: 0.42}
  - {name: o2, shape: cylinder, center: [2.68, 2.32], radius: 0.34}
  - {name: o3, shape: box, center: [1.15, 0.6], size: [0.36, 1.2]}
  - {name: o4, shape: box, center: [3.94, 0.195], size: [0.49, 0.39]}
  - {name: o5, shape: box, center: [3.11, 2.63], size: [0.61, 0.38], yaw: 2.88}
  - {name: o6, shape: box, center: [2.74, 2.66], size: [1.17, 0.42]}
  - {name: o7, shape: box, center: [0.405, 2.4], size: [0.81, 0.34]}
  - {name: o8, shape: box, center: [5.525, 3.38], size: [0.35, 0.39]}
regions:
  a: {shape: circle, center: [3.53, 3.74], radius: 0.31, color: blue}
  b: {shape: rect, center: [3.84, 1.51], size: [0.56, 0.56], color: yellow}
  c: {shape: circle, center: [5.07, 2.34], radius: 0.33, color: green}
task: {formula: "(GF(a | b) & GF(b | c)) & G F a"}
cost: {d_safe: 0.2, limit: 230.0}
episode: {max_steps: 400}
