# Non-stationary scene (paper section 4): the target drifts sideways and
# sways in depth, so the scene changes between one cycle and the next.
name: moving
noise_class: moving
sensor: {noise_sd_grey: 2.0, gain_right: 1.05, offset_right_grey: -4}
target:
  distance_m: [0.3, 6.0]
  size_deg: 40
  texture: {type: natural, size_px: 1024, seed: 0}
  motion: {velocity_m_s: [0.05, 0, 0], depth_sway_m: 0.1, sway_period_s: 3.0}
planes:
  - name: background
    centre_m: [0, 0, 12]
    width_m: 40
    height_m: 32
    texture: {type: natural, size_px: 1024, seed: 7}
