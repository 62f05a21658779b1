# The two off-policy rows of Table I (SAC-Lagrangian, RCRL) on Case 2 at 100k env steps, a
# tenth of sweeps/table1.yaml's budget: one gradient step of 256 x 256 networks per env step
# runs at 15-70 env steps/s on one core of the README's 2-core machine, so 1M steps take 4-18
# hours a run there. The `aids` rows of the README's Table I were measured at this budget one
# run at a time (bench/train.py); this file runs both settings as one sweep.
#   fspo sweep sweeps/table1-offpolicy.yaml --out runs/table1-offpolicy
#   fspo table runs/table1-offpolicy -o table1-offpolicy.md
tasks: [tasks/case2.yaml]
algos: [sac_lag, rcrl]
seeds: [0, 1, 2]
steps: 100000
count_baseline: true
config:   # sweeps/table1.yaml's, so that only the budget differs (neither algorithm has a pi_B)
  baseline_steps: 300000
  extend_factor: 1   # Table I's fixed budget: no extension past it (fspo.budget)
  baseline_algo: ppo
  vector: sync   # each trial one core
variants:
  - name: aids
  - name: paper     # the paper's agent (sweeps/table1.yaml): no guide, no shaping
    aids: none
    shaping: none
