# Case 2 of the paper (Sec. IV-A, Fig. 3d): six obstacles; reach b, then y, then g:
#   (!y U b) & (!g U y) & F g
# The paper prints ((!area_g) U area_y) & ((!area_y) U area_b) & (<> area_b), which never asks
# for g (it holds once b is reached); we follow the text "reach area b, y and g sequentially".
#
# Layout: a wall-mounted box stands across each leg (o1 below start -> b, o2 right of b -> y,
# o4 above y -> g) and o3, o5 + o6 narrow the middle, so every leg needs a detour; every
# passage is at least 1.1 m wide (robot 0.3 m across plus its d_safe halo on both sides,
# with ~0.2 m to spare). The time-optimal route hugs the obstacles at d ~ d_safe and costs
# ~1,850 per episode; the scripted reference that keeps d >= 0.35 m costs ~260
# (tests/test_feasibility.py). h_C = 500 lets a learner wobble but not cut corners.
# (The first layout, 4 x 4 m, had 0.7-0.9 m gaps: its safest route ran at d ~ 0.27 m, inside
# the reach of a stochastic policy's noise, and no learner was safe in it.)
name: case2
seed: 0

arena:
  size: [5.0, 5.0]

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
  - {name: o1, shape: box, center: [2.4, 0.4], size: [0.4, 0.8]}       # from the bottom wall
  - {name: o2, shape: box, center: [4.65, 2.5], size: [0.7, 0.4]}      # from the right wall
  - {name: o3, shape: cylinder, center: [2.85, 2.4], radius: 0.25}
  - {name: o4, shape: box, center: [2.4, 4.4], size: [0.4, 1.2]}       # from the top wall
  - {name: o5, shape: cylinder, center: [1.15, 2.2], radius: 0.3}
  - {name: o6, shape: box, center: [0.425, 2.2], size: [0.85, 0.3]}     # left wall to o5

regions:
  b: {shape: circle, center: [4.2, 0.9], radius: 0.35, color: blue}
  y: {shape: circle, center: [3.9, 4.1], radius: 0.35, color: yellow}
  g: {shape: circle, center: [0.9, 4.1], radius: 0.35, color: green}

task:
  formula: "(!y U b) & (!g U y) & F g"
  rewards: {r0: -1, r1: 20, r2: 20, r3: 100}

cost:
  d_safe: 0.2
  # h_C on the undiscounted episode cost (the unit of every task's cost.limit)
  limit: 500

episode:
  max_steps: 500

physics:
  control_hz: 10
  substeps: 4
