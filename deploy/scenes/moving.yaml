# Non-stationary scene (paper section 4): the target sways along the gaze
# (+-8 % of its distance, 3 s period), so the vergence that fixates it changes
# between one cycle and the next; it stays in the fovea (a vergence system
# tracks depth, docs/SIMULATOR.md).
name: moving
noise_class: moving
sensor: {noise_sd_grey: 2.0, gain_right: 1.05, offset_right_grey: -4}
target:
  distance_m: [0.3, 6.0]
  size_deg: 40
  texture: {type: natural, size_px: 1024, seed: 0}
  motion: {depth_sway_rel: 0.08, sway_period_s: 3.0}
planes:
  - name: background
    centre_m: [0, 0, 12]
    width_m: 40
    height_m: 32
    texture: {type: natural, size_px: 1024, seed: 7}
