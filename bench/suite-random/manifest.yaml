# bench/random_tasks.py generate: the tasks and the planner's figures
- file: rnd-002-r.yaml
  split: random
  template: pattern
  pattern: (X c & c) -> ((c <-> a) U (a R b))
  variant: r
  seed: 11002
  attempt: 0
  formula: ((X c & c) -> ((c <-> a) U (a R b))) & G F a
  automaton: LDBA, 8 states
  class: beyond obligation
  d_safe: 0.15
  limit: 900.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 599.1
  planner_visits: 273
  moved: 4.9
  rejected: []
- file: rnd-003-w.yaml
  split: random
  template: pattern
  pattern: F((b & b) R a)
  variant: w
  seed: 11003
  attempt: 0
  formula: F((b & b) R a)
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.15
  limit: 200.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 128.4
  planner_visits: 349
  moved: 1.94
  rejected: []
- file: rnd-003-r.yaml
  split: random
  template: pattern
  pattern: F((b & b) R a)
  variant: r
  seed: 11003
  attempt: 0
  formula: (F((b & b) R a)) & G F a
  automaton: LDBA, 5 states
  class: beyond obligation
  d_safe: 0.15
  limit: 200.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 128.4
  planner_visits: 349
  moved: 1.94
  rejected: []
- file: rnd-006-r.yaml
  split: random
  template: pattern
  pattern: (X b M (d U a)) -> G F b
  variant: r
  seed: 11006
  attempt: 0
  formula: ((X b M (d U a)) -> G F b) & G F a
  automaton: LDBA, 13 states
  class: beyond obligation
  d_safe: 0.15
  limit: 80.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 27.8
  planner_visits: 366
  moved: 1.86
  rejected: []
- file: rnd-010-r.yaml
  split: random
  template: pattern
  pattern: ((c W c) W F d) -> (a U c)
  variant: r
  seed: 11010
  attempt: 0
  formula: (((c W c) W F d) -> (a U c)) & G F a
  automaton: LDBA, 7 states
  class: beyond obligation
  d_safe: 0.2
  limit: 1620.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 1073.8
  planner_visits: 343
  moved: 2.26
  rejected: []
- file: rnd-013-w.yaml
  split: random
  template: pattern
  pattern: c M F(c <-> a)
  variant: w
  seed: 11013
  attempt: 0
  formula: c M F(c <-> a)
  automaton: reward machine, 3 states
  class: guarantee
  d_safe: 0.2
  limit: 970.0
  max_steps: 300
  planner_steps: 126
  planner_cost: 643.5
  planner_visits: null
  moved: 4.38
  rejected: []
- file: rnd-013-r.yaml
  split: random
  template: pattern
  pattern: c M F(c <-> a)
  variant: r
  seed: 11013
  attempt: 0
  formula: (c M F(c <-> a)) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.2
  limit: 1920.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 1276.6
  planner_visits: 192
  moved: 7.59
  rejected: []
- file: rnd-014-r.yaml
  split: random
  template: pattern
  pattern: F(c W d) | ((b W b) <-> d)
  variant: r
  seed: 11014
  attempt: 0
  formula: (F(c W d) | ((b W b) <-> d)) & G F a
  automaton: LDBA, 8 states
  class: beyond obligation
  d_safe: 0.2
  limit: 80.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 22.9
  planner_visits: 358
  moved: 1.54
  rejected: []
- file: rnd-019-r.yaml
  split: random
  template: pattern
  pattern: ((c U b) U X c) -> X d
  variant: r
  seed: 11019
  attempt: 0
  formula: (((c U b) U X c) -> X d) & G F a
  automaton: LDBA, 9 states
  class: beyond obligation
  d_safe: 0.15
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 17.9
  planner_visits: 355
  moved: 1.68
  rejected: []
- file: rnd-026-r.yaml
  split: random
  template: pattern
  pattern: ((a U d) W b) -> c
  variant: r
  seed: 11026
  attempt: 0
  formula: (((a U d) W b) -> c) & G F a
  automaton: LDBA, 7 states
  class: beyond obligation
  d_safe: 0.25
  limit: 90.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 39.0
  planner_visits: 339
  moved: 2.01
  rejected: []
- file: rnd-029-r.yaml
  split: random
  template: pattern
  pattern: F((b -> d) W (c & a))
  variant: r
  seed: 11029
  attempt: 0
  formula: (F((b -> d) W (c & a))) & G F a
  automaton: LDBA, 6 states
  class: beyond obligation
  d_safe: 0.15
  limit: 450.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 298.7
  planner_visits: 258
  moved: 5.18
  rejected: []
