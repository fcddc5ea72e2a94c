# The one-command demo on one host: sim_head, the vergence
# component, the scheduler and two anytime tasks as separate processes over
# DDS (loopback QoS: shared memory and UDP on 127.0.0.1 only), and a recorder.
# tools/demo.sh runs it (docs/DEMO.md); by hand:
#
#   build/bin/verge_launch deploy/launch/demo.yaml     # defaults below (${NAME:-default}), or set:
#   VERGE_DDS_DOMAIN VERGE_DEMO_OUT VERGE_DEMO_QTABLE VERGE_DEMO_PROFILES VERGE_CAN_PORT_HEAD
#   VERGE_CAN_PORT_COMPONENT VERGE_CAN_PORT_MONITOR VERGE_TIME_SCALE VERGE_FRAMES
#
# The CAN bus is CAN over UDP between sim_head and the vergence component;
# both ends mirror every frame they send to a monitor port, where `verge can
# dump` listens and writes the run's candump log (record/can.log; on a real
# head: `candump -l can0`, or `verge can dump --bus socketcan:can0`).
#
# The domain (private: tools/demo.sh draws one), the CAN-over-UDP ports, the
# time scale, the number of frames and the output folder come from the
# environment, so that runs side by side do not meet. `verge_launch --check`
# shows the resolved commands. Format: docs/DEPLOY.md.
name: demo
qos: {profile: loopback}          # deploy/qos/loopback.xml (+ topics.xml)
stop_timeout_s: 5                 # SIGTERM, then SIGKILL
environment:
  VERGE_LOG: warn
processes:
  # Subscribes first, so that it sees every profile, grant, outcome and telemetry sample.
  - name: record
    command: ${VERGE_BIN_DIR}/verge
    args: [record, --out, "${VERGE_DEMO_OUT:-out/demo}/record", --domain, "${VERGE_DDS_DOMAIN:-77}"]
    required: false

  # The CAN traffic of the run (SDO, PDO, SYNC, heartbeats, NMT, EMCY) in candump -l format.
  - name: can_dump
    command: ${VERGE_BIN_DIR}/verge
    args: [can, dump, --bus, "udp-monitor:127.0.0.1:${VERGE_CAN_PORT_MONITOR:-29002}", --ifname, can0,
           --log, "${VERGE_DEMO_OUT:-out/demo}/record/can.log", --quiet]
    required: false

  - name: sim_head
    command: ${VERGE_BIN_DIR}/sim_head
    args: [--config, "${VERGE_CONFIG}", --domain, "${VERGE_DDS_DOMAIN:-77}", --time-scale, "${VERGE_TIME_SCALE:-5}",
           --bus, "udp:127.0.0.1:${VERGE_CAN_PORT_HEAD:-29000}:${VERGE_CAN_PORT_COMPONENT:-29001},monitor=${VERGE_CAN_PORT_MONITOR:-29002}"]
    config: ../config/sim_head.yaml
    restart: {policy: on-failure, max_restarts: 3, delay_s: 1.0}

  - name: vergence
    command: ${VERGE_BIN_DIR}/vergence_component
    args: [--config, "${VERGE_CONFIG}", --task, vergence, --domain, "${VERGE_DDS_DOMAIN:-77}",
           --time-scale, "${VERGE_TIME_SCALE:-5}", --qtable, "${VERGE_DEMO_QTABLE:-out/train/qtable.yaml}", --profiles, "${VERGE_DEMO_PROFILES:-out/evaluate/profiles.yaml}",
           --bus, "udp:127.0.0.1:${VERGE_CAN_PORT_COMPONENT:-29001}:${VERGE_CAN_PORT_HEAD:-29000},monitor=${VERGE_CAN_PORT_MONITOR:-29002}"]
    config: ../config/vergence_component.yaml
    start_delay_s: 0.5            # after sim_head's drives are on the bus
    restart: {policy: on-failure, max_restarts: 3, delay_s: 1.0}

  - name: concave
    command: ${VERGE_BIN_DIR}/anytime_task
    args: [--config, "${VERGE_CONFIG}", --domain, "${VERGE_DDS_DOMAIN:-77}", --time-scale, "${VERGE_TIME_SCALE:-5}"]
    config: ../config/anytime_concave.yaml
    restart: {policy: on-failure, max_restarts: 3, delay_s: 1.0}

  - name: table
    command: ${VERGE_BIN_DIR}/anytime_task
    args: [--config, "${VERGE_CONFIG}", --domain, "${VERGE_DDS_DOMAIN:-77}", --time-scale, "${VERGE_TIME_SCALE:-5}"]
    config: ../config/anytime_table.yaml
    restart: {policy: on-failure, max_restarts: 3, delay_s: 1.0}

  # The scheduler runs a fixed number of frames and exits: it is required, so
  # its end stops the others and its status is the launch's.
  - name: scheduler
    command: ${VERGE_BIN_DIR}/scheduler
    args: [--config, "${VERGE_CONFIG}", --domain, "${VERGE_DDS_DOMAIN:-77}", --time-scale, "${VERGE_TIME_SCALE:-5}",
           --frames, "${VERGE_FRAMES:-20}", --csv, "${VERGE_DEMO_OUT:-out/demo}/frames.csv", --log-level, info]
    config: ../config/scheduler.yaml
    start_delay_s: 1.0
