# random formula 56 of seed 12000: '(b xor b xor c) R (c <-> (d U b))' on the arena of sequence seed 12056, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 162, limit 250)
name: rnd-056-r

arena: {size: [3.9, 4.1]}
robot: {radius: 0.15, start: {position: [1.93, 3.31], heading: 1.11}}
obstacles:
  - {name: o1, shape: box, center: [3.08, 1.72], size: [0.65, 0.33], yaw: 1.6}
  - {name: o2, shape: box, center: [1.06, 1.88], size: [0.62, 0.21], yaw: 1.19}
  - {name: o3, shape: cylinder, center: [1.27, 1.97], radius: 0.25}
regions:
  a: {shape: rect, center: [2.12, 1.35], size: [0.72, 0.72], color: blue}
  b: {shape: circle, center: [0.97, 0.98], radius: 0.28, color: yellow}
  c: {shape: circle, center: [3.19, 0.7], radius: 0.37, color: green}
  d: {shape: circle, center: [1.95, 2.05], radius: 0.32, color: purple}
task: {formula: "((b xor b xor c) R (c <-> (d U b))) & G F a"}
cost: {d_safe: 0.25, limit: 250.0}
episode: {max_steps: 400}
