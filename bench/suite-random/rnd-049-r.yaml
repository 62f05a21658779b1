# random formula 49 of seed 11000: '((d | d) W (a M b)) xor !X d' on the arena of sequence seed 11049, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 158, limit 240)
name: rnd-049-r

arena: {size: [4.3, 3.7]}
robot: {radius: 0.15, start: {position: [3.06, 2.07], heading: 0.93}}
obstacles:
  - {name: o1, shape: box, center: [1.51, 0.445], size: [0.38, 0.89]}
  - {name: o2, shape: cylinder, center: [1.84, 2.45], radius: 0.28}
  - {name: o3, shape: cylinder, center: [1.26, 2.45], radius: 0.31}
regions:
  a: {shape: rect, center: [2.72, 0.56], size: [0.58, 0.58], color: blue}
  b: {shape: circle, center: [0.77, 1.23], radius: 0.34, color: yellow}
  d: {shape: rect, center: [2.15, 1.85], size: [0.58, 0.58], color: purple}
task: {formula: "(((d | d) W (a M b)) xor !X d) & G F a"}
cost: {d_safe: 0.2, limit: 240.0}
episode: {max_steps: 400}
