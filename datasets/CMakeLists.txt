add_library(castbench_datasets tsplib.cc point_file.cc catalogue.cc)
target_link_libraries(castbench_datasets PUBLIC castbench_tour castbench_generators
  PRIVATE castbench_warnings)
