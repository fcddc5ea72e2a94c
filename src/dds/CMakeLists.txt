# verge_dds: typed participants, readers and writers over Fast DDS, QoS from
# deploy/qos/*.xml, validation of every incoming sample.
add_library(verge_dds participant.cpp dds_choice.cpp validate.cpp grant_tracker.cpp convert.cpp endpoint.cpp clock_skew.cpp)
target_include_directories(verge_dds PUBLIC ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(verge_dds PUBLIC verge_idl verge_common verge_profiles fastrtps fastcdr)
# The QoS XML when VERGE_QOS_DIR is not set: DataPath("qos") (common/data_dir.h).
verge_register_library(verge_dds)
