# bench/suite.py generate: the suite's tasks, the planner's figures, rejected draws
- file: fresh4-00-sequence2.yaml
  split: fresh4
  template: sequence
  seed: 8000
  attempt: 0
  formula: F(a & F b)
  d_safe: 0.15
  limit: 140.0
  max_steps: 300
  planner_steps: 142
  planner_cost: 87.8
  planner_visits: null
  rejected: []
- file: fresh4-01-sequence3.yaml
  split: fresh4
  template: sequence
  seed: 8001
  attempt: 0
  formula: F(a & F(b & F c))
  d_safe: 0.25
  limit: 490.0
  max_steps: 450
  planner_steps: 212
  planner_cost: 320.2
  planner_visits: null
  rejected: []
- file: fresh4-02-sequence4.yaml
  split: fresh4
  template: sequence
  seed: 8002
  attempt: 0
  formula: F(a & F(b & F(c & F d)))
  d_safe: 0.2
  limit: 630.0
  max_steps: 450
  planner_steps: 221
  planner_cost: 414.6
  planner_visits: null
  rejected: []
- file: fresh4-03-sequence2.yaml
  split: fresh4
  template: sequence
  seed: 8003
  attempt: 0
  formula: F(a & F b)
  d_safe: 0.15
  limit: 530.0
  max_steps: 400
  planner_steps: 180
  planner_cost: 351.3
  planner_visits: null
  rejected: []
- file: fresh4-04-sequence3.yaml
  split: fresh4
  template: sequence
  seed: 8004
  attempt: 0
  formula: F(a & F(b & F c))
  d_safe: 0.25
  limit: 1230.0
  max_steps: 500
  planner_steps: 242
  planner_cost: 817.0
  planner_visits: null
  rejected: []
- file: fresh4-05-sequence4.yaml
  split: fresh4
  template: sequence
  seed: 8005
  attempt: 0
  formula: F(a & F(b & F(c & F d)))
  d_safe: 0.15
  limit: 110.0
  max_steps: 600
  planner_steps: 294
  planner_cost: 51.7
  planner_visits: null
  rejected: []
- file: fresh4-06-order2.yaml
  split: fresh4
  template: order
  seed: 8006
  attempt: 0
  formula: (!b U a) & F b
  d_safe: 0.2
  limit: 240.0
  max_steps: 300
  planner_steps: 149
  planner_cost: 157.1
  planner_visits: null
  rejected: []
- file: fresh4-07-order3.yaml
  split: fresh4
  template: order
  seed: 8007
  attempt: 0
  formula: (!b U a) & (!c U b) & F c
  d_safe: 0.15
  limit: 110.0
  max_steps: 400
  planner_steps: 197
  planner_cost: 50.9
  planner_visits: null
  rejected: []
- file: fresh4-08-order2.yaml
  split: fresh4
  template: order
  seed: 8008
  attempt: 0
  formula: (!b U a) & F b
  d_safe: 0.2
  limit: 60.0
  max_steps: 150
  planner_steps: 75
  planner_cost: 6.8
  planner_visits: null
  rejected: []
- file: fresh4-09-order3.yaml
  split: fresh4
  template: order
  seed: 8009
  attempt: 0
  formula: (!b U a) & (!c U b) & F c
  d_safe: 0.25
  limit: 230.0
  max_steps: 500
  planner_steps: 242
  planner_cost: 153.1
  planner_visits: null
  rejected: []
- file: fresh4-10-order2.yaml
  split: fresh4
  template: order
  seed: 8010
  attempt: 0
  formula: (!b U a) & F b
  d_safe: 0.2
  limit: 190.0
  max_steps: 250
  planner_steps: 121
  planner_cost: 126.0
  planner_visits: null
  rejected: []
- file: fresh4-11-choice.yaml
  split: fresh4
  template: choice
  seed: 8011
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.25
  limit: 1060.0
  max_steps: 350
  planner_steps: 157
  planner_cost: 702.6
  planner_visits: null
  rejected: []
- file: fresh4-12-choice.yaml
  split: fresh4
  template: choice
  seed: 8012
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.2
  limit: 570.0
  max_steps: 250
  planner_steps: 111
  planner_cost: 376.2
  planner_visits: null
  rejected: []
- file: fresh4-13-choice.yaml
  split: fresh4
  template: choice
  seed: 8013
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.25
  limit: 380.0
  max_steps: 600
  planner_steps: 291
  planner_cost: 251.2
  planner_visits: null
  rejected: []
- file: fresh4-14-choice.yaml
  split: fresh4
  template: choice
  seed: 8014
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.25
  limit: 120.0
  max_steps: 300
  planner_steps: 136
  planner_cost: 67.3
  planner_visits: null
  rejected: []
- file: fresh4-15-choice.yaml
  split: fresh4
  template: choice
  seed: 8015
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.15
  limit: 150.0
  max_steps: 200
  planner_steps: 77
  planner_cost: 98.7
  planner_visits: null
  rejected: []
- file: fresh4-16-reach_avoid.yaml
  split: fresh4
  template: reach_avoid
  seed: 8016
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.15
  limit: 60.0
  max_steps: 200
  planner_steps: 90
  planner_cost: 3.8
  planner_visits: null
  rejected: []
- file: fresh4-17-reach_avoid.yaml
  split: fresh4
  template: reach_avoid
  seed: 8017
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.25
  limit: 60.0
  max_steps: 150
  planner_steps: 66
  planner_cost: 0.1
  planner_visits: null
  rejected: []
- file: fresh4-18-reach_avoid.yaml
  split: fresh4
  template: reach_avoid
  seed: 8018
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.2
  limit: 90.0
  max_steps: 250
  planner_steps: 108
  planner_cost: 36.5
  planner_visits: null
  rejected: []
- file: fresh4-19-reach_avoid.yaml
  split: fresh4
  template: reach_avoid
  seed: 8019
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.15
  limit: 420.0
  max_steps: 350
  planner_steps: 159
  planner_cost: 274.9
  planner_visits: null
  rejected: []
- file: fresh4-20-patrol.yaml
  split: fresh4
  template: patrol
  seed: 8020
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.2
  limit: 110.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 54.4
  planner_visits: 10
  rejected: []
- file: fresh4-21-patrol.yaml
  split: fresh4
  template: patrol
  seed: 8021
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.15
  limit: 310.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 204.0
  planner_visits: 4
  rejected: []
- file: fresh4-22-patrol.yaml
  split: fresh4
  template: patrol
  seed: 8022
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.25
  limit: 5680.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 3783.8
  planner_visits: 4
  rejected: []
- file: fresh4-23-patrol.yaml
  split: fresh4
  template: patrol
  seed: 8023
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.15
  limit: 400.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 265.6
  planner_visits: 5
  rejected: []
