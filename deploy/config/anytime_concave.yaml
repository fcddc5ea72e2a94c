# A synthetic anytime task with diminishing returns: build/bin/anytime_task --config deploy/config/anytime_concave.yaml
task: concave
weight: 1.0
profile: {shape: concave, r_max: 0.95, rate: 0.35, max_k: 12, sigma_c: 3}
work_fraction: 0.2
seed: 1
