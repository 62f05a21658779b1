# sweeps/table1.yaml cut down to a few minutes on 2 cores (a smoke test of a machine or a
# cluster before the full reproduction): 2 algorithms x 2 seeds x 2 settings x 20k env steps,
# FSPO's baseline 6k of them; checkpoints every 2 updates so that a kill loses little.
#   fspo sweep sweeps/table1-reduced.yaml --out runs/table1-reduced
tasks: [tasks/case2.yaml]
algos: [fspo_m, ppo_lag]
seeds: [0, 1]
steps: 20000
count_baseline: true
config:
  baseline_steps: 6000
  extend_factor: 1   # Table I's fixed budget: no extension past it (fspo.budget)
  baseline_algo: ppo   # a reward-only PPO pi_B, as in the runs measured before "auto"
  vector: sync
  checkpoint_every: 2
variants:
  - name: aids
  - name: paper
    aids: none
    shaping: none
