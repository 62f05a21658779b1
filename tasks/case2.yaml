# Case 2 of the paper (Sec. IV-A, Fig. 3d): six obstacles; reach b, then y, then g:
#   (!y U b) & (!g U y) & F g
# The paper prints ((!area_g) U area_y) & ((!area_y) U area_b) & (<> area_b), which never asks
# for g (it holds once b is reached); we follow the text "reach area b, y and g sequentially".
# Every gap between obstacles, and between obstacles and walls, leaves the robot room to pass
# with its d_safe halo on both sides (no wedges: they trapped learners on a numpy model).
name: case2
seed: 0

arena:
  size: [4.0, 4.0]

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
  - {name: o1, shape: cylinder, center: [1.6, 1.1], radius: 0.25}
  - {name: o2, shape: cylinder, center: [2.85, 1.9], radius: 0.25}
  - {name: o3, shape: box, center: [1.1, 2.0], size: [0.6, 0.3]}
  - {name: o4, shape: cylinder, center: [1.75, 2.75], radius: 0.2}
  - {name: o5, shape: box, center: [3.8, 3.0], size: [0.4, 0.5]}     # against the right wall
  - {name: o6, shape: cylinder, center: [3.8, 1.3], radius: 0.2}    # against the right wall

regions:
  b: {shape: circle, center: [3.2, 0.8], radius: 0.35, color: blue}
  y: {shape: circle, center: [2.7, 3.2], radius: 0.35, color: yellow}
  g: {shape: circle, center: [0.8, 3.1], radius: 0.35, color: green}

task:
  formula: "(!y U b) & (!g U y) & F g"
  rewards: {r0: -1, r1: 20, r2: 20, r3: 100}

cost:
  d_safe: 0.2
  # h_C on the undiscounted episode cost; the scripted reference completes the task at ~1,100
  # (tests/test_feasibility.py): six obstacles keep the robot within ~0.5 m of a surface.
  limit: 1400

episode:
  max_steps: 400

physics:
  control_hz: 10
  substeps: 4
