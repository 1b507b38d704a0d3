# Exact k-nearest neighbours on an own uniform grid (faster than a k-d tree on scanned
# surfaces); no third-party dependency beyond Eigen.
add_library(castbench_normals normals.cc)
target_link_libraries(castbench_normals PUBLIC castbench_core PRIVATE castbench_warnings)
