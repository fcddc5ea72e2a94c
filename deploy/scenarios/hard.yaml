# Hard scenes only: the paper's three noise classes in equal shares.
name: hard
description: poorly textured, self-similar and moving targets only
seed: 3
distance_m: [0.3, 6.0]
start_error_deg: [-8, 8]
fixation_spread_deg: 6      # the gaze lands up to 6 deg off the target centre (docs/LEARNING.md)
sensor_noise_sd: 2.0
classes:
  - {class: low_contrast, share: 1}
  - {class: periodic, share: 1}
  - {class: moving, share: 1}
