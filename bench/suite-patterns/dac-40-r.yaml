# dac pattern 40: 'G((p0 & XFp1) -> XF(p1 & Fp2))' on the arena of sequence seed 9040, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 29, limit 80)
name: dac-40-r

arena: {size: [3.8, 4.7]}
robot: {radius: 0.15, start: {position: [2.94, 1.04], heading: -1.78}}
obstacles:
  - {name: o1, shape: box, center: [1.22, 3.9], size: [0.37, 0.23], yaw: 0.45}
  - {name: o2, shape: box, center: [2.71, 0.17], size: [0.5, 0.34]}
  - {name: o3, shape: box, center: [1.13, 1.26], size: [0.46, 0.35], yaw: 0.37}
regions:
  a: {shape: circle, center: [0.8, 2.46], radius: 0.37, color: blue}
  b: {shape: circle, center: [2.02, 2.4], radius: 0.32, color: yellow}
  c: {shape: rect, center: [3.0, 3.38], size: [0.7, 0.7], color: green}
task: {formula: "(G((a & XFb) -> XF(b & Fc))) & G F a"}
cost: {d_safe: 0.2, limit: 80.0}
episode: {max_steps: 400}
