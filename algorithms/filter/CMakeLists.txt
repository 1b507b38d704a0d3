# PCL's headers stay inside pcl_filters.cc; linked privately.
add_library(castbench_filter filter.cc registry.cc invalid.cc grid_radius.cc
  paper_radius_count.cc voxel_grid.cc pcl_filters.cc)
target_include_directories(castbench_filter SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(castbench_filter PUBLIC castbench_core castbench_spatial
  PRIVATE ${PCL_LIBRARIES} castbench_warnings)
