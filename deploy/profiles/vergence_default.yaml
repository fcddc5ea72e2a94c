format: verge-profiles
version: 1
profiles:
  - task: vergence
    policy: specialised
    condition: ""
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.865476, r_low: 0.848323, r_high: 0.880962, sigma_c: 4.51104, sigma_c_low: 3.1734, sigma_c_high: 5.75087, cycle_mean_s: 0.657721, cycle_p50_s: 0.654384, cycle_p90_s: 0.67354, cycle_max_s: 1.6492, dropped_fraction: 0, trials: 1680, hist_min_bin: -66, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0, 0, 1, 0, 2, 4, 31, 104, 243, 356, 445, 146, 48, 21, 13, 7, 3, 4, 4, 2, 2, 2, 1, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 3, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}
      - {k: 2, r: 0.854131, r_low: 0.836843, r_high: 0.869872, sigma_c: 3.39642, sigma_c_low: 1.93946, sigma_c_high: 4.77007, cycle_mean_s: 0.650009, cycle_p50_s: 0.639683, cycle_p90_s: 0.668845, cycle_max_s: 1.77495, dropped_fraction: 0.00973451, trials: 1755, hist_min_bin: -65, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 2, 4, 15, 14, 104, 1020, 243, 53, 18, 6, 7, 2, 1, 0, 0, 2, 0, 0, 1]}
      - {k: 3, r: 0.869369, r_low: 0.852896, r_high: 0.884249, sigma_c: 3.53971, sigma_c_low: 2.13723, sigma_c_high: 4.7183, cycle_mean_s: 0.649633, cycle_p50_s: 0.637353, cycle_p90_s: 0.667373, cycle_max_s: 1.87264, dropped_fraction: 0.0165854, trials: 1776, hist_min_bin: -55, hist_bin_cols: 0.125, hist: [1, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 1, 0, 3, 1, 3, 3, 6, 5, 8, 17, 29, 58, 227, 998, 136, 20, 8, 3, 3, 3, 0, 0, 3, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 4, r: 0.868786, r_low: 0.852055, r_high: 0.883883, sigma_c: 2.4665, sigma_c_low: 1.34747, sigma_c_high: 3.48806, cycle_mean_s: 0.648393, cycle_p50_s: 0.636514, cycle_p90_s: 0.665224, cycle_max_s: 1.9067, dropped_fraction: 0.0197427, trials: 1730, hist_min_bin: -11, hist_bin_cols: 0.125, hist: [1, 1, 0, 0, 0, 1, 3, 20, 24, 91, 160, 1082, 75, 21, 8, 3, 1, 1, 1, 3, 0, 0, 1, 1, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 5, r: 0.859639, r_low: 0.842696, r_high: 0.875028, sigma_c: 2.8146, sigma_c_low: 1.53566, sigma_c_high: 4.03883, cycle_mean_s: 0.648204, cycle_p50_s: 0.635801, cycle_p90_s: 0.663255, cycle_max_s: 1.97183, dropped_fraction: 0.0212018, trials: 1774, hist_min_bin: -65, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 3, 7, 10, 22, 65, 1153, 133, 50, 29, 14, 12, 7, 3, 5, 2, 4, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
  - task: vergence
    policy: iterated-1
    condition: ""
    serving: false
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.865476, r_low: 0.848323, r_high: 0.880962, sigma_c: 4.51104, sigma_c_low: 3.1734, sigma_c_high: 5.75087, cycle_mean_s: 0.657721, cycle_p50_s: 0.654384, cycle_p90_s: 0.67354, cycle_max_s: 1.6492, dropped_fraction: 0, trials: 1680, hist_min_bin: -66, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0, 1, 0, 0, 1, 0, 2, 4, 31, 104, 243, 356, 445, 146, 48, 21, 13, 7, 3, 4, 4, 2, 2, 2, 1, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 3, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}
      - {k: 2, r: 0.853561, r_low: 0.836248, r_high: 0.86933, sigma_c: 3.3979, sigma_c_low: 1.90767, sigma_c_high: 4.66374, cycle_mean_s: 0.649933, cycle_p50_s: 0.639712, cycle_p90_s: 0.668906, cycle_max_s: 1.77495, dropped_fraction: 0.00975177, trials: 1755, hist_min_bin: -65, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 2, 4, 14, 14, 112, 1004, 252, 52, 18, 6, 7, 2, 1, 0, 0, 2, 0, 0, 1]}
      - {k: 3, r: 0.866554, r_low: 0.849945, r_high: 0.881581, sigma_c: 3.20922, sigma_c_low: 1.96494, sigma_c_high: 4.12397, cycle_mean_s: 0.649901, cycle_p50_s: 0.637433, cycle_p90_s: 0.667119, cycle_max_s: 1.87264, dropped_fraction: 0.0171106, trials: 1776, hist_min_bin: -55, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 2, 1, 0, 3, 1, 3, 3, 6, 5, 8, 16, 29, 76, 165, 1037, 131, 24, 9, 3, 5, 3, 0, 0, 2, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 4, r: 0.868786, r_low: 0.852055, r_high: 0.883883, sigma_c: 1.77186, sigma_c_low: 1.14592, sigma_c_high: 2.37071, cycle_mean_s: 0.648577, cycle_p50_s: 0.636507, cycle_p90_s: 0.664985, cycle_max_s: 1.94521, dropped_fraction: 0.0197575, trials: 1730, hist_min_bin: -11, hist_bin_cols: 0.125, hist: [1, 1, 0, 0, 1, 0, 3, 18, 19, 84, 164, 1066, 101, 23, 8, 2, 0, 4, 0, 2, 0, 0, 1, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]}
      - {k: 5, r: 0.860203, r_low: 0.843286, r_high: 0.875563, sigma_c: 2.29622, sigma_c_low: 1.29963, sigma_c_high: 3.46978, cycle_mean_s: 0.648329, cycle_p50_s: 0.635602, cycle_p90_s: 0.662707, cycle_max_s: 1.86768, dropped_fraction: 0.0217136, trials: 1774, hist_min_bin: -65, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 4, 5, 14, 15, 80, 1158, 134, 43, 25, 10, 9, 8, 3, 5, 2, 5, 1]}
  - task: vergence
    policy: shortcut-5
    condition: ""
    serving: false
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.855995, r_low: 0.838729, r_high: 0.871696, sigma_c: 4.33286, sigma_c_low: 3.11758, sigma_c_high: 5.25656, cycle_mean_s: 0.658453, cycle_p50_s: 0.654978, cycle_p90_s: 0.673105, cycle_max_s: 1.62459, dropped_fraction: 0, trials: 1743, hist_min_bin: -53, hist_bin_cols: 0.125, hist: [1, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 2, 7, 22, 96, 311, 376, 420, 144, 39, 21, 9, 9, 7, 4, 1, 3, 3, 1, 0, 2, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 2, r: 0.855422, r_low: 0.83813, r_high: 0.87115, sigma_c: 3.5618, sigma_c_low: 2.30232, sigma_c_high: 4.61111, cycle_mean_s: 0.650524, cycle_p50_s: 0.640596, cycle_p90_s: 0.669723, cycle_max_s: 1.62459, dropped_fraction: 0.0139301, trials: 1743, hist_min_bin: -53, hist_bin_cols: 0.125, hist: [1, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0, 2, 2, 0, 10, 22, 227, 854, 278, 54, 19, 3, 2, 1, 0, 2, 1, 1, 2, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 3, r: 0.855422, r_low: 0.83813, r_high: 0.87115, sigma_c: 2.71954, sigma_c_low: 1.54784, sigma_c_high: 3.8972, cycle_mean_s: 0.650465, cycle_p50_s: 0.637938, cycle_p90_s: 0.667632, cycle_max_s: 1.94748, dropped_fraction: 0.0154946, trials: 1743, hist_min_bin: -50, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4, 3, 2, 0, 4, 5, 8, 9, 7, 17, 59, 222, 982, 118, 24, 13, 3, 1, 0, 1, 1, 2, 1, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 4, r: 0.853127, r_low: 0.835732, r_high: 0.868968, sigma_c: 2.45816, sigma_c_low: 1.27745, sigma_c_high: 3.41756, cycle_mean_s: 0.64894, cycle_p50_s: 0.636678, cycle_p90_s: 0.665944, cycle_max_s: 1.94748, dropped_fraction: 0.01882, trials: 1743, hist_min_bin: -50, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 2, 1, 1, 2, 5, 22, 21, 68, 179, 1056, 84, 21, 7, 5, 2, 2, 0, 2, 0, 1, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 5, r: 0.857717, r_low: 0.840529, r_high: 0.873331, sigma_c: 2.39973, sigma_c_low: 1.42698, sigma_c_high: 3.33825, cycle_mean_s: 0.648334, cycle_p50_s: 0.636084, cycle_p90_s: 0.664026, cycle_max_s: 1.94748, dropped_fraction: 0.0212179, trials: 1743, hist_min_bin: -50, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 3, 6, 8, 29, 66, 1124, 149, 51, 13, 5, 11, 9, 2, 7, 1, 3, 2, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
  - task: vergence
    policy: theta-m
    condition: ""
    serving: false
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.866071, r_low: 0.848947, r_high: 0.881525, sigma_c: 3.70348, sigma_c_low: 2.4992, sigma_c_high: 4.87568, cycle_mean_s: 0.659251, cycle_p50_s: 0.657088, cycle_p90_s: 0.67595, cycle_max_s: 1.59158, dropped_fraction: 0, trials: 1680, hist_min_bin: -66, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 3, 5, 18, 63, 251, 444, 444, 120, 35, 20, 12, 9, 4, 5, 3, 2, 1, 1, 3, 0, 0, 2, 0, 0, 2, 0, 0, 0, 0, 0, 0, 2, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 2, r: 0.85641, r_low: 0.839225, r_high: 0.872039, sigma_c: 3.47702, sigma_c_low: 1.66027, sigma_c_high: 4.7945, cycle_mean_s: 0.650539, cycle_p50_s: 0.640377, cycle_p90_s: 0.670406, cycle_max_s: 1.84325, dropped_fraction: 0.0095952, trials: 1755, hist_min_bin: -65, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 4, 4, 13, 19, 246, 829, 321, 30, 18, 4, 3, 2, 0, 0, 0, 2, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 3, r: 0.868243, r_low: 0.851715, r_high: 0.883182, sigma_c: 3.01297, sigma_c_low: 1.99957, sigma_c_high: 4.01749, cycle_mean_s: 0.649302, cycle_p50_s: 0.637693, cycle_p90_s: 0.668318, cycle_max_s: 1.68564, dropped_fraction: 0.0174361, trials: 1776, hist_min_bin: -55, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3, 0, 2, 2, 1, 5, 3, 3, 8, 13, 22, 36, 92, 264, 865, 169, 25, 12, 2, 5, 3, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 4, r: 0.869364, r_low: 0.852662, r_high: 0.88443, sigma_c: 2.86812, sigma_c_low: 1.43892, sigma_c_high: 4.11442, cycle_mean_s: 0.648276, cycle_p50_s: 0.636705, cycle_p90_s: 0.666792, cycle_max_s: 1.82387, dropped_fraction: 0.0194995, trials: 1730, hist_min_bin: -11, hist_bin_cols: 0.125, hist: [1, 1, 0, 0, 0, 2, 2, 10, 28, 46, 234, 1013, 119, 22, 12, 1, 2, 0, 2, 1, 1, 0, 1, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 5, r: 0.857948, r_low: 0.840928, r_high: 0.873421, sigma_c: 2.35026, sigma_c_low: 1.37023, sigma_c_high: 3.51858, cycle_mean_s: 0.647589, cycle_p50_s: 0.635864, cycle_p90_s: 0.665502, cycle_max_s: 1.73637, dropped_fraction: 0.0214535, trials: 1774, hist_min_bin: -65, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 3, 7, 13, 18, 101, 1026, 197, 72, 37, 13, 10, 7, 3, 5, 2, 0, 2, 1, 0, 0, 0, 1]}
  - task: vergence
    policy: theta-s
    condition: ""
    serving: false
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.864881, r_low: 0.847699, r_high: 0.880398, sigma_c: 3.36587, sigma_c_low: 2.37275, sigma_c_high: 4.30826, cycle_mean_s: 0.658231, cycle_p50_s: 0.655461, cycle_p90_s: 0.675228, cycle_max_s: 1.62459, dropped_fraction: 0, trials: 1680, hist_min_bin: -63, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 4, 0, 9, 14, 78, 167, 251, 214, 351, 220, 72, 27, 13, 4, 6, 5, 4, 2, 2, 1, 1, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 2, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 2, r: 0.853561, r_low: 0.836248, r_high: 0.86933, sigma_c: 3.06184, sigma_c_low: 1.53494, sigma_c_high: 4.40628, cycle_mean_s: 0.649877, cycle_p50_s: 0.639838, cycle_p90_s: 0.669896, cycle_max_s: 1.65784, dropped_fraction: 0.00956652, trials: 1755, hist_min_bin: -65, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 1, 2, 6, 15, 14, 78, 1120, 169, 51, 17, 10, 4, 1, 0, 0, 0, 2, 0, 0, 1, 1]}
      - {k: 3, r: 0.86768, r_low: 0.851125, r_high: 0.882648, sigma_c: 2.58385, sigma_c_low: 1.6081, sigma_c_high: 3.56665, cycle_mean_s: 0.649785, cycle_p50_s: 0.637532, cycle_p90_s: 0.667641, cycle_max_s: 1.81712, dropped_fraction: 0.0172859, trials: 1776, hist_min_bin: -55, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 3, 1, 3, 1, 2, 3, 1, 9, 7, 14, 29, 60, 171, 1115, 72, 24, 6, 5, 4, 2, 1, 0, 2, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 4, r: 0.867052, r_low: 0.850237, r_high: 0.882241, sigma_c: 1.45863, sigma_c_low: 1.08081, sigma_c_high: 1.90376, cycle_mean_s: 0.64854, cycle_p50_s: 0.636606, cycle_p90_s: 0.666244, cycle_max_s: 1.94521, dropped_fraction: 0.019539, trials: 1730, hist_min_bin: -9, hist_bin_cols: 0.125, hist: [1, 0, 1, 1, 6, 21, 23, 86, 147, 1110, 60, 22, 11, 0, 3, 2, 1, 1, 0, 0, 1, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 5, r: 0.858512, r_low: 0.841518, r_high: 0.873957, sigma_c: 2.79635, sigma_c_low: 1.33347, sigma_c_high: 4.11372, cycle_mean_s: 0.648171, cycle_p50_s: 0.635729, cycle_p90_s: 0.664376, cycle_max_s: 1.94405, dropped_fraction: 0.0214423, trials: 1774, hist_min_bin: -65, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 5, 10, 24, 63, 1139, 163, 50, 27, 10, 9, 4, 5, 3, 1, 3, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
  - task: vergence
    policy: pd
    condition: ""
    serving: false
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.865476, r_low: 0.848323, r_high: 0.880962, sigma_c: 3.23142, sigma_c_low: 2.1645, sigma_c_high: 4.2836, cycle_mean_s: 0.658543, cycle_p50_s: 0.656217, cycle_p90_s: 0.675062, cycle_max_s: 1.62459, dropped_fraction: 0, trials: 1680, hist_min_bin: -62, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 2, 0, 0, 1, 0, 0, 1, 0, 3, 6, 32, 108, 244, 340, 459, 144, 47, 22, 12, 7, 3, 4, 4, 2, 2, 2, 1, 0, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 2, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 2, r: 0.85584, r_low: 0.838629, r_high: 0.871497, sigma_c: 3.15193, sigma_c_low: 1.64282, sigma_c_high: 4.35861, cycle_mean_s: 0.650128, cycle_p50_s: 0.640044, cycle_p90_s: 0.669876, cycle_max_s: 1.63849, dropped_fraction: 0.0095751, trials: 1755, hist_min_bin: -65, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0, 0, 0, 1, 0, 1, 0, 0, 0, 0, 0, 1, 1, 2, 2, 11, 12, 83, 1083, 209, 54, 16, 12, 3, 1, 1, 0, 0, 2, 0, 0, 1]}
      - {k: 3, r: 0.865991, r_low: 0.849355, r_high: 0.881047, sigma_c: 2.69243, sigma_c_low: 1.71047, sigma_c_high: 3.61625, cycle_mean_s: 0.65005, cycle_p50_s: 0.637557, cycle_p90_s: 0.668046, cycle_max_s: 1.81712, dropped_fraction: 0.0164487, trials: 1776, hist_min_bin: -55, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 2, 1, 3, 0, 3, 3, 4, 7, 10, 19, 29, 68, 165, 1100, 76, 22, 8, 3, 5, 2, 0, 0, 2, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1]}
      - {k: 4, r: 0.869364, r_low: 0.852662, r_high: 0.88443, sigma_c: 2.12144, sigma_c_low: 1.3678, sigma_c_high: 2.77751, cycle_mean_s: 0.648738, cycle_p50_s: 0.636629, cycle_p90_s: 0.666662, cycle_max_s: 1.94521, dropped_fraction: 0.0192661, trials: 1730, hist_min_bin: -29, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 3, 20, 30, 99, 135, 1115, 50, 22, 9, 3, 1, 3, 0, 4, 0, 0, 2, 0, 1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 1]}
      - {k: 5, r: 0.859076, r_low: 0.842107, r_high: 0.874492, sigma_c: 2.3865, sigma_c_low: 1.3523, sigma_c_high: 3.38486, cycle_mean_s: 0.648564, cycle_p50_s: 0.635854, cycle_p90_s: 0.665118, cycle_max_s: 1.9376, dropped_fraction: 0.0216977, trials: 1774, hist_min_bin: -65, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 3, 5, 9, 27, 65, 1130, 161, 48, 29, 13, 11, 4, 4, 3, 3, 3, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=0,nb=1
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 1, r_low: 0.845356, r_high: 1, sigma_c: 2.92026, sigma_c_low: 1.44002, sigma_c_high: 4.25443, cycle_mean_s: 0.682791, cycle_p50_s: 0.63467, cycle_p90_s: 0.646389, cycle_max_s: 1.6492, dropped_fraction: 0, trials: 21, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [1, 1, 0, 8, 3, 2, 3, 2, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 2, r: 0.95, r_low: 0.763864, r_high: 0.991119, sigma_c: 1.30863, sigma_c_low: 0.404239, sigma_c_high: 1.89351, cycle_mean_s: 0.649082, cycle_p50_s: 0.633736, cycle_p90_s: 0.644014, cycle_max_s: 1.23454, dropped_fraction: 0.025, trials: 20, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [14, 1, 3, 0, 0, 1]}
      - {k: 3, r: 1, r_low: 0.845356, r_high: 1, sigma_c: 0.614695, sigma_c_low: 0.28203, sigma_c_high: 0.866774, cycle_mean_s: 0.659631, cycle_p50_s: 0.633827, cycle_p90_s: 0.645885, cycle_max_s: 1.65265, dropped_fraction: 0.015873, trials: 21, hist_min_bin: -2, hist_bin_cols: 0.125, hist: [1, 2, 15, 2, 1]}
      - {k: 4, r: 1, r_low: 0.856879, r_high: 1, sigma_c: 1.25465, sigma_c_low: 0.621798, sigma_c_high: 1.77057, cycle_mean_s: 0.682207, cycle_p50_s: 0.634404, cycle_p90_s: 0.653187, cycle_max_s: 1.4723, dropped_fraction: 0.0869565, trials: 23, hist_min_bin: -4, hist_bin_cols: 0.125, hist: [1, 1, 0, 0, 18, 2, 0, 1]}
      - {k: 5, r: 1, r_low: 0.889741, r_high: 1, sigma_c: 0.882075, sigma_c_low: 0.353159, sigma_c_high: 1.21866, cycle_mean_s: 0.646342, cycle_p50_s: 0.632494, cycle_p90_s: 0.645305, cycle_max_s: 1.38021, dropped_fraction: 0.0258065, trials: 31, hist_min_bin: -1, hist_bin_cols: 0.125, hist: [3, 24, 2, 1, 0, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=1,nb=1
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 1, r_low: 0.866804, r_high: 1, sigma_c: 2.14818, sigma_c_low: 1.26577, sigma_c_high: 2.82793, cycle_mean_s: 0.63458, cycle_p50_s: 0.629096, cycle_p90_s: 0.636923, cycle_max_s: 0.766694, dropped_fraction: 0, trials: 25, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [1, 1, 7, 6, 5, 0, 3, 0, 1, 0, 1]}
      - {k: 2, r: 1, r_low: 0.862019, r_high: 1, sigma_c: 0.721313, sigma_c_low: 0.547917, sigma_c_high: 0.847508, cycle_mean_s: 0.63204, cycle_p50_s: 0.630805, cycle_p90_s: 0.643537, cycle_max_s: 0.652266, dropped_fraction: 0, trials: 24, hist_min_bin: -1, hist_bin_cols: 0.125, hist: [2, 14, 5, 3]}
      - {k: 3, r: 1, r_low: 0.871267, r_high: 1, sigma_c: 0.936265, sigma_c_low: 0.369191, sigma_c_high: 1.39097, cycle_mean_s: 0.634486, cycle_p50_s: 0.633836, cycle_p90_s: 0.643069, cycle_max_s: 0.666846, dropped_fraction: 0, trials: 26, hist_min_bin: -4, hist_bin_cols: 0.125, hist: [1, 0, 1, 4, 20]}
      - {k: 4, r: 1, r_low: 0.824115, r_high: 1, sigma_c: 1.00612, sigma_c_low: 0.183347, sigma_c_high: 1.45136, cycle_mean_s: 0.635021, cycle_p50_s: 0.634655, cycle_p90_s: 0.644736, cycle_max_s: 0.707086, dropped_fraction: 0.0138889, trials: 18, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [1, 1, 0, 15, 1]}
      - {k: 5, r: 0.970588, r_low: 0.850841, r_high: 0.994789, sigma_c: 1.61059, sigma_c_low: 0.395487, sigma_c_high: 2.56801, cycle_mean_s: 0.641311, cycle_p50_s: 0.632477, cycle_p90_s: 0.643811, cycle_max_s: 1.56478, dropped_fraction: 0.00588235, trials: 34, hist_min_bin: -2, hist_bin_cols: 0.125, hist: [1, 1, 25, 4, 1, 0, 0, 0, 0, 0, 0, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=10,nb=0
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.0434783, r_low: 0.0120052, r_high: 0.145325, sigma_c: 24.4762, sigma_c_low: 0, sigma_c_high: 24.4762, cycle_mean_s: 0.657643, cycle_p50_s: 0.645927, cycle_p90_s: 0.666379, cycle_max_s: 0.955827, dropped_fraction: 0, trials: 46, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 2, r: 0.0243902, r_low: 0.00431842, r_high: 0.125953, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.653996, cycle_p50_s: 0.649366, cycle_p90_s: 0.666548, cycle_max_s: 0.964889, dropped_fraction: 0.025641, trials: 41, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [0, 0, 0, 0, 0, 0, 1]}
      - {k: 3, r: 0.0740741, r_low: 0.0205542, r_high: 0.2337, sigma_c: 0.810286, sigma_c_low: 0, sigma_c_high: 0.810286, cycle_mean_s: 0.65024, cycle_p50_s: 0.651799, cycle_p90_s: 0.667675, cycle_max_s: 0.68254, dropped_fraction: 0, trials: 27, hist_min_bin: -1, hist_bin_cols: 0.125, hist: [1, 1]}
      - {k: 4, r: 0.0512821, r_low: 0.0141777, r_high: 0.168859, sigma_c: 8.22688, sigma_c_low: 0, sigma_c_high: 8.22688, cycle_mean_s: 0.64955, cycle_p50_s: 0.646217, cycle_p90_s: 0.670148, cycle_max_s: 0.871286, dropped_fraction: 0.0075188, trials: 39, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 5, r: 0.0810811, r_low: 0.0279601, r_high: 0.21301, sigma_c: 5.81052, sigma_c_low: 0, sigma_c_high: 5.82228, cycle_mean_s: 0.649899, cycle_p50_s: 0.641821, cycle_p90_s: 0.667517, cycle_max_s: 0.890225, dropped_fraction: 0.0283688, trials: 37, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [2, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=10,nb=1
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.990991, r_low: 0.967752, r_high: 0.997526, sigma_c: 1.98528, sigma_c_low: 1.6637, sigma_c_high: 2.29376, cycle_mean_s: 0.67061, cycle_p50_s: 0.66781, cycle_p90_s: 0.678997, cycle_max_s: 0.937922, dropped_fraction: 0, trials: 222, hist_min_bin: -4, hist_bin_cols: 0.125, hist: [2, 9, 25, 42, 62, 44, 17, 7, 3, 3, 2, 1, 1, 2]}
      - {k: 2, r: 0.994949, r_low: 0.971951, r_high: 0.999108, sigma_c: 0.917103, sigma_c_low: 0.704547, sigma_c_high: 1.09411, cycle_mean_s: 0.657918, cycle_p50_s: 0.651902, cycle_p90_s: 0.675643, cycle_max_s: 1.49069, dropped_fraction: 0.00757576, trials: 198, hist_min_bin: -4, hist_bin_cols: 0.125, hist: [1, 0, 3, 16, 118, 49, 6, 2, 0, 2]}
      - {k: 3, r: 0.995238, r_low: 0.973524, r_high: 0.999159, sigma_c: 1.48257, sigma_c_low: 1.08609, sigma_c_high: 1.88542, cycle_mean_s: 0.649254, cycle_p50_s: 0.640841, cycle_p90_s: 0.671761, cycle_max_s: 1.62447, dropped_fraction: 0.0111111, trials: 210, hist_min_bin: -11, hist_bin_cols: 0.125, hist: [1, 0, 0, 1, 0, 1, 3, 1, 7, 11, 31, 131, 17, 4, 1]}
      - {k: 4, r: 0.988235, r_low: 0.958124, r_high: 0.996768, sigma_c: 1.44163, sigma_c_low: 0.868949, sigma_c_high: 2.02541, cycle_mean_s: 0.646789, cycle_p50_s: 0.637658, cycle_p90_s: 0.671232, cycle_max_s: 1.5717, dropped_fraction: 0.0117647, trials: 170, hist_min_bin: -11, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 1, 1, 4, 12, 18, 118, 9, 1, 1, 1, 0, 0, 0, 1]}
      - {k: 5, r: 1, r_low: 0.981517, r_high: 1, sigma_c: 1.63075, sigma_c_low: 1.26198, sigma_c_high: 2.00885, cycle_mean_s: 0.650939, cycle_p50_s: 0.637525, cycle_p90_s: 0.669189, cycle_max_s: 1.70511, dropped_fraction: 0.0264706, trials: 204, hist_min_bin: -6, hist_bin_cols: 0.125, hist: [1, 1, 1, 1, 3, 9, 143, 19, 6, 11, 3, 2, 2, 0, 0, 1, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=11,nb=0
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.0540541, r_low: 0.0149507, r_high: 0.17705, sigma_c: 1.64797, sigma_c_low: 0, sigma_c_high: 1.64797, cycle_mean_s: 0.65286, cycle_p50_s: 0.655502, cycle_p90_s: 0.669498, cycle_max_s: 0.672819, dropped_fraction: 0, trials: 37, hist_min_bin: -55, hist_bin_cols: 0.125, hist: [1, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}
      - {k: 2, r: 0.0285714, r_low: 0.00506136, r_high: 0.145334, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.649783, cycle_p50_s: 0.645506, cycle_p90_s: 0.665201, cycle_max_s: 0.857413, dropped_fraction: 0.0151515, trials: 35, hist_min_bin: -58, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}
      - {k: 3, r: 0.0512821, r_low: 0.0141777, r_high: 0.168859, sigma_c: 36.6112, sigma_c_low: 0, sigma_c_high: 36.6112, cycle_mean_s: 0.657569, cycle_p50_s: 0.661055, cycle_p90_s: 0.679499, cycle_max_s: 0.703299, dropped_fraction: 0.019802, trials: 39, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 4, r: 0.0512821, r_low: 0.0141777, r_high: 0.168859, sigma_c: 0.300189, sigma_c_low: 0, sigma_c_high: 0.300189, cycle_mean_s: 0.672203, cycle_p50_s: 0.647717, cycle_p90_s: 0.674054, cycle_max_s: 1.68162, dropped_fraction: 0.0454545, trials: 39, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [2]}
      - {k: 5, r: 0.0285714, r_low: 0.00506136, r_high: 0.145334, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.656335, cycle_p50_s: 0.65466, cycle_p90_s: 0.67126, cycle_max_s: 1.28571, dropped_fraction: 0, trials: 35, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [1]}
  - task: vergence
    policy: specialised
    condition: pbin=11,nb=1
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.909091, r_low: 0.622635, r_high: 0.983768, sigma_c: 2.92571, sigma_c_low: 0.703247, sigma_c_high: 4.34751, cycle_mean_s: 0.705436, cycle_p50_s: 0.67395, cycle_p90_s: 0.707486, cycle_max_s: 1.01181, dropped_fraction: 0, trials: 11, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [1, 1, 2, 4, 1, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 2, r: 0.875, r_low: 0.529105, r_high: 0.977583, sigma_c: 2.84322, sigma_c_low: 0.618651, sigma_c_high: 3.94544, cycle_mean_s: 0.666721, cycle_p50_s: 0.65844, cycle_p90_s: 0.700015, cycle_max_s: 0.702717, dropped_fraction: 0.125, trials: 8, hist_min_bin: -8, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 1, 3, 1, 1]}
      - {k: 3, r: 1, r_low: 0.74116, r_high: 1, sigma_c: 2.74659, sigma_c_low: 0.155568, sigma_c_high: 4.29043, cycle_mean_s: 0.652474, cycle_p50_s: 0.638111, cycle_p90_s: 0.690922, cycle_max_s: 0.802528, dropped_fraction: 0.0909091, trials: 11, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [10, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 4, r: 1, r_low: 0.74116, r_high: 1, sigma_c: 0.467413, sigma_c_low: 0.268326, sigma_c_high: 0.617579, cycle_mean_s: 0.651591, cycle_p50_s: 0.637666, cycle_p90_s: 0.692638, cycle_max_s: 0.89237, dropped_fraction: 0.0227273, trials: 11, hist_min_bin: -1, hist_bin_cols: 0.125, hist: [2, 8, 1]}
      - {k: 5, r: 0.818182, r_low: 0.523014, r_high: 0.948633, sigma_c: 30.3709, sigma_c_low: 0.175286, sigma_c_high: 47.1488, cycle_mean_s: 0.653394, cycle_p50_s: 0.64162, cycle_p90_s: 0.667476, cycle_max_s: 1.11344, dropped_fraction: 0, trials: 11, hist_min_bin: -65, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 6, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=2,nb=1
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 1, r_low: 0.856879, r_high: 1, sigma_c: 0.97326, sigma_c_low: 0.652726, sigma_c_high: 1.20733, cycle_mean_s: 0.662999, cycle_p50_s: 0.635378, cycle_p90_s: 0.645032, cycle_max_s: 1.21292, dropped_fraction: 0, trials: 23, hist_min_bin: -2, hist_bin_cols: 0.125, hist: [1, 3, 8, 10, 1]}
      - {k: 2, r: 0.972222, r_low: 0.8583, r_high: 0.99508, sigma_c: 1.22819, sigma_c_low: 0.464018, sigma_c_high: 1.93716, cycle_mean_s: 0.644533, cycle_p50_s: 0.633944, cycle_p90_s: 0.646034, cycle_max_s: 1.23709, dropped_fraction: 0, trials: 36, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [1, 0, 2, 26, 4, 1, 0, 0, 0, 1]}
      - {k: 3, r: 1, r_low: 0.895727, r_high: 1, sigma_c: 1.1251, sigma_c_low: 0.521543, sigma_c_high: 1.65513, cycle_mean_s: 0.652809, cycle_p50_s: 0.634984, cycle_p90_s: 0.648786, cycle_max_s: 1.1644, dropped_fraction: 0.020202, trials: 33, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [1, 1, 2, 23, 4, 1, 0, 1]}
      - {k: 4, r: 1, r_low: 0.898482, r_high: 1, sigma_c: 0.823604, sigma_c_low: 0.571033, sigma_c_high: 1.01185, cycle_mean_s: 0.645604, cycle_p50_s: 0.634459, cycle_p90_s: 0.648048, cycle_max_s: 1.2063, dropped_fraction: 0.0294118, trials: 34, hist_min_bin: -2, hist_bin_cols: 0.125, hist: [6, 1, 24, 2, 1]}
      - {k: 5, r: 0.96875, r_low: 0.842554, r_high: 0.994462, sigma_c: 1.44066, sigma_c_low: 0.511459, sigma_c_high: 2.17334, cycle_mean_s: 0.661852, cycle_p50_s: 0.632982, cycle_p90_s: 0.645699, cycle_max_s: 1.63026, dropped_fraction: 0.03125, trials: 32, hist_min_bin: -2, hist_bin_cols: 0.125, hist: [1, 1, 19, 7, 2, 0, 0, 0, 0, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=3,nb=1
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 1, r_low: 0.932416, r_high: 1, sigma_c: 1.34341, sigma_c_low: 0.85911, sigma_c_high: 1.77637, cycle_mean_s: 0.640336, cycle_p50_s: 0.635379, cycle_p90_s: 0.653963, cycle_max_s: 0.807205, dropped_fraction: 0, trials: 53, hist_min_bin: -5, hist_bin_cols: 0.125, hist: [1, 0, 1, 0, 10, 27, 8, 3, 2, 0, 1]}
      - {k: 2, r: 1, r_low: 0.925897, r_high: 1, sigma_c: 1.0841, sigma_c_low: 0.587739, sigma_c_high: 1.50225, cycle_mean_s: 0.63335, cycle_p50_s: 0.632493, cycle_p90_s: 0.646255, cycle_max_s: 0.665695, dropped_fraction: 0, trials: 48, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [2, 0, 4, 34, 4, 2, 1, 1]}
      - {k: 3, r: 1, r_low: 0.92865, r_high: 1, sigma_c: 0.79087, sigma_c_low: 0.571767, sigma_c_high: 0.99868, cycle_mean_s: 0.649326, cycle_p50_s: 0.634368, cycle_p90_s: 0.645938, cycle_max_s: 1.56571, dropped_fraction: 0.00666667, trials: 50, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [1, 2, 14, 28, 5]}
      - {k: 4, r: 1, r_low: 0.947261, r_high: 1, sigma_c: 0.75603, sigma_c_low: 0.558903, sigma_c_high: 0.981394, cycle_mean_s: 0.645147, cycle_p50_s: 0.633905, cycle_p90_s: 0.645868, cycle_max_s: 1.79918, dropped_fraction: 0.0181159, trials: 69, hist_min_bin: -2, hist_bin_cols: 0.125, hist: [5, 7, 54, 1, 2]}
      - {k: 5, r: 1, r_low: 0.922924, r_high: 1, sigma_c: 1.01931, sigma_c_low: 0.424033, sigma_c_high: 1.55332, cycle_mean_s: 0.647706, cycle_p50_s: 0.634293, cycle_p90_s: 0.64724, cycle_max_s: 1.3544, dropped_fraction: 0.0304348, trials: 46, hist_min_bin: -1, hist_bin_cols: 0.125, hist: [4, 34, 6, 1, 0, 0, 0, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=4,nb=1
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.986111, r_low: 0.925432, r_high: 0.997544, sigma_c: 1.99898, sigma_c_low: 1.09802, sigma_c_high: 2.95023, cycle_mean_s: 0.637545, cycle_p50_s: 0.63529, cycle_p90_s: 0.651312, cycle_max_s: 0.668992, dropped_fraction: 0, trials: 72, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [1, 2, 16, 21, 19, 7, 2, 1, 1, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 2, r: 1, r_low: 0.956267, r_high: 1, sigma_c: 0.810401, sigma_c_low: 0.559025, sigma_c_high: 1.04467, cycle_mean_s: 0.648599, cycle_p50_s: 0.635499, cycle_p90_s: 0.653401, cycle_max_s: 1.54766, dropped_fraction: 0.0178571, trials: 84, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [1, 0, 7, 65, 6, 3, 1, 1]}
      - {k: 3, r: 0.987952, r_low: 0.934863, r_high: 0.99787, sigma_c: 1.04088, sigma_c_low: 0.698012, sigma_c_high: 1.34871, cycle_mean_s: 0.649296, cycle_p50_s: 0.634412, cycle_p90_s: 0.647489, cycle_max_s: 1.78465, dropped_fraction: 0.0120482, trials: 83, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [2, 7, 18, 43, 11, 0, 0, 0, 1]}
      - {k: 4, r: 1, r_low: 0.959495, r_high: 1, sigma_c: 0.952838, sigma_c_low: 0.669721, sigma_c_high: 1.24412, cycle_mean_s: 0.637898, cycle_p50_s: 0.63383, cycle_p90_s: 0.647659, cycle_max_s: 1.10453, dropped_fraction: 0.0164835, trials: 91, hist_min_bin: -5, hist_bin_cols: 0.125, hist: [1, 2, 0, 5, 17, 62, 3, 1]}
      - {k: 5, r: 0.986842, r_low: 0.929162, r_high: 0.997674, sigma_c: 1.19737, sigma_c_low: 0.706041, sigma_c_high: 1.56022, cycle_mean_s: 0.642076, cycle_p50_s: 0.634756, cycle_p90_s: 0.6465, cycle_max_s: 1.53936, dropped_fraction: 0.0184211, trials: 76, hist_min_bin: -2, hist_bin_cols: 0.125, hist: [3, 3, 56, 6, 3, 1, 0, 3]}
  - task: vergence
    policy: specialised
    condition: pbin=5,nb=0
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.0714286, r_low: 0.0127219, r_high: 0.314693, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.645409, cycle_p50_s: 0.641206, cycle_p90_s: 0.656852, cycle_max_s: 0.708865, dropped_fraction: 0, trials: 14, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [0, 1]}
      - {k: 2, r: 0.173913, r_low: 0.0697854, r_high: 0.371381, sigma_c: 1.29668, sigma_c_low: 0.207405, sigma_c_high: 1.56921, cycle_mean_s: 0.645297, cycle_p50_s: 0.637743, cycle_p90_s: 0.660141, cycle_max_s: 0.834718, dropped_fraction: 0, trials: 23, hist_min_bin: -2, hist_bin_cols: 0.125, hist: [1, 0, 1, 2]}
      - {k: 3, r: 0.111111, r_low: 0.0198904, r_high: 0.435006, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.636782, cycle_p50_s: 0.633915, cycle_p90_s: 0.65617, cycle_max_s: 0.661023, dropped_fraction: 0, trials: 9, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [0, 0, 0, 1]}
      - {k: 4, r: 0.105263, r_low: 0.0293579, r_high: 0.313946, sigma_c: 1.85763, sigma_c_low: 0, sigma_c_high: 1.85763, cycle_mean_s: 0.636606, cycle_p50_s: 0.633994, cycle_p90_s: 0.657472, cycle_max_s: 0.668496, dropped_fraction: 0, trials: 19, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [1, 0, 0, 1]}
      - {k: 5, r: 0.117647, r_low: 0.0328791, r_high: 0.343368, sigma_c: 24.8655, sigma_c_low: 0, sigma_c_high: 24.8655, cycle_mean_s: 0.641002, cycle_p50_s: 0.637573, cycle_p90_s: 0.663352, cycle_max_s: 0.703336, dropped_fraction: 0, trials: 17, hist_min_bin: -31, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=5,nb=1
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 1, r_low: 0.981866, r_high: 1, sigma_c: 1.41093, sigma_c_low: 1.03819, sigma_c_high: 1.77521, cycle_mean_s: 0.645376, cycle_p50_s: 0.637921, cycle_p90_s: 0.661132, cycle_max_s: 0.939141, dropped_fraction: 0, trials: 208, hist_min_bin: -5, hist_bin_cols: 0.125, hist: [1, 0, 1, 4, 18, 38, 100, 38, 4, 1, 1, 0, 0, 0, 1, 1]}
      - {k: 2, r: 0.995633, r_low: 0.975683, r_high: 0.999229, sigma_c: 0.789196, sigma_c_low: 0.562594, sigma_c_high: 0.981117, cycle_mean_s: 0.640263, cycle_p50_s: 0.635688, cycle_p90_s: 0.657289, cycle_max_s: 1.0005, dropped_fraction: 0.0131004, trials: 229, hist_min_bin: -4, hist_bin_cols: 0.125, hist: [1, 0, 1, 9, 172, 33, 6, 4, 1, 1]}
      - {k: 3, r: 0.995392, r_low: 0.974362, r_high: 0.999186, sigma_c: 1.46544, sigma_c_low: 0.975883, sigma_c_high: 1.94503, cycle_mean_s: 0.644004, cycle_p50_s: 0.634553, cycle_p90_s: 0.65011, cycle_max_s: 1.34181, dropped_fraction: 0.0122888, trials: 217, hist_min_bin: -9, hist_bin_cols: 0.125, hist: [1, 0, 2, 0, 1, 3, 1, 5, 38, 147, 11, 2, 2, 1, 0, 1, 0, 0, 1]}
      - {k: 4, r: 0.991071, r_low: 0.968035, r_high: 0.997548, sigma_c: 1.0234, sigma_c_low: 0.721623, sigma_c_high: 1.31056, cycle_mean_s: 0.647774, cycle_p50_s: 0.635414, cycle_p90_s: 0.649612, cycle_max_s: 1.87707, dropped_fraction: 0.0178571, trials: 224, hist_min_bin: -5, hist_bin_cols: 0.125, hist: [1, 2, 2, 13, 34, 153, 11, 5, 0, 0, 0, 0, 0, 1]}
      - {k: 5, r: 0.995595, r_low: 0.975472, r_high: 0.999222, sigma_c: 0.96594, sigma_c_low: 0.696071, sigma_c_high: 1.20117, cycle_mean_s: 0.639587, cycle_p50_s: 0.634101, cycle_p90_s: 0.648004, cycle_max_s: 1.39897, dropped_fraction: 0.0114537, trials: 227, hist_min_bin: -4, hist_bin_cols: 0.125, hist: [2, 2, 2, 4, 194, 13, 1, 2, 3, 3]}
  - task: vergence
    policy: specialised
    condition: pbin=6,nb=0
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.0625, r_low: 0.0111191, r_high: 0.283293, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.689695, cycle_p50_s: 0.634647, cycle_p90_s: 0.647315, cycle_max_s: 1.53409, dropped_fraction: 0, trials: 16, hist_min_bin: -14, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}
      - {k: 2, r: 0, r_low: 0, r_high: 0.16113, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.636308, cycle_p50_s: 0.63559, cycle_p90_s: 0.649068, cycle_max_s: 0.664482, dropped_fraction: 0, trials: 20, hist_min_bin: 0, hist_bin_cols: 1, hist: [0]}
      - {k: 3, r: 0.0833333, r_low: 0.0231583, r_high: 0.258492, sigma_c: 1.44354, sigma_c_low: 0, sigma_c_high: 1.44354, cycle_mean_s: 0.647177, cycle_p50_s: 0.638016, cycle_p90_s: 0.664009, cycle_max_s: 0.862994, dropped_fraction: 0.0307692, trials: 24, hist_min_bin: -1, hist_bin_cols: 0.125, hist: [1, 0, 1]}
      - {k: 4, r: 0.105263, r_low: 0.0293579, r_high: 0.313946, sigma_c: 46.7336, sigma_c_low: 0, sigma_c_high: 46.7336, cycle_mean_s: 0.646526, cycle_p50_s: 0.638094, cycle_p90_s: 0.668395, cycle_max_s: 0.837169, dropped_fraction: 0, trials: 19, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 5, r: 0, r_low: 0, r_high: 0.154644, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.643295, cycle_p50_s: 0.640083, cycle_p90_s: 0.662763, cycle_max_s: 0.785741, dropped_fraction: 0.0120482, trials: 21, hist_min_bin: 0, hist_bin_cols: 1, hist: [0]}
  - task: vergence
    policy: specialised
    condition: pbin=6,nb=1
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.994444, r_low: 0.969206, r_high: 0.999019, sigma_c: 1.35529, sigma_c_low: 1.09698, sigma_c_high: 1.66647, cycle_mean_s: 0.649332, cycle_p50_s: 0.642518, cycle_p90_s: 0.664991, cycle_max_s: 0.998595, dropped_fraction: 0, trials: 180, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [2, 5, 22, 32, 82, 25, 7, 2, 1, 0, 0, 0, 1]}
      - {k: 2, r: 0.995169, r_low: 0.973147, r_high: 0.999147, sigma_c: 0.75765, sigma_c_low: 0.558767, sigma_c_high: 0.9558, cycle_mean_s: 0.649909, cycle_p50_s: 0.638289, cycle_p90_s: 0.663915, cycle_max_s: 1.77495, dropped_fraction: 0.00241546, trials: 207, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [3, 1, 15, 150, 31, 4, 0, 1, 1]}
      - {k: 3, r: 0.994949, r_low: 0.971951, r_high: 0.999108, sigma_c: 1.51052, sigma_c_low: 0.933928, sigma_c_high: 2.03302, cycle_mean_s: 0.652817, cycle_p50_s: 0.635981, cycle_p90_s: 0.663224, cycle_max_s: 1.7016, dropped_fraction: 0.023569, trials: 198, hist_min_bin: -9, hist_bin_cols: 0.125, hist: [1, 0, 1, 1, 1, 0, 3, 2, 29, 139, 14, 2, 2, 1, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 4, r: 0.99061, r_low: 0.966416, r_high: 0.997421, sigma_c: 0.909138, sigma_c_low: 0.731663, sigma_c_high: 1.09117, cycle_mean_s: 0.645284, cycle_p50_s: 0.635422, cycle_p90_s: 0.654469, cycle_max_s: 1.68467, dropped_fraction: 0.02, trials: 213, hist_min_bin: -4, hist_bin_cols: 0.125, hist: [3, 2, 17, 15, 158, 13, 2, 0, 1]}
      - {k: 5, r: 0.995475, r_low: 0.974818, r_high: 0.999201, sigma_c: 1.27905, sigma_c_low: 0.792038, sigma_c_high: 1.65861, cycle_mean_s: 0.647929, cycle_p50_s: 0.634641, cycle_p90_s: 0.65062, cycle_max_s: 1.77287, dropped_fraction: 0.0226244, trials: 221, hist_min_bin: -4, hist_bin_cols: 0.125, hist: [1, 2, 1, 13, 164, 25, 6, 2, 2, 1, 1, 0, 1, 0, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=7,nb=0
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.0714286, r_low: 0.0127219, r_high: 0.314693, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.655312, cycle_p50_s: 0.655904, cycle_p90_s: 0.671966, cycle_max_s: 0.676337, dropped_fraction: 0, trials: 14, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [0, 0, 0, 0, 0, 1]}
      - {k: 2, r: 0, r_low: 0, r_high: 0.203889, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.692932, cycle_p50_s: 0.639052, cycle_p90_s: 0.671262, cycle_max_s: 1.62097, dropped_fraction: 0.0357143, trials: 15, hist_min_bin: 0, hist_bin_cols: 1, hist: [0]}
      - {k: 3, r: 0.0833333, r_low: 0.0148647, r_high: 0.353886, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.657982, cycle_p50_s: 0.643939, cycle_p90_s: 0.682904, cycle_max_s: 0.855176, dropped_fraction: 0.0666667, trials: 12, hist_min_bin: -4, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0]}
      - {k: 4, r: 0, r_low: 0, r_high: 0.203889, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.651587, cycle_p50_s: 0.642189, cycle_p90_s: 0.664959, cycle_max_s: 0.971904, dropped_fraction: 0.0178571, trials: 15, hist_min_bin: 0, hist_bin_cols: 1, hist: [0]}
      - {k: 5, r: 0.0909091, r_low: 0.0252949, r_high: 0.278154, sigma_c: 3.51223, sigma_c_low: 0, sigma_c_high: 3.51223, cycle_mean_s: 0.651523, cycle_p50_s: 0.643454, cycle_p90_s: 0.671346, cycle_max_s: 0.900075, dropped_fraction: 0.021978, trials: 22, hist_min_bin: -4, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=7,nb=1
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.995516, r_low: 0.97504, r_high: 0.999208, sigma_c: 1.31781, sigma_c_low: 1.17635, sigma_c_high: 1.46558, cycle_mean_s: 0.656526, cycle_p50_s: 0.654571, cycle_p90_s: 0.669579, cycle_max_s: 0.989899, dropped_fraction: 0, trials: 223, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [3, 15, 42, 49, 80, 21, 9, 2, 0, 1]}
      - {k: 2, r: 0.995495, r_low: 0.97493, r_high: 0.999204, sigma_c: 0.998228, sigma_c_low: 0.754852, sigma_c_high: 1.24744, cycle_mean_s: 0.645873, cycle_p50_s: 0.638811, cycle_p90_s: 0.66485, cycle_max_s: 1.56653, dropped_fraction: 0.00675676, trials: 222, hist_min_bin: -6, hist_bin_cols: 0.125, hist: [1, 1, 1, 3, 2, 10, 158, 33, 10, 1, 0, 1]}
      - {k: 3, r: 0.987552, r_low: 0.964046, r_high: 0.995758, sigma_c: 1.60115, sigma_c_low: 1.07657, sigma_c_high: 2.08135, cycle_mean_s: 0.648303, cycle_p50_s: 0.638258, cycle_p90_s: 0.662219, cycle_max_s: 1.60064, dropped_fraction: 0.0138313, trials: 241, hist_min_bin: -14, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 1, 0, 0, 0, 0, 1, 5, 5, 7, 38, 148, 25, 4, 0, 0, 1, 2]}
      - {k: 4, r: 0.99005, r_low: 0.964452, r_high: 0.997267, sigma_c: 1.13516, sigma_c_low: 0.708705, sigma_c_high: 1.63563, cycle_mean_s: 0.647131, cycle_p50_s: 0.636387, cycle_p90_s: 0.658625, cycle_max_s: 1.9067, dropped_fraction: 0.0186567, trials: 201, hist_min_bin: -4, hist_bin_cols: 0.125, hist: [1, 5, 9, 19, 153, 6, 4, 1, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 5, r: 0.995455, r_low: 0.974706, r_high: 0.999197, sigma_c: 0.98071, sigma_c_low: 0.731553, sigma_c_high: 1.26297, cycle_mean_s: 0.644173, cycle_p50_s: 0.634923, cycle_p90_s: 0.657897, cycle_max_s: 1.57361, dropped_fraction: 0.0190909, trials: 220, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [3, 4, 7, 168, 19, 11, 6, 0, 0, 0, 0, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=8,nb=0
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.117647, r_low: 0.0328791, r_high: 0.343368, sigma_c: 2.13922, sigma_c_low: 0, sigma_c_high: 2.13922, cycle_mean_s: 0.691815, cycle_p50_s: 0.66671, cycle_p90_s: 0.747563, cycle_max_s: 0.969351, dropped_fraction: 0, trials: 17, hist_min_bin: -1, hist_bin_cols: 0.125, hist: [1, 0, 0, 1]}
      - {k: 2, r: 0.0833333, r_low: 0.0231583, r_high: 0.258492, sigma_c: 0.260951, sigma_c_low: 0, sigma_c_high: 0.260951, cycle_mean_s: 0.682722, cycle_p50_s: 0.654803, cycle_p90_s: 0.671286, cycle_max_s: 1.41381, dropped_fraction: 0, trials: 24, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [2]}
      - {k: 3, r: 0.037037, r_low: 0.00656798, r_high: 0.182839, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.651668, cycle_p50_s: 0.646919, cycle_p90_s: 0.666672, cycle_max_s: 0.976412, dropped_fraction: 0, trials: 27, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [1]}
      - {k: 4, r: 0.0384615, r_low: 0.00682181, r_high: 0.188932, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.663216, cycle_p50_s: 0.642069, cycle_p90_s: 0.672829, cycle_max_s: 1.66657, dropped_fraction: 0.0510204, trials: 26, hist_min_bin: -1, hist_bin_cols: 0.125, hist: [1, 0]}
      - {k: 5, r: 0, r_low: 0, r_high: 0.128733, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.654927, cycle_p50_s: 0.647872, cycle_p90_s: 0.670898, cycle_max_s: 0.987679, dropped_fraction: 0.0176991, trials: 26, hist_min_bin: 0, hist_bin_cols: 1, hist: [0]}
  - task: vergence
    policy: specialised
    condition: pbin=8,nb=1
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.989899, r_low: 0.963924, r_high: 0.997226, sigma_c: 4.82148, sigma_c_low: 1.46673, sigma_c_high: 7.91643, cycle_mean_s: 0.661677, cycle_p50_s: 0.662416, cycle_p90_s: 0.674192, cycle_max_s: 0.831911, dropped_fraction: 0, trials: 198, hist_min_bin: -62, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 5, 21, 34, 51, 54, 14, 7, 5, 2, 0, 1, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 2, r: 0.995261, r_low: 0.973647, r_high: 0.999163, sigma_c: 0.995095, sigma_c_low: 0.768426, sigma_c_high: 1.24564, cycle_mean_s: 0.652405, cycle_p50_s: 0.644077, cycle_p90_s: 0.671349, cycle_max_s: 1.43067, dropped_fraction: 0.00947867, trials: 211, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [3, 2, 18, 132, 40, 9, 4, 0, 1, 0, 1]}
      - {k: 3, r: 0.991416, r_low: 0.969248, r_high: 0.997643, sigma_c: 1.88162, sigma_c_low: 1.27439, sigma_c_high: 2.38129, cycle_mean_s: 0.652011, cycle_p50_s: 0.638263, cycle_p90_s: 0.668614, cycle_max_s: 1.87264, dropped_fraction: 0.018598, trials: 233, hist_min_bin: -13, hist_bin_cols: 0.125, hist: [1, 0, 2, 0, 1, 1, 1, 2, 0, 3, 4, 13, 29, 150, 21, 3]}
      - {k: 4, r: 1, r_low: 0.980967, r_high: 1, sigma_c: 1.4596, sigma_c_low: 1.03201, sigma_c_high: 1.86944, cycle_mean_s: 0.64932, cycle_p50_s: 0.636764, cycle_p90_s: 0.668073, cycle_max_s: 1.76456, dropped_fraction: 0.0214646, trials: 198, hist_min_bin: -10, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 4, 6, 11, 21, 140, 9, 2, 1, 1, 0, 0, 1, 1]}
      - {k: 5, r: 0.989362, r_low: 0.962047, r_high: 0.997078, sigma_c: 1.12383, sigma_c_low: 0.75951, sigma_c_high: 1.4572, cycle_mean_s: 0.655975, cycle_p50_s: 0.636433, cycle_p90_s: 0.667521, cycle_max_s: 1.97183, dropped_fraction: 0.0276596, trials: 188, hist_min_bin: -5, hist_bin_cols: 0.125, hist: [1, 0, 0, 2, 11, 141, 14, 12, 1, 2, 0, 1, 0, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=9,nb=0
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.0740741, r_low: 0.0205542, r_high: 0.2337, sigma_c: 5.08719, sigma_c_low: 0, sigma_c_high: 5.08719, cycle_mean_s: 0.664508, cycle_p50_s: 0.659757, cycle_p90_s: 0.671252, cycle_max_s: 0.892622, dropped_fraction: 0, trials: 27, hist_min_bin: -10, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0]}
      - {k: 2, r: 0.138889, r_low: 0.0608173, r_high: 0.286599, sigma_c: 2.71436, sigma_c_low: 0.34697, sigma_c_high: 3.48983, cycle_mean_s: 0.653717, cycle_p50_s: 0.655632, cycle_p90_s: 0.670289, cycle_max_s: 0.696587, dropped_fraction: 0, trials: 36, hist_min_bin: -3, hist_bin_cols: 0.125, hist: [2, 1, 0, 1, 0, 0, 1]}
      - {k: 3, r: 0.15, r_low: 0.0706109, r_high: 0.290726, sigma_c: 35.9048, sigma_c_low: 3.02245, sigma_c_high: 50.4839, cycle_mean_s: 0.649392, cycle_p50_s: 0.640365, cycle_p90_s: 0.670122, cycle_max_s: 0.900077, dropped_fraction: 0.0192308, trials: 40, hist_min_bin: -52, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 4, r: 0, r_low: 0, r_high: 0.128733, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.653152, cycle_p50_s: 0.65389, cycle_p90_s: 0.673207, cycle_max_s: 0.733602, dropped_fraction: 0.0232558, trials: 26, hist_min_bin: 0, hist_bin_cols: 1, hist: [0]}
      - {k: 5, r: 0.0294118, r_low: 0.00521077, r_high: 0.149159, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.660543, cycle_p50_s: 0.651628, cycle_p90_s: 0.671284, cycle_max_s: 1.32869, dropped_fraction: 0.00675676, trials: 34, hist_min_bin: 0, hist_bin_cols: 0.125, hist: [0, 0, 0, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=9,nb=1
    serving: true
    computed_at_unix_s: 1798167460.970
    budgets:
      - {k: 1, r: 0.980952, r_low: 0.952056, r_high: 0.992569, sigma_c: 2.52034, sigma_c_low: 2.04115, sigma_c_high: 3.03992, cycle_mean_s: 0.667738, cycle_p50_s: 0.665793, cycle_p90_s: 0.678241, cycle_max_s: 0.960824, dropped_fraction: 0, trials: 210, hist_min_bin: -7, hist_bin_cols: 0.125, hist: [1, 0, 0, 1, 5, 28, 46, 50, 37, 17, 4, 5, 2, 4, 0, 2, 0, 1, 1, 2]}
      - {k: 2, r: 0.994975, r_low: 0.972089, r_high: 0.999112, sigma_c: 0.880238, sigma_c_low: 0.704847, sigma_c_high: 1.07855, cycle_mean_s: 0.656257, cycle_p50_s: 0.64881, cycle_p90_s: 0.674199, cycle_max_s: 1.75734, dropped_fraction: 0.0125628, trials: 199, hist_min_bin: -5, hist_bin_cols: 0.125, hist: [1, 1, 0, 2, 18, 132, 34, 6, 3, 1]}
      - {k: 3, r: 0.995192, r_low: 0.973274, r_high: 0.999151, sigma_c: 1.65472, sigma_c_low: 1.05871, sigma_c_high: 2.19335, cycle_mean_s: 0.65057, cycle_p50_s: 0.640013, cycle_p90_s: 0.672892, cycle_max_s: 1.09838, dropped_fraction: 0.0224359, trials: 208, hist_min_bin: -14, hist_bin_cols: 0.125, hist: [1, 0, 0, 0, 0, 0, 1, 1, 1, 1, 3, 5, 8, 18, 138, 24, 3, 2, 0, 1]}
      - {k: 4, r: 0.995968, r_low: 0.977517, r_high: 0.999288, sigma_c: 2.56725, sigma_c_low: 0.966523, sigma_c_high: 4.13814, cycle_mean_s: 0.651273, cycle_p50_s: 0.638077, cycle_p90_s: 0.670392, cycle_max_s: 1.8031, dropped_fraction: 0.0192113, trials: 248, hist_min_bin: -6, hist_bin_cols: 0.125, hist: [1, 0, 6, 3, 12, 25, 174, 17, 3, 3, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 5, r: 0.991266, r_low: 0.96872, r_high: 0.997602, sigma_c: 1.69245, sigma_c_low: 1.22952, sigma_c_high: 2.10358, cycle_mean_s: 0.650063, cycle_p50_s: 0.636998, cycle_p90_s: 0.668481, cycle_max_s: 1.89686, dropped_fraction: 0.0262009, trials: 229, hist_min_bin: -5, hist_bin_cols: 0.125, hist: [1, 2, 2, 5, 8, 172, 17, 5, 5, 2, 2, 1, 2, 1, 0, 1, 1]}
crc32: 357b1077
