ers_core_library(ers_link)
target_link_libraries(ers_link PUBLIC ers_common)
