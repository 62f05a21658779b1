# random formula 8 of seed 12000: '(!a xor (c xor d)) | ((b U d) & (d W a))' on the arena of sequence seed 12008, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 212, limit 320)
name: rnd-008-r

arena: {size: [4.0, 4.7]}
robot: {radius: 0.15, start: {position: [2.04, 3.0], heading: -1.91}}
obstacles:
  - {name: o1, shape: cylinder, center: [1.3, 1.92], radius: 0.26}
  - {name: o2, shape: box, center: [3.04, 3.01], size: [0.43, 0.34], yaw: 2.97}
  - {name: o3, shape: cylinder, center: [1.44, 2.18], radius: 0.23}
  - {name: o4, shape: box, center: [2.96, 4.04], size: [0.72, 0.29], yaw: 3.08}
  - {name: o5, shape: box, center: [2.94, 4.405], size: [0.49, 0.59]}
  - {name: o6, shape: box, center: [1.04, 2.03], size: [0.94, 0.45]}
  - {name: o7, shape: box, center: [1.67, 1.96], size: [1.09, 0.24], yaw: 1.88}
regions:
  a: {shape: rect, center: [0.66, 1.16], size: [0.74, 0.74], color: blue}
  b: {shape: circle, center: [3.41, 1.71], radius: 0.27, color: yellow}
  c: {shape: circle, center: [1.98, 0.82], radius: 0.37, color: green}
  d: {shape: rect, center: [3.28, 0.54], size: [0.6, 0.6], color: purple}
task: {formula: "((!a xor (c xor d)) | ((b U d) & (d W a))) & G F a"}
cost: {d_safe: 0.2, limit: 320.0}
episode: {max_steps: 400}
