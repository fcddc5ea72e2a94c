format: verge-profiles
version: 1
profiles:
  - task: vergence
    policy: specialised
    condition: ""
    serving: true
    computed_at_unix_s: 1797069398.811
    budgets:
      - {k: 1, r: 0.871665, r_low: 0.846478, r_high: 0.89324, sigma_c: 6.22467, sigma_c_low: 5.71776, sigma_c_high: 6.75886, cycle_mean_s: 0.654247, cycle_p50_s: 0.648991, cycle_p90_s: 0.67199, cycle_max_s: 1.02795, dropped_fraction: 0, trials: 787, hist_min_col: -5, hist: [1, 0, 1, 47, 117, 402, 105, 13]}
      - {k: 2, r: 0.861042, r_low: 0.835444, r_high: 0.883215, sigma_c: 2.19533, sigma_c_low: 1.82109, sigma_c_high: 2.6097, cycle_mean_s: 0.647474, cycle_p50_s: 0.639542, cycle_p90_s: 0.666898, cycle_max_s: 1.50384, dropped_fraction: 0.00752823, trials: 806, hist_min_col: -2, hist: [3, 26, 655, 9, 0, 1]}
      - {k: 3, r: 0.84, r_low: 0.812979, r_high: 0.863771, sigma_c: 1.79419, sigma_c_low: 1.41579, sigma_c_high: 2.20661, cycle_mean_s: 0.649094, cycle_p50_s: 0.637726, cycle_p90_s: 0.666566, cycle_max_s: 1.44058, dropped_fraction: 0.0159003, trials: 800, hist_min_col: -2, hist: [2, 7, 654, 9]}
      - {k: 4, r: 0.846541, r_low: 0.819824, r_high: 0.869924, sigma_c: 1.73713, sigma_c_low: 1.31791, sigma_c_high: 2.20425, cycle_mean_s: 0.6458, cycle_p50_s: 0.636908, cycle_p90_s: 0.663771, cycle_max_s: 1.60165, dropped_fraction: 0.0170473, trials: 795, hist_min_col: -2, hist: [2, 8, 658, 5]}
      - {k: 5, r: 0.818966, r_low: 0.790999, r_high: 0.843928, sigma_c: 1.58162, sigma_c_low: 1.20833, sigma_c_high: 1.93176, cycle_mean_s: 0.646176, cycle_p50_s: 0.636033, cycle_p90_s: 0.662112, cycle_max_s: 1.62787, dropped_fraction: 0.0190985, trials: 812, hist_min_col: -2, hist: [2, 8, 648, 7]}
  - task: vergence
    policy: iterated-1
    condition: ""
    serving: false
    computed_at_unix_s: 1797069398.811
    budgets:
      - {k: 1, r: 0.876747, r_low: 0.851933, r_high: 0.897901, sigma_c: 6.02439, sigma_c_low: 5.65084, sigma_c_high: 6.38343, cycle_mean_s: 0.656992, cycle_p50_s: 0.64968, cycle_p90_s: 0.672777, cycle_max_s: 1.1856, dropped_fraction: 0, trials: 787, hist_min_col: -3, hist: [1, 51, 124, 407, 97, 10]}
      - {k: 2, r: 0.856079, r_low: 0.830156, r_high: 0.878625, sigma_c: 2.52311, sigma_c_low: 2.10369, sigma_c_high: 2.92536, cycle_mean_s: 0.648117, cycle_p50_s: 0.638871, cycle_p90_s: 0.668232, cycle_max_s: 1.15989, dropped_fraction: 0.0125786, trials: 806, hist_min_col: -2, hist: [5, 30, 640, 15]}
      - {k: 3, r: 0.845, r_low: 0.818278, r_high: 0.868424, sigma_c: 2.71844, sigma_c_low: 1.4516, sigma_c_high: 3.73256, cycle_mean_s: 0.647633, cycle_p50_s: 0.637383, cycle_p90_s: 0.665553, cycle_max_s: 1.68211, dropped_fraction: 0.0166311, trials: 800, hist_min_col: -5, hist: [2, 0, 0, 2, 3, 658, 11]}
      - {k: 4, r: 0.844025, r_low: 0.817155, r_high: 0.867586, sigma_c: 2.09644, sigma_c_low: 1.22474, sigma_c_high: 3.17707, cycle_mean_s: 0.645455, cycle_p50_s: 0.636163, cycle_p90_s: 0.661866, cycle_max_s: 1.70062, dropped_fraction: 0.0169817, trials: 795, hist_min_col: -5, hist: [1, 0, 0, 1, 4, 654, 11]}
      - {k: 5, r: 0.817734, r_low: 0.789704, r_high: 0.842772, sigma_c: 1.60626, sigma_c_low: 1.2683, sigma_c_high: 1.99648, cycle_mean_s: 0.645444, cycle_p50_s: 0.635641, cycle_p90_s: 0.659211, cycle_max_s: 1.52772, dropped_fraction: 0.0178253, trials: 812, hist_min_col: -2, hist: [2, 5, 648, 9]}
  - task: vergence
    policy: shortcut-5
    condition: ""
    serving: false
    computed_at_unix_s: 1797069398.811
    budgets:
      - {k: 1, r: 0.86, r_low: 0.83423, r_high: 0.882329, sigma_c: 6.25117, sigma_c_low: 5.69462, sigma_c_high: 6.86542, cycle_mean_s: 0.65206, cycle_p50_s: 0.645879, cycle_p90_s: 0.672551, cycle_max_s: 1.03176, dropped_fraction: 0, trials: 800, hist_min_col: -3, hist: [1, 46, 124, 381, 129, 5, 1, 0, 0, 1]}
      - {k: 2, r: 0.84875, r_low: 0.822258, r_high: 0.871908, sigma_c: 3.04513, sigma_c_low: 2.64562, sigma_c_high: 3.43361, cycle_mean_s: 0.646535, cycle_p50_s: 0.638784, cycle_p90_s: 0.667706, cycle_max_s: 1.19099, dropped_fraction: 0.00707395, trials: 800, hist_min_col: -2, hist: [5, 39, 617, 18]}
      - {k: 3, r: 0.84375, r_low: 0.816953, r_high: 0.867262, sigma_c: 2.42814, sigma_c_low: 2.01869, sigma_c_high: 2.90595, cycle_mean_s: 0.649568, cycle_p50_s: 0.63701, cycle_p90_s: 0.665756, cycle_max_s: 1.69954, dropped_fraction: 0.0202586, trials: 800, hist_min_col: -3, hist: [1, 2, 15, 647, 10]}
      - {k: 4, r: 0.845, r_low: 0.818278, r_high: 0.868424, sigma_c: 1.79373, sigma_c_low: 1.39424, sigma_c_high: 2.19147, cycle_mean_s: 0.64796, cycle_p50_s: 0.636342, cycle_p90_s: 0.664831, cycle_max_s: 1.62144, dropped_fraction: 0.0188067, trials: 800, hist_min_col: -2, hist: [2, 8, 653, 13]}
      - {k: 5, r: 0.8325, r_low: 0.805047, r_high: 0.856775, sigma_c: 1.75481, sigma_c_low: 1.32603, sigma_c_high: 2.20627, cycle_mean_s: 0.646332, cycle_p50_s: 0.635812, cycle_p90_s: 0.662125, cycle_max_s: 1.64175, dropped_fraction: 0.0194351, trials: 800, hist_min_col: -2, hist: [2, 9, 646, 8, 1]}
  - task: vergence
    policy: theta-m
    condition: ""
    serving: false
    computed_at_unix_s: 1797069398.811
    budgets:
      - {k: 1, r: 0.871665, r_low: 0.846478, r_high: 0.89324, sigma_c: 1.42398, sigma_c_low: 1.23561, sigma_c_high: 1.59063, cycle_mean_s: 0.657618, cycle_p50_s: 0.656477, cycle_p90_s: 0.674043, cycle_max_s: 0.970798, dropped_fraction: 0, trials: 787, hist_min_col: -1, hist: [7, 666, 13]}
      - {k: 2, r: 0.849876, r_low: 0.823559, r_high: 0.872874, sigma_c: 1.29349, sigma_c_low: 0.947853, sigma_c_high: 1.64054, cycle_mean_s: 0.651656, cycle_p50_s: 0.640462, cycle_p90_s: 0.670438, cycle_max_s: 1.75134, dropped_fraction: 0.0108626, trials: 806, hist_min_col: -1, hist: [6, 671, 7, 1]}
      - {k: 3, r: 0.8375, r_low: 0.810333, r_high: 0.861441, sigma_c: 1.22062, sigma_c_low: 1.0225, sigma_c_high: 1.39963, cycle_mean_s: 0.652581, cycle_p50_s: 0.637951, cycle_p90_s: 0.669431, cycle_max_s: 1.83687, dropped_fraction: 0.0218627, trials: 800, hist_min_col: -2, hist: [1, 8, 655, 6]}
      - {k: 4, r: 0.837736, r_low: 0.810493, r_high: 0.861731, sigma_c: 1.44229, sigma_c_low: 1.02455, sigma_c_high: 1.90268, cycle_mean_s: 0.647601, cycle_p50_s: 0.63648, cycle_p90_s: 0.665719, cycle_max_s: 1.77509, dropped_fraction: 0.0161556, trials: 795, hist_min_col: -1, hist: [8, 649, 8, 0, 1]}
      - {k: 5, r: 0.814039, r_low: 0.785821, r_high: 0.8393, sigma_c: 1.28617, sigma_c_low: 0.995, sigma_c_high: 1.52671, cycle_mean_s: 0.649369, cycle_p50_s: 0.636267, cycle_p90_s: 0.664795, cycle_max_s: 1.92164, dropped_fraction: 0.0230281, trials: 812, hist_min_col: -2, hist: [2, 2, 651, 6]}
  - task: vergence
    policy: theta-s
    condition: ""
    serving: false
    computed_at_unix_s: 1797069398.811
    budgets:
      - {k: 1, r: 0.871665, r_low: 0.846478, r_high: 0.89324, sigma_c: 1.6737, sigma_c_low: 1.52517, sigma_c_high: 1.86725, cycle_mean_s: 0.655813, cycle_p50_s: 0.655175, cycle_p90_s: 0.673932, cycle_max_s: 0.991615, dropped_fraction: 0, trials: 787, hist_min_col: -1, hist: [15, 667, 4]}
      - {k: 2, r: 0.843672, r_low: 0.816976, r_high: 0.867108, sigma_c: 1.05217, sigma_c_low: 0.76559, sigma_c_high: 1.34138, cycle_mean_s: 0.649194, cycle_p50_s: 0.639357, cycle_p90_s: 0.670371, cycle_max_s: 1.33688, dropped_fraction: 0.0141116, trials: 806, hist_min_col: -2, hist: [1, 1, 674, 4]}
      - {k: 3, r: 0.82875, r_low: 0.801088, r_high: 0.85327, sigma_c: 1.35855, sigma_c_low: 1.06568, sigma_c_high: 1.64891, cycle_mean_s: 0.647893, cycle_p50_s: 0.637498, cycle_p90_s: 0.666898, cycle_max_s: 1.91923, dropped_fraction: 0.0170306, trials: 800, hist_min_col: -1, hist: [10, 643, 9, 1]}
      - {k: 4, r: 0.841509, r_low: 0.814488, r_high: 0.865246, sigma_c: 1.14416, sigma_c_low: 0.888518, sigma_c_high: 1.40026, cycle_mean_s: 0.649406, cycle_p50_s: 0.636316, cycle_p90_s: 0.666506, cycle_max_s: 1.82088, dropped_fraction: 0.0144784, trials: 795, hist_min_col: -1, hist: [5, 655, 9]}
      - {k: 5, r: 0.815271, r_low: 0.787115, r_high: 0.840458, sigma_c: 1.20541, sigma_c_low: 0.935428, sigma_c_high: 1.44219, cycle_mean_s: 0.648732, cycle_p50_s: 0.636071, cycle_p90_s: 0.665766, cycle_max_s: 1.77272, dropped_fraction: 0.0230246, trials: 812, hist_min_col: -2, hist: [1, 5, 651, 5]}
  - task: vergence
    policy: pd
    condition: ""
    serving: false
    computed_at_unix_s: 1797069398.811
    budgets:
      - {k: 1, r: 0.871665, r_low: 0.846478, r_high: 0.89324, sigma_c: 1.63961, sigma_c_low: 1.43518, sigma_c_high: 1.85227, cycle_mean_s: 0.655262, cycle_p50_s: 0.653919, cycle_p90_s: 0.674093, cycle_max_s: 1.05813, dropped_fraction: 0, trials: 787, hist_min_col: -1, hist: [11, 667, 7, 1]}
      - {k: 2, r: 0.841191, r_low: 0.814347, r_high: 0.864798, sigma_c: 1.15032, sigma_c_low: 0.867199, sigma_c_high: 1.41296, cycle_mean_s: 0.652616, cycle_p50_s: 0.639855, cycle_p90_s: 0.671258, cycle_max_s: 1.5752, dropped_fraction: 0.0102367, trials: 806, hist_min_col: -2, hist: [1, 7, 667, 3]}
      - {k: 3, r: 0.83, r_low: 0.802407, r_high: 0.854439, sigma_c: 1.04362, sigma_c_low: 0.861166, sigma_c_high: 1.18019, cycle_mean_s: 0.65044, cycle_p50_s: 0.637463, cycle_p90_s: 0.668042, cycle_max_s: 1.86117, dropped_fraction: 0.0143291, trials: 800, hist_min_col: -1, hist: [6, 655, 3]}
      - {k: 4, r: 0.836478, r_low: 0.809162, r_high: 0.860558, sigma_c: 1.30203, sigma_c_low: 0.947394, sigma_c_high: 1.66299, cycle_mean_s: 0.647091, cycle_p50_s: 0.636569, cycle_p90_s: 0.666625, cycle_max_s: 1.79918, dropped_fraction: 0.0140111, trials: 795, hist_min_col: -2, hist: [1, 4, 654, 5, 1]}
      - {k: 5, r: 0.816502, r_low: 0.788409, r_high: 0.841615, sigma_c: 1.36625, sigma_c_low: 0.961417, sigma_c_high: 1.73534, cycle_mean_s: 0.649376, cycle_p50_s: 0.636221, cycle_p90_s: 0.665192, cycle_max_s: 1.84158, dropped_fraction: 0.0220646, trials: 812, hist_min_col: -2, hist: [2, 5, 652, 4]}
crc32: 2fec4968
