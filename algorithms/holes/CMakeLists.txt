# PCL's headers stay inside pcl_peer.cc; linked privately.
add_library(castbench_holes holes.cc geometry.cc pcl_peer.cc)
target_include_directories(castbench_holes SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(castbench_holes PRIVATE ${PCL_DEFINITIONS})
target_link_libraries(castbench_holes PUBLIC castbench_core castbench_filter castbench_boundary
  castbench_normals
  PRIVATE castbench_circle castbench_plane castbench_cylinder castbench_spatial ${PCL_LIBRARIES}
  castbench_warnings)
