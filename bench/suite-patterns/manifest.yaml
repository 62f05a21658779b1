# bench/patterns.py generate: the patterns' tasks and the planner's figures
- file: dac-00-w.yaml
  split: dac
  template: pattern
  pattern: G!p0
  variant: w
  seed: 9000
  attempt: 0
  formula: G!a
  automaton: reward machine, 2 states
  class: safety
  d_safe: 0.15
  limit: 80.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 25.3
  planner_visits: null
  moved: 0.46
  rejected: []
- file: dac-01-w.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> (!p1 U p0)
  variant: w
  seed: 9001
  attempt: 0
  formula: Fa -> (!b U a)
  automaton: reward machine, 4 states
  class: safety
  d_safe: 0.15
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 1.5
  planner_visits: null
  moved: 0.12
  rejected: []
- file: dac-01-r.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> (!p1 U p0)
  variant: r
  seed: 9001
  attempt: 0
  formula: (Fa -> (!b U a)) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.15
  limit: 140.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 80.9
  planner_visits: 328
  moved: 2.76
  rejected: []
- file: dac-02-w.yaml
  split: dac
  template: pattern
  pattern: G(p0 -> G!p1)
  variant: w
  seed: 9002
  attempt: 0
  formula: G(a -> G!b)
  automaton: reward machine, 3 states
  class: safety
  d_safe: 0.2
  limit: 90.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 34.9
  planner_visits: null
  moved: 0.6
  rejected: []
- file: dac-02-r.yaml
  split: dac
  template: pattern
  pattern: G(p0 -> G!p1)
  variant: r
  seed: 9002
  attempt: 0
  formula: (G(a -> G!b)) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.2
  limit: 370.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 246.5
  planner_visits: 316
  moved: 3.06
  rejected: []
- file: dac-03-w.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1 & Fp1) -> (!p2 U p1))
  variant: w
  seed: 9003
  attempt: 0
  formula: G((a & !b & Fb) -> (!c U b))
  automaton: reward machine, 4 states
  class: safety
  d_safe: 0.25
  limit: 280.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 184.4
  planner_visits: null
  moved: 0.34
  rejected: []
- file: dac-03-r.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1 & Fp1) -> (!p2 U p1))
  variant: r
  seed: 9003
  attempt: 0
  formula: (G((a & !b & Fb) -> (!c U b))) & G F a
  automaton: LDBA, 8 states
  class: beyond obligation
  d_safe: 0.25
  limit: 830.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 552.2
  planner_visits: 329
  moved: 2.5
  rejected: []
- file: dac-04-w.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1) -> (!p2 W p1))
  variant: w
  seed: 9004
  attempt: 0
  formula: G((a & !b) -> (!c W b))
  automaton: reward machine, 3 states
  class: safety
  d_safe: 0.25
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 14.8
  planner_visits: null
  moved: 0.38
  rejected: []
- file: dac-04-r.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1) -> (!p2 W p1))
  variant: r
  seed: 9004
  attempt: 0
  formula: (G((a & !b) -> (!c W b))) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.25
  limit: 350.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 226.8
  planner_visits: 345
  moved: 2.12
  rejected: []
- file: dac-05-w.yaml
  split: dac
  template: pattern
  pattern: Fp0
  variant: w
  seed: 9005
  attempt: 0
  formula: Fa
  automaton: reward machine, 2 states
  class: guarantee
  d_safe: 0.2
  limit: 60.0
  max_steps: 150
  planner_steps: 64
  planner_cost: 5.8
  planner_visits: null
  moved: 2.32
  rejected: []
- file: dac-05-r.yaml
  split: dac
  template: pattern
  pattern: Fp0
  variant: r
  seed: 9005
  attempt: 0
  formula: (Fa) & G F a
  automaton: LDBA, 2 states
  class: beyond obligation
  d_safe: 0.2
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 9.9
  planner_visits: 337
  moved: 2.35
  rejected: []
- file: dac-06-w.yaml
  split: dac
  template: pattern
  pattern: '!p0 W (!p0 & p1)'
  variant: w
  seed: 9006
  attempt: 0
  formula: '!a W (!a & b)'
  automaton: reward machine, 3 states
  class: safety
  d_safe: 0.2
  limit: 120.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 60.1
  planner_visits: null
  moved: 0.98
  rejected: []
- file: dac-06-r.yaml
  split: dac
  template: pattern
  pattern: '!p0 W (!p0 & p1)'
  variant: r
  seed: 9006
  attempt: 0
  formula: (!a W (!a & b)) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.2
  limit: 160.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 100.3
  planner_visits: 332
  moved: 2.57
  rejected: []
- file: dac-07-w.yaml
  split: dac
  template: pattern
  pattern: G!p0 | F(p0 & Fp1)
  variant: w
  seed: 9007
  attempt: 0
  formula: G!a | F(a & Fb)
  automaton: reward machine, 3 states
  class: obligation
  d_safe: 0.25
  limit: 80.0
  max_steps: 400
  planner_steps: 199
  planner_cost: 21.1
  planner_visits: null
  moved: 6.99
  rejected: []
- file: dac-07-r.yaml
  split: dac
  template: pattern
  pattern: G!p0 | F(p0 & Fp1)
  variant: r
  seed: 9007
  attempt: 0
  formula: (G!a | F(a & Fb)) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.25
  limit: 130.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 77.2
  planner_visits: 84
  moved: 11.25
  rejected: []
