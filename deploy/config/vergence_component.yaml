# vergence_component: learned vergence served to the scheduler (docs/COMPONENTS.md).
# Relative paths are taken from this file's folder.
task: vergence                    # the task name in profiles, grants, outcomes, telemetry
bus: udp:127.0.0.1:29001:29000    # the peer of sim_head's bus; or socketcan:vcan0
time_scale: 1
domain: 0                         # DDS domain; --domain, then $VERGE_DDS_DOMAIN, then this (docs/DEPLOY.md)
qos_profile: loopback             # <QoS folder>/<profile>.xml; --qos-profile, then $VERGE_QOS_PROFILE, then this
axes: [../axes/pan.yaml, ../axes/tilt.yaml, ../axes/vergence.yaml]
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
  tick_period_s: 0.7              # the cycle period; a grant's period_s must be tick_period_s / time_scale (wall s)
  move_timeout_s: 4.0
grants:                           # whose grants are served, and how large (docs/COMPONENTS.md); refusals logged, counted
  scheduler_participant: scheduler  # DDS participant name of the scheduler; the first one matched is pinned, others are conflicts
  period_tolerance: 0.05          # relative: period_s within 5% of tick_period_s / time_scale
  max_duration_s: 120             # wall seconds: cycles x period_s at most
  max_start_ahead_s: 60           # wall seconds a grant may start after its receipt
  max_pending: 16                 # grants waiting behind the one under way
online_learning:
  enabled: false                  # off for field runs
  min_alpha: 0.05                 # fixed minimum step size while adapting
  checkpoint: ../../out/component/qtable_online.yaml
  checkpoint_every: 50            # grants
  window: 2000                    # recent outcomes the re-evaluated profiles use
  min_trials: 30                  # per budget before its profile is replaced
  republish_min_interval_s: 10    # wall seconds between profile republications
