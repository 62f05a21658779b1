# dac pattern 36: 'Fp0 -> (!(!p0 & p1 & X(!p0 U (!p0 & p2))) U (p0 | p3))' on the arena of sequence seed 9036, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 70, limit 120)
name: dac-36-r

arena: {size: [5.0, 5.1]}
robot: {radius: 0.15, start: {position: [3.69, 3.29], heading: -1.06}}
obstacles:
  - {name: o1, shape: cylinder, center: [2.5, 2.54], radius: 0.3}
  - {name: o2, shape: box, center: [2.8, 2.52], size: [0.42, 0.87]}
  - {name: o3, shape: box, center: [3.01, 2.25], size: [1.14, 0.37], yaw: 2.04}
  - {name: o4, shape: box, center: [2.75, 2.08], size: [0.43, 0.26], yaw: 1.66}
  - {name: o5, shape: cylinder, center: [4.12, 2.09], radius: 0.23}
  - {name: o6, shape: cylinder, center: [0.7, 3.67], radius: 0.16}
  - {name: o7, shape: cylinder, center: [0.75, 2.91], radius: 0.17}
regions:
  a: {shape: rect, center: [2.77, 0.81], size: [0.74, 0.74], color: blue}
  b: {shape: rect, center: [0.76, 0.89], size: [0.54, 0.54], color: yellow}
  c: {shape: circle, center: [2.21, 4.19], radius: 0.37, color: green}
  d: {shape: circle, center: [4.29, 0.59], radius: 0.25, color: purple}
task: {formula: "(Fa -> (!(!a & b & X(!a U (!a & c))) U (a | d))) & G F a"}
cost: {d_safe: 0.15, limit: 120.0}
episode: {max_steps: 400}
