# A state-dependent task: easy or hard, with a conditional profile per state
# (published when drawn, every state_period_s); its overall profile is the mixture.
task: stateful
weight: 1.0
states:
  - {condition: "pbin=0,nb=1", probability: 0.6, profile: {shape: concave, r_max: 0.95, rate: 1.5, max_k: 10}}
  - {condition: "pbin=3,nb=0", probability: 0.4, profile: {shape: concave, r_max: 0.8, rate: 0.2, max_k: 10}}
state_persistence: 0.3
state_period_s: 14           # one frame of the default scheduler (20 x 0.7 s)
seed: 5
