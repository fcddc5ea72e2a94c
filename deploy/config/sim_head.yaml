# sim_head: the simulated stereo head as a process (docs/COMPONENTS.md).
# Relative paths are taken from this file's folder.
bus: udp:127.0.0.1:29000:29001   # CAN over UDP on loopback (local 29000, peer 29001); or socketcan:vcan0
time_scale: 1                     # clock seconds per wall second (drives, frames, timing)
domain: 0                         # DDS domain; --domain, then $VERGE_DDS_DOMAIN, then this (docs/DEPLOY.md)
qos_profile: loopback             # <QoS folder>/<profile>.xml; --qos-profile, then $VERGE_QOS_PROFILE, then this
axes: [../axes/pan.yaml, ../axes/tilt.yaml, ../axes/vergence.yaml]
vergence_dynamics: simulator      # the vergence drive moves as the simulator's Table 1 model (DefaultRigAxis)
scene: ../scenes/natural.yaml     # one scene file, or `scenario: ../scenarios/default.yaml`
change_scene_every_s: 0           # clock seconds; 0: change only on SIGUSR1
distance_m: [0.5, 3.0]            # target distance range of each drawn scene
frame_rate_hz: 30                 # paper: 30 Hz
camera:
  exposure_s: 0.010
  pipeline_latency_s: 0.0667      # exposure start -> pair at the host (2 frames)
  delivery_jitter_s: 0.0          # the real host adds its own
seed: 1
