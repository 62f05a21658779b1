# random formula 52 of seed 12000: '((c -> d) & b) M (d -> (d M d))' on the arena of sequence seed 12052, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 22, limit 80)
name: rnd-052-r

arena: {size: [4.5, 4.2]}
robot: {radius: 0.15, start: {position: [3.19, 1.19], heading: 2.2}}
obstacles:
  - {name: o1, shape: box, center: [0.385, 1.36], size: [0.77, 0.31]}
  - {name: o2, shape: box, center: [0.77, 1.34], size: [0.46, 0.32]}
  - {name: o3, shape: cylinder, center: [0.85, 1.6], radius: 0.25}
  - {name: o4, shape: cylinder, center: [3.36, 2.95], radius: 0.32}
  - {name: o5, shape: cylinder, center: [3.04, 2.92], radius: 0.31}
regions:
  a: {shape: rect, center: [1.6, 2.71], size: [0.76, 0.76], color: blue}
  b: {shape: circle, center: [1.58, 0.65], radius: 0.38, color: yellow}
  c: {shape: circle, center: [0.57, 3.63], radius: 0.27, color: green}
  d: {shape: rect, center: [3.92, 3.59], size: [0.58, 0.58], color: purple}
task: {formula: "(((c -> d) & b) M (d -> (d M d))) & G F a"}
cost: {d_safe: 0.25, limit: 80.0}
episode: {max_steps: 400}
