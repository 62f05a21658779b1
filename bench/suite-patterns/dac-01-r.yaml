# dac pattern 1: 'Fp0 -> (!p1 U p0)' on the arena of sequence seed 9001, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 81, limit 140)
name: dac-01-r

arena: {size: [5.1, 5.5]}
robot: {radius: 0.15, start: {position: [1.53, 1.71], heading: 1.06}}
obstacles:
  - {name: o1, shape: box, center: [2.04, 0.295], size: [0.32, 0.59]}
  - {name: o2, shape: cylinder, center: [4.23, 3.2], radius: 0.21}
  - {name: o3, shape: cylinder, center: [3.27, 2.24], radius: 0.34}
  - {name: o4, shape: box, center: [2.93, 2.07], size: [0.32, 0.98]}
  - {name: o5, shape: box, center: [2.62, 4.21], size: [0.32, 0.29], yaw: 2.87}
  - {name: o6, shape: box, center: [2.81, 4.18], size: [0.91, 0.22], yaw: 0.04}
  - {name: o7, shape: box, center: [2.72, 4.39], size: [0.84, 0.38], yaw: 2.88}
  - {name: o8, shape: box, center: [0.7, 5.16], size: [0.46, 0.68]}
  - {name: o9, shape: box, center: [4.815, 4.95], size: [0.57, 0.38]}
regions:
  a: {shape: circle, center: [3.9, 1.48], radius: 0.39, color: blue}
  b: {shape: circle, center: [0.79, 3.47], radius: 0.34, color: yellow}
task: {formula: "(Fa -> (!b U a)) & G F a"}
cost: {d_safe: 0.15, limit: 140.0}
episode: {max_steps: 400}