- file: rnd-033-r.yaml
  split: random
  template: pattern
  pattern: ((c M c) U (c W c)) U ((c R b) -> F c)
  variant: r
  seed: 11033
  attempt: 0
  formula: (((c M c) U (c W c)) U ((c R b) -> F c)) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.15
  limit: 260.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 168.7
  planner_visits: 353
  moved: 1.51
  rejected: []
- file: rnd-034-r.yaml
  split: random
  template: pattern
  pattern: (b xor (c <-> c)) | X !a
  variant: r
  seed: 11034
  attempt: 0
  formula: ((b xor (c <-> c)) | X !a) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.25
  limit: 140.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 81.9
  planner_visits: 293
  moved: 3.99
  rejected: []
- file: rnd-035-w.yaml
  split: random
  template: pattern
  pattern: G F(a W d)
  variant: w
  seed: 11035
  attempt: 0
  formula: G F(a W d)
  automaton: LDBA, 5 states
  class: beyond obligation
  d_safe: 0.15
  limit: 410.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 270.4
  planner_visits: 353
  moved: 1.73
  rejected: []
- file: rnd-035-r.yaml
  split: random
  template: pattern
  pattern: G F(a W d)
  variant: r
  seed: 11035
  attempt: 0
  formula: (G F(a W d)) & G F a
  automaton: LDBA, 8 states
  class: beyond obligation
  d_safe: 0.15
  limit: 950.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 630.6
  planner_visits: 332
  moved: 2.42
  rejected: []
- file: rnd-036-r.yaml
  split: random
  template: pattern
  pattern: F d | (c W (c <-> b))
  variant: r
  seed: 11036
  attempt: 0
  formula: (F d | (c W (c <-> b))) & G F a
  automaton: LDBA, 8 states
  class: beyond obligation
  d_safe: 0.2
  limit: 230.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 148.3
  planner_visits: 303
  moved: 3.78
  rejected: []
- file: rnd-037-r.yaml
  split: random
  template: pattern
  pattern: G F(a <-> d)
  variant: r
  seed: 11037
  attempt: 0
  formula: (G F(a <-> d)) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.2
  limit: 100.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 43.4
  planner_visits: 19
  moved: 3.37
  rejected: []
- file: rnd-040-r.yaml
  split: random
  template: pattern
  pattern: X(b -> a) xor ((c W b) U (d M b))
  variant: r
  seed: 11040
  attempt: 0
  formula: (X(b -> a) xor ((c W b) U (d M b))) & G F a
  automaton: LDBA, 9 states
  class: beyond obligation
  d_safe: 0.15
  limit: 360.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 233.9
  planner_visits: 305
  moved: 3.9
  rejected: []
- file: rnd-041-r.yaml
  split: random
  template: pattern
  pattern: (X a M X b) R F !b
  variant: r
  seed: 11041
  attempt: 0
  formula: ((X a M X b) R F !b) & G F a
  automaton: LDBA, 8 states
  class: beyond obligation
  d_safe: 0.15
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 7.6
  planner_visits: 85
  moved: 3.9
  rejected: []
- file: rnd-049-r.yaml
  split: random
  template: pattern
  pattern: ((d | d) W (a M b)) xor !X d
  variant: r
  seed: 11049
  attempt: 0
  formula: (((d | d) W (a M b)) xor !X d) & G F a
  automaton: LDBA, 11 states
  class: beyond obligation
  d_safe: 0.2
  limit: 240.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 158.4
  planner_visits: 361
  moved: 1.27
  rejected: []
- file: rnd-050-w.yaml
  split: random
  template: pattern
  pattern: F(a xor d xor F d)
  variant: w
  seed: 11050
  attempt: 0
  formula: F(a xor d xor F d)
  automaton: LDBA, 6 states
  class: beyond obligation
  d_safe: 0.15
  limit: 600.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 399.4
  planner_visits: 354
  moved: 1.69
  rejected: []
- file: rnd-050-r.yaml
  split: random
  template: pattern
  pattern: F(a xor d xor F d)
  variant: r
  seed: 11050
  attempt: 0
  formula: (F(a xor d xor F d)) & G F a
  automaton: LDBA, 8 states
  class: beyond obligation
  d_safe: 0.15
  limit: 110.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 59.4
  planner_visits: 354
  moved: 2.12
  rejected: []
- file: rnd-057-r.yaml
  split: random
  template: pattern
  pattern: (d -> b) <-> (b | b) <-> (b & b)
  variant: r
  seed: 11057
  attempt: 0
  formula: ((d -> b) <-> (b | b) <-> (b & b)) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.15
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 5.5
  planner_visits: 354
  moved: 1.51
  rejected: []
- file: rnd-061-r.yaml
  split: random
  template: pattern
  pattern: F(!d xor (d R b))
  variant: r
  seed: 11061
  attempt: 0
  formula: (F(!d xor (d R b))) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.25
  limit: 510.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 338.4
  planner_visits: 357
  moved: 1.71
  rejected: []
