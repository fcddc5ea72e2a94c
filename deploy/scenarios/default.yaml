# The default scene mix of `verge train` and `verge evaluate` (docs/LEARNING.md).
# Single planes (natural 1/f textures, photographs), scenes with depth
# (clutter: surfaces at several depths and slants before a wall; real_depth:
# the Middlebury Aloe pair with its ground-truth disparity; docs/SIMULATOR.md
# "Scenes with depth"), and 35 % hard scenes (the paper's noise classes:
# poorly textured, self-similar, non-stationary: moving targets move in depth).
# Every scene has sensor noise and a gain/offset difference between the
# cameras. Photographs come from Debian's opencv-doc (tools/setup.sh copies
# them into build/data/textures). The vergence drive has the default
# transmission imperfection (docs/SIMULATOR.md), written out here.
# The clutter generator's ranges are those of a room-sized lab, fixed from
# first principles before any measurement (docs/SIMULATOR.md "Clutter"):
# a wall 2-6 m away, seen up to 20 deg obliquely; 2-6 objects 0.3-3 m away,
# 0.1-0.8 m in size (a book to a monitor), centred within 12 deg of the gaze
# axis (about the half-width of the fovea's coarsest block, 23 deg), turned up
# to 60 deg about the vertical and 30 deg about the horizontal.
name: default
description: single planes, clutter and real depth, with 35 % hard scenes
seed: 1
distance_m: [0.3, 6.0]      # single-plane targets; depth classes: the first surface on the gaze axis
start_error_deg: [-8, 8]
fixation_spread_deg: 6      # the gaze lands up to 6 deg off the target centre (docs/LEARNING.md)
drive: {backlash_deg: 0.2, gain_error_sd: 0.03}
sensor_noise_sd: 2.0
textures_per_class: 16
classes:
  - {class: natural, share: 0.20}
  - {class: photo, share: 0.15, photos: [baboon.jpg, fruits.jpg, building.jpg, home.jpg, messi5.jpg, starry_night.jpg, board.jpg, pic1.png]}
  - {class: clutter, share: 0.20, photos: [baboon.jpg, fruits.jpg, building.jpg, home.jpg, messi5.jpg, starry_night.jpg, board.jpg, pic1.png],
     wall_distance_m: [2, 6], wall_yaw_deg: [-20, 20], wall_pitch_deg: [-10, 10], wall_size_rel: 2.5,
     surfaces: [2, 6], surface_distance_m: [0.3, 3.0], surface_size_m: [0.1, 0.8], surface_spread_deg: 12,
     surface_yaw_deg: [-60, 60], surface_pitch_deg: [-30, 30], photo_share: 0.5}
  - {class: real_depth, share: 0.10, left: aloeL.jpg, right: aloeR.jpg, disparity: aloeGT.png,
     disparity_scale: 1, photo_focal_px: 1240, window_px: [256, 128]}
  - {class: low_contrast, share: 0.12}
  - {class: periodic, share: 0.12}
  - {class: moving, share: 0.11}
