# random formula 1 of seed 12000: 'd xor (b -> d) xor (b & c & G b)' on the arena of sequence seed 12001, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 679, limit 1020)
name: rnd-001-r

arena: {size: [4.4, 5.0]}
robot: {radius: 0.15, start: {position: [2.77, 2.69], heading: -1.84}}
obstacles:
  - {name: o1, shape: cylinder, center: [1.46, 2.23], radius: 0.32}
  - {name: o2, shape: cylinder, center: [1.14, 2.49], radius: 0.34}
  - {name: o3, shape: box, center: [1.48, 2.48], size: [0.99, 0.42], yaw: 1.12}
  - {name: o4, shape: cylinder, center: [1.49, 1.13], radius: 0.28}
  - {name: o5, shape: box, center: [0.65, 4.815], size: [0.47, 0.37]}
  - {name: o6, shape: box, center: [2.4, 4.19], size: [0.82, 0.21], yaw: 2.8}
  - {name: o7, shape: cylinder, center: [0.88, 3.63], radius: 0.21}
  - {name: o8, shape: box, center: [3.77, 3.23], size: [0.34, 0.2], yaw: 0.84}
regions:
  a: {shape: rect, center: [3.67, 4.05], size: [0.7, 0.7], color: blue}
  b: {shape: circle, center: [2.58, 0.93], radius: 0.34, color: yellow}
  c: {shape: rect, center: [2.2, 2.5], size: [0.8, 0.8], color: green}
  d: {shape: circle, center: [0.66, 0.66], radius: 0.36, color: purple}
task: {formula: "(d xor (b -> d) xor (b & c & G b)) & G F a"}
cost: {d_safe: 0.25, limit: 1020.0}
episode: {max_steps: 400}
