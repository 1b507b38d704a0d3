add_library(castbench_datasets file_text.cc tsplib.cc point_file.cc catalogue.cc fit4cad.cc)
target_link_libraries(castbench_datasets PUBLIC castbench_tour castbench_generators
  PRIVATE castbench_warnings)

# PLY / PCD / XYZ clouds. PCL stays private to this library: no public header includes it.
add_library(castbench_cloud_io point_cloud.cc ply_pcd.cc)
target_link_libraries(castbench_cloud_io PUBLIC castbench_datasets PRIVATE ${PCL_LIBRARIES}
  castbench_warnings)
target_include_directories(castbench_cloud_io SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(castbench_cloud_io PRIVATE ${PCL_DEFINITIONS})
