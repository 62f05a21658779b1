# random formula 23 of seed 12000: '(X c <-> (c M b)) | d' on the arena of sequence seed 12023, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 44, limit 100)
name: rnd-023-r

arena: {size: [5.2, 5.8]}
robot: {radius: 0.15, start: {position: [2.59, 3.93], heading: -1.86}}
obstacles:
  - {name: o1, shape: box, center: [2.3, 1.65], size: [0.91, 0.37], yaw: 2.97}
  - {name: o2, shape: box, center: [2.58, 1.91], size: [0.38, 0.32]}
  - {name: o3, shape: box, center: [4.65, 3.91], size: [1.1, 0.29]}
  - {name: o4, shape: cylinder, center: [2.69, 1.75], radius: 0.34}
  - {name: o5, shape: box, center: [2.66, 1.75], size: [0.47, 0.23]}
  - {name: o6, shape: box, center: [3.79, 0.96], size: [1.03, 0.34], yaw: 2.08}
  - {name: o7, shape: box, center: [0.91, 4.06], size: [0.38, 0.43], yaw: 2.52}
  - {name: o8, shape: box, center: [4.1, 3.95], size: [0.78, 0.32], yaw: 1.0}
  - {name: o9, shape: box, center: [4.1, 3.89], size: [0.25, 1.04]}
regions:
  a: {shape: rect, center: [0.8, 1.32], size: [0.6, 0.6], color: blue}
  b: {shape: circle, center: [1.18, 2.39], radius: 0.29, color: yellow}
  c: {shape: rect, center: [0.98, 4.85], size: [0.54, 0.54], color: green}
  d: {shape: circle, center: [3.04, 0.79], radius: 0.26, color: purple}
task: {formula: "((X c <-> (c M b)) | d) & G F a"}
cost: {d_safe: 0.2, limit: 100.0}
episode: {max_steps: 400}
