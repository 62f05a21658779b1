# bench/patterns.py generate: patterns with no task, and why
- name: dac-00-r
  pattern: G!p0
  formula: (G!a) & G F a
  reason: 'invalid: <mapping>: task.formula: `G !a & G F a` is unsatisfiable: no behaviour
    satisfies it, so every episode fails; check the task formula'
- name: dac-13-r
  pattern: G((p0 & Fp1) -> ((!p1 & !p2) U (p1 | ((!p1 & p2) U (p1 | ((!p1 & !p2) U
    (p1 | ((!p1 & p2) U (p1 | (!p2 U p1))))))))))
  formula: (G((a & Fb) -> ((!b & !c) U (b | ((!b & c) U (b | ((!b & !c) U (b | ((!b
    & c) U (b | (!c U b))))))))))) & G F a
  reason: 2 accepting visits in 400 steps
- name: dac-15-w
  pattern: Gp0
  formula: Ga
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: dac-15-r
  pattern: Gp0
  formula: (Ga) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: dac-16-r
  pattern: Fp0 -> (p1 U p0)
  formula: (Fa -> (b U a)) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: dac-17-r
  pattern: G(p0 -> Gp1)
  formula: (G(a -> Gb)) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(G(a -> Gb)) & G F a`: no run over the label sets that the arena''s points make
    true ({}, {a}, {b}) visits an accepting state of its LDBA again and again; move
    or resize the regions so that those the formula needs at once overlap, or change
    the formula'
- name: dac-19-r
  pattern: G((p0 & !p1) -> (p2 W p1))
  formula: (G((a & !b) -> (c W b))) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(G((a & !b) -> (c W b))) & G F a`: no run over the label sets that the arena''s
    points make true ({}, {a}, {b}, {c}) visits an accepting state of its LDBA again
    and again; move or resize the regions so that those the formula needs at once
    overlap, or change the formula'
- name: dac-32-w
  pattern: G!p0 | (!p0 U ((p0 & Fp1) -> (!p1 U (!p1 & p2 & X(!p1 U p3)))))
  formula: G!a | (!a U ((a & Fb) -> (!b U (!b & c & X(!b U d)))))
  reason: 'trivial: the route takes 1 steps'
- name: dac-33
  pattern: G((p0 & Fp1) -> (!p2 U (p1 | (!p2 & p3 & X(!p2 U p4)))))
  reason: more atoms than the arena's 4 regions
- name: dac-34
  pattern: G(p0 -> (Fp1 -> (!p1 U (p2 | (!p1 & p3 & X(!p1 U p4))))))
  reason: more atoms than the arena's 4 regions
- name: dac-38
  pattern: G((p0 & Fp1) -> (!(!p1 & p2 & X(!p1 U (!p1 & p3))) U (p1 | p4)))
  reason: more atoms than the arena's 4 regions
- name: dac-39
  pattern: G(p0 -> ((!(!p1 & p2 & X(!p1 U (!p1 & p3))) U (p1 | p4)) | G!(p2 & XFp3)))
  reason: more atoms than the arena's 4 regions
- name: dac-41-w
  pattern: Fp0 -> (((p1 & X(!p0 U p2)) -> X(!p0 U (p2 & Fp3))) U p0)
  formula: Fa -> (((b & X(!a U c)) -> X(!a U (c & Fd))) U a)
  reason: 'trivial: the route takes 54 steps'
- name: dac-43
  pattern: G((p0 & Fp1) -> (((p2 & X(!p1 U p3)) -> X(!p1 U (p3 & Fp4))) U p1))
  reason: more atoms than the arena's 4 regions
- name: dac-44
  pattern: G(p0 -> (((p1 & X(!p2 U p3)) -> X(!p2 U (p3 & Fp4))) U (p2 | G((p1 & X(!p2
    U p3)) -> X(!p2 U (p3 & Fp4))))))
  reason: more atoms than the arena's 4 regions
