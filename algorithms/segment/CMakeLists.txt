# PCL and CGAL headers stay inside the .cc files that wrap them; they are linked privately,
# so nothing that includes the public headers sees them.
add_library(castbench_segment
  segment.cc registry.cc region_growing.cc
  cgal_efficient_ransac.cc cgal_region_growing.cc pcl_region_growing.cc)
target_include_directories(castbench_segment SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(castbench_segment PUBLIC castbench_core castbench_plane castbench_cylinder
  PRIVATE castbench_normals castbench_spatial CGAL::CGAL ${PCL_LIBRARIES} castbench_warnings)
