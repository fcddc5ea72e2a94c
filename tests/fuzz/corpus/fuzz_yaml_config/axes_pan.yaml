# Pan axis of the stereo head: one CiA 402 drive (format: docs/CAN.md).
axis: pan
node_id: 0x11
counts_per_degree: 1000          # encoder counts per degree at the output
limits_deg: [-90, 90]            # 0x607D, enforced by the client and the drive
profile:
  velocity_deg_s: 90             # 0x6081
  acceleration_deg_s2: 600       # 0x6083
  deceleration_deg_s2: 600       # 0x6084
  quick_stop_deceleration_deg_s2: 2000   # 0x6085
heartbeat:
  drive_producer_ms: 100         # 0x1017 of the drive
  drive_consumer_ms: 300         # 0x1016: the drive's timeout for the controller's heartbeat
  controller_consumer_ms: 350    # the controller's timeout for the drive's heartbeat
on_controller_loss:
  comm_error_behaviour: 0        # 0x1029:1: enter pre-operational
  abort_connection_option: 3     # 0x6007: quick stop
  quick_stop_option: 2           # 0x605A: quick stop ramp, then switch on disabled
pdo:
  tpdo1_event_timer_ms: 100
  tpdo2_sync_every: 1
start: absolute                  # absolute encoder: 0x6064 valid at power-on
boot_timeout_s: 2.0
sdo_timeout_s: 0.5
drive:                           # the drive emulator's dynamics (src/sim/drive_model.h)
  max_velocity_deg_s: 120
  max_acceleration_deg_s2: 1000
  max_deceleration_deg_s2: 2500
  settle_base_s: 0.02
  settle_jitter_s: 0.01
  position_error_sd_deg: 0.0
  power_on_deg: 0.0
