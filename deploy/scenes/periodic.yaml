# Self-similar scene (paper section 4): vertical stripes, so that several
# column pairs match about equally well.
name: periodic
noise_class: periodic
sensor: {noise_sd_grey: 2.0, gain_right: 1.05, offset_right_grey: -4}
target:
  distance_m: [0.3, 6.0]
  size_deg: 40
  texture: {type: periodic, size_px: 1024, period_px: 24, seed: 0}
planes:
  - name: background
    centre_m: [0, 0, 12]
    width_m: 40
    height_m: 32
    texture: {type: natural, size_px: 1024, seed: 7}
