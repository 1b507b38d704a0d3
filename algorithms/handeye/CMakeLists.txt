# Ceres and OpenCV headers stay inside ml.cc and opencv_peers.cc; linked privately.
add_library(castbench_handeye handeye.cc pose_pairs.cc registry.cc tsai.cc park.cc horaud.cc
  andreff.cc daniilidis.cc shah.cc li.cc opencv_peers.cc ml.cc)
target_link_libraries(castbench_handeye PUBLIC castbench_core castbench_calibration
  PRIVATE Ceres::ceres castbench_opencv castbench_warnings)
