# bench/random_tasks.py generate: formulas with no task, and why
- name: rnd-000
  formula: d
  reason: names under two atoms
- name: rnd-001-w
  pattern: d xor (b -> d) xor (b & c & G b)
  formula: d xor (b -> d) xor (b & c & G b)
  reason: 'trivial: the route takes 1 steps'
- name: rnd-003
  formula: G !F a
  reason: names under two atoms
- name: rnd-004-w
  pattern: X d -> (b xor (c xor a))
  formula: X d -> (b xor (c xor a))
  reason: 'trivial: the route takes 2 steps'
- name: rnd-005
  formula: '!(d U (d & d))'
  reason: names under two atoms
- name: rnd-006
  formula: X(F b R F b)
  reason: names under two atoms
- name: rnd-007-w
  pattern: (a <-> F b) M c
  formula: (a <-> F b) M c
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-007-r
  pattern: (a <-> F b) M c
  formula: ((a <-> F b) M c) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-008-w
  pattern: (!a xor (c xor d)) | ((b U d) & (d W a))
  formula: (!a xor (c xor d)) | ((b U d) & (d W a))
  reason: 'trivial: the route takes 1 steps'
- name: rnd-009-w
  pattern: b & !(a M b)
  formula: b & !(a M b)
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-009-r
  pattern: b & !(a M b)
  formula: (b & !(a M b)) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-011
  formula: X a
  reason: names under two atoms
- name: rnd-012-w
  formula: c R !F b
  reason: 'the planner''s route moves 0.33 m: nothing to learn but staying at the
    start'
- name: rnd-013-w
  pattern: ((b -> c) M (d & d)) R (d U a) R b
  formula: ((b -> c) M (d & d)) R (d U a) R b
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `((b -> c) M (d & d)) R (d U a) R b`: no run over the label sets that the arena''s
    points make true ({}, {a}, {b}, {c}, {d}) reaches its goal; move or resize the
    regions so that those the formula needs at once overlap, or change the formula'
- name: rnd-013-r
  pattern: ((b -> c) M (d & d)) R (d U a) R b
  formula: (((b -> c) M (d & d)) R (d U a) R b) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(((b -> c) M (d & d)) R (d U a) R b) & G F a`: no run over the label sets that
    the arena''s points make true ({}, {a}, {b}, {c}, {d}) visits an accepting state
    of its LDBA again and again; move or resize the regions so that those the formula
    needs at once overlap, or change the formula'
- name: rnd-016-r
  pattern: ((d -> d) W d W d) <-> F G b
  formula: (((d -> d) W d W d) <-> F G b) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(((d -> d) W d W d) <-> F G b) & G F a`: no run over the label sets that the
    arena''s points make true ({}, {a}, {b}, {d}) visits an accepting state of its
    LDBA again and again; move or resize the regions so that those the formula needs
    at once overlap, or change the formula'
- name: rnd-017-w
  pattern: X X(a R b)
  formula: X X(a R b)
  reason: 'the formula is violated at step 3 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-017-r
  pattern: X X(a R b)
  formula: (X X(a R b)) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(X X(a R b)) & G F a`: no run over the label sets that the arena''s points make
    true ({}, {a}, {b}) visits an accepting state of its LDBA again and again; move
    or resize the regions so that those the formula needs at once overlap, or change
    the formula'
- name: rnd-018
  formula: G b
  reason: names under two atoms
- name: rnd-019-w
  pattern: (G c -> (b W b)) M ((d <-> d) W (d M d))
  formula: (G c -> (b W b)) M ((d <-> d) W (d M d))
  reason: 'trivial: the route takes 1 steps'
- name: rnd-020-w
  formula: d R (!b W (a <-> b))
  reason: 'the planner''s route moves 0.44 m: nothing to learn but staying at the
    start'
- name: rnd-021
  formula: G c
  reason: names under two atoms
- name: rnd-022-w
  pattern: X G(a W b)
  formula: X G(a W b)
  reason: 'the formula is violated at step 2 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-022-r
  pattern: X G(a W b)
  formula: (X G(a W b)) & G F a
  reason: 'the formula is violated at step 2 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-023-w
  pattern: (X c <-> (c M b)) | d
  formula: (X c <-> (c M b)) | d
  reason: 'trivial: the route takes 2 steps'
- name: rnd-024
  formula: d <-> d
  reason: names under two atoms
- name: rnd-025-w
  pattern: '!(d | b) R G c'
  formula: '!(d | b) R G c'
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-025-r
  pattern: '!(d | b) R G c'
  formula: (!(d | b) R G c) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(!(d | b) R G c) & G F a`: no run over the label sets that the arena''s points
    make true ({}, {a}, {b}, {c}, {d}) visits an accepting state of its LDBA again
    and again; move or resize the regions so that those the formula needs at once
    overlap, or change the formula'
