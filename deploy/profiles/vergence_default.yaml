format: verge-profiles
version: 1
profiles:
  - task: vergence
    policy: specialised
    condition: ""
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0.879762, r_low: 0.863336, r_high: 0.894455, sigma_c: 6.12523, sigma_c_low: 5.77137, sigma_c_high: 6.56132, cycle_mean_s: 0.654876, cycle_p50_s: 0.649106, cycle_p90_s: 0.673012, cycle_max_s: 1.36996, dropped_fraction: 0, trials: 1680, hist_min_col: -7, hist: [1, 0, 0, 0, 1, 102, 293, 776, 283, 20, 2]}
      - {k: 2, r: 0.874644, r_low: 0.858329, r_high: 0.889322, sigma_c: 2.85649, sigma_c_low: 2.15756, sigma_c_high: 3.74527, cycle_mean_s: 0.650529, cycle_p50_s: 0.639706, cycle_p90_s: 0.670123, cycle_max_s: 1.52727, dropped_fraction: 0.0119638, trials: 1755, hist_min_col: -2, hist: [8, 75, 1421, 28, 1, 0, 0, 1, 0, 1]}
      - {k: 3, r: 0.884572, r_low: 0.868874, r_high: 0.89861, sigma_c: 2.14319, sigma_c_low: 1.56294, sigma_c_high: 2.88082, cycle_mean_s: 0.647838, cycle_p50_s: 0.637328, cycle_p90_s: 0.666509, cycle_max_s: 1.7078, dropped_fraction: 0.0160201, trials: 1776, hist_min_col: -6, hist: [1, 0, 0, 0, 5, 28, 1505, 30, 2]}
      - {k: 4, r: 0.880347, r_low: 0.864204, r_high: 0.894804, sigma_c: 2.09965, sigma_c_low: 1.12406, sigma_c_high: 2.95543, cycle_mean_s: 0.64652, cycle_p50_s: 0.636527, cycle_p90_s: 0.663745, cycle_max_s: 1.61321, dropped_fraction: 0.0184393, trials: 1730, hist_min_col: -6, hist: [1, 0, 0, 0, 1, 17, 1489, 14, 0, 0, 0, 0, 1]}
      - {k: 5, r: 0.875423, r_low: 0.859239, r_high: 0.889984, sigma_c: 1.28565, sigma_c_low: 1.10537, sigma_c_high: 1.45131, cycle_mean_s: 0.64673, cycle_p50_s: 0.635699, cycle_p90_s: 0.662095, cycle_max_s: 1.68908, dropped_fraction: 0.0187745, trials: 1774, hist_min_col: -2, hist: [2, 26, 1507, 18]}
  - task: vergence
    policy: iterated-1
    condition: ""
    serving: false
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0.878571, r_low: 0.862083, r_high: 0.893333, sigma_c: 6.11331, sigma_c_low: 5.81945, sigma_c_high: 6.45136, cycle_mean_s: 0.653475, cycle_p50_s: 0.648792, cycle_p90_s: 0.673045, cycle_max_s: 1.03468, dropped_fraction: 0, trials: 1680, hist_min_col: -5, hist: [1, 0, 0, 106, 290, 776, 282, 19, 1, 0, 1]}
      - {k: 2, r: 0.878632, r_low: 0.862522, r_high: 0.893089, sigma_c: 3.33672, sigma_c_low: 2.23089, sigma_c_high: 4.24512, cycle_mean_s: 0.648128, cycle_p50_s: 0.638848, cycle_p90_s: 0.667835, cycle_max_s: 1.55954, dropped_fraction: 0.0116414, trials: 1755, hist_min_col: -7, hist: [1, 0, 0, 0, 1, 6, 69, 1434, 27, 1, 1, 0, 0, 0, 1, 1]}
      - {k: 3, r: 0.886261, r_low: 0.870654, r_high: 0.900201, sigma_c: 1.9449, sigma_c_low: 1.36256, sigma_c_high: 2.7032, cycle_mean_s: 0.648351, cycle_p50_s: 0.637065, cycle_p90_s: 0.665955, cycle_max_s: 1.70209, dropped_fraction: 0.0173277, trials: 1776, hist_min_col: -2, hist: [4, 24, 1523, 22, 0, 0, 0, 0, 1]}
      - {k: 4, r: 0.880925, r_low: 0.864812, r_high: 0.895349, sigma_c: 1.6244, sigma_c_low: 1.12895, sigma_c_high: 2.13878, cycle_mean_s: 0.646031, cycle_p50_s: 0.636209, cycle_p90_s: 0.662915, cycle_max_s: 1.66692, dropped_fraction: 0.0166913, trials: 1730, hist_min_col: -2, hist: [3, 17, 1486, 17, 0, 0, 0, 1]}
      - {k: 5, r: 0.872604, r_low: 0.85628, r_high: 0.887319, sigma_c: 1.25303, sigma_c_low: 1.08255, sigma_c_high: 1.46669, cycle_mean_s: 0.647358, cycle_p50_s: 0.635648, cycle_p90_s: 0.661018, cycle_max_s: 1.70291, dropped_fraction: 0.0195099, trials: 1774, hist_min_col: -2, hist: [1, 14, 1505, 28]}
  - task: vergence
    policy: shortcut-5
    condition: ""
    serving: false
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0.876076, r_low: 0.859775, r_high: 0.890723, sigma_c: 10.6646, sigma_c_low: 10.0741, sigma_c_high: 11.227, cycle_mean_s: 0.652652, cycle_p50_s: 0.645303, cycle_p90_s: 0.669534, cycle_max_s: 1.60199, dropped_fraction: 0, trials: 1743, hist_min_col: -4, hist: [97, 59, 8, 240, 851, 230, 1, 22, 17, 2]}
      - {k: 2, r: 0.874355, r_low: 0.857966, r_high: 0.889096, sigma_c: 2.8822, sigma_c_low: 2.3953, sigma_c_high: 3.33568, cycle_mean_s: 0.649384, cycle_p50_s: 0.640573, cycle_p90_s: 0.66829, cycle_max_s: 1.60504, dropped_fraction: 0.0116347, trials: 1743, hist_min_col: -4, hist: [3, 3, 3, 75, 1389, 49, 1, 1]}
      - {k: 3, r: 0.874928, r_low: 0.858569, r_high: 0.889639, sigma_c: 1.82307, sigma_c_low: 1.43605, sigma_c_high: 2.23668, cycle_mean_s: 0.647678, cycle_p50_s: 0.63781, cycle_p90_s: 0.66616, cycle_max_s: 1.70052, dropped_fraction: 0.0144165, trials: 1743, hist_min_col: -4, hist: [1, 0, 3, 19, 1468, 32, 2]}
      - {k: 4, r: 0.878944, r_low: 0.862791, r_high: 0.893431, sigma_c: 2.09665, sigma_c_low: 1.46762, sigma_c_high: 2.74483, cycle_mean_s: 0.647263, cycle_p50_s: 0.636671, cycle_p90_s: 0.664055, cycle_max_s: 1.70979, dropped_fraction: 0.0178389, trials: 1743, hist_min_col: -6, hist: [1, 0, 0, 1, 3, 15, 1486, 23, 3]}
      - {k: 5, r: 0.879518, r_low: 0.863395, r_high: 0.893972, sigma_c: 2.22917, sigma_c_low: 1.28904, sigma_c_high: 3.33233, cycle_mean_s: 0.645546, cycle_p50_s: 0.636147, cycle_p90_s: 0.661291, cycle_max_s: 1.72543, dropped_fraction: 0.0158451, trials: 1743, hist_min_col: -2, hist: [4, 19, 1490, 19, 0, 0, 0, 0, 0, 0, 1]}
  - task: vergence
    policy: theta-m
    condition: ""
    serving: false
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0.882143, r_low: 0.865845, r_high: 0.896697, sigma_c: 2.18035, sigma_c_low: 1.3877, sigma_c_high: 3.0357, cycle_mean_s: 0.657742, cycle_p50_s: 0.655925, cycle_p90_s: 0.674341, cycle_max_s: 1.09072, dropped_fraction: 0, trials: 1680, hist_min_col: -7, hist: [1, 0, 0, 0, 0, 1, 21, 1429, 29, 0, 0, 1]}
      - {k: 2, r: 0.874074, r_low: 0.85773, r_high: 0.888784, sigma_c: 1.54403, sigma_c_low: 0.960594, sigma_c_high: 2.25778, cycle_mean_s: 0.650974, cycle_p50_s: 0.6397, cycle_p90_s: 0.670437, cycle_max_s: 1.77181, dropped_fraction: 0.009538, trials: 1755, hist_min_col: -1, hist: [13, 1504, 16, 0, 0, 0, 0, 1]}
      - {k: 3, r: 0.885698, r_low: 0.87006, r_high: 0.899671, sigma_c: 2.53107, sigma_c_low: 1.27533, sigma_c_high: 3.69441, cycle_mean_s: 0.650067, cycle_p50_s: 0.637721, cycle_p90_s: 0.667788, cycle_max_s: 1.84969, dropped_fraction: 0.0171192, trials: 1776, hist_min_col: -1, hist: [21, 1524, 23, 3, 0, 0, 0, 0, 1, 1]}
      - {k: 4, r: 0.882659, r_low: 0.866639, r_high: 0.896983, sigma_c: 1.46671, sigma_c_low: 1.27804, sigma_c_high: 1.65946, cycle_mean_s: 0.648061, cycle_p50_s: 0.636226, cycle_p90_s: 0.665582, cycle_max_s: 1.85316, dropped_fraction: 0.0190694, trials: 1730, hist_min_col: -2, hist: [3, 21, 1477, 26]}
      - {k: 5, r: 0.875986, r_low: 0.859831, r_high: 0.890517, sigma_c: 2.28144, sigma_c_low: 1.27231, sigma_c_high: 3.08969, cycle_mean_s: 0.648221, cycle_p50_s: 0.635633, cycle_p90_s: 0.664503, cycle_max_s: 1.90975, dropped_fraction: 0.0194805, trials: 1774, hist_min_col: -4, hist: [1, 0, 1, 21, 1508, 20, 1, 0, 0, 0, 2]}
  - task: vergence
    policy: theta-s
    condition: ""
    serving: false
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0.879762, r_low: 0.863336, r_high: 0.894455, sigma_c: 1.69318, sigma_c_low: 1.57947, sigma_c_high: 1.83044, cycle_mean_s: 0.654741, cycle_p50_s: 0.652994, cycle_p90_s: 0.672946, cycle_max_s: 1.36722, dropped_fraction: 0, trials: 1680, hist_min_col: -2, hist: [1, 35, 1419, 23]}
      - {k: 2, r: 0.872934, r_low: 0.856534, r_high: 0.887706, sigma_c: 2.00885, sigma_c_low: 0.986988, sigma_c_high: 3.12364, cycle_mean_s: 0.648768, cycle_p50_s: 0.638623, cycle_p90_s: 0.669351, cycle_max_s: 1.77276, dropped_fraction: 0.0103919, trials: 1755, hist_min_col: -1, hist: [14, 1498, 19, 0, 0, 0, 0, 0, 0, 1]}
      - {k: 3, r: 0.883446, r_low: 0.867687, r_high: 0.897549, sigma_c: 1.78728, sigma_c_low: 1.15224, sigma_c_high: 2.46969, cycle_mean_s: 0.649824, cycle_p50_s: 0.637751, cycle_p90_s: 0.66746, cycle_max_s: 1.91701, dropped_fraction: 0.0185583, trials: 1776, hist_min_col: -1, hist: [21, 1523, 22, 1, 1, 0, 0, 1]}
      - {k: 4, r: 0.878613, r_low: 0.862379, r_high: 0.893169, sigma_c: 1.81838, sigma_c_low: 1.02177, sigma_c_high: 2.74478, cycle_mean_s: 0.648293, cycle_p50_s: 0.636134, cycle_p90_s: 0.665947, cycle_max_s: 1.9107, dropped_fraction: 0.0169903, trials: 1730, hist_min_col: -2, hist: [1, 11, 1492, 14, 1, 0, 0, 0, 0, 1]}
      - {k: 5, r: 0.872604, r_low: 0.85628, r_high: 0.887319, sigma_c: 1.21716, sigma_c_low: 1.06944, sigma_c_high: 1.36051, cycle_mean_s: 0.649876, cycle_p50_s: 0.636144, cycle_p90_s: 0.663815, cycle_max_s: 1.8411, dropped_fraction: 0.0231498, trials: 1774, hist_min_col: -1, hist: [22, 1505, 21]}
  - task: vergence
    policy: pd
    condition: ""
    serving: false
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0.879762, r_low: 0.863336, r_high: 0.894455, sigma_c: 1.64794, sigma_c_low: 1.48238, sigma_c_high: 1.8025, cycle_mean_s: 0.656224, cycle_p50_s: 0.654676, cycle_p90_s: 0.673718, cycle_max_s: 1.19776, dropped_fraction: 0, trials: 1680, hist_min_col: -2, hist: [2, 30, 1420, 26]}
      - {k: 2, r: 0.874644, r_low: 0.858329, r_high: 0.889322, sigma_c: 1.7972, sigma_c_low: 1.02895, sigma_c_high: 2.61138, cycle_mean_s: 0.651672, cycle_p50_s: 0.639587, cycle_p90_s: 0.670098, cycle_max_s: 1.86763, dropped_fraction: 0.00988024, trials: 1755, hist_min_col: -2, hist: [1, 15, 1502, 15, 1, 0, 0, 0, 0, 1]}
      - {k: 3, r: 0.885698, r_low: 0.87006, r_high: 0.899671, sigma_c: 1.55797, sigma_c_low: 1.21362, sigma_c_high: 1.9962, cycle_mean_s: 0.651112, cycle_p50_s: 0.637766, cycle_p90_s: 0.668042, cycle_max_s: 1.83044, dropped_fraction: 0.0169525, trials: 1776, hist_min_col: -2, hist: [1, 25, 1527, 17, 2, 0, 1]}
      - {k: 4, r: 0.878035, r_low: 0.861771, r_high: 0.892624, sigma_c: 2.30877, sigma_c_low: 1.17625, sigma_c_high: 3.14325, cycle_mean_s: 0.648655, cycle_p50_s: 0.636232, cycle_p90_s: 0.665668, cycle_max_s: 1.87758, dropped_fraction: 0.0186618, trials: 1730, hist_min_col: -7, hist: [1, 1, 0, 0, 0, 0, 19, 1481, 16, 0, 0, 1]}
      - {k: 5, r: 0.873732, r_low: 0.857463, r_high: 0.888385, sigma_c: 1.27121, sigma_c_low: 1.10115, sigma_c_high: 1.4153, cycle_mean_s: 0.648284, cycle_p50_s: 0.635757, cycle_p90_s: 0.663956, cycle_max_s: 1.8944, dropped_fraction: 0.0203644, trials: 1774, hist_min_col: -1, hist: [22, 1500, 28]}
  - task: vergence
    policy: specialised
    condition: pbin=0,nb=1
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 1, r_low: 0.831816, r_high: 1, sigma_c: 0.526159, sigma_c_low: 0.245129, sigma_c_high: 0.742683, cycle_mean_s: 0.632883, cycle_p50_s: 0.632424, cycle_p90_s: 0.643879, cycle_max_s: 0.647179, dropped_fraction: 0, trials: 19, hist_min_col: 0, hist: [19]}
      - {k: 2, r: 1, r_low: 0.866804, r_high: 1, sigma_c: 2.08849, sigma_c_low: 0.337002, sigma_c_high: 3.35605, cycle_mean_s: 0.64873, cycle_p50_s: 0.63095, cycle_p90_s: 0.644916, cycle_max_s: 1.47573, dropped_fraction: 0, trials: 25, hist_min_col: -1, hist: [1, 24]}
      - {k: 3, r: 1, r_low: 0.871267, r_high: 1, sigma_c: 1.35069, sigma_c_low: 0.66675, sigma_c_high: 1.93184, cycle_mean_s: 0.64134, cycle_p50_s: 0.635489, cycle_p90_s: 0.647692, cycle_max_s: 1.12583, dropped_fraction: 0.0128205, trials: 26, hist_min_col: -1, hist: [1, 25]}
      - {k: 4, r: 1, r_low: 0.856879, r_high: 1, sigma_c: 0.973504, sigma_c_low: 0.42329, sigma_c_high: 1.41675, cycle_mean_s: 0.634685, cycle_p50_s: 0.635371, cycle_p90_s: 0.644484, cycle_max_s: 0.667447, dropped_fraction: 0, trials: 23, hist_min_col: 0, hist: [23]}
      - {k: 5, r: 1, r_low: 0.898482, r_high: 1, sigma_c: 1.93747, sigma_c_low: 0.46825, sigma_c_high: 2.8799, cycle_mean_s: 0.647826, cycle_p50_s: 0.63362, cycle_p90_s: 0.647166, cycle_max_s: 1.49867, dropped_fraction: 0.0352941, trials: 34, hist_min_col: -1, hist: [1, 32, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=1,nb=1
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 1, r_low: 0.824115, r_high: 1, sigma_c: 1.55751, sigma_c_low: 0.68973, sigma_c_high: 2.03413, cycle_mean_s: 0.674911, cycle_p50_s: 0.635131, cycle_p90_s: 0.648167, cycle_max_s: 1.36996, dropped_fraction: 0, trials: 18, hist_min_col: 0, hist: [16, 2]}
      - {k: 2, r: 0.961538, r_low: 0.811068, r_high: 0.993178, sigma_c: 0.954499, sigma_c_low: 0.509417, sigma_c_high: 1.32292, cycle_mean_s: 0.648094, cycle_p50_s: 0.633677, cycle_p90_s: 0.647987, cycle_max_s: 0.964531, dropped_fraction: 0.0384615, trials: 26, hist_min_col: 0, hist: [25]}
      - {k: 3, r: 1, r_low: 0.862019, r_high: 1, sigma_c: 0.857112, sigma_c_low: 0.384206, sigma_c_high: 1.16473, cycle_mean_s: 0.656071, cycle_p50_s: 0.636739, cycle_p90_s: 0.648891, cycle_max_s: 1.43459, dropped_fraction: 0.0277778, trials: 24, hist_min_col: 0, hist: [24]}
      - {k: 4, r: 0.928571, r_low: 0.685307, r_high: 0.987278, sigma_c: 1.62876, sigma_c_low: 0.215282, sigma_c_high: 2.57969, cycle_mean_s: 0.641655, cycle_p50_s: 0.633073, cycle_p90_s: 0.645981, cycle_max_s: 0.939266, dropped_fraction: 0.0178571, trials: 14, hist_min_col: -1, hist: [1, 12]}
      - {k: 5, r: 1, r_low: 0.895727, r_high: 1, sigma_c: 1.55873, sigma_c_low: 0.95847, sigma_c_high: 2.09022, cycle_mean_s: 0.637453, cycle_p50_s: 0.63387, cycle_p90_s: 0.645081, cycle_max_s: 0.945303, dropped_fraction: 0.0121212, trials: 33, hist_min_col: -1, hist: [2, 30, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=10,nb=0
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0, r_low: 0, r_high: 0.094061, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.647116, cycle_p50_s: 0.643861, cycle_p90_s: 0.664671, cycle_max_s: 0.673069, dropped_fraction: 0, trials: 37, hist_min_col: 0, hist: [0]}
      - {k: 2, r: 0.0408163, r_low: 0.0112654, r_high: 0.137133, sigma_c: 5.17804, sigma_c_low: 0, sigma_c_high: 5.17804, cycle_mean_s: 0.658556, cycle_p50_s: 0.654502, cycle_p90_s: 0.674171, cycle_max_s: 0.937777, dropped_fraction: 0, trials: 49, hist_min_col: -2, hist: [1, 1, 0]}
      - {k: 3, r: 0, r_low: 0, r_high: 0.0964218, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.646452, cycle_p50_s: 0.637362, cycle_p90_s: 0.66499, cycle_max_s: 1.05035, dropped_fraction: 0.0103093, trials: 36, hist_min_col: 0, hist: [0]}
      - {k: 4, r: 0.0454545, r_low: 0.0125548, r_high: 0.151353, sigma_c: 0.172041, sigma_c_low: 0, sigma_c_high: 0.172041, cycle_mean_s: 0.643853, cycle_p50_s: 0.636025, cycle_p90_s: 0.661142, cycle_max_s: 1.00233, dropped_fraction: 0.00645161, trials: 44, hist_min_col: 0, hist: [2]}
      - {k: 5, r: 0.0512821, r_low: 0.0141777, r_high: 0.168859, sigma_c: 0.611175, sigma_c_low: 0, sigma_c_high: 0.611175, cycle_mean_s: 0.64605, cycle_p50_s: 0.637983, cycle_p90_s: 0.663288, cycle_max_s: 1.13414, dropped_fraction: 0.0184049, trials: 39, hist_min_col: 0, hist: [2]}
  - task: vergence
    policy: specialised
    condition: pbin=10,nb=1
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 1, r_low: 0.982202, r_high: 1, sigma_c: 9.53177, sigma_c_low: 8.50873, sigma_c_high: 10.5568, cycle_mean_s: 0.671663, cycle_p50_s: 0.666007, cycle_p90_s: 0.678596, cycle_max_s: 0.964076, dropped_fraction: 0, trials: 212, hist_min_col: -3, hist: [1, 99, 74, 0, 20, 17, 1]}
      - {k: 2, r: 1, r_low: 0.979549, r_high: 1, sigma_c: 4.5165, sigma_c_low: 3.00463, sigma_c_high: 6.27053, cycle_mean_s: 0.66301, cycle_p50_s: 0.656983, cycle_p90_s: 0.676216, cycle_max_s: 0.992998, dropped_fraction: 0.0217391, trials: 184, hist_min_col: -2, hist: [4, 43, 130, 6, 0, 0, 0, 1]}
      - {k: 3, r: 0.994845, r_low: 0.971384, r_high: 0.99909, sigma_c: 2.23845, sigma_c_low: 1.7028, sigma_c_high: 2.84647, cycle_mean_s: 0.653997, cycle_p50_s: 0.647999, cycle_p90_s: 0.672003, cycle_max_s: 1.23311, dropped_fraction: 0.0171821, trials: 194, hist_min_col: -2, hist: [1, 8, 173, 10, 1]}
      - {k: 4, r: 0.994253, r_low: 0.968168, r_high: 0.998985, sigma_c: 1.05563, sigma_c_low: 0.818983, sigma_c_high: 1.30127, cycle_mean_s: 0.649076, cycle_p50_s: 0.639892, cycle_p90_s: 0.669189, cycle_max_s: 1.44457, dropped_fraction: 0.0100719, trials: 174, hist_min_col: -1, hist: [1, 171, 1]}
      - {k: 5, r: 1, r_low: 0.980582, r_high: 1, sigma_c: 1.28438, sigma_c_low: 0.928857, sigma_c_high: 1.54539, cycle_mean_s: 0.651487, cycle_p50_s: 0.638439, cycle_p90_s: 0.668706, cycle_max_s: 1.50739, dropped_fraction: 0.0226804, trials: 194, hist_min_col: -1, hist: [5, 187, 2]}
  - task: vergence
    policy: specialised
    condition: pbin=11,nb=0
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0, r_low: 0, r_high: 0.0964218, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.638742, cycle_p50_s: 0.632675, cycle_p90_s: 0.65048, cycle_max_s: 0.76835, dropped_fraction: 0, trials: 36, hist_min_col: 0, hist: [0]}
      - {k: 2, r: 0.0357143, r_low: 0.00633236, r_high: 0.177126, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.650214, cycle_p50_s: 0.63961, cycle_p90_s: 0.662283, cycle_max_s: 0.921055, dropped_fraction: 0.0185185, trials: 28, hist_min_col: 0, hist: [0, 1]}
      - {k: 3, r: 0.0263158, r_low: 0.00466047, r_high: 0.134952, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.647482, cycle_p50_s: 0.637527, cycle_p90_s: 0.666151, cycle_max_s: 0.991229, dropped_fraction: 0.0183486, trials: 38, hist_min_col: -6, hist: [1, 0, 0, 0, 0, 0, 0]}
      - {k: 4, r: 0.0227273, r_low: 0.00402315, r_high: 0.11808, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.650217, cycle_p50_s: 0.640313, cycle_p90_s: 0.665523, cycle_max_s: 1.11272, dropped_fraction: 0.0292398, trials: 44, hist_min_col: -6, hist: [1, 0, 0, 0, 0, 0, 0]}
      - {k: 5, r: 0, r_low: 6.93889e-18, r_high: 0.0755602, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.650436, cycle_p50_s: 0.637842, cycle_p90_s: 0.663246, cycle_max_s: 1.49883, dropped_fraction: 0.0295567, trials: 47, hist_min_col: 0, hist: [0]}
  - task: vergence
    policy: specialised
    condition: pbin=2,nb=1
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 1, r_low: 0.898482, r_high: 1, sigma_c: 1.92017, sigma_c_low: 0.620704, sigma_c_high: 3.38165, cycle_mean_s: 0.636524, cycle_p50_s: 0.635102, cycle_p90_s: 0.648591, cycle_max_s: 0.660228, dropped_fraction: 0, trials: 34, hist_min_col: -1, hist: [1, 33]}
      - {k: 2, r: 1, r_low: 0.898482, r_high: 1, sigma_c: 0.411189, sigma_c_low: 0.271512, sigma_c_high: 0.534482, cycle_mean_s: 0.645383, cycle_p50_s: 0.635683, cycle_p90_s: 0.644968, cycle_max_s: 1.32748, dropped_fraction: 0, trials: 34, hist_min_col: 0, hist: [34]}
      - {k: 3, r: 1, r_low: 0.912375, r_high: 1, sigma_c: 1.2685, sigma_c_low: 0.78745, sigma_c_high: 1.71124, cycle_mean_s: 0.635425, cycle_p50_s: 0.633998, cycle_p90_s: 0.645503, cycle_max_s: 0.828594, dropped_fraction: 0.00833333, trials: 40, hist_min_col: -1, hist: [1, 39]}
      - {k: 4, r: 1, r_low: 0.901096, r_high: 1, sigma_c: 1.80553, sigma_c_low: 0.884768, sigma_c_high: 2.53769, cycle_mean_s: 0.654742, cycle_p50_s: 0.635969, cycle_p90_s: 0.649523, cycle_max_s: 1.60006, dropped_fraction: 0.028777, trials: 35, hist_min_col: -1, hist: [1, 32, 2]}
      - {k: 5, r: 1, r_low: 0.91433, r_high: 1, sigma_c: 1.82873, sigma_c_low: 0.597205, sigma_c_high: 2.93083, cycle_mean_s: 0.645083, cycle_p50_s: 0.633227, cycle_p90_s: 0.646901, cycle_max_s: 1.4643, dropped_fraction: 0.0341463, trials: 41, hist_min_col: 0, hist: [40, 1]}
  - task: vergence
    policy: specialised
    condition: pbin=3,nb=1
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 1, r_low: 0.929951, r_high: 1, sigma_c: 2.16541, sigma_c_low: 1.55261, sigma_c_high: 2.6855, cycle_mean_s: 0.657993, cycle_p50_s: 0.634168, cycle_p90_s: 0.649815, cycle_max_s: 1.09661, dropped_fraction: 0, trials: 51, hist_min_col: -1, hist: [1, 47, 3]}
      - {k: 2, r: 1, r_low: 0.934713, r_high: 1, sigma_c: 1.66683, sigma_c_low: 0.765806, sigma_c_high: 2.3666, cycle_mean_s: 0.643192, cycle_p50_s: 0.634296, cycle_p90_s: 0.646235, cycle_max_s: 1.17999, dropped_fraction: 0.00909091, trials: 55, hist_min_col: -1, hist: [2, 53]}
      - {k: 3, r: 0.979167, r_low: 0.891005, r_high: 0.996313, sigma_c: 1.47325, sigma_c_low: 0.82788, sigma_c_high: 2.06074, cycle_mean_s: 0.640285, cycle_p50_s: 0.634047, cycle_p90_s: 0.646298, cycle_max_s: 1.00574, dropped_fraction: 0.0138889, trials: 48, hist_min_col: 0, hist: [46, 1]}
      - {k: 4, r: 1, r_low: 0.95248, r_high: 1, sigma_c: 0.959478, sigma_c_low: 0.644543, sigma_c_high: 1.24401, cycle_mean_s: 0.643193, cycle_p50_s: 0.63442, cycle_p90_s: 0.648893, cycle_max_s: 1.36968, dropped_fraction: 0.0194805, trials: 77, hist_min_col: 0, hist: [76, 1]}
      - {k: 5, r: 1, r_low: 0.931205, r_high: 1, sigma_c: 0.693448, sigma_c_low: 0.476001, sigma_c_high: 0.899174, cycle_mean_s: 0.638592, cycle_p50_s: 0.635123, cycle_p90_s: 0.646186, cycle_max_s: 1.00033, dropped_fraction: 0.0153846, trials: 52, hist_min_col: 0, hist: [52]}
  - task: vergence
    policy: specialised
    condition: pbin=4,nb=1
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 1, r_low: 0.949347, r_high: 1, sigma_c: 1.47353, sigma_c_low: 1.03856, sigma_c_high: 1.81499, cycle_mean_s: 0.638825, cycle_p50_s: 0.636352, cycle_p90_s: 0.653221, cycle_max_s: 0.769998, dropped_fraction: 0, trials: 72, hist_min_col: -1, hist: [2, 69, 1]}
      - {k: 2, r: 1, r_low: 0.951274, r_high: 1, sigma_c: 0.976365, sigma_c_low: 0.585716, sigma_c_high: 1.34425, cycle_mean_s: 0.640367, cycle_p50_s: 0.634088, cycle_p90_s: 0.648561, cycle_max_s: 1.0337, dropped_fraction: 0.0133333, trials: 75, hist_min_col: 0, hist: [74, 1]}
      - {k: 3, r: 1, r_low: 0.950648, r_high: 1, sigma_c: 1.53933, sigma_c_low: 0.882978, sigma_c_high: 2.07309, cycle_mean_s: 0.651998, cycle_p50_s: 0.633117, cycle_p90_s: 0.649493, cycle_max_s: 1.6998, dropped_fraction: 0.018018, trials: 74, hist_min_col: -1, hist: [1, 71, 2]}
      - {k: 4, r: 1, r_low: 0.949347, r_high: 1, sigma_c: 0.744099, sigma_c_low: 0.531866, sigma_c_high: 0.94643, cycle_mean_s: 0.642666, cycle_p50_s: 0.634016, cycle_p90_s: 0.649009, cycle_max_s: 1.27435, dropped_fraction: 0.0243056, trials: 72, hist_min_col: 0, hist: [72]}
      - {k: 5, r: 1, r_low: 0.939826, r_high: 1, sigma_c: 1.61191, sigma_c_low: 0.566069, sigma_c_high: 2.3798, cycle_mean_s: 0.640751, cycle_p50_s: 0.634088, cycle_p90_s: 0.644486, cycle_max_s: 1.46776, dropped_fraction: 0.01, trials: 60, hist_min_col: 0, hist: [58, 2]}
  - task: vergence
    policy: specialised
    condition: pbin=5,nb=0
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0.0909091, r_low: 0.0162318, r_high: 0.377365, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.632443, cycle_p50_s: 0.630574, cycle_p90_s: 0.644591, cycle_max_s: 0.646337, dropped_fraction: 0, trials: 11, hist_min_col: -1, hist: [1, 0]}
      - {k: 2, r: 0.0714286, r_low: 0.0127219, r_high: 0.314693, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.669491, cycle_p50_s: 0.657648, cycle_p90_s: 0.673798, cycle_max_s: 1.03925, dropped_fraction: 0, trials: 14, hist_min_col: 0, hist: [0, 1]}
      - {k: 3, r: 0.0714286, r_low: 0.0127219, r_high: 0.314693, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.650657, cycle_p50_s: 0.637733, cycle_p90_s: 0.669898, cycle_max_s: 0.900198, dropped_fraction: 0, trials: 14, hist_min_col: 0, hist: [1]}
      - {k: 4, r: 0.0769231, r_low: 0.0137101, r_high: 0.333145, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.644464, cycle_p50_s: 0.635152, cycle_p90_s: 0.661608, cycle_max_s: 0.967738, dropped_fraction: 0, trials: 13, hist_min_col: 0, hist: [1]}
      - {k: 5, r: 0.0526316, r_low: 0.00935175, r_high: 0.246392, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.642529, cycle_p50_s: 0.634049, cycle_p90_s: 0.659096, cycle_max_s: 0.94643, dropped_fraction: 0.0253165, trials: 19, hist_min_col: 0, hist: [1]}
  - task: vergence
    policy: specialised
    condition: pbin=5,nb=1
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0.992337, r_low: 0.972495, r_high: 0.997896, sigma_c: 2.55905, sigma_c_low: 2.2969, sigma_c_high: 2.82725, cycle_mean_s: 0.642178, cycle_p50_s: 0.637368, cycle_p90_s: 0.657612, cycle_max_s: 0.965734, dropped_fraction: 0, trials: 261, hist_min_col: -1, hist: [13, 178, 67, 1]}
      - {k: 2, r: 1, r_low: 0.986466, r_high: 1, sigma_c: 1.13256, sigma_c_low: 0.943693, sigma_c_high: 1.32516, cycle_mean_s: 0.644194, cycle_p50_s: 0.635671, cycle_p90_s: 0.656434, cycle_max_s: 1.15704, dropped_fraction: 0.0142857, trials: 280, hist_min_col: -1, hist: [3, 272, 5]}
      - {k: 3, r: 0.989247, r_low: 0.968868, r_high: 0.996337, sigma_c: 1.17876, sigma_c_low: 0.750554, sigma_c_high: 1.58892, cycle_mean_s: 0.642666, cycle_p50_s: 0.635908, cycle_p90_s: 0.658372, cycle_max_s: 1.43687, dropped_fraction: 0.0119474, trials: 279, hist_min_col: -1, hist: [1, 272, 3]}
      - {k: 4, r: 1, r_low: 0.987145, r_high: 1, sigma_c: 0.862467, sigma_c_low: 0.709222, sigma_c_high: 1.01972, cycle_mean_s: 0.643447, cycle_p50_s: 0.6343, cycle_p90_s: 0.648037, cycle_max_s: 1.53762, dropped_fraction: 0.0220339, trials: 295, hist_min_col: -1, hist: [3, 291, 1]}
      - {k: 5, r: 0.996416, r_low: 0.97998, r_high: 0.999367, sigma_c: 0.828688, sigma_c_low: 0.617831, sigma_c_high: 1.03618, cycle_mean_s: 0.644687, cycle_p50_s: 0.63502, cycle_p90_s: 0.651193, cycle_max_s: 1.58902, dropped_fraction: 0.0143369, trials: 279, hist_min_col: -1, hist: [1, 274, 3]}
  - task: vergence
    policy: specialised
    condition: pbin=6,nb=0
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0, r_low: 0, r_high: 0.228102, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.637339, cycle_p50_s: 0.635548, cycle_p90_s: 0.657621, cycle_max_s: 0.662451, dropped_fraction: 0, trials: 13, hist_min_col: 0, hist: [0]}
      - {k: 2, r: 0, r_low: 0, r_high: 0.193613, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.639085, cycle_p50_s: 0.634169, cycle_p90_s: 0.656981, cycle_max_s: 0.664893, dropped_fraction: 0, trials: 16, hist_min_col: 0, hist: [0]}
      - {k: 3, r: 0, r_low: 0, r_high: 0.27754, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.638699, cycle_p50_s: 0.635351, cycle_p90_s: 0.661221, cycle_max_s: 0.66796, dropped_fraction: 0, trials: 10, hist_min_col: 0, hist: [0]}
      - {k: 4, r: 0.0666667, r_low: 0.0118666, r_high: 0.298171, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.647763, cycle_p50_s: 0.638798, cycle_p90_s: 0.668624, cycle_max_s: 0.937132, dropped_fraction: 0.0338983, trials: 15, hist_min_col: 0, hist: [1]}
      - {k: 5, r: 0.0625, r_low: 0.0111191, r_high: 0.283293, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.645991, cycle_p50_s: 0.642999, cycle_p90_s: 0.669131, cycle_max_s: 0.682765, dropped_fraction: 0, trials: 16, hist_min_col: 0, hist: [1]}
  - task: vergence
    policy: specialised
    condition: pbin=6,nb=1
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 1, r_low: 0.983213, r_high: 1, sigma_c: 1.75012, sigma_c_low: 1.54544, sigma_c_high: 1.97432, cycle_mean_s: 0.649095, cycle_p50_s: 0.64152, cycle_p90_s: 0.667726, cycle_max_s: 0.982893, dropped_fraction: 0, trials: 225, hist_min_col: -1, hist: [5, 214, 6]}
      - {k: 2, r: 0.991837, r_low: 0.970729, r_high: 0.997759, sigma_c: 1.25559, sigma_c_low: 0.873077, sigma_c_high: 1.63438, cycle_mean_s: 0.647651, cycle_p50_s: 0.637199, cycle_p90_s: 0.661894, cycle_max_s: 1.13223, dropped_fraction: 0.0163265, trials: 245, hist_min_col: -1, hist: [3, 238, 2]}
      - {k: 3, r: 0.991935, r_low: 0.971077, r_high: 0.997786, sigma_c: 1.16589, sigma_c_low: 0.802065, sigma_c_high: 1.56539, cycle_mean_s: 0.646312, cycle_p50_s: 0.635733, cycle_p90_s: 0.657476, cycle_max_s: 1.33791, dropped_fraction: 0.0201613, trials: 248, hist_min_col: -1, hist: [2, 240, 4]}
      - {k: 4, r: 0.995798, r_low: 0.976587, r_high: 0.999258, sigma_c: 1.13495, sigma_c_low: 0.785517, sigma_c_high: 1.45245, cycle_mean_s: 0.643563, cycle_p50_s: 0.635824, cycle_p90_s: 0.653091, cycle_max_s: 1.54653, dropped_fraction: 0.0157563, trials: 238, hist_min_col: -1, hist: [4, 231, 2]}
      - {k: 5, r: 0.996063, r_low: 0.97804, r_high: 0.999305, sigma_c: 1.11737, sigma_c_low: 0.846593, sigma_c_high: 1.35204, cycle_mean_s: 0.649341, cycle_p50_s: 0.634634, cycle_p90_s: 0.652409, cycle_max_s: 1.68908, dropped_fraction: 0.0244094, trials: 254, hist_min_col: -1, hist: [4, 246, 3]}
  - task: vergence
    policy: specialised
    condition: pbin=7,nb=0
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0.0714286, r_low: 0.0127219, r_high: 0.314693, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.660941, cycle_p50_s: 0.638634, cycle_p90_s: 0.650797, cycle_max_s: 0.973765, dropped_fraction: 0, trials: 14, hist_min_col: 0, hist: [0, 0, 1]}
      - {k: 2, r: 0.0588235, r_low: 0.0104601, r_high: 0.269825, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.644823, cycle_p50_s: 0.634647, cycle_p90_s: 0.661422, cycle_max_s: 0.868334, dropped_fraction: 0, trials: 17, hist_min_col: 0, hist: [1]}
      - {k: 3, r: 0.0588235, r_low: 0.0104601, r_high: 0.269825, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.652726, cycle_p50_s: 0.641905, cycle_p90_s: 0.676499, cycle_max_s: 0.867715, dropped_fraction: 0.0465116, trials: 17, hist_min_col: 0, hist: [1]}
      - {k: 4, r: 0, r_low: 0, r_high: 0.228102, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.64466, cycle_p50_s: 0.638556, cycle_p90_s: 0.66615, cycle_max_s: 0.702038, dropped_fraction: 0, trials: 13, hist_min_col: 0, hist: [0]}
      - {k: 5, r: 0.117647, r_low: 0.0328791, r_high: 0.343368, sigma_c: 0.644751, sigma_c_low: 0, sigma_c_high: 0.644751, cycle_mean_s: 0.646729, cycle_p50_s: 0.638258, cycle_p90_s: 0.668578, cycle_max_s: 0.86017, dropped_fraction: 0.0365854, trials: 17, hist_min_col: 0, hist: [2]}
  - task: vergence
    policy: specialised
    condition: pbin=7,nb=1
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0.994792, r_low: 0.971092, r_high: 0.99908, sigma_c: 5.75392, sigma_c_low: 5.50153, sigma_c_high: 5.96403, cycle_mean_s: 0.652498, cycle_p50_s: 0.642365, cycle_p90_s: 0.667132, cycle_max_s: 0.970807, dropped_fraction: 0, trials: 192, hist_min_col: -1, hist: [81, 26, 83, 1]}
      - {k: 2, r: 0.995146, r_low: 0.973019, r_high: 0.999143, sigma_c: 1.61665, sigma_c_low: 1.34231, sigma_c_high: 1.94112, cycle_mean_s: 0.646661, cycle_p50_s: 0.638436, cycle_p90_s: 0.664843, cycle_max_s: 0.966803, dropped_fraction: 0.00973236, trials: 206, hist_min_col: -1, hist: [6, 198, 1]}
      - {k: 3, r: 0.995283, r_low: 0.973769, r_high: 0.999167, sigma_c: 1.64078, sigma_c_low: 1.01343, sigma_c_high: 2.18803, cycle_mean_s: 0.648402, cycle_p50_s: 0.63611, cycle_p90_s: 0.661513, cycle_max_s: 1.7078, dropped_fraction: 0.0157233, trials: 212, hist_min_col: -1, hist: [3, 205, 2, 1]}
      - {k: 4, r: 1, r_low: 0.978399, r_high: 1, sigma_c: 1.32899, sigma_c_low: 0.822019, sigma_c_high: 1.71877, cycle_mean_s: 0.645711, cycle_p50_s: 0.636177, cycle_p90_s: 0.658739, cycle_max_s: 1.61321, dropped_fraction: 0.0158046, trials: 174, hist_min_col: -1, hist: [1, 170, 3]}
      - {k: 5, r: 0.989848, r_low: 0.963745, r_high: 0.997212, sigma_c: 0.991163, sigma_c_low: 0.758829, sigma_c_high: 1.1819, cycle_mean_s: 0.643249, cycle_p50_s: 0.634997, cycle_p90_s: 0.651381, cycle_max_s: 1.60518, dropped_fraction: 0.0152284, trials: 197, hist_min_col: -1, hist: [3, 190, 2]}
  - task: vergence
    policy: specialised
    condition: pbin=8,nb=0
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0, r_low: 0, r_high: 0.154644, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.647039, cycle_p50_s: 0.64611, cycle_p90_s: 0.669774, cycle_max_s: 0.679009, dropped_fraction: 0, trials: 21, hist_min_col: 0, hist: [0]}
      - {k: 2, r: 0.0333333, r_low: 0.00590844, r_high: 0.166708, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.648536, cycle_p50_s: 0.636324, cycle_p90_s: 0.66227, cycle_max_s: 1.00591, dropped_fraction: 0.0169492, trials: 30, hist_min_col: -1, hist: [1, 0]}
      - {k: 3, r: 0.0588235, r_low: 0.0104601, r_high: 0.269825, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.63705, cycle_p50_s: 0.633482, cycle_p90_s: 0.658872, cycle_max_s: 0.670448, dropped_fraction: 0, trials: 17, hist_min_col: 0, hist: [0, 1]}
      - {k: 4, r: 0, r_low: 0, r_high: 0.215317, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.638164, cycle_p50_s: 0.636592, cycle_p90_s: 0.655164, cycle_max_s: 0.673401, dropped_fraction: 0, trials: 14, hist_min_col: 0, hist: [0]}
      - {k: 5, r: 0.0357143, r_low: 0.00633236, r_high: 0.177126, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.641735, cycle_p50_s: 0.636244, cycle_p90_s: 0.661163, cycle_max_s: 0.934518, dropped_fraction: 0.00900901, trials: 28, hist_min_col: 0, hist: [1]}
  - task: vergence
    policy: specialised
    condition: pbin=8,nb=1
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0.99435, r_low: 0.968696, r_high: 0.999002, sigma_c: 5.38969, sigma_c_low: 5.00535, sigma_c_high: 5.71869, cycle_mean_s: 0.670461, cycle_p50_s: 0.665525, cycle_p90_s: 0.676058, cycle_max_s: 1.00101, dropped_fraction: 0, trials: 177, hist_min_col: -1, hist: [44, 51, 81]}
      - {k: 2, r: 0.98995, r_low: 0.964102, r_high: 0.99724, sigma_c: 2.33964, sigma_c_low: 2.01255, sigma_c_high: 2.64232, cycle_mean_s: 0.654716, cycle_p50_s: 0.652013, cycle_p90_s: 0.675801, cycle_max_s: 1.02653, dropped_fraction: 0.0125628, trials: 199, hist_min_col: -1, hist: [10, 179, 8]}
      - {k: 3, r: 1, r_low: 0.982119, r_high: 1, sigma_c: 1.46933, sigma_c_low: 1.14245, sigma_c_high: 1.79322, cycle_mean_s: 0.64975, cycle_p50_s: 0.641337, cycle_p90_s: 0.672178, cycle_max_s: 1.08321, dropped_fraction: 0.0157978, trials: 211, hist_min_col: -1, hist: [5, 203, 3]}
      - {k: 4, r: 0.989744, r_low: 0.963381, r_high: 0.997183, sigma_c: 1.37687, sigma_c_low: 0.964651, sigma_c_high: 1.77109, cycle_mean_s: 0.650953, cycle_p50_s: 0.639658, cycle_p90_s: 0.669237, cycle_max_s: 1.4785, dropped_fraction: 0.0166667, trials: 195, hist_min_col: -1, hist: [3, 188, 2]}
      - {k: 5, r: 0.994681, r_low: 0.970489, r_high: 0.99906, sigma_c: 1.40032, sigma_c_low: 0.920387, sigma_c_high: 1.96188, cycle_mean_s: 0.649541, cycle_p50_s: 0.637034, cycle_p90_s: 0.667229, cycle_max_s: 1.6738, dropped_fraction: 0.0159574, trials: 188, hist_min_col: -2, hist: [1, 1, 183, 2]}
  - task: vergence
    policy: specialised
    condition: pbin=9,nb=0
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0.04, r_low: 0.00709605, r_high: 0.195445, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.637394, cycle_p50_s: 0.634319, cycle_p90_s: 0.652093, cycle_max_s: 0.66733, dropped_fraction: 0, trials: 25, hist_min_col: 0, hist: [0, 0, 0, 1]}
      - {k: 2, r: 0.04, r_low: 0.00709605, r_high: 0.195445, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.641355, cycle_p50_s: 0.636098, cycle_p90_s: 0.661971, cycle_max_s: 0.758528, dropped_fraction: 0.0204082, trials: 25, hist_min_col: -1, hist: [1, 0]}
      - {k: 3, r: 0.0526316, r_low: 0.00935175, r_high: 0.246392, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.664374, cycle_p50_s: 0.636349, cycle_p90_s: 0.672774, cycle_max_s: 1.33979, dropped_fraction: 0.0204082, trials: 19, hist_min_col: 0, hist: [1]}
      - {k: 4, r: 0.0344828, r_low: 0.00611306, r_high: 0.171759, sigma_c: 0, sigma_c_low: 0, sigma_c_high: 0, cycle_mean_s: 0.66197, cycle_p50_s: 0.638023, cycle_p90_s: 0.671141, cycle_max_s: 1.56728, dropped_fraction: 0.0642202, trials: 29, hist_min_col: 0, hist: [1]}
      - {k: 5, r: 0.0625, r_low: 0.0173102, r_high: 0.201475, sigma_c: 0.424134, sigma_c_low: 0, sigma_c_high: 0.424134, cycle_mean_s: 0.648673, cycle_p50_s: 0.640163, cycle_p90_s: 0.670025, cycle_max_s: 0.862838, dropped_fraction: 0.0234375, trials: 32, hist_min_col: 0, hist: [2]}
  - task: vergence
    policy: specialised
    condition: pbin=9,nb=1
    serving: true
    computed_at_unix_s: 1797078680.525
    budgets:
      - {k: 1, r: 0.995349, r_low: 0.974128, r_high: 0.999179, sigma_c: 3.82957, sigma_c_low: 3.46889, sigma_c_high: 4.15434, cycle_mean_s: 0.66724, cycle_p50_s: 0.664841, cycle_p90_s: 0.676821, cycle_max_s: 1.00747, dropped_fraction: 0, trials: 215, hist_min_col: -1, hist: [71, 123, 20]}
      - {k: 2, r: 0.995025, r_low: 0.972361, r_high: 0.999121, sigma_c: 2.0706, sigma_c_low: 1.26642, sigma_c_high: 2.89175, cycle_mean_s: 0.659753, cycle_p50_s: 0.651244, cycle_p90_s: 0.675418, cycle_max_s: 1.52727, dropped_fraction: 0, trials: 201, hist_min_col: -1, hist: [4, 192, 3, 1]}
      - {k: 3, r: 0.995327, r_low: 0.97401, r_high: 0.999175, sigma_c: 1.50423, sigma_c_low: 1.18204, sigma_c_high: 1.76958, cycle_mean_s: 0.651482, cycle_p50_s: 0.640765, cycle_p90_s: 0.672245, cycle_max_s: 1.1676, dropped_fraction: 0.0187207, trials: 214, hist_min_col: -1, hist: [6, 203, 4]}
      - {k: 4, r: 0.991111, r_low: 0.968175, r_high: 0.997559, sigma_c: 1.24138, sigma_c_low: 0.937629, sigma_c_high: 1.49967, cycle_mean_s: 0.649907, cycle_p50_s: 0.637875, cycle_p90_s: 0.669206, cycle_max_s: 1.30635, dropped_fraction: 0.02, trials: 225, hist_min_col: -1, hist: [3, 218, 2]}
      - {k: 5, r: 0.995283, r_low: 0.973769, r_high: 0.999167, sigma_c: 1.67955, sigma_c_low: 1.10002, sigma_c_high: 2.27011, cycle_mean_s: 0.648253, cycle_p50_s: 0.636893, cycle_p90_s: 0.668141, cycle_max_s: 1.60747, dropped_fraction: 0.0160377, trials: 212, hist_min_col: -2, hist: [1, 8, 201, 1]}
crc32: 406e2996