- file: dac-08-w.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1) -> (!p1 W (!p1 & p2)))
  variant: w
  seed: 9008
  attempt: 0
  formula: G((a & !b) -> (!b W (!b & c)))
  automaton: reward machine, 3 states
  class: safety
  d_safe: 0.25
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 7.3
  planner_visits: null
  moved: 0.0
  rejected: []
- file: dac-08-r.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1) -> (!p1 W (!p1 & p2)))
  variant: r
  seed: 9008
  attempt: 0
  formula: (G((a & !b) -> (!b W (!b & c)))) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.25
  limit: 780.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 513.5
  planner_visits: 309
  moved: 3.45
  rejected: []
- file: dac-09-w.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1) -> (!p1 U (!p1 & p2)))
  variant: w
  seed: 9009
  attempt: 0
  formula: G((a & !b) -> (!b U (!b & c)))
  automaton: LDBA, 2 states
  class: beyond obligation
  d_safe: 0.2
  limit: 780.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 519.8
  planner_visits: 400
  moved: 0.01
  rejected: []
- file: dac-09-r.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1) -> (!p1 U (!p1 & p2)))
  variant: r
  seed: 9009
  attempt: 0
  formula: (G((a & !b) -> (!b U (!b & c)))) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.2
  limit: 90.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 32.7
  planner_visits: 3
  moved: 12.91
  rejected: []
- file: dac-10-w.yaml
  split: dac
  template: pattern
  pattern: '!p0 W (p0 W (!p0 W (p0 W G!p0)))'
  variant: w
  seed: 9010
  attempt: 0
  formula: '!a W (a W (!a W (a W G!a)))'
  automaton: reward machine, 6 states
  class: safety
  d_safe: 0.15
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 2.4
  planner_visits: null
  moved: 0.1
  rejected: []
- file: dac-10-r.yaml
  split: dac
  template: pattern
  pattern: '!p0 W (p0 W (!p0 W (p0 W G!p0)))'
  variant: r
  seed: 9010
  attempt: 0
  formula: (!a W (a W (!a W (a W G!a)))) & G F a
  automaton: reward machine, 5 states
  class: obligation
  d_safe: 0.15
  limit: 350.0
  max_steps: 200
  planner_steps: 93
  planner_cost: 229.7
  planner_visits: null
  moved: 2.65
  rejected: []
- file: dac-11-w.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> ((!p0 & !p1) U (p0 | ((!p0 & p1) U (p0 | ((!p0 & !p1) U (p0 | ((!p0
    & p1) U (p0 | (!p1 U p0)))))))))
  variant: w
  seed: 9011
  attempt: 0
  formula: Fa -> ((!a & !b) U (a | ((!a & b) U (a | ((!a & !b) U (a | ((!a & b) U
    (a | (!b U a)))))))))
  automaton: reward machine, 8 states
  class: safety
  d_safe: 0.2
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 16.1
  planner_visits: null
  moved: 0.66
  rejected: []
- file: dac-11-r.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> ((!p0 & !p1) U (p0 | ((!p0 & p1) U (p0 | ((!p0 & !p1) U (p0 | ((!p0
    & p1) U (p0 | (!p1 U p0)))))))))
  variant: r
  seed: 9011
  attempt: 0
  formula: (Fa -> ((!a & !b) U (a | ((!a & b) U (a | ((!a & !b) U (a | ((!a & b) U
    (a | (!b U a)))))))))) & G F a
  automaton: LDBA, 7 states
  class: beyond obligation
  d_safe: 0.2
  limit: 520.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 343.8
  planner_visits: 352
  moved: 1.89
  rejected: []
- file: dac-12-w.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> (!p0 U (p0 & (!p1 W (p1 W (!p1 W (p1 W G!p1))))))
  variant: w
  seed: 9012
  attempt: 0
  formula: Fa -> (!a U (a & (!b W (b W (!b W (b W G!b))))))
  automaton: reward machine, 7 states
  class: safety
  d_safe: 0.25
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 19.3
  planner_visits: null
  moved: 1.5
  rejected: []
- file: dac-12-r.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> (!p0 U (p0 & (!p1 W (p1 W (!p1 W (p1 W G!p1))))))
  variant: r
  seed: 9012
  attempt: 0
  formula: (Fa -> (!a U (a & (!b W (b W (!b W (b W G!b))))))) & G F a
  automaton: LDBA, 11 states
  class: beyond obligation
  d_safe: 0.25
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 19.0
  planner_visits: 333
  moved: 2.56
  rejected: []
- file: dac-13-w.yaml
  split: dac
  template: pattern
  pattern: G((p0 & Fp1) -> ((!p1 & !p2) U (p1 | ((!p1 & p2) U (p1 | ((!p1 & !p2) U
    (p1 | ((!p1 & p2) U (p1 | (!p2 U p1))))))))))
  variant: w
  seed: 9013
  attempt: 0
  formula: G((a & Fb) -> ((!b & !c) U (b | ((!b & c) U (b | ((!b & !c) U (b | ((!b
    & c) U (b | (!c U b))))))))))
  automaton: reward machine, 8 states
  class: safety
  d_safe: 0.25
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 14.6
  planner_visits: null
  moved: 0.33
  rejected: []
- file: dac-14-w.yaml
  split: dac
  template: pattern
  pattern: G(p0 -> ((!p1 & !p2) U (p2 | ((p1 & !p2) U (p2 | ((!p1 & !p2) U (p2 | ((p1
    & !p2) U (p2 | (!p1 W p2) | Gp1)))))))))
  variant: w
  seed: 9014
  attempt: 0
  formula: G(a -> ((!b & !c) U (c | ((b & !c) U (c | ((!b & !c) U (c | ((b & !c) U
    (c | (!b W c) | Gb)))))))))
  automaton: reward machine, 7 states
  class: safety
  d_safe: 0.15
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 4.4
  planner_visits: null
  moved: 0.32
  rejected: []
