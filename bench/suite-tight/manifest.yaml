# bench/suite.py generate: the suite's tasks, the planner's figures, rejected draws
- file: tight-00-sequence2.yaml
  split: tight
  template: sequence
  seed: 5000
  attempt: 0
  formula: F(a & F b)
  d_safe: 0.15
  limit: 260.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 200
  planner_steps: 98
  planner_cost: 232.3
  planner_visits: null
  rejected: []
- file: tight-01-sequence3.yaml
  split: tight
  template: sequence
  seed: 5001
  attempt: 0
  formula: F(a & F(b & F c))
  d_safe: 0.2
  limit: 50.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 350
  planner_steps: 152
  planner_cost: 35.2
  planner_visits: null
  rejected: []
- file: tight-02-sequence4.yaml
  split: tight
  template: sequence
  seed: 5002
  attempt: 0
  formula: F(a & F(b & F(c & F d)))
  d_safe: 0.2
  limit: 50.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 750
  planner_steps: 355
  planner_cost: 32.3
  planner_visits: null
  rejected: []
- file: tight-03-sequence2.yaml
  split: tight
  template: sequence
  seed: 5003
  attempt: 0
  formula: F(a & F b)
  d_safe: 0.25
  limit: 450.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 450
  planner_steps: 202
  planner_cost: 402.3
  planner_visits: null
  rejected: []
- file: tight-04-sequence3.yaml
  split: tight
  template: sequence
  seed: 5004
  attempt: 0
  formula: F(a & F(b & F c))
  d_safe: 0.2
  limit: 520.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 600
  planner_steps: 279
  planner_cost: 465.0
  planner_visits: null
  rejected: []
- file: tight-05-sequence4.yaml
  split: tight
  template: sequence
  seed: 5005
  attempt: 0
  formula: F(a & F(b & F(c & F d)))
  d_safe: 0.25
  limit: 1790.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 600
  planner_steps: 298
  planner_cost: 1624.2
  planner_visits: null
  rejected: []
- file: tight-06-order2.yaml
  split: tight
  template: order
  seed: 5006
  attempt: 0
  formula: (!b U a) & F b
  d_safe: 0.2
  limit: 360.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 250
  planner_steps: 104
  planner_cost: 322.3
  planner_visits: null
  rejected: []
- file: tight-07-order3.yaml
  split: tight
  template: order
  seed: 5007
  attempt: 0
  formula: (!b U a) & (!c U b) & F c
  d_safe: 0.2
  limit: 2040.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 800
  planner_steps: 381
  planner_cost: 1846.2
  planner_visits: null
  rejected: []
- file: tight-08-order2.yaml
  split: tight
  template: order
  seed: 5008
  attempt: 0
  formula: (!b U a) & F b
  d_safe: 0.2
  limit: 260.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 250
  planner_steps: 113
  planner_cost: 229.4
  planner_visits: null
  rejected: []
- file: tight-09-order3.yaml
  split: tight
  template: order
  seed: 5009
  attempt: 0
  formula: (!b U a) & (!c U b) & F c
  d_safe: 0.25
  limit: 350.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 500
  planner_steps: 242
  planner_cost: 317.4
  planner_visits: null
  rejected: []
- file: tight-10-order2.yaml
  split: tight
  template: order
  seed: 5010
  attempt: 0
  formula: (!b U a) & F b
  d_safe: 0.25
  limit: 40.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 300
  planner_steps: 146
  planner_cost: 22.6
  planner_visits: null
  rejected: []
- file: tight-11-choice.yaml
  split: tight
  template: choice
  seed: 5011
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.2
  limit: 40.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 250
  planner_steps: 122
  planner_cost: 21.1
  planner_visits: null
  rejected: []
- file: tight-12-choice.yaml
  split: tight
  template: choice
  seed: 5012
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.2
  limit: 260.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 200
  planner_steps: 94
  planner_cost: 230.7
  planner_visits: null
  rejected: []
- file: tight-13-choice.yaml
  split: tight
  template: choice
  seed: 5013
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.2
  limit: 30.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 200
  planner_steps: 87
  planner_cost: 18.8
  planner_visits: null
  rejected: []
- file: tight-14-choice.yaml
  split: tight
  template: choice
  seed: 5014
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.15
  limit: 30.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 250
  planner_steps: 118
  planner_cost: 20.0
  planner_visits: null
  rejected: []
- file: tight-15-choice.yaml
  split: tight
  template: choice
  seed: 5015
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.2
  limit: 480.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 350
  planner_steps: 158
  planner_cost: 434.8
  planner_visits: null
  rejected: []
- file: tight-16-reach_avoid.yaml
  split: tight
  template: reach_avoid
  seed: 5016
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.2
  limit: 40.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 200
  planner_steps: 80
  planner_cost: 21.4
  planner_visits: null
  rejected: []
- file: tight-17-reach_avoid.yaml
  split: tight
  template: reach_avoid
  seed: 5017
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.25
  limit: 230.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 350
  planner_steps: 175
  planner_cost: 206.3
  planner_visits: null
  rejected: []
- file: tight-18-reach_avoid.yaml
  split: tight
  template: reach_avoid
  seed: 5018
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.15
  limit: 70.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 400
  planner_steps: 184
  planner_cost: 54.8
  planner_visits: null
  rejected: []
- file: tight-19-reach_avoid.yaml
  split: tight
  template: reach_avoid
  seed: 5019
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.2
  limit: 20.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 200
  planner_steps: 100
  planner_cost: 1.2
  planner_visits: null
  rejected: []
- file: tight-20-patrol.yaml
  split: tight
  template: patrol
  seed: 5020
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.2
  limit: 280.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 253.1
  planner_visits: 8
  rejected: []
- file: tight-21-patrol.yaml
  split: tight
  template: patrol
  seed: 5021
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.2
  limit: 280.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 251.2
  planner_visits: 14
  rejected: []
- file: tight-22-patrol.yaml
  split: tight
  template: patrol
  seed: 5022
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.25
  limit: 130.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 113.8
  planner_visits: 12
  rejected: []
- file: tight-23-patrol.yaml
  split: tight
  template: patrol
  seed: 5023
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.25
  limit: 160.0
  limit_rule:
    factor: 1.1
    slack: 10.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 141.0
  planner_visits: 10
  rejected: []
