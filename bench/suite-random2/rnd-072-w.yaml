# random formula 72 of seed 12000: 'F G(a W c)' on the arena of sequence seed 12072, attempt 0 (bench/random_tasks.py)
# fspo check: feasible (cheapest route found costs 51, limit 110)
name: rnd-072-w

arena: {size: [4.8, 4.5]}
robot: {radius: 0.15, start: {position: [2.22, 1.22], heading: 0.9}}
obstacles:
  - {name: o1, shape: cylinder, center: [1.05, 0.96], radius: 0.19}
  - {name: o2, shape: box, center: [0.56, 2.05], size: [1.12, 0.33]}
  - {name: o3, shape: cylinder, center: [1.33, 2.35], radius: 0.26}
  - {name: o4, shape: cylinder, center: [1.07, 2.19], radius: 0.27}
  - {name: o5, shape: box, center: [2.88, 3.77], size: [1.03, 0.5]}
  - {name: o6, shape: cylinder, center: [1.24, 0.79], radius: 0.31}
regions:
  a: {shape: rect, center: [2.58, 2.87], size: [0.5, 0.5], color: blue}
  c: {shape: rect, center: [4.02, 0.58], size: [0.68, 0.68], color: green}
task: {formula: "F G(a W c)"}
cost: {d_safe: 0.15, limit: 110.0}
episode: {max_steps: 400}