- file: dac-14-r.yaml
  split: dac
  template: pattern
  pattern: G(p0 -> ((!p1 & !p2) U (p2 | ((p1 & !p2) U (p2 | ((!p1 & !p2) U (p2 | ((p1
    & !p2) U (p2 | (!p1 W p2) | Gp1)))))))))
  variant: r
  seed: 9014
  attempt: 0
  formula: (G(a -> ((!b & !c) U (c | ((b & !c) U (c | ((!b & !c) U (c | ((b & !c)
    U (c | (!b W c) | Gb)))))))))) & G F a
  automaton: LDBA, 30 states
  class: beyond obligation
  d_safe: 0.15
  limit: 100.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 40.8
  planner_visits: 15
  moved: 10.49
  rejected: []
- file: dac-16-w.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> (p1 U p0)
  variant: w
  seed: 9016
  attempt: 0
  formula: Fa -> (b U a)
  automaton: reward machine, 4 states
  class: safety
  d_safe: 0.25
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 9.2
  planner_visits: null
  moved: 1.39
  rejected: []
- file: dac-17-w.yaml
  split: dac
  template: pattern
  pattern: G(p0 -> Gp1)
  variant: w
  seed: 9017
  attempt: 0
  formula: G(a -> Gb)
  automaton: reward machine, 3 states
  class: safety
  d_safe: 0.2
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 6.5
  planner_visits: null
  moved: 0.02
  rejected: []
- file: dac-18-w.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1 & Fp1) -> (p2 U p1))
  variant: w
  seed: 9018
  attempt: 0
  formula: G((a & !b & Fb) -> (c U b))
  automaton: reward machine, 4 states
  class: safety
  d_safe: 0.2
  limit: 90.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 35.9
  planner_visits: null
  moved: 0.48
  rejected: []
- file: dac-18-r.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1 & Fp1) -> (p2 U p1))
  variant: r
  seed: 9018
  attempt: 0
  formula: (G((a & !b & Fb) -> (c U b))) & G F a
  automaton: LDBA, 8 states
  class: beyond obligation
  d_safe: 0.2
  limit: 90.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 39.9
  planner_visits: 350
  moved: 1.84
  rejected: []
- file: dac-19-w.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1) -> (p2 W p1))
  variant: w
  seed: 9019
  attempt: 0
  formula: G((a & !b) -> (c W b))
  automaton: reward machine, 3 states
  class: safety
  d_safe: 0.2
  limit: 90.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 39.1
  planner_visits: null
  moved: 2.5
  rejected: []
- file: dac-20-w.yaml
  split: dac
  template: pattern
  pattern: '!p0 W p1'
  variant: w
  seed: 9020
  attempt: 0
  formula: '!a W b'
  automaton: reward machine, 3 states
  class: safety
  d_safe: 0.25
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 2.1
  planner_visits: null
  moved: 0.02
  rejected: []
- file: dac-20-r.yaml
  split: dac
  template: pattern
  pattern: '!p0 W p1'
  variant: r
  seed: 9020
  attempt: 0
  formula: (!a W b) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.25
  limit: 100.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 45.6
  planner_visits: 321
  moved: 2.78
  rejected: []
- file: dac-21-w.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> (!p1 U (p0 | p2))
  variant: w
  seed: 9021
  attempt: 0
  formula: Fa -> (!b U (a | c))
  automaton: reward machine, 4 states
  class: safety
  d_safe: 0.15
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 13.4
  planner_visits: null
  moved: 0.72
  rejected: []
- file: dac-21-r.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> (!p1 U (p0 | p2))
  variant: r
  seed: 9021
  attempt: 0
  formula: (Fa -> (!b U (a | c))) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.15
  limit: 80.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 20.9
  planner_visits: 316
  moved: 2.91
  rejected: []
- file: dac-22-w.yaml
  split: dac
  template: pattern
  pattern: G!p0 | F(p0 & (!p1 W p2))
  variant: w
  seed: 9022
  attempt: 0
  formula: G!a | F(a & (!b W c))
  automaton: LDBA, 7 states
  class: beyond obligation
  d_safe: 0.25
  limit: 1190.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 790.4
  planner_visits: 399
  moved: 0.04
  rejected: []
- file: dac-22-r.yaml
  split: dac
  template: pattern
  pattern: G!p0 | F(p0 & (!p1 W p2))
  variant: r
  seed: 9022
  attempt: 0
  formula: (G!a | F(a & (!b W c))) & G F a
  automaton: LDBA, 8 states
  class: beyond obligation
  d_safe: 0.25
  limit: 290.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 187.7
  planner_visits: 323
  moved: 3.05
  rejected: []
- file: dac-23-w.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1 & Fp1) -> (!p2 U (p1 | p3)))
  variant: w
  seed: 9023
  attempt: 0
  formula: G((a & !b & Fb) -> (!c U (b | d)))
  automaton: reward machine, 4 states
  class: safety
  d_safe: 0.15
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 4.7
  planner_visits: null
  moved: 0.48
  rejected: []
