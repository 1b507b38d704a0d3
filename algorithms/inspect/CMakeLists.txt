# The end-to-end chain: composes registration, holes, tour and calibration's chain.
add_library(castbench_inspect inspect.cc)
target_link_libraries(castbench_inspect PUBLIC castbench_core castbench_holes castbench_registration
  castbench_tour castbench_segment PRIVATE castbench_calibration castbench_filter castbench_warnings)
