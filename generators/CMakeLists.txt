add_library(castbench_generators tour_layouts.cc primitives.cc part.cc depth_camera.cc
  robot_poses.cc scenes.cc truth.cc calibration_session.cc)
target_link_libraries(castbench_generators PUBLIC castbench_core Threads::Threads
  PRIVATE nlohmann_json::nlohmann_json castbench_warnings)
