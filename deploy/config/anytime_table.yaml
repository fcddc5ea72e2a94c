# A profile given as a table of success rates r(1..K), capped at 6 cycles by its request.
task: table
weight: 0.8
max_k: 6
profile: {shape: table, success: [0.3, 0.5, 0.62, 0.7, 0.75, 0.78, 0.8, 0.81]}
seed: 4
