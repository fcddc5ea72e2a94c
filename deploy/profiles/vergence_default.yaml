format: verge-profiles
version: 1
profiles:
  - task: vergence
    policy: specialised
    condition: ""
    serving: true
    computed_at_unix_s: 1797070817.682
    budgets:
      - {k: 1, r: 0.864881, r_low: 0.847699, r_high: 0.880398, sigma_c: 6.24491, sigma_c_low: 5.88688, sigma_c_high: 6.58163, cycle_mean_s: 0.653133, cycle_p50_s: 0.648103, cycle_p90_s: 0.671688, cycle_max_s: 1.10147, dropped_fraction: 0, trials: 1680, hist_min_col: -5, hist: [2, 0, 3, 95, 263, 848, 216, 26]}
      - {k: 2, r: 0.852422, r_low: 0.835058, r_high: 0.868246, sigma_c: 2.4165, sigma_c_low: 2.11246, sigma_c_high: 2.69188, cycle_mean_s: 0.648389, cycle_p50_s: 0.639409, cycle_p90_s: 0.667605, cycle_max_s: 1.50384, dropped_fraction: 0.00927267, trials: 1755, hist_min_col: -3, hist: [1, 11, 53, 1409, 20, 1, 1]}
      - {k: 3, r: 0.854167, r_low: 0.836987, r_high: 0.869817, sigma_c: 1.92191, sigma_c_low: 1.63174, sigma_c_high: 2.23213, cycle_mean_s: 0.648045, cycle_p50_s: 0.637624, cycle_p90_s: 0.666238, cycle_max_s: 1.45312, dropped_fraction: 0.0162068, trials: 1776, hist_min_col: -2, hist: [7, 17, 1473, 19, 1]}
      - {k: 4, r: 0.847399, r_low: 0.829685, r_high: 0.863573, sigma_c: 1.55717, sigma_c_low: 1.3365, sigma_c_high: 1.81541, cycle_mean_s: 0.646461, cycle_p50_s: 0.63663, cycle_p90_s: 0.663566, cycle_max_s: 1.60165, dropped_fraction: 0.0189517, trials: 1730, hist_min_col: -2, hist: [2, 15, 1436, 13]}
      - {k: 5, r: 0.840474, r_low: 0.822701, r_high: 0.856775, sigma_c: 1.56811, sigma_c_low: 1.32957, sigma_c_high: 1.87256, cycle_mean_s: 0.646287, cycle_p50_s: 0.635949, cycle_p90_s: 0.662336, cycle_max_s: 1.67956, dropped_fraction: 0.0198683, trials: 1774, hist_min_col: -3, hist: [1, 2, 16, 1458, 14]}
  - task: vergence
    policy: iterated-1
    condition: ""
    serving: false
    computed_at_unix_s: 1797070817.682
    budgets:
      - {k: 1, r: 0.8625, r_low: 0.845203, r_high: 0.878143, sigma_c: 5.99953, sigma_c_low: 5.74485, sigma_c_high: 6.21617, cycle_mean_s: 0.654824, cycle_p50_s: 0.648871, cycle_p90_s: 0.672052, cycle_max_s: 1.1856, dropped_fraction: 0, trials: 1680, hist_min_col: -3, hist: [3, 100, 265, 851, 212, 18]}
      - {k: 2, r: 0.847863, r_low: 0.830301, r_high: 0.863906, sigma_c: 2.46324, sigma_c_low: 2.18984, sigma_c_high: 2.71225, cycle_mean_s: 0.647982, cycle_p50_s: 0.638966, cycle_p90_s: 0.668485, cycle_max_s: 1.15989, dropped_fraction: 0.0124746, trials: 1755, hist_min_col: -2, hist: [11, 67, 1383, 26, 1]}
      - {k: 3, r: 0.84741, r_low: 0.829937, r_high: 0.863383, sigma_c: 2.16924, sigma_c_low: 1.51289, sigma_c_high: 2.76417, cycle_mean_s: 0.64731, cycle_p50_s: 0.637262, cycle_p90_s: 0.665423, cycle_max_s: 1.68211, dropped_fraction: 0.0159861, trials: 1776, hist_min_col: -5, hist: [2, 0, 0, 3, 11, 1466, 22, 1]}
      - {k: 4, r: 0.843353, r_low: 0.825466, r_high: 0.859717, sigma_c: 1.76236, sigma_c_low: 1.31515, sigma_c_high: 2.30644, cycle_mean_s: 0.647073, cycle_p50_s: 0.636322, cycle_p90_s: 0.66231, cycle_max_s: 1.70062, dropped_fraction: 0.019935, trials: 1730, hist_min_col: -5, hist: [1, 0, 0, 1, 10, 1422, 25]}
      - {k: 5, r: 0.837091, r_low: 0.819182, r_high: 0.853544, sigma_c: 1.89255, sigma_c_low: 1.41392, sigma_c_high: 2.44602, cycle_mean_s: 0.645631, cycle_p50_s: 0.635751, cycle_p90_s: 0.660092, cycle_max_s: 1.59275, dropped_fraction: 0.019479, trials: 1774, hist_min_col: -5, hist: [1, 0, 0, 3, 16, 1445, 20]}
  - task: vergence
    policy: shortcut-5
    condition: ""
    serving: false
    computed_at_unix_s: 1797070817.682
    budgets:
      - {k: 1, r: 0.863454, r_low: 0.846532, r_high: 0.878777, sigma_c: 6.02076, sigma_c_low: 5.72927, sigma_c_high: 6.35035, cycle_mean_s: 0.6518, cycle_p50_s: 0.645149, cycle_p90_s: 0.670976, cycle_max_s: 1.01001, dropped_fraction: 0, trials: 1743, hist_min_col: -4, hist: [1, 1, 88, 274, 862, 263, 13, 1, 1, 1]}
      - {k: 2, r: 0.85829, r_low: 0.841129, r_high: 0.873876, sigma_c: 2.99987, sigma_c_low: 2.72866, sigma_c_high: 3.25168, cycle_mean_s: 0.647689, cycle_p50_s: 0.638965, cycle_p90_s: 0.66787, cycle_max_s: 1.16682, dropped_fraction: 0.0141343, trials: 1743, hist_min_col: -2, hist: [11, 84, 1365, 33, 3]}
      - {k: 3, r: 0.849684, r_low: 0.832138, r_high: 0.865693, sigma_c: 2.19953, sigma_c_low: 1.96514, sigma_c_high: 2.48794, cycle_mean_s: 0.645341, cycle_p50_s: 0.637415, cycle_p90_s: 0.665846, cycle_max_s: 1.62871, dropped_fraction: 0.0124309, trials: 1743, hist_min_col: -2, hist: [5, 15, 1438, 22, 0, 1]}
      - {k: 4, r: 0.846816, r_low: 0.829146, r_high: 0.86296, sigma_c: 1.82116, sigma_c_low: 1.53987, sigma_c_high: 2.12571, cycle_mean_s: 0.645752, cycle_p50_s: 0.636405, cycle_p90_s: 0.663355, cycle_max_s: 1.69745, dropped_fraction: 0.0155995, trials: 1743, hist_min_col: -2, hist: [5, 16, 1428, 26, 1]}
      - {k: 5, r: 0.841079, r_low: 0.823167, r_high: 0.85749, sigma_c: 1.53119, sigma_c_low: 1.28, sigma_c_high: 1.80669, cycle_mean_s: 0.645367, cycle_p50_s: 0.635906, cycle_p90_s: 0.661456, cycle_max_s: 1.63047, dropped_fraction: 0.0183159, trials: 1743, hist_min_col: -2, hist: [3, 16, 1433, 14]}
  - task: vergence
    policy: theta-m
    condition: ""
    serving: false
    computed_at_unix_s: 1797070817.682
    budgets:
      - {k: 1, r: 0.85119, r_low: 0.833371, r_high: 0.867408, sigma_c: 1.52858, sigma_c_low: 1.35601, sigma_c_high: 1.69596, cycle_mean_s: 0.657304, cycle_p50_s: 0.655678, cycle_p90_s: 0.674196, cycle_max_s: 1.13606, dropped_fraction: 0, trials: 1680, hist_min_col: -2, hist: [1, 21, 1393, 14, 1]}
      - {k: 2, r: 0.839316, r_low: 0.821396, r_high: 0.855754, sigma_c: 1.11721, sigma_c_low: 0.988754, sigma_c_high: 1.25646, cycle_mean_s: 0.651731, cycle_p50_s: 0.640048, cycle_p90_s: 0.670217, cycle_max_s: 1.84161, dropped_fraction: 0.0120447, trials: 1755, hist_min_col: -1, hist: [11, 1456, 6]}
      - {k: 3, r: 0.84009, r_low: 0.822312, r_high: 0.8564, sigma_c: 1.36634, sigma_c_low: 1.20643, sigma_c_high: 1.56255, cycle_mean_s: 0.649203, cycle_p50_s: 0.637946, cycle_p90_s: 0.668212, cycle_max_s: 1.79369, dropped_fraction: 0.0160438, trials: 1776, hist_min_col: -2, hist: [1, 18, 1456, 16, 1]}
      - {k: 4, r: 0.845087, r_low: 0.827274, r_high: 0.861371, sigma_c: 1.24415, sigma_c_low: 1.0729, sigma_c_high: 1.41351, cycle_mean_s: 0.649332, cycle_p50_s: 0.636628, cycle_p90_s: 0.66696, cycle_max_s: 1.86705, dropped_fraction: 0.0206512, trials: 1730, hist_min_col: -2, hist: [1, 13, 1436, 12]}
      - {k: 5, r: 0.832582, r_low: 0.814493, r_high: 0.849233, sigma_c: 1.26201, sigma_c_low: 1.09029, sigma_c_high: 1.42752, cycle_mean_s: 0.648587, cycle_p50_s: 0.635993, cycle_p90_s: 0.665308, cycle_max_s: 1.82647, dropped_fraction: 0.0198347, trials: 1774, hist_min_col: -1, hist: [18, 1444, 15]}
  - task: vergence
    policy: theta-s
    condition: ""
    serving: false
    computed_at_unix_s: 1797070817.682
    budgets:
      - {k: 1, r: 0.860714, r_low: 0.843333, r_high: 0.87645, sigma_c: 1.76046, sigma_c_low: 1.62747, sigma_c_high: 1.89594, cycle_mean_s: 0.655755, cycle_p50_s: 0.653862, cycle_p90_s: 0.673532, cycle_max_s: 1.00438, dropped_fraction: 0, trials: 1680, hist_min_col: -2, hist: [1, 23, 1403, 19]}
      - {k: 2, r: 0.842735, r_low: 0.824956, r_high: 0.859017, sigma_c: 1.57821, sigma_c_low: 0.954565, sigma_c_high: 2.31327, cycle_mean_s: 0.652239, cycle_p50_s: 0.640045, cycle_p90_s: 0.670818, cycle_max_s: 1.7482, dropped_fraction: 0.0143991, trials: 1755, hist_min_col: -2, hist: [1, 10, 1457, 9, 1, 0, 0, 1]}
      - {k: 3, r: 0.834459, r_low: 0.816455, r_high: 0.85102, sigma_c: 1.32285, sigma_c_low: 1.16574, sigma_c_high: 1.50451, cycle_mean_s: 0.65005, cycle_p50_s: 0.637273, cycle_p90_s: 0.668455, cycle_max_s: 1.85674, dropped_fraction: 0.0162777, trials: 1776, hist_min_col: -2, hist: [1, 21, 1446, 13, 1]}
      - {k: 4, r: 0.839884, r_low: 0.821853, r_high: 0.856409, sigma_c: 1.1192, sigma_c_low: 0.963037, sigma_c_high: 1.28734, cycle_mean_s: 0.648901, cycle_p50_s: 0.636306, cycle_p90_s: 0.665437, cycle_max_s: 1.87299, dropped_fraction: 0.0184068, trials: 1730, hist_min_col: -2, hist: [1, 14, 1427, 11]}
      - {k: 5, r: 0.8292, r_low: 0.81098, r_high: 0.845996, sigma_c: 1.30573, sigma_c_low: 1.10354, sigma_c_high: 1.49632, cycle_mean_s: 0.64934, cycle_p50_s: 0.636034, cycle_p90_s: 0.664676, cycle_max_s: 1.9335, dropped_fraction: 0.022687, trials: 1774, hist_min_col: -2, hist: [1, 20, 1441, 8, 1]}
  - task: vergence
    policy: pd
    condition: ""
    serving: false
    computed_at_unix_s: 1797070817.682
    budgets:
      - {k: 1, r: 0.857143, r_low: 0.839594, r_high: 0.873062, sigma_c: 1.65604, sigma_c_low: 1.5009, sigma_c_high: 1.79948, cycle_mean_s: 0.655995, cycle_p50_s: 0.654113, cycle_p90_s: 0.674459, cycle_max_s: 1.0379, dropped_fraction: 0, trials: 1680, hist_min_col: -2, hist: [2, 18, 1402, 17, 1]}
      - {k: 2, r: 0.837037, r_low: 0.819024, r_high: 0.853577, sigma_c: 1.1578, sigma_c_low: 0.988152, sigma_c_high: 1.36831, cycle_mean_s: 0.651043, cycle_p50_s: 0.640264, cycle_p90_s: 0.670444, cycle_max_s: 1.67356, dropped_fraction: 0.0135374, trials: 1755, hist_min_col: -2, hist: [1, 9, 1449, 9, 1]}
      - {k: 3, r: 0.841779, r_low: 0.824071, r_high: 0.858013, sigma_c: 1.2342, sigma_c_low: 1.06655, sigma_c_high: 1.3989, cycle_mean_s: 0.649893, cycle_p50_s: 0.637662, cycle_p90_s: 0.667678, cycle_max_s: 1.86025, dropped_fraction: 0.0146857, trials: 1776, hist_min_col: -1, hist: [18, 1463, 14]}
      - {k: 4, r: 0.843353, r_low: 0.825466, r_high: 0.859717, sigma_c: 1.12348, sigma_c_low: 0.984023, sigma_c_high: 1.25361, cycle_mean_s: 0.64947, cycle_p50_s: 0.636645, cycle_p90_s: 0.666599, cycle_max_s: 1.80072, dropped_fraction: 0.0196226, trials: 1730, hist_min_col: -1, hist: [22, 1426, 11]}
      - {k: 5, r: 0.837091, r_low: 0.819182, r_high: 0.853544, sigma_c: 1.28038, sigma_c_low: 1.1024, sigma_c_high: 1.44411, cycle_mean_s: 0.648631, cycle_p50_s: 0.636083, cycle_p90_s: 0.665038, cycle_max_s: 1.91016, dropped_fraction: 0.0181433, trials: 1774, hist_min_col: -2, hist: [1, 18, 1451, 14, 1]}
crc32: 29f87bbe
