# All or nothing: below step_k cycles the task rarely succeeds. Requires r >= 0.8.
task: step
weight: 1.0
required_success: 0.8
profile: {shape: step, step_k: 4, r_low: 0.05, r_high: 0.85, max_k: 8}
seed: 3
