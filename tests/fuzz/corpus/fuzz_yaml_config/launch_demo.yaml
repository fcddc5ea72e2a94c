# The one-command demo of issue 8 on one host: sim_head, the vergence
# component, the scheduler and two anytime tasks as separate processes over
# DDS (loopback QoS: shared memory and UDP on 127.0.0.1 only).
#
#   build/bin/verge_launch deploy/launch/demo.yaml
#
# The component flags below follow the components' --help as they are being
# written (issue 6, scheduler/); `verge_launch --check` shows the resolved
# commands. Format: docs/DEPLOY.md.
name: demo
domain: 0
qos: {profile: loopback}          # deploy/qos/loopback.xml (+ topics.xml)
stop_timeout_s: 5                 # SIGTERM, then SIGKILL
environment:
  VERGE_LOG: warn
processes:
  - name: sim_head
    command: ${VERGE_BIN_DIR}/sim_head
    args: [--scene, "${VERGE_CONFIG}"]
    config: ../scenes/natural.yaml
    restart: {policy: on-failure, max_restarts: 3, delay_s: 1.0}

  - name: vergence
    command: ${VERGE_BIN_DIR}/vergence_component
    args: [--task, vergence, --axis, ../axes/vergence.yaml, --axis, ../axes/pan.yaml, --axis, ../axes/tilt.yaml]
    config: [../axes/vergence.yaml, ../axes/pan.yaml, ../axes/tilt.yaml]
    start_delay_s: 0.5            # after sim_head's drives are on the bus
    restart: {policy: on-failure, max_restarts: 3, delay_s: 1.0}

  - name: task_a
    command: ${VERGE_BIN_DIR}/anytime_task
    args: [--task, task_a]
    restart: {policy: on-failure, max_restarts: 3, delay_s: 1.0}

  - name: task_b
    command: ${VERGE_BIN_DIR}/anytime_task
    args: [--task, task_b]
    restart: {policy: on-failure, max_restarts: 3, delay_s: 1.0}

  # The scheduler runs a fixed number of frames and exits: it is required, so
  # its end stops the others and its status is the launch's.
  - name: scheduler
    command: ${VERGE_BIN_DIR}/scheduler
    args: [--frames, "20"]
    start_delay_s: 1.0
