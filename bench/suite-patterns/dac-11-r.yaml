# dac pattern 11: 'Fp0 -> ((!p0 & !p1) U (p0 | ((!p0 & p1) U (p0 | ((!p0 & !p1) U (p0 | ((!p0 & p1) U (p0 | (!p1 U p0)))))))))' on the arena of sequence seed 9011, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 344, limit 520)
name: dac-11-r

arena: {size: [4.3, 3.8]}
robot: {radius: 0.15, start: {position: [0.6, 1.71], heading: 0.66}}
obstacles:
  - {name: o1, shape: box, center: [2.44, 3.445], size: [0.47, 0.71]}
  - {name: o2, shape: box, center: [2.96, 1.7], size: [0.43, 0.25], yaw: 0.65}
  - {name: o3, shape: box, center: [2.82, 1.93], size: [1.04, 0.33], yaw: 1.3}
  - {name: o4, shape: box, center: [3.91, 3.565], size: [0.31, 0.47]}
  - {name: o5, shape: box, center: [1.42, 3.64], size: [0.26, 0.32]}
regions:
  a: {shape: rect, center: [2.39, 0.56], size: [0.54, 0.54], color: blue}
  b: {shape: rect, center: [3.41, 1.26], size: [0.56, 0.56], color: yellow}
task: {formula: "(Fa -> ((!a & !b) U (a | ((!a & b) U (a | ((!a & !b) U (a | ((!a & b) U (a | (!b U a)))))))))) & G F a"}
cost: {d_safe: 0.2, limit: 520.0}
episode: {max_steps: 400}
