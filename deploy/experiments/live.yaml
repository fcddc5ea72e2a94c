# A short experiment sized for the live multi-process deployment:
#   verge experiment deploy/experiments/live.yaml --live            (time scale 10: ~20 s per policy)
#   verge experiment deploy/experiments/live.yaml                   (the same on the virtual clock)
# Three anytime tasks; the table task dies (SIGKILL) after 10 frames, and its
# cycles go to the others.
name: live
frames: 20
seeds: 1
policies: [exact, greedy, equal_share]
scheduler:
  horizon_slots: 10
  period_s: 0.7
  utility: success            # its synthetic tasks specify r only (their accuracy histograms are the default filler, sigma_c 3): r alone is measured
tasks:
  - name: concave
    weight: 1.0
    profile: {shape: concave, r_max: 0.95, rate: 0.35, max_k: 12}
  - name: convex
    weight: 1.5
    profile: {shape: convex, r_max: 0.9, power: 2, max_k: 10}
  - name: table
    weight: 0.8
    max_k: 6
    profile: {shape: table, success: [0.3, 0.5, 0.62, 0.7, 0.75, 0.78, 0.8, 0.81]}
    lost_s: 70
