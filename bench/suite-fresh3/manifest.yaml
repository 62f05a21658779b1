# bench/suite.py generate: the suite's tasks, the planner's figures, rejected draws
- file: fresh3-00-sequence2.yaml
  split: fresh3
  template: sequence
  seed: 6000
  attempt: 0
  formula: F(a & F b)
  d_safe: 0.2
  limit: 220.0
  max_steps: 350
  planner_steps: 156
  planner_cost: 141.9
  planner_visits: null
  rejected: []
- file: fresh3-01-sequence3.yaml
  split: fresh3
  template: sequence
  seed: 6001
  attempt: 0
  formula: F(a & F(b & F c))
  d_safe: 0.15
  limit: 60.0
  max_steps: 250
  planner_steps: 115
  planner_cost: 1.8
  planner_visits: null
  rejected: []
- file: fresh3-02-sequence4.yaml
  split: fresh3
  template: sequence
  seed: 6002
  attempt: 0
  formula: F(a & F(b & F(c & F d)))
  d_safe: 0.25
  limit: 670.0
  max_steps: 650
  planner_steps: 302
  planner_cost: 441.1
  planner_visits: null
  rejected: []
- file: fresh3-03-sequence2.yaml
  split: fresh3
  template: sequence
  seed: 6003
  attempt: 0
  formula: F(a & F b)
  d_safe: 0.15
  limit: 750.0
  max_steps: 350
  planner_steps: 151
  planner_cost: 498.8
  planner_visits: null
  rejected: []
- file: fresh3-04-sequence3.yaml
  split: fresh3
  template: sequence
  seed: 6004
  attempt: 0
  formula: F(a & F(b & F c))
  d_safe: 0.15
  limit: 1080.0
  max_steps: 500
  planner_steps: 244
  planner_cost: 719.5
  planner_visits: null
  rejected: []
- file: fresh3-05-sequence4.yaml
  split: fresh3
  template: sequence
  seed: 6005
  attempt: 0
  formula: F(a & F(b & F(c & F d)))
  d_safe: 0.15
  limit: 180.0
  max_steps: 700
  planner_steps: 345
  planner_cost: 118.3
  planner_visits: null
  rejected: []
- file: fresh3-06-order2.yaml
  split: fresh3
  template: order
  seed: 6006
  attempt: 0
  formula: (!b U a) & F b
  d_safe: 0.25
  limit: 260.0
  max_steps: 350
  planner_steps: 168
  planner_cost: 167.1
  planner_visits: null
  rejected: []
- file: fresh3-07-order3.yaml
  split: fresh3
  template: order
  seed: 6007
  attempt: 0
  formula: (!b U a) & (!c U b) & F c
  d_safe: 0.2
  limit: 60.0
  max_steps: 350
  planner_steps: 156
  planner_cost: 0.9
  planner_visits: null
  rejected: []
- file: fresh3-08-order2.yaml
  split: fresh3
  template: order
  seed: 6008
  attempt: 0
  formula: (!b U a) & F b
  d_safe: 0.15
  limit: 80.0
  max_steps: 300
  planner_steps: 135
  planner_cost: 24.4
  planner_visits: null
  rejected: []
- file: fresh3-09-order3.yaml
  split: fresh3
  template: order
  seed: 6009
  attempt: 0
  formula: (!b U a) & (!c U b) & F c
  d_safe: 0.25
  limit: 100.0
  max_steps: 550
  planner_steps: 257
  planner_cost: 43.3
  planner_visits: null
  rejected: []
- file: fresh3-10-order2.yaml
  split: fresh3
  template: order
  seed: 6010
  attempt: 0
  formula: (!b U a) & F b
  d_safe: 0.15
  limit: 60.0
  max_steps: 200
  planner_steps: 79
  planner_cost: 0.1
  planner_visits: null
  rejected: []
- file: fresh3-11-choice.yaml
  split: fresh3
  template: choice
  seed: 6011
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.25
  limit: 60.0
  max_steps: 200
  planner_steps: 90
  planner_cost: 1.0
  planner_visits: null
  rejected: []
- file: fresh3-12-choice.yaml
  split: fresh3
  template: choice
  seed: 6012
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.15
  limit: 520.0
  max_steps: 250
  planner_steps: 106
  planner_cost: 342.0
  planner_visits: null
  rejected: []
- file: fresh3-13-choice.yaml
  split: fresh3
  template: choice
  seed: 6013
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.2
  limit: 500.0
  max_steps: 200
  planner_steps: 97
  planner_cost: 332.1
  planner_visits: null
  rejected: []
- file: fresh3-14-choice.yaml
  split: fresh3
  template: choice
  seed: 6014
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.2
  limit: 60.0
  max_steps: 200
  planner_steps: 79
  planner_cost: 1.3
  planner_visits: null
  rejected: []
- file: fresh3-15-choice.yaml
  split: fresh3
  template: choice
  seed: 6015
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.2
  limit: 120.0
  max_steps: 250
  planner_steps: 122
  planner_cost: 66.5
  planner_visits: null
  rejected: []
- file: fresh3-16-reach_avoid.yaml
  split: fresh3
  template: reach_avoid
  seed: 6016
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.15
  limit: 180.0
  max_steps: 250
  planner_steps: 118
  planner_cost: 116.5
  planner_visits: null
  rejected: []
- file: fresh3-17-reach_avoid.yaml
  split: fresh3
  template: reach_avoid
  seed: 6017
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.15
  limit: 80.0
  max_steps: 350
  planner_steps: 175
  planner_cost: 22.0
  planner_visits: null
  rejected: []
- file: fresh3-18-reach_avoid.yaml
  split: fresh3
  template: reach_avoid
  seed: 6018
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.15
  limit: 270.0
  max_steps: 350
  planner_steps: 164
  planner_cost: 178.1
  planner_visits: null
  rejected: []
- file: fresh3-19-reach_avoid.yaml
  split: fresh3
  template: reach_avoid
  seed: 6019
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.25
  limit: 940.0
  max_steps: 450
  planner_steps: 219
  planner_cost: 623.7
  planner_visits: null
  rejected: []
- file: fresh3-20-patrol.yaml
  split: fresh3
  template: patrol
  seed: 6020
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.15
  limit: 2980.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 1983.8
  planner_visits: 6
  rejected: []
- file: fresh3-21-patrol.yaml
  split: fresh3
  template: patrol
  seed: 6021
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.25
  limit: 550.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 364.2
  planner_visits: 750
  rejected: []
- file: fresh3-22-patrol.yaml
  split: fresh3
  template: patrol
  seed: 6022
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.15
  limit: 130.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 76.7
  planner_visits: 12
  rejected: []
- file: fresh3-23-patrol.yaml
  split: fresh3
  template: patrol
  seed: 6023
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.2
  limit: 200.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 127.5
  planner_visits: 10
  rejected: []
