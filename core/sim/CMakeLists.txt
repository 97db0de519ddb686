ers_core_library(ers_sim)
target_link_libraries(ers_sim PUBLIC ers_common)
