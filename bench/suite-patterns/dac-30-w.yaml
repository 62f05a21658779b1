# dac pattern 30: 'Fp0 -> (!p0 U (!p0 & p1 & X(!p0 U p2)))' on the arena of sequence seed 9030, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 3, limit 60)
name: dac-30-w

arena: {size: [4.5, 4.4]}
robot: {radius: 0.15, start: {position: [0.9, 2.77], heading: 2.24}}
obstacles:
  - {name: o1, shape: box, center: [3.905, 0.73], size: [1.19, 0.34]}
  - {name: o2, shape: cylinder, center: [3.73, 0.9], radius: 0.33}
  - {name: o3, shape: cylinder, center: [3.79, 1.91], radius: 0.26}
regions:
  a: {shape: circle, center: [2.33, 1.46], radius: 0.36, color: blue}
  b: {shape: rect, center: [3.48, 3.31], size: [0.62, 0.62], color: yellow}
  c: {shape: rect, center: [2.48, 2.6], size: [0.5, 0.5], color: green}
task: {formula: "Fa -> (!a U (!a & b & X(!a U c)))"}
cost: {d_safe: 0.15, limit: 60.0}
episode: {max_steps: 400}
