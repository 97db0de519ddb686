ers_core_library(ers_recognition)
target_link_libraries(ers_recognition PUBLIC ers_common)
# The cascade's own evaluator rounds every operation as OpenCV's scalar one does (no FMA contraction).
set_source_files_properties(cascade_evaluator.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
# The stump search finds the plain search's stump bit for bit (test_stump_search.cpp): no contraction either.
set_source_files_properties(stump_search.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
