# dac pattern 32: 'G!p0 | (!p0 U ((p0 & Fp1) -> (!p1 U (!p1 & p2 & X(!p1 U p3)))))' on the arena of sequence seed 9032, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 107, limit 170)
name: dac-32-r

arena: {size: [4.8, 3.7]}
robot: {radius: 0.15, start: {position: [2.19, 2.13], heading: 0.83}}
obstacles:
  - {name: o1, shape: box, center: [1.1, 2.54], size: [0.9, 0.21], yaw: 2.69}
  - {name: o2, shape: box, center: [3.21, 2.41], size: [0.88, 0.43], yaw: 1.15}
  - {name: o3, shape: box, center: [4.525, 1.12], size: [0.55, 0.41]}
  - {name: o4, shape: box, center: [1.05, 2.83], size: [0.83, 0.31], yaw: 3.07}
  - {name: o5, shape: cylinder, center: [3.48, 2.41], radius: 0.35}
  - {name: o6, shape: cylinder, center: [0.76, 1.45], radius: 0.2}
regions:
  a: {shape: circle, center: [2.76, 0.65], radius: 0.28, color: blue}
  b: {shape: circle, center: [1.22, 0.7], radius: 0.4, color: yellow}
  c: {shape: circle, center: [4.19, 3.04], radius: 0.35, color: green}
  d: {shape: circle, center: [2.4, 1.85], radius: 0.37, color: purple}
task: {formula: "(G!a | (!a U ((a & Fb) -> (!b U (!b & c & X(!b U d)))))) & G F a"}
cost: {d_safe: 0.2, limit: 170.0}
episode: {max_steps: 400}
