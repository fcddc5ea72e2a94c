# Photographs (OpenCV's examples, copied by tools/setup.sh into
# build/data/textures; never committed): a photo target, a second plane
# partly occluding it, and a photo background.
name: photo_occluder
noise_class: natural
sensor: {noise_sd_grey: 2.0, gain_right: 1.05, offset_right_grey: -4}
target:
  distance_m: [0.5, 4.0]
  size_deg: 35
  texture: {type: photo, file: baboon.jpg}
planes:
  - name: occluder
    centre_m: [-0.12, 0.05, 0.45]
    width_m: 0.12
    height_m: 0.25
    yaw_deg: 20
    texture: {type: photo, file: building.jpg}
  - name: background
    centre_m: [0, 0, 9]
    width_m: 30
    height_m: 24
    texture: {type: photo, file: starry_night.jpg}
