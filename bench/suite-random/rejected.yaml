# bench/random_tasks.py generate: formulas with no task, and why
- name: rnd-000
  formula: d
  reason: names under two atoms
- name: rnd-001
  formula: F a
  reason: names under two atoms
- name: rnd-002-w
  formula: (X c & c) -> ((c <-> a) U (a R b))
  reason: 'the planner''s route moves 0.04 m: nothing to learn but staying at the
    start'
- name: rnd-004
  formula: a
  reason: names under two atoms
- name: rnd-005
  formula: c
  reason: names under two atoms
- name: rnd-006-w
  formula: (X b M (d U a)) -> G F b
  reason: 'the planner''s route moves 0.03 m: nothing to learn but staying at the
    start'
- name: rnd-008
  formula: F b
  reason: names under two atoms
- name: rnd-009-w
  pattern: c M (F a R b)
  formula: c M (F a R b)
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `c M (F a R b)`: no run over the label sets that the arena''s points make true
    ({}, {a}, {b}, {c}) reaches its goal; move or resize the regions so that those
    the formula needs at once overlap, or change the formula'
- name: rnd-009-r
  pattern: c M (F a R b)
  formula: (c M (F a R b)) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(c M (F a R b)) & G F a`: no run over the label sets that the arena''s points
    make true ({}, {a}, {b}, {c}) visits an accepting state of its LDBA again and
    again; move or resize the regions so that those the formula needs at once overlap,
    or change the formula'
- name: rnd-010-w
  pattern: ((c W c) W F d) -> (a U c)
  formula: ((c W c) W F d) -> (a U c)
  reason: 'trivial: the route takes 1 steps'
- name: rnd-012-w
  pattern: b W F(c xor c)
  formula: b W F(c xor c)
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-012-r
  pattern: b W F(c xor c)
  formula: (b W F(c xor c)) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(b W F(c xor c)) & G F a`: no run over the label sets that the arena''s points
    make true ({}, {a}, {b}, {c}) visits an accepting state of its LDBA again and
    again; move or resize the regions so that those the formula needs at once overlap,
    or change the formula'
- name: rnd-014-w
  formula: F(c W d) | ((b W b) <-> d)
  reason: 'the planner''s route moves 0.02 m: nothing to learn but staying at the
    start'
- name: rnd-015
  formula: F X d
  reason: names under two atoms
- name: rnd-016
  formula: X a
  reason: names under two atoms
- name: rnd-017
  formula: ((b <-> b) W (d & c)) W (b <-> X c)
  reason: valid
- name: rnd-019-w
  pattern: ((c U b) U X c) -> X d
  formula: ((c U b) U X c) -> X d
  reason: 'trivial: the route takes 2 steps'
- name: rnd-020
  formula: c M F c
  reason: names under two atoms
- name: rnd-024-w
  pattern: b W d
  formula: b W d
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-024-r
  pattern: b W d
  formula: (b W d) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-026-w
  formula: ((a U d) W b) -> c
  reason: 'the planner''s route moves 0.01 m: nothing to learn but staying at the
    start'
- name: rnd-027-w
  pattern: ((d M d) U G c) R (a <-> d <-> a)
  formula: ((d M d) U G c) R (a <-> d <-> a)
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-027-r
  pattern: ((d M d) U G c) R (a <-> d <-> a)
  formula: (((d M d) U G c) R (a <-> d <-> a)) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(((d M d) U G c) R (a <-> d <-> a)) & G F a`: no run over the label sets that
    the arena''s points make true ({}, {a}, {c}, {d}) visits an accepting state of
    its LDBA again and again; move or resize the regions so that those the formula
    needs at once overlap, or change the formula'
- name: rnd-028
  formula: '!F c'
  reason: names under two atoms
- name: rnd-029-w
  formula: F((b -> d) W (c & a))
  reason: 'the planner''s route moves 0.04 m: nothing to learn but staying at the
    start'
- name: rnd-030
  formula: F a -> X(c -> c)
  reason: valid
- name: rnd-031-w
  pattern: a R d
  formula: a R d
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-031-r
  pattern: a R d
  formula: (a R d) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(a R d) & G F a`: no run over the label sets that the arena''s points make true
    ({}, {a}, {d}) visits an accepting state of its LDBA again and again; move or
    resize the regions so that those the formula needs at once overlap, or change
    the formula'
- name: rnd-033-w
  pattern: ((c M c) U (c W c)) U ((c R b) -> F c)
  formula: ((c M c) U (c W c)) U ((c R b) -> F c)
  reason: 'trivial: the route takes 1 steps'
- name: rnd-034-w
  pattern: (b xor (c <-> c)) | X !a
  formula: (b xor (c <-> c)) | X !a
  reason: 'trivial: the route takes 1 steps'
- name: rnd-036-w
  pattern: F d | (c W (c <-> b))
  formula: F d | (c W (c <-> b))
  reason: 'trivial: the route takes 1 steps'
