# Poorly textured scene (paper section 4): contrast cut to 1 %, below the
# sensor noise, so that matches become unreliable.
name: low_contrast
noise_class: low_contrast
sensor: {noise_sd_grey: 2.0, gain_right: 1.05, offset_right_grey: -4}
target:
  distance_m: [0.3, 6.0]
  size_deg: 40
  texture: {type: natural, size_px: 1024, seed: 0, contrast: 0.01}
planes:
  - name: background
    centre_m: [0, 0, 12]
    width_m: 40
    height_m: 32
    texture: {type: natural, size_px: 1024, seed: 7, contrast: 0.01}
