# random formula 16 of seed 12000: '((d -> d) W d W d) <-> F G b' on the arena of sequence seed 12016, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 502, limit 760)
name: rnd-016-w

arena: {size: [3.6, 5.3]}
robot: {radius: 0.15, start: {position: [2.31, 2.1], heading: 1.0}}
obstacles:
  - {name: o1, shape: cylinder, center: [1.98, 3.58], radius: 0.26}
  - {name: o2, shape: cylinder, center: [2.24, 3.63], radius: 0.29}
  - {name: o3, shape: cylinder, center: [2.27, 3.34], radius: 0.19}
  - {name: o4, shape: box, center: [0.75, 1.08], size: [0.59, 0.4], yaw: 3.01}
  - {name: o5, shape: box, center: [3.17, 0.78], size: [0.86, 0.22]}
  - {name: o6, shape: box, center: [1.07, 1.0], size: [0.49, 1.05]}
regions:
  b: {shape: circle, center: [2.73, 4.5], radius: 0.38, color: yellow}
  d: {shape: circle, center: [1.8, 2.65], radius: 0.31, color: purple}
task: {formula: "((d -> d) W d W d) <-> F G b"}
cost: {d_safe: 0.25, limit: 760.0}
episode: {max_steps: 400}
