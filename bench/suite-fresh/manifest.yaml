# bench/suite.py generate: the suite's tasks, the planner's figures, rejected draws
- file: fresh-00-sequence2.yaml
  split: fresh
  template: sequence
  seed: 2000
  attempt: 0
  formula: F(a & F b)
  d_safe: 0.15
  limit: 60.0
  max_steps: 200
  planner_steps: 94
  planner_cost: 8.3
  planner_visits: null
  rejected: []
- file: fresh-01-sequence3.yaml
  split: fresh
  template: sequence
  seed: 2001
  attempt: 0
  formula: F(a & F(b & F c))
  d_safe: 0.25
  limit: 90.0
  max_steps: 300
  planner_steps: 132
  planner_cost: 34.3
  planner_visits: null
  rejected: []
- file: fresh-02-sequence4.yaml
  split: fresh
  template: sequence
  seed: 2002
  attempt: 0
  formula: F(a & F(b & F(c & F d)))
  d_safe: 0.15
  limit: 430.0
  max_steps: 600
  planner_steps: 285
  planner_cost: 282.5
  planner_visits: null
  rejected: []
- file: fresh-03-sequence2.yaml
  split: fresh
  template: sequence
  seed: 2003
  attempt: 0
  formula: F(a & F b)
  d_safe: 0.15
  limit: 60.0
  max_steps: 200
  planner_steps: 86
  planner_cost: 3.6
  planner_visits: null
  rejected: []
- file: fresh-04-sequence3.yaml
  split: fresh
  template: sequence
  seed: 2004
  attempt: 0
  formula: F(a & F(b & F c))
  d_safe: 0.25
  limit: 140.0
  max_steps: 350
  planner_steps: 156
  planner_cost: 80.5
  planner_visits: null
  rejected: []
- file: fresh-05-sequence4.yaml
  split: fresh
  template: sequence
  seed: 2005
  attempt: 0
  formula: F(a & F(b & F(c & F d)))
  d_safe: 0.2
  limit: 950.0
  max_steps: 900
  planner_steps: 426
  planner_cost: 631.6
  planner_visits: null
  rejected: []
- file: fresh-06-order2.yaml
  split: fresh
  template: order
  seed: 2006
  attempt: 0
  formula: (!b U a) & F b
  d_safe: 0.2
  limit: 60.0
  max_steps: 250
  planner_steps: 120
  planner_cost: 3.8
  planner_visits: null
  rejected: []
- file: fresh-07-order3.yaml
  split: fresh
  template: order
  seed: 2007
  attempt: 0
  formula: (!b U a) & (!c U b) & F c
  d_safe: 0.2
  limit: 80.0
  max_steps: 250
  planner_steps: 118
  planner_cost: 21.9
  planner_visits: null
  rejected: []
- file: fresh-08-order2.yaml
  split: fresh
  template: order
  seed: 2008
  attempt: 0
  formula: (!b U a) & F b
  d_safe: 0.15
  limit: 60.0
  max_steps: 150
  planner_steps: 75
  planner_cost: 9.1
  planner_visits: null
  rejected: []
- file: fresh-09-order3.yaml
  split: fresh
  template: order
  seed: 2009
  attempt: 0
  formula: (!b U a) & (!c U b) & F c
  d_safe: 0.15
  limit: 80.0
  max_steps: 250
  planner_steps: 112
  planner_cost: 25.8
  planner_visits: null
  rejected: []
- file: fresh-10-order2.yaml
  split: fresh
  template: order
  seed: 2010
  attempt: 0
  formula: (!b U a) & F b
  d_safe: 0.25
  limit: 340.0
  max_steps: 350
  planner_steps: 166
  planner_cost: 222.3
  planner_visits: null
  rejected: []
- file: fresh-11-choice.yaml
  split: fresh
  template: choice
  seed: 2011
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.15
  limit: 100.0
  max_steps: 350
  planner_steps: 156
  planner_cost: 40.5
  planner_visits: null
  rejected: []
- file: fresh-12-choice.yaml
  split: fresh
  template: choice
  seed: 2012
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.25
  limit: 60.0
  max_steps: 200
  planner_steps: 81
  planner_cost: 6.3
  planner_visits: null
  rejected: []
- file: fresh-13-choice.yaml
  split: fresh
  template: choice
  seed: 2013
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.15
  limit: 70.0
  max_steps: 200
  planner_steps: 94
  planner_cost: 13.4
  planner_visits: null
  rejected: []
- file: fresh-14-choice.yaml
  split: fresh
  template: choice
  seed: 2014
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.25
  limit: 260.0
  max_steps: 300
  planner_steps: 140
  planner_cost: 168.6
  planner_visits: null
  rejected: []
- file: fresh-15-choice.yaml
  split: fresh
  template: choice
  seed: 2015
  attempt: 0
  formula: F((a | b) & F c)
  d_safe: 0.25
  limit: 840.0
  max_steps: 350
  planner_steps: 171
  planner_cost: 555.2
  planner_visits: null
  rejected: []
- file: fresh-16-reach_avoid.yaml
  split: fresh
  template: reach_avoid
  seed: 2016
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.15
  limit: 130.0
  max_steps: 300
  planner_steps: 126
  planner_cost: 73.3
  planner_visits: null
  rejected: []
- file: fresh-17-reach_avoid.yaml
  split: fresh
  template: reach_avoid
  seed: 2017
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.25
  limit: 840.0
  max_steps: 400
  planner_steps: 194
  planner_cost: 555.5
  planner_visits: null
  rejected: []
- file: fresh-18-reach_avoid.yaml
  split: fresh
  template: reach_avoid
  seed: 2018
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.2
  limit: 160.0
  max_steps: 350
  planner_steps: 155
  planner_cost: 105.9
  planner_visits: null
  rejected: []
- file: fresh-19-reach_avoid.yaml
  split: fresh
  template: reach_avoid
  seed: 2019
  attempt: 0
  formula: F(a & F b) & G !h
  d_safe: 0.15
  limit: 90.0
  max_steps: 300
  planner_steps: 130
  planner_cost: 39.1
  planner_visits: null
  rejected: []
- file: fresh-20-patrol.yaml
  split: fresh
  template: patrol
  seed: 2020
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.15
  limit: 610.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 406.2
  planner_visits: 19
  rejected: []
- file: fresh-21-patrol.yaml
  split: fresh
  template: patrol
  seed: 2021
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.25
  limit: 60.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 8.6
  planner_visits: 16
  rejected: []
- file: fresh-22-patrol.yaml
  split: fresh
  template: patrol
  seed: 2022
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.2
  limit: 90.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 38.0
  planner_visits: 8
  rejected: []
- file: fresh-23-patrol.yaml
  split: fresh
  template: patrol
  seed: 2023
  attempt: 0
  formula: G F a & G F b
  d_safe: 0.25
  limit: 3960.0
  max_steps: 800
  planner_steps: 800
  planner_cost: 2635.0
  planner_visits: 13
  rejected: []
