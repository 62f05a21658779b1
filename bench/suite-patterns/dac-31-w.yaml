# dac pattern 31: 'Fp0 -> (!p1 U (p0 | (!p1 & p2 & X(!p1 U p3))))' on the arena of sequence seed 9031, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 0, limit 60)
name: dac-31-w

arena: {size: [4.1, 3.6]}
robot: {radius: 0.15, start: {position: [1.71, 1.54], heading: 1.59}}
obstacles:
  - {name: o1, shape: box, center: [3.685, 2.69], size: [0.83, 0.3]}
  - {name: o2, shape: box, center: [3.27, 2.84], size: [0.35, 0.21]}
  - {name: o3, shape: cylinder, center: [3.27, 2.72], radius: 0.29}
regions:
  a: {shape: rect, center: [3.25, 0.57], size: [0.64, 0.64], color: blue}
  b: {shape: rect, center: [2.38, 3.07], size: [0.54, 0.54], color: yellow}
  c: {shape: circle, center: [3.29, 1.82], radius: 0.29, color: green}
  d: {shape: rect, center: [0.71, 2.94], size: [0.74, 0.74], color: purple}
task: {formula: "Fa -> (!b U (a | (!b & c & X(!b U d))))"}
cost: {d_safe: 0.2, limit: 60.0}
episode: {max_steps: 400}