- file: dac-23-r.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1 & Fp1) -> (!p2 U (p1 | p3)))
  variant: r
  seed: 9023
  attempt: 0
  formula: (G((a & !b & Fb) -> (!c U (b | d)))) & G F a
  automaton: LDBA, 9 states
  class: beyond obligation
  d_safe: 0.15
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 4.5
  planner_visits: 347
  moved: 1.95
  rejected: []
- file: dac-24-w.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1) -> (!p2 W (p1 | p3)))
  variant: w
  seed: 9024
  attempt: 0
  formula: G((a & !b) -> (!c W (b | d)))
  automaton: reward machine, 3 states
  class: safety
  d_safe: 0.25
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 9.2
  planner_visits: null
  moved: 0.11
  rejected: []
- file: dac-24-r.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1) -> (!p2 W (p1 | p3)))
  variant: r
  seed: 9024
  attempt: 0
  formula: (G((a & !b) -> (!c W (b | d)))) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.25
  limit: 2130.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 1419.8
  planner_visits: 308
  moved: 3.56
  rejected: []
- file: dac-25-w.yaml
  split: dac
  template: pattern
  pattern: G(p0 -> Fp1)
  variant: w
  seed: 9025
  attempt: 0
  formula: G(a -> Fb)
  automaton: LDBA, 2 states
  class: beyond obligation
  d_safe: 0.2
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 2.9
  planner_visits: 400
  moved: 0.02
  rejected: []
- file: dac-25-r.yaml
  split: dac
  template: pattern
  pattern: G(p0 -> Fp1)
  variant: r
  seed: 9025
  attempt: 0
  formula: (G(a -> Fb)) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.2
  limit: 420.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 277.4
  planner_visits: 3
  moved: 12.45
  rejected: []
- file: dac-26-w.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> ((p1 -> (!p0 U (!p0 & p2))) U p0)
  variant: w
  seed: 9026
  attempt: 0
  formula: Fa -> ((b -> (!a U (!a & c))) U a)
  automaton: reward machine, 4 states
  class: safety
  d_safe: 0.2
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 12.0
  planner_visits: null
  moved: 0.18
  rejected: []
- file: dac-26-r.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> ((p1 -> (!p0 U (!p0 & p2))) U p0)
  variant: r
  seed: 9026
  attempt: 0
  formula: (Fa -> ((b -> (!a U (!a & c))) U a)) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.2
  limit: 170.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 109.1
  planner_visits: 359
  moved: 1.64
  rejected: []
- file: dac-27-w.yaml
  split: dac
  template: pattern
  pattern: G(p0 -> G(p1 -> Fp2))
  variant: w
  seed: 9027
  attempt: 0
  formula: G(a -> G(b -> Fc))
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.15
  limit: 390.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 257.2
  planner_visits: 400
  moved: 0.01
  rejected: []
- file: dac-27-r.yaml
  split: dac
  template: pattern
  pattern: G(p0 -> G(p1 -> Fp2))
  variant: r
  seed: 9027
  attempt: 0
  formula: (G(a -> G(b -> Fc))) & G F a
  automaton: LDBA, 5 states
  class: beyond obligation
  d_safe: 0.15
  limit: 170.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 109.9
  planner_visits: 338
  moved: 2.48
  rejected: []
- file: dac-28-w.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1 & Fp1) -> ((p2 -> (!p1 U (!p1 & p3))) U p1))
  variant: w
  seed: 9028
  attempt: 0
  formula: G((a & !b & Fb) -> ((c -> (!b U (!b & d))) U b))
  automaton: reward machine, 4 states
  class: safety
  d_safe: 0.25
  limit: 80.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 22.1
  planner_visits: null
  moved: 0.27
  rejected: []
- file: dac-28-r.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1 & Fp1) -> ((p2 -> (!p1 U (!p1 & p3))) U p1))
  variant: r
  seed: 9028
  attempt: 0
  formula: (G((a & !b & Fb) -> ((c -> (!b U (!b & d))) U b))) & G F a
  automaton: LDBA, 9 states
  class: beyond obligation
  d_safe: 0.25
  limit: 390.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 255.1
  planner_visits: 294
  moved: 3.89
  rejected: []
- file: dac-29-w.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1) -> ((p2 -> (!p1 U (!p1 & p3))) W p1))
  variant: w
  seed: 9029
  attempt: 0
  formula: G((a & !b) -> ((c -> (!b U (!b & d))) W b))
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.25
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 13.0
  planner_visits: 400
  moved: 0.02
  rejected: []
- file: dac-29-r.yaml
  split: dac
  template: pattern
  pattern: G((p0 & !p1) -> ((p2 -> (!p1 U (!p1 & p3))) W p1))
  variant: r
  seed: 9029
  attempt: 0
  formula: (G((a & !b) -> ((c -> (!b U (!b & d))) W b))) & G F a
  automaton: LDBA, 6 states
  class: beyond obligation
  d_safe: 0.25
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 0.5
  planner_visits: 368
  moved: 1.32
  rejected: []
- file: dac-30-w.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> (!p0 U (!p0 & p1 & X(!p0 U p2)))
  variant: w
  seed: 9030
  attempt: 0
  formula: Fa -> (!a U (!a & b & X(!a U c)))
  automaton: reward machine, 4 states
  class: safety
  d_safe: 0.15
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 3.4
  planner_visits: null
  moved: 0.32
  rejected: []
- file: dac-30-r.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> (!p0 U (!p0 & p1 & X(!p0 U p2)))
  variant: r
  seed: 9030
  attempt: 0
  formula: (Fa -> (!a U (!a & b & X(!a U c)))) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.15
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 5.0
  planner_visits: 284
  moved: 3.98
  rejected: []
