# bench/random_tasks.py generate: the tasks and the planner's figures
- file: rnd-001-r.yaml
  split: random
  template: pattern
  pattern: d xor (b -> d) xor (b & c & G b)
  variant: r
  seed: 12001
  attempt: 0
  formula: (d xor (b -> d) xor (b & c & G b)) & G F a
  automaton: LDBA, 5 states
  class: beyond obligation
  d_safe: 0.25
  limit: 1020.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 678.8
  planner_visits: 357
  moved: 1.75
  rejected: []
- file: rnd-002-w.yaml
  split: random
  template: pattern
  pattern: X(c M a) U X F c
  variant: w
  seed: 12002
  attempt: 1
  formula: X(c M a) U X F c
  automaton: reward machine, 3 states
  class: guarantee
  d_safe: 0.2
  limit: 70.0
  max_steps: 300
  planner_steps: 141
  planner_cost: 15.2
  planner_visits: null
  moved: 5.34
  rejected: []
- file: rnd-002-r.yaml
  split: random
  template: pattern
  pattern: X(c M a) U X F c
  variant: r
  seed: 12002
  attempt: 1
  formula: (X(c M a) U X F c) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.2
  limit: 100.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 49.4
  planner_visits: 188
  moved: 7.9
  rejected: []
- file: rnd-004-r.yaml
  split: random
  template: pattern
  pattern: X d -> (b xor (c xor a))
  variant: r
  seed: 12004
  attempt: 0
  formula: (X d -> (b xor (c xor a))) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.2
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 16.9
  planner_visits: 352
  moved: 1.74
  rejected: []
- file: rnd-008-r.yaml
  split: random
  template: pattern
  pattern: (!a xor (c xor d)) | ((b U d) & (d W a))
  variant: r
  seed: 12008
  attempt: 0
  formula: ((!a xor (c xor d)) | ((b U d) & (d W a))) & G F a
  automaton: LDBA, 5 states
  class: beyond obligation
  d_safe: 0.2
  limit: 320.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 211.9
  planner_visits: 295
  moved: 4.15
  rejected: []
- file: rnd-012-r.yaml
  split: random
  template: pattern
  pattern: c R !F b
  variant: r
  seed: 12012
  attempt: 0
  formula: (c R !F b) & G F a
  automaton: LDBA, 2 states
  class: beyond obligation
  d_safe: 0.15
  limit: 80.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 20.3
  planner_visits: 357
  moved: 1.62
  rejected: []
- file: rnd-016-w.yaml
  split: random
  template: pattern
  pattern: ((d -> d) W d W d) <-> F G b
  variant: w
  seed: 12016
  attempt: 0
  formula: ((d -> d) W d W d) <-> F G b
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.25
  limit: 760.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 502.3
  planner_visits: 281
  moved: 4.79
  rejected: []
- file: rnd-019-r.yaml
  split: random
  template: pattern
  pattern: (G c -> (b W b)) M ((d <-> d) W (d M d))
  variant: r
  seed: 12019
  attempt: 0
  formula: ((G c -> (b W b)) M ((d <-> d) W (d M d))) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.15
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 13.2
  planner_visits: 348
  moved: 2.03
  rejected: []
- file: rnd-020-r.yaml
  split: random
  template: pattern
  pattern: d R (!b W (a <-> b))
  variant: r
  seed: 12020
  attempt: 0
  formula: (d R (!b W (a <-> b))) & G F a
  automaton: LDBA, 5 states
  class: beyond obligation
  d_safe: 0.15
  limit: 100.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 46.6
  planner_visits: 342
  moved: 2.03
  rejected: []
- file: rnd-023-r.yaml
  split: random
  template: pattern
  pattern: (X c <-> (c M b)) | d
  variant: r
  seed: 12023
  attempt: 0
  formula: ((X c <-> (c M b)) | d) & G F a
  automaton: LDBA, 8 states
  class: beyond obligation
  d_safe: 0.2
  limit: 100.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 44.4
  planner_visits: 324
  moved: 3.47
  rejected: []
- file: rnd-033-r.yaml
  split: random
  template: pattern
  pattern: (a & F a) W !X c
  variant: r
  seed: 12033
  attempt: 0
  formula: ((a & F a) W !X c) & G F a
  automaton: LDBA, 6 states
  class: beyond obligation
  d_safe: 0.15
  limit: 110.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 57.9
  planner_visits: 333
  moved: 2.5
  rejected: []
- file: rnd-036-w.yaml
  split: random
  template: pattern
  pattern: F(!c U F b)
  variant: w
  seed: 12036
  attempt: 0
  formula: F(!c U F b)
  automaton: reward machine, 2 states
  class: guarantee
  d_safe: 0.15
  limit: 220.0
  max_steps: 300
  planner_steps: 146
  planner_cost: 140.2
  planner_visits: null
  moved: 5.47
  rejected: []
