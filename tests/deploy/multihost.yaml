# The multi-host test's deployment (test_multihost.cpp): the real processes on
# the field profile, in three network namespaces that stand for three hosts,
# joined by a bridge (a fourth namespace) with addresses 10.231.N.1-3:
#
#   scheduler's host  VERGE_NETNS_SCHED  10.231.N.1  scheduler (and, with a
#                                                    discovery server, `fastdds
#                                                    discovery -i 0 -l 10.231.N.1
#                                                    -p 11811`, started by the test)
#   the head          VERGE_NETNS_ROBOT  10.231.N.2  sim_head + vergence_component
#                                                    (CAN over UDP on the
#                                                    namespace's own 127.0.0.1)
#   a task's host     VERGE_NETNS_TASK   10.231.N.3  anytime_task (task watch)
#
# Each host's QoS folder (VERGE_QOS_DIR_*) is made by deploy/launch/make_qos_dir.sh,
# --discovery-server 10.231.N.1:11811 or --initial-peers 10.231.N.1,10.231.N.2,10.231.N.3,
# with --address <the host's own> (no multicast locator).
# The test also sets VERGE_DDS_DOMAIN, VERGE_MULTIHOST_OUT (scheduler.yaml
# written there, frames.csv written there), VERGE_LEARNED (the Q-table and
# profiles of the ctest fixture components_learn) and VERGE_TIME_SCALE.
name: multihost
stop_timeout_s: 5
qos: {profile: field, dir: "${VERGE_QOS_DIR_SCHED}"}
environment:
  VERGE_LOG: warn
processes:
  - name: sim_head
    command: ip
    args: [netns, exec, "${VERGE_NETNS_ROBOT}", "${VERGE_BIN_DIR}/sim_head", --config, "${VERGE_CONFIG}",
           --time-scale, "${VERGE_TIME_SCALE}", --log-level, info, --bus, "udp:127.0.0.1:29000:29001"]
    config: ../../deploy/config/sim_head.yaml
    qos: {dir: "${VERGE_QOS_DIR_ROBOT}"}

  - name: vergence
    command: ip
    args: [netns, exec, "${VERGE_NETNS_ROBOT}", "${VERGE_BIN_DIR}/vergence_component", --config, "${VERGE_CONFIG}",
           --task, vergence, --time-scale, "${VERGE_TIME_SCALE}", --log-level, info,
           --qtable, "${VERGE_LEARNED}/qtable.yaml", --profiles, "${VERGE_LEARNED}/profiles.yaml",
           --bus, "udp:127.0.0.1:29001:29000"]
    config: ../../deploy/config/vergence_component.yaml
    qos: {dir: "${VERGE_QOS_DIR_ROBOT}"}
    start_delay_s: 0.5            # after sim_head's drives are on the bus

  # Task `watch` (a concave profile): named after `vergence` because the
  # scheduler starts a frame's grants in task-name order when no deadline
  # decides; vergence's cycles then start at the frame's first slot, and
  # "grant received -> first set-point" measures the component, not a wait
  # for its slot.
  - name: watch
    command: ip
    args: [netns, exec, "${VERGE_NETNS_TASK}", "${VERGE_BIN_DIR}/anytime_task", --config, "${VERGE_CONFIG}",
           --task, watch, --time-scale, "${VERGE_TIME_SCALE}", --log-level, info]
    config: ../../deploy/config/anytime_concave.yaml
    qos: {dir: "${VERGE_QOS_DIR_TASK}"}

  - name: scheduler
    command: ip
    args: [netns, exec, "${VERGE_NETNS_SCHED}", "${VERGE_BIN_DIR}/scheduler", --config, "${VERGE_CONFIG}",
           --time-scale, "${VERGE_TIME_SCALE}", --csv, "${VERGE_MULTIHOST_OUT}/frames.csv", --log-level, info]
    config: "${VERGE_MULTIHOST_OUT}/scheduler.yaml"
    start_delay_s: 1.0
