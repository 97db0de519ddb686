ers_core_library(ers_common)
target_link_libraries(ers_common PUBLIC ${OpenCV_LIBS} Eigen3::Eigen Threads::Threads)
target_compile_definitions(ers_common PUBLIC ERS_SOURCE_RESOURCES="${ERS_SOURCE_RESOURCES}"
                                              ERS_INSTALL_DATADIR="${ERS_INSTALL_DATADIR}")
