# A task that needs many cycles before it pays off (convex profile).
task: convex
weight: 1.5
profile: {shape: convex, r_max: 0.9, power: 2, max_k: 10}
work_fraction: 0.2
seed: 2
