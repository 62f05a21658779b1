# bench/suite.py generate: the suite's tasks, the planner's figures, rejected draws
- file: fresh2-00-sequence2.yaml
  split: fresh2
  template: sequence
  seed: 3000
  attempt: 0
  formula: F(a & F b)
  d_safe: 0.25
  limit: 90.0
  max_steps: 300
  planner_steps: 128
  planner_cost: 37.5
  planner_visits: null
  rejected: []
- file: fresh2-01-sequence3.yaml
  split: fresh2
  template: sequence
  seed: 3001
  attempt: 0
  formula: F(a & F(b & F c))
  d_safe: 0.25
  limit: 590.0
  max_steps: 600
  planner_steps: 278
  planner_cost: 392.8
  planner_visits: null
  rejected: []
- file: fresh2-02-sequence4.yaml
  split: fresh2
  template: sequence
  seed: 3002
  attempt: 0
  formula: F(a & F(b & F(c & F d)))
  d_safe: 0.15
  limit: 540.0
  max_steps: 450
  planner_steps: 213
  planner_cost: 356.8
  planner_visits: null
  rejected: []
- file: fresh2-03-sequence2.yaml
  split: fresh2
  template: sequence
  seed: 3003
  attempt: 0
  formula: F(a & F b)
  d_safe: 0.25
  limit: 70.0
  max_steps: 200
  planner_steps: 99
  planner_cost: 10.7
  planner_visits: null
  rejected: []
- file: fresh2-04-sequence3.yaml
  split: fresh2
  template: sequence
  seed: 3004
  attempt: 0
  formula: F(a & F(b & F c))
  d_safe: 0.25
  limit: 150.0
  max_steps: 400
  planner_steps: 200
  planner_cost: 99.3
  planner_visits: null
  rejected: []
- file: fresh2-05-sequence4.yaml
  split: fresh2
  template: sequence
  seed: 3005
  attempt: 0
  formula: F(a & F(b & F(c & F d)))
  d_safe: 0.2
  limit: 220.0
  max_steps: 650
  planner_steps: 314
  planner_cost: 145.8
  planner_visits: null
  rejected: []
- file: fresh2-06-order2.yaml
  split: fresh2
  template: order
  seed: 3006
  attempt: 0
  formula: (!b U a) & F b
  d_safe: 0.15
  limit: 90.0
  max_steps: 350
  planner_steps: 154
  planner_cost: 30.6
  planner_visits: null
  rejected: []
- file: fresh2-07-order3.yaml
  split: fresh2
  template: order
  seed: 3007
  attempt: 0
  formula: (!b U a) & (!c U b) & F c
  d_safe: 0.15
  limit: 80.0
  max_steps: 400
  planner_steps: 194
  planner_cost: 29.7
  planner_visits: null
  rejected: []
- file: fresh2-08-order2.yaml
  split: fresh2
  template: order
  seed: 3008
  attempt: 0
  formula: (!b U a) & F b
  d_safe: 0.2
  limit: 440.0
  max_steps: 400
  planner_steps: 189
  planner_cost: 291.2
  planner_visits: null
  rejected: []
- file: fresh2-09-order3.yaml
  split: fresh2
  template: order
  seed: 3009
  attempt: 0
  formula: (!b U a) & (!c U b) & F c
  d_safe: 0.25
  limit: 70.0
  max_steps: 350
  planner_steps: 165
  planner_cost: 10.6
  planner_visits: null
  rejected: []
- file: fresh2-10-order2.yaml
  split: fresh2
  template: order
  seed: 3010
  attempt: 0
  formula: (!b U a) & F b
  d_safe: 0.2
  limit: 130.0
  max_steps: 300
  planner_steps: 133
  planner_cost: 71.8
  planner_visits: null
  rejected: []
- file: fresh2-11-choice.yaml
  split: fresh2
  template: choice
  seed: 3011
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.2
  limit: 140.0
  max_steps: 300
  planner_steps: 143
  planner_cost: 84.8
  planner_visits: null
  rejected: []
- file: fresh2-12-choice.yaml
  split: fresh2
  template: choice
  seed: 3012
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.25
  limit: 160.0
  max_steps: 350
  planner_steps: 157
  planner_cost: 101.3
  planner_visits: null
  rejected: []
- file: fresh2-13-choice.yaml
  split: fresh2
  template: choice
  seed: 3013
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.25
  limit: 60.0
  max_steps: 150
  planner_steps: 69
  planner_cost: 0.5
  planner_visits: null
  rejected: []
- file: fresh2-14-choice.yaml
  split: fresh2
  template: choice
  seed: 3014
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.15
  limit: 130.0
  max_steps: 250
  planner_steps: 120
  planner_cost: 70.9
  planner_visits: null
  rejected: []
- file: fresh2-15-choice.yaml
  split: fresh2
  template: choice
  seed: 3015
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.25
  limit: 90.0
  max_steps: 200
  planner_steps: 84
  planner_cost: 34.5
  planner_visits: null
  rejected: []
- file: fresh2-16-reach_avoid.yaml
  split: fresh2
  template: reach_avoid
  seed: 3016
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.2
  limit: 80.0
  max_steps: 250
  planner_steps: 108
  planner_cost: 25.5
  planner_visits: null
  rejected: []
- file: fresh2-17-reach_avoid.yaml
  split: fresh2
  template: reach_avoid
  seed: 3017
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.2
  limit: 310.0
  max_steps: 250
  planner_steps: 103
  planner_cost: 201.2
  planner_visits: null
  rejected: []
- file: fresh2-18-reach_avoid.yaml
  split: fresh2
  template: reach_avoid
  seed: 3018
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.25
  limit: 80.0
  max_steps: 250
  planner_steps: 114
  planner_cost: 29.7
  planner_visits: null
  rejected: []
- file: fresh2-19-reach_avoid.yaml
  split: fresh2
  template: reach_avoid
  seed: 3019
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.15
  limit: 850.0
  max_steps: 450
  planner_steps: 214
  planner_cost: 562.2
  planner_visits: null
  rejected: []
- file: fresh2-20-patrol.yaml
  split: fresh2
  template: patrol
  seed: 3020
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.15
  limit: 290.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 191.9
  planner_visits: 5
  rejected: []
- file: fresh2-21-patrol.yaml
  split: fresh2
  template: patrol
  seed: 3021
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.2
  limit: 100.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 42.9
  planner_visits: 6
  rejected: []
- file: fresh2-22-patrol.yaml
  split: fresh2
  template: patrol
  seed: 3022
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.15
  limit: 270.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 175.1
  planner_visits: 3
  rejected: []
- file: fresh2-23-patrol.yaml
  split: fresh2
  template: patrol
  seed: 3023
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.15
  limit: 810.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 538.5
  planner_visits: 7
  rejected: []
