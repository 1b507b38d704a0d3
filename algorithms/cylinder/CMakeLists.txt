# Ceres, PCL, CGAL and NLopt headers stay inside the .cc files that wrap them; they are linked
# privately, so nothing that includes the public headers sees them.
add_library(castbench_cylinder
  fitter.cc registry.cc
  least_squares.cc robust_least_squares.cc paper_gauss_newton.cc
  ceres_lm.cc pcl_ransac.cc cgal_ransac.cc nlopt_minimum_zone.cc)
target_include_directories(castbench_cylinder SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(castbench_cylinder PUBLIC castbench_core
  PRIVATE castbench_circle castbench_normals Ceres::ceres NLopt::nlopt CGAL::CGAL ${PCL_LIBRARIES}
  castbench_warnings)
