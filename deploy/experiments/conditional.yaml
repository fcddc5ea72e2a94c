# What conditional profiles (profiles given the task's current state, after
# Zilberstein) gain over overall profiles. The state-dependent task is easy
# half the time (one cycle nearly suffices) and hard otherwise (it needs many);
# its overall profile is the mixture. With compare_conditional every policy
# also runs with overall profiles only, paired by seed and frame.
# Run: verge experiment deploy/experiments/conditional.yaml
name: conditional
frames: 300
seeds: 5
policies: [exact, greedy, requirement_first]
compare_conditional: true
scheduler:
  horizon_slots: 12
  period_s: 0.7
  utility: success            # its synthetic tasks specify r only (their accuracy histograms are the default filler, sigma_c 3): r alone is measured
tasks:
  - name: stateful
    weight: 1.5
    state_persistence: 0.5
    states:
      - condition: "pbin=0,nb=1"
        probability: 0.5
        profile: {shape: table, success: [0.9, 0.93, 0.95, 0.96, 0.96, 0.97, 0.97, 0.97]}
      - condition: "pbin=3,nb=0"
        probability: 0.5
        profile: {shape: table, success: [0.05, 0.15, 0.3, 0.5, 0.65, 0.75, 0.82, 0.86]}
  - name: steady_a
    weight: 1.0
    profile: {shape: concave, r_max: 0.9, rate: 0.35, max_k: 8}
  - name: steady_b
    weight: 1.0
    profile: {shape: concave, r_max: 0.8, rate: 0.6, max_k: 8}
