# Ceres and OpenCV headers stay inside the .cc files that wrap them; both are linked privately.
add_library(castbench_calibration camera_calibration.cc opencv_calibrate_camera.cc registry.cc
  tcp.cc chain.cc)
target_link_libraries(castbench_calibration PUBLIC castbench_core
  PRIVATE Ceres::ceres castbench_opencv castbench_warnings)
