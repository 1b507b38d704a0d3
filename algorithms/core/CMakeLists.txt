add_library(castbench_core termination.cc registry.cc rng.cc)
target_include_directories(castbench_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(castbench_core PUBLIC Eigen3::Eigen PRIVATE castbench_warnings)
