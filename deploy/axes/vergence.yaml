# Vergence axis: the total vergence angle (each camera turns by half of it),
# symmetric vergence in 0..30 deg (docs/CAN.md, DESIGN.md).
axis: vergence
node_id: 0x13
counts_per_degree: 2000
limits_deg: [0, 30]
# The motion profile the controller writes to the drive at boot: the simulated
# head's vergence drive profiles at its limits (docs/SIMULATOR.md, Table 1);
# a real head's axis file gives its own drive's.
profile:
  velocity_deg_s: 250
  acceleration_deg_s2: 30000
  deceleration_deg_s2: 30000
  quick_stop_deceleration_deg_s2: 1500
heartbeat:
  drive_producer_ms: 100
  drive_consumer_ms: 300
  controller_consumer_ms: 350
on_controller_loss:
  comm_error_behaviour: 0
  abort_connection_option: 3
  quick_stop_option: 2
pdo:
  tpdo1_event_timer_ms: 100
  tpdo2_sync_every: 1
start: absolute
boot_timeout_s: 2.0
sdo_timeout_s: 0.5
# Drive emulator only (sim_head with vergence_dynamics: file, verge can
# emulate): the emulated drive's own limits and settling.
drive:
  max_velocity_deg_s: 90
  max_acceleration_deg_s2: 800
  max_deceleration_deg_s2: 2000
  settle_base_s: 0.02
  settle_jitter_s: 0.01
  position_error_sd_deg: 0.0
  power_on_deg: 5.0
