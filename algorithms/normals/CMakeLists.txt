# The normals family. PCL and CGAL headers stay inside pcl_normal_estimation.cc, cgal_jet.cc
# and cgal_vcm.cc; linked privately. cgal_jet runs in parallel through TBB.
add_library(castbench_normals normals.cc registry.cc knn.cc cells.cc pca_knn.cc pca_cells.cc
  crease_aware.cc crease_aware_knn.cc cgal_jet.cc cgal_vcm.cc pcl_normal_estimation.cc)
target_include_directories(castbench_normals SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(castbench_normals PRIVATE CGAL_LINKED_WITH_TBB)
target_link_libraries(castbench_normals PUBLIC castbench_core castbench_spatial
  PRIVATE ${PCL_LIBRARIES} CGAL::CGAL TBB::tbb castbench_warnings)
