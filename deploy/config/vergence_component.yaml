# vergence_component: learned vergence served to the scheduler (docs/COMPONENTS.md).
# Relative paths are taken from this file's folder.
task: vergence                    # the task name in profiles, grants, outcomes, telemetry
bus: udp:127.0.0.1:29001:29000    # the peer of sim_head's bus; or socketcan:vcan0
time_scale: 1
domain: 0                         # DDS domain; --domain, then $VERGE_DDS_DOMAIN, then this (docs/DEPLOY.md)
qos_profile: loopback             # <QoS folder>/<profile>.xml; --qos-profile, then $VERGE_QOS_PROFILE, then this
axes: [../axes/pan.yaml, ../axes/tilt.yaml, ../axes/vergence.yaml]
vergence_dynamics: simulator      # same profile as sim_head's vergence drive
clock_skew_tolerance_s: 0.02      # warn when grants' issued_at or frames' exposure show a peer clock off by more (0: off)
matcher: dense                    # stereo matcher: dense or fixed (docs/VISION.md); the Q-table must be learned with it
qtable: ../../out/train/qtable.yaml
profiles: ../../out/evaluate/profiles.yaml
train:                            # used only with --train (or train.enabled: true)
  enabled: false
  scenario: ../scenarios/default.yaml
  trials: 9667
  eval_trials: 2000
  actions: paper                  # action set learned: paper (steps 0.1..5 deg) or gain (docs/LEARNING.md)
  out: ../../out/component
camera:
  source: dds                     # dds (StereoFrame from sim_head) or video
  frame_timeout_s: 0.3
  # video:  {left: /dev/video0, right: /dev/video1, calibration_left: cal_l.yaml,
  #          calibration_right: cal_r.yaml, sync_tolerance_s: 0.005, rate_hz: 30}
executor:
  tick_period_s: 0.7              # used when a grant names no period
  move_timeout_s: 4.0
online_learning:
  enabled: false                  # off for field runs
  min_alpha: 0.05                 # fixed minimum step size while adapting
  checkpoint: ../../out/component/qtable_online.yaml
  checkpoint_every: 50            # grants
  window: 2000                    # recent outcomes the re-evaluated profiles use
  min_trials: 30                  # per budget before its profile is replaced
  republish_min_interval_s: 10    # wall seconds between profile republications
