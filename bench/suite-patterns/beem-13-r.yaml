# beem pattern 13: 'G(p0 -> (p1 R (p1 | !p2)))' on the arena of sequence seed 9013, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 114, limit 180)
name: beem-13-r

arena: {size: [5.3, 5.7]}
robot: {radius: 0.15, start: {position: [3.21, 4.58], heading: -2.02}}
obstacles:
  - {name: o1, shape: box, center: [4.28, 0.49], size: [0.27, 0.98]}
  - {name: o2, shape: cylinder, center: [4.16, 0.98], radius: 0.21}
  - {name: o3, shape: box, center: [4.41, 4.28], size: [0.79, 0.2], yaw: 0.25}
  - {name: o4, shape: box, center: [0.315, 4.81], size: [0.63, 0.28]}
  - {name: o5, shape: cylinder, center: [1.38, 1.29], radius: 0.21}
  - {name: o6, shape: box, center: [1.87, 3.05], size: [0.94, 0.47], yaw: 0.79}
  - {name: o7, shape: cylinder, center: [4.46, 3.21], radius: 0.21}
  - {name: o8, shape: cylinder, center: [0.86, 3.62], radius: 0.26}
  - {name: o9, shape: cylinder, center: [4.26, 3.42], radius: 0.24}
  - {name: o10, shape: cylinder, center: [2.44, 3.12], radius: 0.25}
regions:
  a: {shape: circle, center: [1.24, 4.45], radius: 0.37, color: blue}
  b: {shape: circle, center: [2.5, 2.09], radius: 0.26, color: yellow}
  c: {shape: rect, center: [4.66, 1.81], size: [0.64, 0.64], color: green}
task: {formula: "(G(a -> (b R (b | !c)))) & G F a"}
cost: {d_safe: 0.25, limit: 180.0}
episode: {max_steps: 400}