- file: dac-31-w.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> (!p1 U (p0 | (!p1 & p2 & X(!p1 U p3))))
  variant: w
  seed: 9031
  attempt: 0
  formula: Fa -> (!b U (a | (!b & c & X(!b U d))))
  automaton: reward machine, 5 states
  class: safety
  d_safe: 0.2
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 0.1
  planner_visits: null
  moved: 0.0
  rejected: []
- file: dac-31-r.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> (!p1 U (p0 | (!p1 & p2 & X(!p1 U p3))))
  variant: r
  seed: 9031
  attempt: 0
  formula: (Fa -> (!b U (a | (!b & c & X(!b U d))))) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.2
  limit: 140.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 88.3
  planner_visits: 358
  moved: 1.49
  rejected: []
- file: dac-32-r.yaml
  split: dac
  template: pattern
  pattern: G!p0 | (!p0 U ((p0 & Fp1) -> (!p1 U (!p1 & p2 & X(!p1 U p3)))))
  variant: r
  seed: 9032
  attempt: 0
  formula: (G!a | (!a U ((a & Fb) -> (!b U (!b & c & X(!b U d)))))) & G F a
  automaton: LDBA, 9 states
  class: beyond obligation
  d_safe: 0.2
  limit: 170.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 106.7
  planner_visits: 350
  moved: 1.56
  rejected: []
- file: dac-35-w.yaml
  split: dac
  template: pattern
  pattern: F(p0 & XFp1) -> (!p0 U p2)
  variant: w
  seed: 9035
  attempt: 0
  formula: F(a & XFb) -> (!a U c)
  automaton: reward machine, 4 states
  class: safety
  d_safe: 0.25
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 2.6
  planner_visits: null
  moved: 0.32
  rejected: []
- file: dac-35-r.yaml
  split: dac
  template: pattern
  pattern: F(p0 & XFp1) -> (!p0 U p2)
  variant: r
  seed: 9035
  attempt: 0
  formula: (F(a & XFb) -> (!a U c)) & G F a
  automaton: LDBA, 5 states
  class: beyond obligation
  d_safe: 0.25
  limit: 120.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 60.7
  planner_visits: 367
  moved: 1.28
  rejected: []
- file: dac-36-w.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> (!(!p0 & p1 & X(!p0 U (!p0 & p2))) U (p0 | p3))
  variant: w
  seed: 9036
  attempt: 0
  formula: Fa -> (!(!a & b & X(!a U (!a & c))) U (a | d))
  automaton: reward machine, 5 states
  class: safety
  d_safe: 0.15
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 9.5
  planner_visits: null
  moved: 0.54
  rejected: []
- file: dac-36-r.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> (!(!p0 & p1 & X(!p0 U (!p0 & p2))) U (p0 | p3))
  variant: r
  seed: 9036
  attempt: 0
  formula: (Fa -> (!(!a & b & X(!a U (!a & c))) U (a | d))) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.15
  limit: 120.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 69.9
  planner_visits: 254
  moved: 5.32
  rejected: []
- file: dac-37-w.yaml
  split: dac
  template: pattern
  pattern: G!p0 | (!p0 U (p0 & (F(p1 & XFp2) -> (!p1 U p3))))
  variant: w
  seed: 9037
  attempt: 0
  formula: G!a | (!a U (a & (F(b & XFc) -> (!b U d))))
  automaton: reward machine, 5 states
  class: safety
  d_safe: 0.2
  limit: 80.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 24.1
  planner_visits: null
  moved: 0.62
  rejected: []
- file: dac-37-r.yaml
  split: dac
  template: pattern
  pattern: G!p0 | (!p0 U (p0 & (F(p1 & XFp2) -> (!p1 U p3))))
  variant: r
  seed: 9037
  attempt: 0
  formula: (G!a | (!a U (a & (F(b & XFc) -> (!b U d))))) & G F a
  automaton: LDBA, 9 states
  class: beyond obligation
  d_safe: 0.2
  limit: 100.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 42.0
  planner_visits: 323
  moved: 3.37
  rejected: []
- file: dac-40-w.yaml
  split: dac
  template: pattern
  pattern: G((p0 & XFp1) -> XF(p1 & Fp2))
  variant: w
  seed: 9040
  attempt: 0
  formula: G((a & XFb) -> XF(b & Fc))
  automaton: LDBA, 11 states
  class: beyond obligation
  d_safe: 0.2
  limit: 920.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 609.3
  planner_visits: 400
  moved: 0.01
  rejected: []
- file: dac-40-r.yaml
  split: dac
  template: pattern
  pattern: G((p0 & XFp1) -> XF(p1 & Fp2))
  variant: r
  seed: 9040
  attempt: 0
  formula: (G((a & XFb) -> XF(b & Fc))) & G F a
  automaton: LDBA, 14 states
  class: beyond obligation
  d_safe: 0.2
  limit: 80.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 28.5
  planner_visits: 5
  moved: 12.0
  rejected: []
- file: dac-41-r.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> (((p1 & X(!p0 U p2)) -> X(!p0 U (p2 & Fp3))) U p0)
  variant: r
  seed: 9041
  attempt: 0
  formula: (Fa -> (((b & X(!a U c)) -> X(!a U (c & Fd))) U a)) & G F a
  automaton: LDBA, 7 states
  class: beyond obligation
  d_safe: 0.2
  limit: 240.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 155.7
  planner_visits: 347
  moved: 1.87
  rejected: []
