# Near targets (0.3 to 1 m): large vergence angles and fast-changing disparity.
name: near
description: targets between 0.3 and 1 m, default scene mix
seed: 4
distance_m: [0.3, 1.0]
start_error_deg: [-8, 8]
fixation_spread_deg: 6      # the gaze lands up to 6 deg off the target centre (docs/LEARNING.md)
sensor_noise_sd: 2.0
classes:
  - {class: natural, share: 0.45}
  - {class: photo, share: 0.20, photos: [baboon.jpg, fruits.jpg, building.jpg, home.jpg]}
  - {class: low_contrast, share: 0.12}
  - {class: periodic, share: 0.12}
  - {class: moving, share: 0.11}
