# dac pattern 12: 'Fp0 -> (!p0 U (p0 & (!p1 W (p1 W (!p1 W (p1 W G!p1))))))' on the arena of sequence seed 9012, attempt 0 (bench/patterns.py)
# fspo check: feasible (cheapest route found costs 19, limit 70)
name: dac-12-r

arena: {size: [5.3, 5.5]}
robot: {radius: 0.15, start: {position: [3.61, 4.1], heading: -0.27}}
obstacles:
  - {name: o1, shape: box, center: [2.71, 5.125], size: [0.34, 0.75]}
  - {name: o2, shape: cylinder, center: [2.66, 4.75], radius: 0.17}
  - {name: o3, shape: box, center: [0.205, 2.13], size: [0.41, 0.33]}
  - {name: o4, shape: cylinder, center: [2.83, 4.8], radius: 0.21}
  - {name: o5, shape: box, center: [5.15, 3.19], size: [0.3, 0.22]}
  - {name: o6, shape: box, center: [4.66, 4.82], size: [0.35, 0.37], yaw: 0.14}
  - {name: o7, shape: box, center: [4.94, 0.55], size: [0.72, 0.38]}
  - {name: o8, shape: box, center: [1.86, 4.08], size: [0.88, 0.44], yaw: 0.61}
  - {name: o9, shape: cylinder, center: [1.36, 1.07], radius: 0.35}
  - {name: o10, shape: box, center: [2.35, 3.88], size: [1.19, 0.47]}
regions:
  a: {shape: circle, center: [2.49, 2.45], radius: 0.34, color: blue}
  b: {shape: circle, center: [0.84, 3.27], radius: 0.39, color: yellow}
task: {formula: "(Fa -> (!a U (a & (!b W (b W (!b W (b W G!b))))))) & G F a"}
cost: {d_safe: 0.25, limit: 70.0}
episode: {max_steps: 400}
