# Textured scenes only: natural 1/f textures and photographs, sensor noise.
name: textured
description: well-textured static scenes (the learned length-5 target is r >= 0.95 here)
seed: 2
distance_m: [0.3, 6.0]
start_error_deg: [-8, 8]
fixation_spread_deg: 6      # the gaze lands up to 6 deg off the target centre (docs/LEARNING.md)
sensor_noise_sd: 2.0
classes:
  - {class: natural, share: 0.6}
  - {class: photo, share: 0.4, photos: [baboon.jpg, fruits.jpg, building.jpg, home.jpg, messi5.jpg, starry_night.jpg, board.jpg, pic1.png]}