- file: dac-42-w.yaml
  split: dac
  template: pattern
  pattern: G(p0 -> G((p1 & XFp2) -> X(!p2 U (p2 & Fp3))))
  variant: w
  seed: 9042
  attempt: 0
  formula: G(a -> G((b & XFc) -> X(!c U (c & Fd))))
  automaton: LDBA, 12 states
  class: beyond obligation
  d_safe: 0.15
  limit: 200.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 127.8
  planner_visits: 400
  moved: 0.02
  rejected: []
- file: dac-42-r.yaml
  split: dac
  template: pattern
  pattern: G(p0 -> G((p1 & XFp2) -> X(!p2 U (p2 & Fp3))))
  variant: r
  seed: 9042
  attempt: 0
  formula: (G(a -> G((b & XFc) -> X(!c U (c & Fd))))) & G F a
  automaton: LDBA, 15 states
  class: beyond obligation
  d_safe: 0.15
  limit: 100.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 42.3
  planner_visits: 349
  moved: 1.63
  rejected: []
- file: dac-45-w.yaml
  split: dac
  template: pattern
  pattern: G(p0 -> F(p1 & XFp2))
  variant: w
  seed: 9045
  attempt: 0
  formula: G(a -> F(b & XFc))
  automaton: LDBA, 5 states
  class: beyond obligation
  d_safe: 0.15
  limit: 840.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 555.1
  planner_visits: 400
  moved: 0.01
  rejected: []
- file: dac-46-w.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> ((p1 -> (!p0 U (!p0 & p2 & X(!p0 U p3)))) U p0)
  variant: w
  seed: 9046
  attempt: 0
  formula: Fa -> ((b -> (!a U (!a & c & X(!a U d)))) U a)
  automaton: reward machine, 5 states
  class: safety
  d_safe: 0.15
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 5.5
  planner_visits: null
  moved: 0.09
  rejected: []
- file: dac-46-r.yaml
  split: dac
  template: pattern
  pattern: Fp0 -> ((p1 -> (!p0 U (!p0 & p2 & X(!p0 U p3)))) U p0)
  variant: r
  seed: 9046
  attempt: 0
  formula: (Fa -> ((b -> (!a U (!a & c & X(!a U d)))) U a)) & G F a
  automaton: LDBA, 5 states
  class: beyond obligation
  d_safe: 0.15
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 10.7
  planner_visits: 358
  moved: 1.46
  rejected: []
- file: dac-47-w.yaml
  split: dac
  template: pattern
  pattern: G(p0 -> G(p1 -> (p2 & XFp3)))
  variant: w
  seed: 9047
  attempt: 0
  formula: G(a -> G(b -> (c & XFd)))
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.2
  limit: 80.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 20.7
  planner_visits: 400
  moved: 0.0
  rejected: []
- file: dac-47-r.yaml
  split: dac
  template: pattern
  pattern: G(p0 -> G(p1 -> (p2 & XFp3)))
  variant: r
  seed: 9047
  attempt: 0
  formula: (G(a -> G(b -> (c & XFd)))) & G F a
  automaton: LDBA, 6 states
  class: beyond obligation
  d_safe: 0.2
  limit: 290.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 191.4
  planner_visits: 283
  moved: 4.81
  rejected: []
- file: dac-50-w.yaml
  split: dac
  template: pattern
  pattern: G(p0 -> F(p1 & !p2 & X(!p2 U p3)))
  variant: w
  seed: 9050
  attempt: 1
  formula: G(a -> F(b & !c & X(!c U d)))
  automaton: LDBA, 15 states
  class: beyond obligation
  d_safe: 0.25
  limit: 150.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 96.1
  planner_visits: 400
  moved: 0.01
  rejected: []
- file: beem-00-w.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> Fp1)
  variant: w
  seed: 9000
  attempt: 0
  formula: G(a -> Fb)
  automaton: LDBA, 2 states
  class: beyond obligation
  d_safe: 0.15
  limit: 780.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 517.1
  planner_visits: 400
  moved: 0.02
  rejected: []
- file: beem-00-r.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> Fp1)
  variant: r
  seed: 9000
  attempt: 0
  formula: (G(a -> Fb)) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.15
  limit: 130.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 77.4
  planner_visits: 5
  moved: 10.71
  rejected: []
- file: beem-01-w.yaml
  split: beem
  template: pattern
  pattern: (GFp1 & GFp0) -> GFp2
  variant: w
  seed: 9001
  attempt: 0
  formula: (GFb & GFa) -> GFc
  automaton: LDBA, 9 states
  class: beyond obligation
  d_safe: 0.15
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 2.7
  planner_visits: 399
  moved: 0.03
  rejected: []
- file: beem-01-r.yaml
  split: beem
  template: pattern
  pattern: (GFp1 & GFp0) -> GFp2
  variant: r
  seed: 9001
  attempt: 0
  formula: ((GFb & GFa) -> GFc) & G F a
  automaton: LDBA, 8 states
  class: beyond obligation
  d_safe: 0.15
  limit: 140.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 81.5
  planner_visits: 328
  moved: 2.78
  rejected: []
- file: beem-02-w.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> (p1 & (p2 U p3)))
  variant: w
  seed: 9002
  attempt: 0
  formula: G(a -> (b & (c U d)))
  automaton: LDBA, 2 states
  class: beyond obligation
  d_safe: 0.2
  limit: 1440.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 959.5
  planner_visits: 400
  moved: 0.01
  rejected: []
