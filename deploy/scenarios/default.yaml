# The default scene mix of `verge train` and `verge evaluate` (docs/LEARNING.md).
# 35 % of the trials are hard (the paper's noise classes: poorly textured,
# self-similar, non-stationary: moving targets move in depth); every scene has
# sensor noise and a gain/offset difference between the cameras. Photographs
# come from Debian's opencv-doc (tools/setup.sh extracts them into
# build/data/textures). The vergence drive has the default transmission
# imperfection (docs/SIMULATOR.md), written out here.
name: default
description: natural 1/f textures and photographs, with 35 % hard scenes
seed: 1
distance_m: [0.3, 6.0]
start_error_deg: [-8, 8]
fixation_spread_deg: 6      # the gaze lands up to 6 deg off the target centre (docs/LEARNING.md)
drive: {backlash_deg: 0.2, gain_error_sd: 0.03}
sensor_noise_sd: 2.0
textures_per_class: 16
classes:
  - {class: natural, share: 0.40}
  - {class: photo, share: 0.25, photos: [baboon.jpg, fruits.jpg, building.jpg, home.jpg, messi5.jpg, starry_night.jpg, board.jpg, pic1.png]}
  - {class: low_contrast, share: 0.12}
  - {class: periodic, share: 0.12}
  - {class: moving, share: 0.11}
