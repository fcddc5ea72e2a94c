format: verge-profiles
version: 1
profiles:
  - task: vergence
    policy: specialised
    condition: ""
    serving: true
    computed_at_unix_s: 1797062264.204
    budgets:
      - {k: 1, r: 0.844898, r_low: 0.810174, r_high: 0.874256, sigma_c: 6.50438, sigma_c_low: 5.70438, sigma_c_high: 7.44078, cycle_mean_s: 0.657775, cycle_p50_s: 0.644026, cycle_p90_s: 0.671468, cycle_max_s: 1.45395, dropped_fraction: 0, trials: 490, hist_min_col: -5, hist: [1, 1, 2, 22, 68, 262, 53, 4, 0, 1]}
      - {k: 2, r: 0.842629, r_low: 0.808187, r_high: 0.871868, sigma_c: 2.65733, sigma_c_low: 1.84891, sigma_c_high: 3.45932, cycle_mean_s: 0.648937, cycle_p50_s: 0.639553, cycle_p90_s: 0.6688, cycle_max_s: 1.3331, dropped_fraction: 0.0141129, trials: 502, hist_min_col: -2, hist: [4, 12, 397, 8, 1, 0, 1]}
      - {k: 3, r: 0.815416, r_low: 0.778776, r_high: 0.847178, sigma_c: 2.84843, sigma_c_low: 1.57861, sigma_c_high: 4.01534, cycle_mean_s: 0.648144, cycle_p50_s: 0.63753, cycle_p90_s: 0.665252, cycle_max_s: 1.73124, dropped_fraction: 0.0144928, trials: 493, hist_min_col: -2, hist: [2, 6, 387, 5, 1, 0, 0, 1]}
      - {k: 4, r: 0.79, r_low: 0.752154, r_high: 0.823423, sigma_c: 3.58352, sigma_c_low: 1.19286, sigma_c_high: 5.78163, cycle_mean_s: 0.644645, cycle_p50_s: 0.635389, cycle_p90_s: 0.662795, cycle_max_s: 1.43187, dropped_fraction: 0.0173469, trials: 500, hist_min_col: -2, hist: [1, 1, 389, 1, 2, 0, 0, 0, 0, 0, 1]}
      - {k: 5, r: 0.796117, r_low: 0.759188, r_high: 0.82866, sigma_c: 2.90176, sigma_c_low: 0.979048, sigma_c_high: 4.37346, cycle_mean_s: 0.647402, cycle_p50_s: 0.636048, cycle_p90_s: 0.661598, cycle_max_s: 1.67539, dropped_fraction: 0.0185771, trials: 515, hist_min_col: -5, hist: [2, 0, 0, 1, 1, 402, 4]}
  - task: vergence
    policy: iterated-1
    condition: ""
    serving: false
    computed_at_unix_s: 1797062264.204
    budgets:
      - {k: 1, r: 0.844898, r_low: 0.810174, r_high: 0.874256, sigma_c: 6.15435, sigma_c_low: 5.39122, sigma_c_high: 6.9323, cycle_mean_s: 0.652372, cycle_p50_s: 0.644633, cycle_p90_s: 0.670203, cycle_max_s: 1.09917, dropped_fraction: 0, trials: 490, hist_min_col: -5, hist: [1, 1, 1, 18, 70, 261, 60, 2]}
      - {k: 2, r: 0.850598, r_low: 0.816755, r_high: 0.879115, sigma_c: 2.65742, sigma_c_low: 2.11348, sigma_c_high: 3.11479, cycle_mean_s: 0.64712, cycle_p50_s: 0.639495, cycle_p90_s: 0.667932, cycle_max_s: 1.34144, dropped_fraction: 0.0120482, trials: 502, hist_min_col: -2, hist: [6, 16, 399, 4, 2]}
      - {k: 3, r: 0.825558, r_low: 0.789577, r_high: 0.856505, sigma_c: 2.64266, sigma_c_low: 1.53966, sigma_c_high: 3.66312, cycle_mean_s: 0.646306, cycle_p50_s: 0.637182, cycle_p90_s: 0.663764, cycle_max_s: 1.6924, dropped_fraction: 0.015873, trials: 493, hist_min_col: -4, hist: [1, 0, 2, 6, 395, 2, 1]}
      - {k: 4, r: 0.798, r_low: 0.760596, r_high: 0.830859, sigma_c: 4.84791, sigma_c_low: 1.98794, sigma_c_high: 7.03887, cycle_mean_s: 0.649737, cycle_p50_s: 0.635931, cycle_p90_s: 0.663738, cycle_max_s: 1.76894, dropped_fraction: 0.0245023, trials: 500, hist_min_col: -5, hist: [1, 0, 1, 1, 5, 385, 3, 1, 0, 0, 0, 0, 1, 1]}
      - {k: 5, r: 0.801942, r_low: 0.76534, r_high: 0.834072, sigma_c: 2.43255, sigma_c_low: 0.831321, sigma_c_high: 3.59265, cycle_mean_s: 0.646108, cycle_p50_s: 0.634647, cycle_p90_s: 0.659559, cycle_max_s: 1.62991, dropped_fraction: 0.0178006, trials: 515, hist_min_col: -5, hist: [1, 0, 1, 1, 1, 404, 5]}
  - task: vergence
    policy: shortcut-5
    condition: ""
    serving: false
    computed_at_unix_s: 1797062264.204
    budgets:
      - {k: 1, r: 0.861224, r_low: 0.827794, r_high: 0.889035, sigma_c: 10.8724, sigma_c_low: 9.75705, sigma_c_high: 11.9555, cycle_mean_s: 0.652315, cycle_p50_s: 0.644635, cycle_p90_s: 0.669364, cycle_max_s: 0.979229, dropped_fraction: 0, trials: 490, hist_min_col: -4, hist: [22, 31, 2, 47, 255, 53, 1, 7, 4]}
      - {k: 2, r: 0.844622, r_low: 0.810326, r_high: 0.873683, sigma_c: 3.6495, sigma_c_low: 2.57056, sigma_c_high: 4.63706, cycle_mean_s: 0.651624, cycle_p50_s: 0.640074, cycle_p90_s: 0.668066, cycle_max_s: 1.73025, dropped_fraction: 0.0100503, trials: 502, hist_min_col: -4, hist: [2, 3, 1, 13, 399, 6]}
      - {k: 3, r: 0.809331, r_low: 0.772314, r_high: 0.841564, sigma_c: 2.52947, sigma_c_low: 1.39365, sigma_c_high: 3.70579, cycle_mean_s: 0.651029, cycle_p50_s: 0.637258, cycle_p90_s: 0.666551, cycle_max_s: 1.75328, dropped_fraction: 0.0158511, trials: 493, hist_min_col: -2, hist: [1, 5, 387, 4, 1, 0, 1]}
      - {k: 4, r: 0.792, r_low: 0.754263, r_high: 0.825284, sigma_c: 3.31692, sigma_c_low: 1.70811, sigma_c_high: 4.78048, cycle_mean_s: 0.648537, cycle_p50_s: 0.636849, cycle_p90_s: 0.664041, cycle_max_s: 1.66812, dropped_fraction: 0.0183206, trials: 500, hist_min_col: -3, hist: [1, 1, 0, 385, 6, 2, 0, 0, 0, 1]}
      - {k: 5, r: 0.798058, r_low: 0.761237, r_high: 0.830466, sigma_c: 3.97764, sigma_c_low: 0.791482, sigma_c_high: 6.31755, cycle_mean_s: 0.646836, cycle_p50_s: 0.635353, cycle_p90_s: 0.661059, cycle_max_s: 1.73925, dropped_fraction: 0.0196928, trials: 515, hist_min_col: -7, hist: [1, 1, 0, 0, 0, 1, 1, 406, 1]}
  - task: vergence
    policy: theta-m
    condition: ""
    serving: false
    computed_at_unix_s: 1797062264.204
    budgets:
      - {k: 1, r: 0.834694, r_low: 0.799225, r_high: 0.864956, sigma_c: 1.2751, sigma_c_low: 0.775535, sigma_c_high: 1.76653, cycle_mean_s: 0.656988, cycle_p50_s: 0.65348, cycle_p90_s: 0.673452, cycle_max_s: 0.994213, dropped_fraction: 0, trials: 490, hist_min_col: -1, hist: [4, 402, 2, 1]}
      - {k: 2, r: 0.818725, r_low: 0.782645, r_high: 0.849964, sigma_c: 1.92964, sigma_c_low: 0.795575, sigma_c_high: 3.07759, cycle_mean_s: 0.648573, cycle_p50_s: 0.640085, cycle_p90_s: 0.669919, cycle_max_s: 1.60592, dropped_fraction: 0.00720165, trials: 502, hist_min_col: -4, hist: [1, 0, 1, 5, 399, 5]}
      - {k: 3, r: 0.813387, r_low: 0.77662, r_high: 0.845308, sigma_c: 2.11608, sigma_c_low: 0.770166, sigma_c_high: 3.45412, cycle_mean_s: 0.647967, cycle_p50_s: 0.637798, cycle_p90_s: 0.667886, cycle_max_s: 1.82248, dropped_fraction: 0.0162544, trials: 493, hist_min_col: -4, hist: [1, 0, 0, 3, 396, 0, 1]}
      - {k: 4, r: 0.802, r_low: 0.764825, r_high: 0.834569, sigma_c: 2.72867, sigma_c_low: 1.00974, sigma_c_high: 4.28885, cycle_mean_s: 0.658914, cycle_p50_s: 0.636918, cycle_p90_s: 0.669333, cycle_max_s: 1.86444, dropped_fraction: 0.032207, trials: 500, hist_min_col: -2, hist: [1, 2, 392, 4, 1, 0, 0, 0, 1]}
      - {k: 5, r: 0.803883, r_low: 0.767394, r_high: 0.835873, sigma_c: 2.11854, sigma_c_low: 0.800865, sigma_c_high: 2.98329, cycle_mean_s: 0.652995, cycle_p50_s: 0.63626, cycle_p90_s: 0.667659, cycle_max_s: 1.86933, dropped_fraction: 0.0284553, trials: 515, hist_min_col: -3, hist: [3, 0, 0, 405, 6]}
  - task: vergence
    policy: theta-s
    condition: ""
    serving: false
    computed_at_unix_s: 1797062264.204
    budgets:
      - {k: 1, r: 0.82449, r_low: 0.78832, r_high: 0.855611, sigma_c: 1.58943, sigma_c_low: 0.90498, sigma_c_high: 2.35523, cycle_mean_s: 0.656772, cycle_p50_s: 0.654452, cycle_p90_s: 0.672238, cycle_max_s: 1.00677, dropped_fraction: 0, trials: 490, hist_min_col: -1, hist: [3, 394, 6, 0, 1]}
      - {k: 2, r: 0.824701, r_low: 0.789009, r_high: 0.855462, sigma_c: 1.95644, sigma_c_low: 0.669411, sigma_c_high: 3.20494, cycle_mean_s: 0.653199, cycle_p50_s: 0.640253, cycle_p90_s: 0.670788, cycle_max_s: 1.87233, dropped_fraction: 0.0123584, trials: 502, hist_min_col: -1, hist: [2, 406, 5, 0, 0, 1]}
      - {k: 3, r: 0.819473, r_low: 0.783091, r_high: 0.850913, sigma_c: 2.16357, sigma_c_low: 0.893686, sigma_c_high: 3.08661, cycle_mean_s: 0.652734, cycle_p50_s: 0.637688, cycle_p90_s: 0.668274, cycle_max_s: 1.92388, dropped_fraction: 0.0190141, trials: 493, hist_min_col: -4, hist: [1, 1, 0, 2, 395, 4, 1]}
      - {k: 4, r: 0.796, r_low: 0.758484, r_high: 0.829002, sigma_c: 1.98688, sigma_c_low: 0.728085, sigma_c_high: 3.48023, cycle_mean_s: 0.650926, cycle_p50_s: 0.637046, cycle_p90_s: 0.66838, cycle_max_s: 1.85736, dropped_fraction: 0.0241724, trials: 500, hist_min_col: -4, hist: [1, 0, 1, 4, 391, 1]}
      - {k: 5, r: 0.796117, r_low: 0.759188, r_high: 0.82866, sigma_c: 1.17409, sigma_c_low: 0.744349, sigma_c_high: 1.5831, cycle_mean_s: 0.649281, cycle_p50_s: 0.636796, cycle_p90_s: 0.666999, cycle_max_s: 1.84015, dropped_fraction: 0.0206782, trials: 515, hist_min_col: -2, hist: [1, 4, 401, 4]}
  - task: vergence
    policy: pd
    condition: ""
    serving: false
    computed_at_unix_s: 1797062264.204
    budgets:
      - {k: 1, r: 0.828571, r_low: 0.792677, r_high: 0.859354, sigma_c: 1.53501, sigma_c_low: 0.784717, sigma_c_high: 2.36304, cycle_mean_s: 0.65781, cycle_p50_s: 0.65445, cycle_p90_s: 0.673894, cycle_max_s: 1.00402, dropped_fraction: 0, trials: 490, hist_min_col: -1, hist: [3, 398, 4, 0, 1]}
      - {k: 2, r: 0.826693, r_low: 0.791133, r_high: 0.857291, sigma_c: 1.52732, sigma_c_low: 0.835058, sigma_c_high: 2.13249, cycle_mean_s: 0.650966, cycle_p50_s: 0.640295, cycle_p90_s: 0.670792, cycle_max_s: 1.63324, dropped_fraction: 0.0162933, trials: 502, hist_min_col: -2, hist: [2, 3, 406, 4]}
      - {k: 3, r: 0.809331, r_low: 0.772314, r_high: 0.841564, sigma_c: 2.89498, sigma_c_low: 1.10951, sigma_c_high: 4.43112, cycle_mean_s: 0.652786, cycle_p50_s: 0.638049, cycle_p90_s: 0.668986, cycle_max_s: 1.79633, dropped_fraction: 0.0147059, trials: 493, hist_min_col: -5, hist: [1, 0, 1, 0, 5, 388, 3, 1]}
      - {k: 4, r: 0.788, r_low: 0.750047, r_high: 0.821561, sigma_c: 1.92714, sigma_c_low: 1.03067, sigma_c_high: 2.7696, cycle_mean_s: 0.652283, cycle_p50_s: 0.636657, cycle_p90_s: 0.668266, cycle_max_s: 1.98123, dropped_fraction: 0.0214099, trials: 500, hist_min_col: -2, hist: [1, 3, 385, 4, 0, 1]}
      - {k: 5, r: 0.790291, r_low: 0.753046, r_high: 0.823238, sigma_c: 2.70333, sigma_c_low: 0.660122, sigma_c_high: 4.12555, cycle_mean_s: 0.65312, cycle_p50_s: 0.636955, cycle_p90_s: 0.667824, cycle_max_s: 1.95748, dropped_fraction: 0.0210271, trials: 515, hist_min_col: -5, hist: [1, 1, 0, 0, 0, 403, 2]}
crc32: 664d7f6a