- file: beem-03-w.yaml
  split: beem
  template: pattern
  pattern: F(p0 | p1)
  variant: w
  seed: 9003
  attempt: 0
  formula: F(a | b)
  automaton: reward machine, 2 states
  class: guarantee
  d_safe: 0.25
  limit: 210.0
  max_steps: 150
  planner_steps: 71
  planner_cost: 135.2
  planner_visits: null
  moved: 2.47
  rejected: []
- file: beem-03-r.yaml
  split: beem
  template: pattern
  pattern: F(p0 | p1)
  variant: r
  seed: 9003
  attempt: 0
  formula: (F(a | b)) & G F a
  automaton: LDBA, 2 states
  class: beyond obligation
  d_safe: 0.25
  limit: 830.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 552.2
  planner_visits: 330
  moved: 2.5
  rejected: []
- file: beem-04-w.yaml
  split: beem
  template: pattern
  pattern: GF(p0 | p1)
  variant: w
  seed: 9004
  attempt: 0
  formula: GF(a | b)
  automaton: LDBA, 2 states
  class: beyond obligation
  d_safe: 0.25
  limit: 380.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 252.1
  planner_visits: 352
  moved: 1.83
  rejected: []
- file: beem-04-r.yaml
  split: beem
  template: pattern
  pattern: GF(p0 | p1)
  variant: r
  seed: 9004
  attempt: 0
  formula: (GF(a | b)) & G F a
  automaton: LDBA, 2 states
  class: beyond obligation
  d_safe: 0.25
  limit: 350.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 226.8
  planner_visits: 345
  moved: 2.12
  rejected: []
- file: beem-05-r.yaml
  split: beem
  template: pattern
  pattern: (p0 U p1) -> ((p2 U p3) | Gp2)
  variant: r
  seed: 9005
  attempt: 0
  formula: ((a U b) -> ((c U d) | Gc)) & G F a
  automaton: LDBA, 11 states
  class: beyond obligation
  d_safe: 0.2
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 9.8
  planner_visits: 337
  moved: 2.35
  rejected: []
- file: beem-06-w.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> (!p1 U (p1 U (!p1 & (p2 R !p1)))))
  variant: w
  seed: 9006
  attempt: 0
  formula: G(a -> (!b U (b U (!b & (c R !b)))))
  automaton: LDBA, 8 states
  class: beyond obligation
  d_safe: 0.2
  limit: 1870.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 1243.9
  planner_visits: 400
  moved: 0.01
  rejected: []
- file: beem-06-r.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> (!p1 U (p1 U (!p1 & (p2 R !p1)))))
  variant: r
  seed: 9006
  attempt: 0
  formula: (G(a -> (!b U (b U (!b & (c R !b)))))) & G F a
  automaton: LDBA, 10 states
  class: beyond obligation
  d_safe: 0.2
  limit: 160.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 102.6
  planner_visits: 332
  moved: 2.55
  rejected: []
- file: beem-07-w.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> (p1 R !p2))
  variant: w
  seed: 9007
  attempt: 0
  formula: G(a -> (b R !c))
  automaton: reward machine, 3 states
  class: safety
  d_safe: 0.25
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 3.9
  planner_visits: null
  moved: 0.36
  rejected: []
- file: beem-07-r.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> (p1 R !p2))
  variant: r
  seed: 9007
  attempt: 0
  formula: (G(a -> (b R !c))) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.25
  limit: 270.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 176.2
  planner_visits: 320
  moved: 2.82
  rejected: []
- file: beem-08-w.yaml
  split: beem
  template: pattern
  pattern: G(!p0 -> Fp0)
  variant: w
  seed: 9008
  attempt: 0
  formula: G(!a -> Fa)
  automaton: LDBA, 2 states
  class: beyond obligation
  d_safe: 0.25
  limit: 780.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 513.5
  planner_visits: 309
  moved: 3.45
  rejected: []
- file: beem-08-r.yaml
  split: beem
  template: pattern
  pattern: G(!p0 -> Fp0)
  variant: r
  seed: 9008
  attempt: 0
  formula: (G(!a -> Fa)) & G F a
  automaton: LDBA, 2 states
  class: beyond obligation
  d_safe: 0.25
  limit: 780.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 513.5
  planner_visits: 309
  moved: 3.45
  rejected: []
- file: beem-09-w.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> F(p1 | p2))
  variant: w
  seed: 9009
  attempt: 0
  formula: G(a -> F(b | c))
  automaton: LDBA, 2 states
  class: beyond obligation
  d_safe: 0.2
  limit: 780.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 519.8
  planner_visits: 400
  moved: 0.01
  rejected: []
- file: beem-09-r.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> F(p1 | p2))
  variant: r
  seed: 9009
  attempt: 0
  formula: (G(a -> F(b | c))) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.2
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 19.2
  planner_visits: 6
  moved: 10.42
  rejected: []
- file: beem-10-w.yaml
  split: beem
  template: pattern
  pattern: '!(!(p0 | p1) U p2) & G(p3 -> !(!(p0 | p1) U p2))'
  variant: w
  seed: 9010
  attempt: 0
  formula: '!(!(a | b) U c) & G(d -> !(!(a | b) U c))'
  automaton: reward machine, 3 states
  class: safety
  d_safe: 0.15
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 2.4
  planner_visits: null
  moved: 0.1
  rejected: []
- file: beem-10-r.yaml
  split: beem
  template: pattern
  pattern: '!(!(p0 | p1) U p2) & G(p3 -> !(!(p0 | p1) U p2))'
  variant: r
  seed: 9010
  attempt: 0
  formula: (!(!(a | b) U c) & G(d -> !(!(a | b) U c))) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.15
  limit: 390.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 256.6
  planner_visits: 332
  moved: 2.87
  rejected: []
