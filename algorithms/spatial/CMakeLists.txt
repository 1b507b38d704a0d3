add_library(castbench_spatial grid.cc)
target_link_libraries(castbench_spatial PUBLIC castbench_core Threads::Threads
  PRIVATE castbench_warnings)
