# The multi-host test's deployment (test_multihost.cpp): two network
# namespaces stand for the scheduler's host and the head's computer, joined by
# a veth pair; a Fast DDS discovery server on the scheduler's side; every
# participant on the field profile (rendered for the test's addresses).
#
# The stand-ins (deploy_peer) take the places of the scheduler and of the
# vergence component with sim_head; to run the real components, replace the
# `args` after `netns exec <ns>` with their command lines (deploy/launch/demo.yaml).
# The test sets VERGE_NETNS_SCHEDULER, VERGE_NETNS_HEAD, VERGE_DISCOVERY_ADDRESS,
# VERGE_FIELD_QOS_DIR and VERGE_DDS_DOMAIN.
name: multihost
stop_timeout_s: 3
qos: {profile: field, dir: "${VERGE_FIELD_QOS_DIR}"}
processes:
  - name: discovery
    command: ip
    args: [netns, exec, "${VERGE_NETNS_SCHEDULER}", fastdds, discovery, -i, "0",
           -l, "${VERGE_DISCOVERY_ADDRESS}", -p, "11811"]
  - name: scheduler
    command: ip
    args: [netns, exec, "${VERGE_NETNS_SCHEDULER}", "${VERGE_BIN_DIR}/deploy_peer",
           --role, scheduler, --task, vergence, --period, "0.2", --duration, "55"]
    start_delay_s: 0.3
  - name: vergence
    command: ip
    args: [netns, exec, "${VERGE_NETNS_HEAD}", "${VERGE_BIN_DIR}/deploy_peer",
           --role, task, --task, vergence, --duration, "55"]
    start_delay_s: 0.3