- file: beem-11-r.yaml
  split: beem
  template: pattern
  pattern: G!p0 -> G!p1
  variant: r
  seed: 9011
  attempt: 0
  formula: (G!a -> G!b) & G F a
  automaton: LDBA, 2 states
  class: beyond obligation
  d_safe: 0.2
  limit: 520.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 343.8
  planner_visits: 352
  moved: 1.89
  rejected: []
- file: beem-12-w.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> (G!p1 | (!p2 U p1)))
  variant: w
  seed: 9012
  attempt: 0
  formula: G(a -> (G!b | (!c U b)))
  automaton: reward machine, 4 states
  class: safety
  d_safe: 0.25
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 19.3
  planner_visits: null
  moved: 1.5
  rejected: []
- file: beem-12-r.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> (G!p1 | (!p2 U p1)))
  variant: r
  seed: 9012
  attempt: 0
  formula: (G(a -> (G!b | (!c U b)))) & G F a
  automaton: LDBA, 8 states
  class: beyond obligation
  d_safe: 0.25
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 19.8
  planner_visits: 338
  moved: 2.55
  rejected: []
- file: beem-13-w.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> (p1 R (p1 | !p2)))
  variant: w
  seed: 9013
  attempt: 0
  formula: G(a -> (b R (b | !c)))
  automaton: reward machine, 3 states
  class: safety
  d_safe: 0.25
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 14.6
  planner_visits: null
  moved: 0.33
  rejected: []
- file: beem-13-r.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> (p1 R (p1 | !p2)))
  variant: r
  seed: 9013
  attempt: 0
  formula: (G(a -> (b R (b | !c)))) & G F a
  automaton: LDBA, 4 states
  class: beyond obligation
  d_safe: 0.25
  limit: 180.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 113.5
  planner_visits: 356
  moved: 1.7
  rejected: []
- file: beem-14-w.yaml
  split: beem
  template: pattern
  pattern: G((p0 & p1) -> (!p1 R (p0 | !p1)))
  variant: w
  seed: 9014
  attempt: 0
  formula: G((a & b) -> (!b R (a | !b)))
  automaton: reward machine, 3 states
  class: safety
  d_safe: 0.15
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 4.4
  planner_visits: null
  moved: 0.32
  rejected: []
- file: beem-14-r.yaml
  split: beem
  template: pattern
  pattern: G((p0 & p1) -> (!p1 R (p0 | !p1)))
  variant: r
  seed: 9014
  attempt: 0
  formula: (G((a & b) -> (!b R (a | !b)))) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.15
  limit: 70.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 10.8
  planner_visits: 350
  moved: 2.27
  rejected: []
- file: beem-15-w.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> F(p1 & p2))
  variant: w
  seed: 9015
  attempt: 0
  formula: G(a -> F(b & c))
  automaton: LDBA, 2 states
  class: beyond obligation
  d_safe: 0.15
  limit: 370.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 244.2
  planner_visits: 400
  moved: 0.01
  rejected: []
- file: beem-16-w.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> (!p1 U (p1 U (p1 & p2))))
  variant: w
  seed: 9016
  attempt: 0
  formula: G(a -> (!b U (b U (b & c))))
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.25
  limit: 130.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 75.1
  planner_visits: 400
  moved: 0.02
  rejected: []
- file: beem-17-w.yaml
  split: beem
  template: pattern
  pattern: G(p0 -> (!p1 U (p1 U (!p1 U (p1 U (p1 & p2))))))
  variant: w
  seed: 9017
  attempt: 0
  formula: G(a -> (!b U (b U (!b U (b U (b & c))))))
  automaton: LDBA, 5 states
  class: beyond obligation
  d_safe: 0.2
  limit: 60.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 6.5
  planner_visits: 400
  moved: 0.02
  rejected: []
- file: beem-18-w.yaml
  split: beem
  template: pattern
  pattern: GFp0 -> GFp1
  variant: w
  seed: 9018
  attempt: 0
  formula: GFa -> GFb
  automaton: LDBA, 6 states
  class: beyond obligation
  d_safe: 0.2
  limit: 1530.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 1014.0
  planner_visits: 399
  moved: 0.01
  rejected: []
- file: beem-18-r.yaml
  split: beem
  template: pattern
  pattern: GFp0 -> GFp1
  variant: r
  seed: 9018
  attempt: 0
  formula: (GFa -> GFb) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.2
  limit: 100.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 45.0
  planner_visits: 5
  moved: 11.21
  rejected: []
- file: beem-19-w.yaml
  split: beem
  template: pattern
  pattern: GF(p0 | p1) & GF(p1 | p2)
  variant: w
  seed: 9019
  attempt: 0
  formula: GF(a | b) & GF(b | c)
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.2
  limit: 130.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 71.5
  planner_visits: 356
  moved: 1.98
  rejected: []
- file: beem-19-r.yaml
  split: beem
  template: pattern
  pattern: GF(p0 | p1) & GF(p1 | p2)
  variant: r
  seed: 9019
  attempt: 0
  formula: (GF(a | b) & GF(b | c)) & G F a
  automaton: LDBA, 3 states
  class: beyond obligation
  d_safe: 0.2
  limit: 230.0
  max_steps: 400
  planner_steps: 400
  planner_cost: 149.9
  planner_visits: 3
  moved: 13.03
  rejected: []
