# The closest scenario to the paper's lab conditions (section 4.2: "At the
# beginning of each trial, the stereo head was pointed at a random direction
# in space"; section 4: self-similar, poorly structured and highly
# non-stationary scenes). A head pointed anywhere in a lab sees clutter:
# surfaces at several depths and slants, some occluding others, a wall behind,
# so that the fovea's cells cover several depths; half the trials are the
# clutter class. Real photographs with known depth (the Aloe pair) stand for
# natural structure; the paper's three noise classes keep their default
# shares (35 % hard). The clutter ranges are the default scenario's (a
# room-sized lab, docs/SIMULATOR.md "Clutter"), fixed before any measurement.
# The paper does not state the starting vergence: the default's +-8 deg is kept.
name: paper
description: the paper's lab - clutter-dominated, real depth and the paper's noise classes (35 % hard)
seed: 5
distance_m: [0.3, 6.0]
start_error_deg: [-8, 8]
fixation_spread_deg: 6
drive: {backlash_deg: 0.2, gain_error_sd: 0.03}
sensor_noise_sd: 2.0
textures_per_class: 16
classes:
  - {class: clutter, share: 0.50, photos: [baboon.jpg, fruits.jpg, building.jpg, home.jpg, messi5.jpg, starry_night.jpg, board.jpg, pic1.png],
     wall_distance_m: [2, 6], wall_yaw_deg: [-20, 20], wall_pitch_deg: [-10, 10], wall_size_rel: 2.5,
     surfaces: [2, 6], surface_distance_m: [0.3, 3.0], surface_size_m: [0.1, 0.8], surface_spread_deg: 12,
     surface_yaw_deg: [-60, 60], surface_pitch_deg: [-30, 30], photo_share: 0.5}
  - {class: real_depth, share: 0.15, left: aloeL.jpg, right: aloeR.jpg, disparity: aloeGT.png,
     disparity_scale: 1, photo_focal_px: 1240, window_px: [256, 128]}
  - {class: low_contrast, share: 0.12}
  - {class: periodic, share: 0.12}
  - {class: moving, share: 0.11}
