# The registration family. PCL headers stay inside pcl_icp.cc, pcl_icp_normals.cc and
# pcl_gicp.cc (pcl_util.h is theirs), Ceres inside joint_ceres.cc; linked privately. The top
# level finds PCL without its registration module, so it is found here.
find_package(PCL 1.12 REQUIRED COMPONENTS registration)
add_library(castbench_registration registration.cc common.cc registry.cc pose_prior.cc
  pcl_icp.cc pcl_icp_normals.cc pcl_gicp.cc joint_ceres.cc)
target_include_directories(castbench_registration SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(castbench_registration PUBLIC castbench_core castbench_spatial
  PRIVATE castbench_normals ${PCL_LIBRARIES} Ceres::ceres castbench_warnings)
