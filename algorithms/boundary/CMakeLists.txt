# PCL and CGAL headers stay inside pcl_angle.cc and cgal_alpha_shape.cc; linked privately.
add_library(castbench_boundary boundary.cc registry.cc paper_rolling_circle.cc
  sweep_rolling_circle.cc pcl_angle.cc cgal_alpha_shape.cc)
target_include_directories(castbench_boundary SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(castbench_boundary PUBLIC castbench_core castbench_spatial
  PRIVATE castbench_normals ${PCL_LIBRARIES} CGAL::CGAL castbench_warnings)
