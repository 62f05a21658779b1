# Example 1 of the paper (Sec. III-C, Fig. 2): fetch water and food, bring them back to the
# start, fetch the books, bring them back. As an LTL formula over the regions:
#   F(water & food & F(start & F(books & F start)))
# whose reward machine is the 5-state chain of Fig. 2: q0 -r1-> q1 -r2-> q2 -r3-> q3 -r4-> q4.
# The paper prints ((!start) U books) & ((!books) U start) & ((!start) U (water & food))
# & <>(water & food), which does not say what its text says (the robot starts inside `start`,
# and the first conjunct forbids start before the books).
# Water and food must hold together, so the two regions overlap: a kitchen counter where both
# are picked up. `start` is the region around the robot's start. A small arena and two obstacles
# keep it learnable in a few minutes (~200k steps).
name: delivery
seed: 0

arena:
  size: [3.0, 3.0]

robot:
  radius: 0.15
  wheel_base: 0.23
  wheel_radius: 0.035
  max_linear_speed: 0.5
  max_angular_speed: 2.5
  start: {position: [0.7, 0.7], heading: 0.0}
  num_rays: 16
  ray_range: 2.0

obstacles:
  - {name: table, shape: cylinder, center: [1.55, 1.55], radius: 0.25}
  - {name: shelf, shape: box, center: [2.35, 2.35], size: [0.4, 0.4]}

regions:
  start: {shape: circle, center: [0.7, 0.7], radius: 0.35, color: grey}
  # the counter: water and food overlap on x in [1.95, 2.45], a 0.5 m x 0.7 m patch
  water: {shape: rect, center: [2.1, 0.7], size: [0.7, 0.7], color: cyan}
  food: {shape: rect, center: [2.3, 0.7], size: [0.7, 0.7], color: orange}
  books: {shape: circle, center: [0.7, 2.3], radius: 0.35, color: purple}

task:
  formula: "F(water & food & F(start & F(books & F start)))"
  rewards: {r0: -1, r1: 20, r2: 20, r3: 100, r4: 100}

cost:
  d_safe: 0.2
  # h_C on the undiscounted episode cost; the scripted reference completes it at ~290.
  limit: 400

episode:
  max_steps: 300

physics:
  control_hz: 10
  substeps: 4
