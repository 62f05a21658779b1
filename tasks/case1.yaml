# Case 1 of the paper (Sec. IV-A, Fig. 3a): three obstacles; reach the blue area, then the
# yellow one. The text says "first reach the blue area and then the yellow area", which is
#   (!y U b) & F y
# The paper prints ((!area_y) U area_b) & (<> area_b), which never asks for y; we follow the text.
name: case1
seed: 0

arena:
  size: [4.0, 4.0]          # metres, a lab floor; the arena spans [0, 4] x [0, 4]
  walls: true               # walls count as obstacles for the cost

robot:                      # a turtlebot-like differential drive
  radius: 0.15
  wheel_base: 0.23
  wheel_radius: 0.035
  max_linear_speed: 0.5     # m/s
  max_angular_speed: 2.5    # rad/s
  start: {position: [0.8, 0.8], heading: 0.0}
  num_rays: 16
  ray_range: 2.0

obstacles:
  - {name: c1, shape: cylinder, center: [1.9, 1.6], radius: 0.3}
  - {name: c2, shape: cylinder, center: [1.1, 2.8], radius: 0.3}
  - {name: c3, shape: box, center: [2.9, 2.5], size: [0.8, 0.4]}

regions:
  b: {shape: circle, center: [3.1, 0.9], radius: 0.35, color: blue}
  y: {shape: circle, center: [2.3, 3.2], radius: 0.35, color: yellow}

task:
  formula: "(!y U b) & F y"
  rewards: {r0: -1, r1: 20, r2: 20}   # violation: r0 * max_steps by default

cost:
  d_safe: 0.2
  # h_C bounds the undiscounted episode cost (sum of per-step costs). The scripted reference
  # (fspo.arena.plan, tests/test_feasibility.py) completes the task at ~600: the paper's cost
  # is ~4 per step at 0.4 m from a surface, so a 4 m arena costs hundreds per episode.
  limit: 800

episode:
  max_steps: 300             # 30 s at 10 Hz

physics:
  control_hz: 10
  substeps: 4
