# random formula 36 of seed 12000: 'F(!c U F b)' on the arena of sequence seed 12036, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 140, limit 220)
name: rnd-036-w

arena: {size: [4.1, 5.1]}
robot: {radius: 0.15, start: {position: [1.65, 1.22], heading: 2.17}}
obstacles:
  - {name: o1, shape: box, center: [2.24, 3.19], size: [0.61, 0.37], yaw: 2.85}
  - {name: o2, shape: box, center: [1.15, 2.86], size: [0.96, 0.41], yaw: 1.64}
  - {name: o3, shape: cylinder, center: [0.91, 2.57], radius: 0.19}
  - {name: o4, shape: box, center: [2.59, 3.32], size: [0.9, 0.27], yaw: 0.58}
  - {name: o5, shape: cylinder, center: [0.91, 2.6], radius: 0.34}
  - {name: o6, shape: box, center: [0.43, 4.585], size: [0.4, 1.03]}
regions:
  b: {shape: rect, center: [1.59, 4.33], size: [0.54, 0.54], color: yellow}
  c: {shape: rect, center: [2.97, 4.45], size: [0.62, 0.62], color: green}
task: {formula: "F(!c U F b)"}
cost: {d_safe: 0.15, limit: 220.0}
episode: {max_steps: 300}