- file: rnd-036-r.yaml
  split: random
  template: pattern
  pattern: F(!c U F b)
  variant: r
  seed: 12036
  attempt: 0
  formula: (F(!c U F b)) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.15
  limit: 440.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 288.2
  planner_visits: 135
  moved: 9.72
  rejected: []
- file: rnd-041-w.yaml
  split: random
  template: pattern
  pattern: (F d R (b xor c)) M (a -> c)
  variant: w
  seed: 12041
  attempt: 0
  formula: (F d R (b xor c)) M (a -> c)
  automaton: LDBA, 7 states
  class: beyond obligation
  d_safe: 0.2
  limit: 1100.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 730.5
  planner_visits: 345
  moved: 1.84
  rejected: []
- file: rnd-041-r.yaml
  split: random
  template: pattern
  pattern: (F d R (b xor c)) M (a -> c)
  variant: r
  seed: 12041
  attempt: 0
  formula: ((F d R (b xor c)) M (a -> c)) & G F a
  automaton: LDBA, 10 states
  class: beyond obligation
  d_safe: 0.2
  limit: 2670.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 1778.1
  planner_visits: 207
  moved: 6.71
  rejected: []
- file: rnd-052-r.yaml
  split: random
  template: pattern
  pattern: ((c -> d) & b) M (d -> (d M d))
  variant: r
  seed: 12052
  attempt: 0
  formula: (((c -> d) & b) M (d -> (d M d))) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.25
  limit: 80.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 22.2
  planner_visits: 310
  moved: 3.69
  rejected: []
- file: rnd-056-r.yaml
  split: random
  template: pattern
  pattern: (b xor b xor c) R (c <-> (d U b))
  variant: r
  seed: 12056
  attempt: 0
  formula: ((b xor b xor c) R (c <-> (d U b))) & G F a
  automaton: LDBA, 7 states
  class: beyond obligation
  d_safe: 0.25
  limit: 250.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 162.5
  planner_visits: 350
  moved: 2.33
  rejected: []
- file: rnd-057-r.yaml
  split: random
  template: pattern
  pattern: F(d & (c | d))
  variant: r
  seed: 12057
  attempt: 0
  formula: (F(d & (c | d))) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.15
  limit: 1320.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 877.0
  planner_visits: 214
  moved: 7.02
  rejected: []
- file: rnd-058-r.yaml
  split: random
  template: pattern
  pattern: ((a -> b) W a W d) M F !c
  variant: r
  seed: 12058
  attempt: 0
  formula: (((a -> b) W a W d) M F !c) & G F a
  automaton: LDBA, 11 states
  class: beyond obligation
  d_safe: 0.15
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 11.8
  planner_visits: 280
  moved: 4.66
  rejected: []
- file: rnd-059-r.yaml
  split: random
  template: pattern
  pattern: (G a | X c) -> b
  variant: r
  seed: 12059
  attempt: 0
  formula: ((G a | X c) -> b) & G F a
  automaton: LDBA, 6 states
  class: beyond obligation
  d_safe: 0.2
  limit: 220.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 144.6
  planner_visits: 292
  moved: 4.4
  rejected: []
- file: rnd-064-r.yaml
  split: random
  template: pattern
  pattern: ((a U a) R (b <-> a)) R F(c -> d)
  variant: r
  seed: 12064
  attempt: 0
  formula: (((a U a) R (b <-> a)) R F(c -> d)) & G F a
  automaton: LDBA, 7 states
  class: beyond obligation
  d_safe: 0.15
  limit: 90.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 39.5
  planner_visits: 253
  moved: 5.78
  rejected: []
- file: rnd-072-w.yaml
  split: random
  template: pattern
  pattern: F G(a W c)
  variant: w
  seed: 12072
  attempt: 0
  formula: F G(a W c)
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.15
  limit: 110.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 51.3
  planner_visits: 357
  moved: 1.63
  rejected: []
- file: rnd-072-r.yaml
  split: random
  template: pattern
  pattern: F G(a W c)
  variant: r
  seed: 12072
  attempt: 0
  formula: (F G(a W c)) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.15
  limit: 140.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 86.6
  planner_visits: 361
  moved: 1.55
  rejected: []
- file: rnd-077-w.yaml
  split: random
  template: pattern
  pattern: (F d -> a) -> d
  variant: w
  seed: 12077
  attempt: 0
  formula: (F d -> a) -> d
  automaton: reward machine, 4 states
  class: guarantee
  d_safe: 0.15
  limit: 70.0
  max_steps: 150
  planner_steps: 68
  planner_cost: 18.7
  planner_visits: null
  moved: 2.65
  rejected: []
- file: rnd-077-r.yaml
  split: random
  template: pattern
  pattern: (F d -> a) -> d
  variant: r
  seed: 12077
  attempt: 0
  formula: ((F d -> a) -> d) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.15
  limit: 130.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 72.1
  planner_visits: 198
  moved: 7.49
  rejected: []
