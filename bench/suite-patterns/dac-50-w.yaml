# dac pattern 50: 'G(p0 -> F(p1 & !p2 & X(!p2 U p3)))' on the arena of sequence seed 9050, attempt 1 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 96, limit 150)
name: dac-50-w

arena: {size: [5.5, 5.0]}
robot: {radius: 0.15, start: {position: [0.94, 2.96], heading: 2.8}}
obstacles:
  - {name: o1, shape: box, center: [0.24, 3.95], size: [0.48, 0.35]}
  - {name: o2, shape: box, center: [5.275, 4.47], size: [0.45, 0.45]}
  - {name: o3, shape: cylinder, center: [0.97, 0.79], radius: 0.28}
  - {name: o4, shape: box, center: [2.54, 4.03], size: [0.68, 0.22], yaw: 0.02}
  - {name: o5, shape: cylinder, center: [1.98, 2.4], radius: 0.2}
  - {name: o6, shape: cylinder, center: [0.69, 1.06], radius: 0.21}
  - {name: o7, shape: box, center: [4.935, 0.94], size: [1.13, 0.49]}
  - {name: o8, shape: cylinder, center: [3.08, 1.19], radius: 0.18}
  - {name: o9, shape: box, center: [3.68, 4.545], size: [0.42, 0.91]}
  - {name: o10, shape: box, center: [2.88, 4.02], size: [1.04, 0.21], yaw: 1.47}
regions:
  a: {shape: rect, center: [4.39, 2.54], size: [0.58, 0.58], color: blue}
  b: {shape: rect, center: [2.97, 2.9], size: [0.6, 0.6], color: yellow}
  c: {shape: circle, center: [3.79, 0.8], radius: 0.33, color: green}
  d: {shape: circle, center: [2.11, 0.58], radius: 0.32, color: purple}
task: {formula: "G(a -> F(b & !c & X(!c U d)))"}
cost: {d_safe: 0.25, limit: 150.0}
episode: {max_steps: 400}
