# Four synthetic anytime tasks with differently shaped profiles compete for
# 16 cycle slots per frame; one task joins late and one dies mid-run.
# Run: verge experiment deploy/experiments/shapes.yaml
name: shapes
frames: 200
seeds: 5
policies: [exact, greedy, equal_share, requirement_first, deadline]
scheduler:
  horizon_slots: 16
  period_s: 0.7
  utility: {kind: expression, expression: "0.8*r + 0.2*acc"}
tasks:
  - name: concave
    weight: 1.0
    profile: {shape: concave, r_max: 0.95, rate: 0.5, max_k: 10, sigma_c: 3}
  - name: convex             # pays off only with many cycles: greedy undervalues it
    weight: 1.5
    profile: {shape: convex, r_max: 0.98, power: 2.5, max_k: 10, sigma_c: 2}
  - name: step               # nothing below 4 cycles
    weight: 1.0
    required_success: 0.8
    deadline_s: 5.0          # must end within 5 s (7 slots) of the frame start
    profile: {shape: step, step_k: 4, r_low: 0.05, r_high: 0.9, max_k: 8, sigma_c: 2}
  - name: table
    weight: 0.8
    join_s: 280              # arrives at frame 25 (mid-frame re-plan)
    lost_s: 1500             # dies in frame 133; its cycles go to the others
    profile: {shape: table, success: [0.4, 0.6, 0.7, 0.75, 0.78, 0.8], sigma_c: [4, 3, 2.5, 2, 2, 2]}
