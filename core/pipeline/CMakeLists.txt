# The pipeline wires the perception blocks together, and carries the evaluation harnesses that need them all.
ers_core_library(ers_pipeline)
target_link_libraries(ers_pipeline PUBLIC ers_common ers_sim ers_tracking ers_recognition ers_fusion)
