# The scheduler process (components/scheduler): build/bin/scheduler --config deploy/config/scheduler.yaml
# Command-line flags (--time-scale, --frames, --policy, --csv, --domain, --qos-profile) override these.
scheduler:                   # SchedulerConfig (docs/SCHEDULER.md)
  horizon_slots: 20          # H: cycle slots per frame
  period_s: 0.7              # one slot per perception-action cycle (paper section 3)
  policy: exact              # exact, greedy, equal_share, requirement_first, deadline
  utility: accuracy          # u = success x 1 / (1 + |p| / 1 column): values r and the accuracy histogram; or success, or
                             # {kind: expression, expression: "0.8*r + 0.2*acc"} (docs/SCHEDULER.md, "Utility")
  use_conditional_profiles: true
  max_k: 64                  # largest budget accepted in a profile or request
  calibration_margin: 0.1
  calibration_min_outcomes: 30
time_scale: 1.0              # clock seconds per wall second (10: ten times faster)
frames: 0                    # 0: serve until SIGINT/SIGTERM
duration_s: 0                # wall seconds; 0: no limit
first_frame_s: 1.0           # clock time of frame 0 (discovery)
request_grace_s: 2.0         # wall seconds a request waits for its task's first profile
grant_reader_report_s: 2.0   # wall seconds a task may wait for its grant reader to match before it is logged (docs/SCHEDULER.md)
grant_reader_settle_s: 0.25  # wall seconds a grant reader is matched before its task is granted (the reader's side of the match may come later)
csv: ""                      # frame log, one row per frame ("" none)
qos_profile: loopback        # <QoS folder>/<profile>.xml; --qos-profile, then $VERGE_QOS_PROFILE, then this (docs/DEPLOY.md)
# domain: 0                 # DDS domain; --domain, then $VERGE_DDS_DOMAIN, then this
clock_skew_tolerance_s: 0.02 # warn when a task's profile/request/outcome stamps show its clock off by more (0: off)