- name: rnd-026
  formula: c
  reason: names under two atoms
- name: rnd-028-w
  pattern: b & ((b R d) W a W d)
  formula: b & ((b R d) W a W d)
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `b & ((b R d) W a W d)`: no run over the label sets that the arena''s points make
    true ({}, {a}, {b}, {d}) reaches its goal; move or resize the regions so that
    those the formula needs at once overlap, or change the formula'
- name: rnd-028-r
  pattern: b & ((b R d) W a W d)
  formula: (b & ((b R d) W a W d)) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(b & ((b R d) W a W d)) & G F a`: no run over the label sets that the arena''s
    points make true ({}, {a}, {b}, {d}) visits an accepting state of its LDBA again
    and again; move or resize the regions so that those the formula needs at once
    overlap, or change the formula'
- name: rnd-029-w
  pattern: ((c xor c) & X a) U ((c R a) W (d xor c))
  formula: ((c xor c) & X a) U ((c R a) W (d xor c))
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-029-r
  pattern: ((c xor c) & X a) U ((c R a) W (d xor c))
  formula: (((c xor c) & X a) U ((c R a) W (d xor c))) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-030
  formula: a
  reason: names under two atoms
- name: rnd-033-w
  pattern: (a & F a) W !X c
  formula: (a & F a) W !X c
  reason: 'trivial: the route takes 2 steps'
- name: rnd-034-w
  pattern: ((c xor c) | (c U c)) U a
  formula: ((c xor c) | (c U c)) U a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-034-r
  pattern: ((c xor c) | (c U c)) U a
  formula: (((c xor c) | (c U c)) U a) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-035
  formula: G a
  reason: names under two atoms
- name: rnd-037-w
  pattern: X G(b W c)
  formula: X G(b W c)
  reason: 'the formula is violated at step 2 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-037-r
  pattern: X G(b W c)
  formula: (X G(b W c)) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(X G(b W c)) & G F a`: no run over the label sets that the arena''s points make
    true ({}, {a}, {b}, {c}) visits an accepting state of its LDBA again and again;
    move or resize the regions so that those the formula needs at once overlap, or
    change the formula'
- name: rnd-038
  formula: b
  reason: names under two atoms
- name: rnd-039-w
  pattern: G d U G(a M c)
  formula: G d U G(a M c)
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `G d U G(a M c)`: no run over the label sets that the arena''s points make true
    ({}, {a}, {c}, {d}) visits an accepting state of its LDBA again and again; move
    or resize the regions so that those the formula needs at once overlap, or change
    the formula'
- name: rnd-039-r
  pattern: G d U G(a M c)
  formula: (G d U G(a M c)) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(G d U G(a M c)) & G F a`: no run over the label sets that the arena''s points
    make true ({}, {a}, {c}, {d}) visits an accepting state of its LDBA again and
    again; move or resize the regions so that those the formula needs at once overlap,
    or change the formula'
- name: rnd-040
  formula: X X(b xor b)
  reason: names under two atoms
- name: rnd-043-w
  pattern: c | X(d M b)
  formula: c | X(d M b)
  reason: 'the formula is violated at step 2 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-043-r
  pattern: c | X(d M b)
  formula: (c | X(d M b)) & G F a
  reason: 'the formula is violated at step 2 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-046
  formula: F a
  reason: names under two atoms
- name: rnd-047-w
  pattern: (G d W X c) W d
  formula: (G d W X c) W d
  reason: 'the formula is violated at step 2 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-047-r
  pattern: (G d W X c) W d
  formula: ((G d W X c) W d) & G F a
  reason: 'the formula is violated at step 2 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-048
  formula: F F G c
  reason: names under two atoms
- name: rnd-051
  formula: F d
  reason: names under two atoms
- name: rnd-052-w
  pattern: ((c -> d) & b) M (d -> (d M d))
  formula: ((c -> d) & b) M (d -> (d M d))
  reason: 'trivial: the route takes 39 steps'
- name: rnd-054-w
  pattern: (b U (a xor b)) & (F b U d)
  formula: (b U (a xor b)) & (F b U d)
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-054-r
  pattern: (b U (a xor b)) & (F b U d)
  formula: ((b U (a xor b)) & (F b U d)) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-056-w
  pattern: (b xor b xor c) R (c <-> (d U b))
  formula: (b xor b xor c) R (c <-> (d U b))
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(b xor b xor c) R (c <-> (d U b))`: no run over the label sets that the arena''s
    points make true ({}, {b}, {c}, {d}) reaches its goal; move or resize the regions
    so that those the formula needs at once overlap, or change the formula'