- name: rnd-037-w
  formula: G F(a <-> d)
  reason: 'the planner''s route moves 0.04 m: nothing to learn but staying at the
    start'
- name: rnd-038
  formula: X F c
  reason: names under two atoms
- name: rnd-039
  formula: G(c R c) -> F c
  reason: names under two atoms
- name: rnd-040-w
  pattern: X(b -> a) xor ((c W b) U (d M b))
  formula: X(b -> a) xor ((c W b) U (d M b))
  reason: 'trivial: the route takes 2 steps'
- name: rnd-041-w
  formula: (X a M X b) R F !b
  reason: 'the planner''s route moves 0.01 m: nothing to learn but staying at the
    start'
- name: rnd-043-w
  pattern: a M G G b
  formula: a M G G b
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `a M G G b`: no run over the label sets that the arena''s points make true ({},
    {a}, {b}) reaches its goal; move or resize the regions so that those the formula
    needs at once overlap, or change the formula'
- name: rnd-043-r
  pattern: a M G G b
  formula: (a M G G b) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(a M G G b) & G F a`: no run over the label sets that the arena''s points make
    true ({}, {a}, {b}) visits an accepting state of its LDBA again and again; move
    or resize the regions so that those the formula needs at once overlap, or change
    the formula'
- name: rnd-044-w
  pattern: G(d | c) M (!d R (c | b))
  formula: G(d | c) M (!d R (c | b))
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-044-r
  pattern: G(d | c) M (!d R (c | b))
  formula: (G(d | c) M (!d R (c | b))) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(G(d | c) M (!d R (c | b))) & G F a`: no run over the label sets that the arena''s
    points make true ({}, {a}, {b}, {c}, {d}) visits an accepting state of its LDBA
    again and again; move or resize the regions so that those the formula needs at
    once overlap, or change the formula'
- name: rnd-045
  formula: G c
  reason: names under two atoms
- name: rnd-046-w
  pattern: ((a xor d) U (c M d)) M ((b U b) <-> (c M a))
  formula: ((a xor d) U (c M d)) M ((b U b) <-> (c M a))
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `((a xor d) U (c M d)) M ((b U b) <-> (c M a))`: no run over the label sets that
    the arena''s points make true ({}, {a}, {b}, {c}, {d}) reaches its goal; move
    or resize the regions so that those the formula needs at once overlap, or change
    the formula'
- name: rnd-046-r
  pattern: ((a xor d) U (c M d)) M ((b U b) <-> (c M a))
  formula: (((a xor d) U (c M d)) M ((b U b) <-> (c M a))) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(((a xor d) U (c M d)) M ((b U b) <-> (c M a))) & G F a`: no run over the label
    sets that the arena''s points make true ({}, {a}, {b}, {c}, {d}) visits an accepting
    state of its LDBA again and again; move or resize the regions so that those the
    formula needs at once overlap, or change the formula'
- name: rnd-047
  formula: b
  reason: names under two atoms
- name: rnd-049-w
  pattern: ((d | d) W (a M b)) xor !X d
  formula: ((d | d) W (a M b)) xor !X d
  reason: 'trivial: the route takes 2 steps'
- name: rnd-051-w
  pattern: F(a -> d) M a M G c
  formula: F(a -> d) M a M G c
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-051-r
  pattern: F(a -> d) M a M G c
  formula: (F(a -> d) M a M G c) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-052-w
  pattern: X(c -> d) M d
  formula: X(c -> d) M d
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-052-r
  pattern: X(c -> d) M d
  formula: (X(c -> d) M d) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-053-w
  pattern: (d -> (c M a)) M c
  formula: (d -> (c M a)) M c
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-053-r
  pattern: (d -> (c M a)) M c
  formula: ((d -> (c M a)) M c) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-055-w
  pattern: '!(a <-> G b)'
  formula: '!(a <-> G b)'
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-055-r
  pattern: '!(a <-> G b)'
  formula: (!(a <-> G b)) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-056-w
  pattern: (F d U (a | d)) R d
  formula: (F d U (a | d)) R d
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-056-r
  pattern: (F d U (a | d)) R d
  formula: ((F d U (a | d)) R d) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-057-w
  pattern: (d -> b) <-> (b | b) <-> (b & b)
  formula: (d -> b) <-> (b | b) <-> (b & b)
  reason: 'trivial: the route takes 1 steps'
- name: rnd-060-w
  pattern: (c W (d U b)) U ((d xor c) | a)
  formula: (c W (d U b)) U ((d xor c) | a)
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-060-r
  pattern: (c W (d U b)) U ((d xor c) | a)
  formula: ((c W (d U b)) U ((d xor c) | a)) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-061-w
  pattern: F(!d xor (d R b))
  formula: F(!d xor (d R b))
  reason: 'trivial: the route takes 1 steps'
