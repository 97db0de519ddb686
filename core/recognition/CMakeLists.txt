ers_core_library(ers_recognition)
target_link_libraries(ers_recognition PUBLIC ers_common)
# The cascade's own evaluator rounds every operation as OpenCV's scalar one does (no FMA contraction).
set_source_files_properties(cascade_evaluator.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
