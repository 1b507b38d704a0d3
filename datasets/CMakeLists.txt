add_library(castbench_datasets file_text.cc tsplib.cc point_file.cc catalogue.cc fit4cad.cc
  calibration_session.cc json_fields.cc inspect_session.cc)
target_link_libraries(castbench_datasets PUBLIC castbench_tour castbench_generators
  PRIVATE nlohmann_json::nlohmann_json castbench_warnings)

# PLY / PCD / XYZ clouds. PCL stays private to this library: no public header includes it.
add_library(castbench_cloud_io point_cloud.cc ply_pcd.cc)
target_link_libraries(castbench_cloud_io PUBLIC castbench_datasets PRIVATE ${PCL_LIBRARIES}
  castbench_warnings)
target_include_directories(castbench_cloud_io SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(castbench_cloud_io PRIVATE ${PCL_DEFINITIONS})

# The public hand-eye reference data (shared/data/handeye): Tabb DS1, camodocal.
add_library(castbench_handeye_reference handeye_reference.cc)
target_link_libraries(castbench_handeye_reference PUBLIC castbench_core PRIVATE castbench_warnings)