- name: dac-45-r
  pattern: G(p0 -> F(p1 & XFp2))
  formula: (G(a -> F(b & XFc))) & G F a
  reason: 2 accepting visits in 400 steps
- name: dac-48
  pattern: G((p0 & Fp1) -> ((p2 -> (!p1 U (!p1 & p3 & X(!p1 U p4)))) U p1))
  reason: more atoms than the arena's 4 regions
- name: dac-49
  pattern: G(p0 -> ((p1 -> (!p2 U (!p2 & p3 & X(!p2 U p4)))) U (p2 | G(p1 -> (p3 &
    XFp4)))))
  reason: more atoms than the arena's 4 regions
- name: dac-50-r
  pattern: G(p0 -> F(p1 & !p2 & X(!p2 U p3)))
  formula: (G(a -> F(b & !c & X(!c U d)))) & G F a
  reason: 'the planner made 0 accepting visits in 400 steps, fewer than task.satisfied_after
    = 2: raise episode.max_steps or bring the regions closer'
- name: dac-51
  pattern: Fp0 -> ((p1 -> (!p0 U (!p0 & p2 & !p3 & X((!p0 & !p3) U p4)))) U p0)
  reason: more atoms than the arena's 4 regions
- name: dac-52
  pattern: G(p0 -> G(p1 -> (p2 & !p3 & X(!p3 U p4))))
  reason: more atoms than the arena's 4 regions
- name: dac-53
  pattern: G((p0 & Fp1) -> ((p2 -> (!p1 U (!p1 & p3 & !p4 & X((!p1 & !p4) U p5))))
    U p1))
  reason: more atoms than the arena's 4 regions
- name: dac-54
  pattern: G(p0 -> ((p1 -> (!p2 U (!p2 & p3 & !p4 & X((!p2 & !p4) U p5)))) U (p2 |
    G(p1 -> (p3 & !p4 & X(!p4 U p5))))))
  reason: more atoms than the arena's 4 regions
- name: beem-02-r
  pattern: G(p0 -> (p1 & (p2 U p3)))
  formula: (G(a -> (b & (c U d)))) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(G(a -> (b & (c U d)))) & G F a`: no run over the label sets that the arena''s
    points make true ({}, {a}, {b}, {c}, {d}) visits an accepting state of its LDBA
    again and again; move or resize the regions so that those the formula needs at
    once overlap, or change the formula'
- name: beem-05-w
  pattern: (p0 U p1) -> ((p2 U p3) | Gp2)
  formula: (a U b) -> ((c U d) | Gc)
  reason: 'trivial: the route takes 1 steps'
- name: beem-11-w
  pattern: G!p0 -> G!p1
  formula: G!a -> G!b
  reason: 'trivial: the route takes 49 steps'
- name: beem-15-r
  pattern: G(p0 -> F(p1 & p2))
  formula: (G(a -> F(b & c))) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(G(a -> F(b & c))) & G F a`: no run over the label sets that the arena''s points
    make true ({}, {a}, {b}, {c}) visits an accepting state of its LDBA again and
    again; move or resize the regions so that those the formula needs at once overlap,
    or change the formula'
- name: beem-16-r
  pattern: G(p0 -> (!p1 U (p1 U (p1 & p2))))
  formula: (G(a -> (!b U (b U (b & c))))) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(G(a -> (!b U (b U (b & c))))) & G F a`: no run over the label sets that the
    arena''s points make true ({}, {a}, {b}, {c}) visits an accepting state of its
    LDBA again and again; move or resize the regions so that those the formula needs
    at once overlap, or change the formula'
- name: beem-17-r
  pattern: G(p0 -> (!p1 U (p1 U (!p1 U (p1 U (p1 & p2))))))
  formula: (G(a -> (!b U (b U (!b U (b U (b & c))))))) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(G(a -> (!b U (b U (!b U (b U (b & c))))))) & G F a`: no run over the label sets
    that the arena''s points make true ({}, {a}, {b}, {c}) visits an accepting state
    of its LDBA again and again; move or resize the regions so that those the formula
    needs at once overlap, or change the formula'
