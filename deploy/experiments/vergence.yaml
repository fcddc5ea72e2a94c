# The vergence task (specialised length-k policies, K = 5) among two synthetic
# anytime tasks, with the REAL learned profile: deploy/profiles/vergence_default.yaml
# is the profiles file `verge evaluate` (the paper's 8715 trials per policy) wrote for the default
# Q-table (docs/REPRODUCTION.md). To plan with your own, point `file:` at
# out/evaluate/profiles.yaml (a path relative to this file; the serving policy
# is taken unless `policy:` names another).
# Run: verge experiment deploy/experiments/vergence.yaml
name: vergence
frames: 200
seeds: 5
policies: [exact, greedy, equal_share, requirement_first, deadline]
scheduler:
  horizon_slots: 12
  period_s: 0.7
  utility: accuracy           # u = success x 1 / (1 + |p|): r and the accuracy histogram (docs/SCHEDULER.md, "Utility")
tasks:
  - name: vergence
    weight: 2.0
    required_success: 0.8
    profile: {shape: file, file: ../profiles/vergence_default.yaml, task: vergence, policy: specialised}
  - name: tracker
    weight: 1.0
    deadline_s: 4.5
    profile: {shape: concave, r_max: 0.9, rate: 0.45, max_k: 8, sigma_c: 2}
  - name: grasp_check
    weight: 1.0
    profile: {shape: step, step_k: 3, r_low: 0.1, r_high: 0.85, max_k: 6, sigma_c: 1.5}
