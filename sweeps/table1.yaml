# Table I of the paper on Case 2 (issue 12): every algorithm of `fspo train --algo`, 3 seeds,
# two settings. Run from the repository root (task paths are relative to the current directory):
#
#   fspo sweep sweeps/table1.yaml --out runs/table1            # this machine (embedded Ray)
#   fspo sweep sweeps/table1.yaml --out /shared/table1 --address auto   # a Ray cluster
#   fspo table runs/table1 -o table1.md ; fspo plot runs/table1 -o table1.png
#
# 66 runs of 1M env steps (11 algorithms x 3 seeds x 2 settings). On one core of the 2-core
# machine of the README: the 54 on-policy runs take 8-16 min each (~11 CPU-hours), the 12
# off-policy ones (sac_lag, rcrl: one gradient step per env step) ~8 h each at their ~33 env
# steps/s (~100 CPU-hours): a cluster's job, or `algos:` without them.
tasks: [tasks/case2.yaml]
# every algorithm of fspo.config.ALGOS when the sweep starts (new ones join by themselves)
algos: all
seeds: [0, 1, 2]
# Table I's protocol (bench/train.py): 1M env steps per run, FSPO's reward-only PPO baseline
# (at most 300k steps: it stops once 90% of its last 100 episodes complete, baseline_stop)
# counted in them (its main phase gets 700k). Step 2's anchor is today's default, the ratchet
# (fspo.anchor); `anchor: fixed` and `baseline_stop: null` under config: give Algorithm 1 as
# printed and the full 300k baseline, as every run measured before the ratchet
steps: 1000000
count_baseline: true
config:
  baseline_steps: 300000
  extend_factor: 1   # Table I's fixed budget: no extension past it (fspo.budget)
  baseline_algo: ppo   # a reward-only PPO pi_B, as in the runs measured before "auto"
  vector: sync   # each trial one core; Ray runs as many trials as there are cores
variants:
  # the learner's aids (the defaults): the guide observation (the direction and length of the
  # geodesic way to go: map knowledge) and the halo-weighted geodesic distance-to-go shaping
  - name: aids
  # the paper's agent: it observes the env's own observation (pose, speeds, range readings,
  # the regions' centres in the robot frame, the RM state) and is rewarded by the reward
  # machine alone (r0 per step, r1.. on progress, Sec. IV-A): no guide, no shaping at all
  # (halo_weight 0 as well, so that no part of the safety prior is left)
  - name: paper
    aids: none      # no guide, no geodesic or halo-weighted shaping (TrainConfig.aids)
    shaping: none   # and no shaping at all: the reward machine's rewards alone