- name: rnd-057-w
  pattern: F(d & (c | d))
  formula: F(d & (c | d))
  reason: 'trivial: the route takes 51 steps'
- name: rnd-058-w
  formula: ((a -> b) W a W d) M F !c
  reason: 'the planner''s route moves 0.09 m: nothing to learn but staying at the
    start'
- name: rnd-059-w
  pattern: (G a | X c) -> b
  formula: (G a | X c) -> b
  reason: 'trivial: the route takes 2 steps'
- name: rnd-060-w
  pattern: G(!a -> d)
  formula: G(!a -> d)
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-060-r
  pattern: G(!a -> d)
  formula: (G(!a -> d)) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-061
  formula: b U X G b
  reason: names under two atoms
- name: rnd-063-w
  pattern: (b | c | b) W d
  formula: (b | c | b) W d
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-063-r
  pattern: (b | c | b) W d
  formula: ((b | c | b) W d) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-064-w
  formula: ((a U a) R (b <-> a)) R F(c -> d)
  reason: 'the planner''s route moves 0.0 m: nothing to learn but staying at the start'
- name: rnd-066-w
  pattern: ((c U a) -> c) & X a
  formula: ((c U a) -> c) & X a
  reason: 'the formula is violated at step 2 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-066-r
  pattern: ((c U a) -> c) & X a
  formula: (((c U a) -> c) & X a) & G F a
  reason: 'the formula is violated at step 2 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-067-w
  pattern: ((d xor d) -> d) M b
  formula: ((d xor d) -> d) M b
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-067-r
  pattern: ((d xor d) -> d) M b
  formula: (((d xor d) -> d) M b) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-068-w
  pattern: ((b | c) M G c) W X(d W c)
  formula: ((b | c) M G c) W X(d W c)
  reason: 'the formula is violated at step 2 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-068-r
  pattern: ((b | c) M G c) W X(d W c)
  formula: (((b | c) M G c) W X(d W c)) & G F a
  reason: 'the formula is violated at step 2 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-071
  formula: X((d M c) | (d <-> d))
  reason: valid
- name: rnd-073
  formula: F(F a & a)
  reason: names under two atoms
- name: rnd-074-w
  pattern: c xor (c & !a)
  formula: c xor (c & !a)
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `c xor (c & !a)`: no run over the label sets that the arena''s points make true
    ({}, {a}, {c}) reaches its goal; move or resize the regions so that those the
    formula needs at once overlap, or change the formula'
- name: rnd-074-r
  pattern: c xor (c & !a)
  formula: (c xor (c & !a)) & G F a
  reason: 'invalid: <mapping>: task.formula: no behaviour in this arena satisfies
    `(c xor (c & !a)) & G F a`: no run over the label sets that the arena''s points
    make true ({}, {a}, {c}) visits an accepting state of its LDBA again and again;
    move or resize the regions so that those the formula needs at once overlap, or
    change the formula'
- name: rnd-076-w
  pattern: '!(a -> a) xor d'
  formula: '!(a -> a) xor d'
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
- name: rnd-076-r
  pattern: '!(a -> a) xor d'
  formula: (!(a -> a) xor d) & G F a
  reason: 'the formula is violated at step 1 while the robot is still outside every
    region, as it started: its first steps ask for what the start does not give (an
    X, or a region at the first step); start the robot where they ask, or put them
    under F'
