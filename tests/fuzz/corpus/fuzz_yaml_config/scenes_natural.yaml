# A 1/f-noise target (natural image statistics) in front of a textured
# background: the default training scene (docs/SIMULATOR.md).
name: natural
noise_class: natural
head: {width_px: 512, height_px: 480, focal_px: 620, baseline_m: 0.15}
background_grey: 110
sensor: {noise_sd_grey: 2.0, gain_left: 1.0, gain_right: 1.05, offset_left_grey: 0, offset_right_grey: -4}
target:
  distance_m: [0.3, 6.0]
  size_deg: 40           # grows with distance: always covers the fovea
  yaw_deg: [-15, 15]     # slanted in depth
  texture: {type: natural, size_px: 1024, beta: 2.0, sd_grey: 45, seed: 0}   # seed 0: new per trial
planes:
  - name: background
    centre_m: [0, 0, 12]
    width_m: 40
    height_m: 32
    texture: {type: natural, size_px: 1024, seed: 7}
