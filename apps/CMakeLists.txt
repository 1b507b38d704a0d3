# Large blocks of new/delete on huge pages (large_pages.cc): linked into the programs only.
add_library(castbench_large_pages OBJECT large_pages.cc)
target_link_libraries(castbench_large_pages PRIVATE castbench_warnings)

add_executable(castbench main.cc cli.cc verb_list.cc verb_plan.cc verb_evaluate.cc
  verb_report.cc verb_fit_circle.cc verb_fit_plane.cc verb_generate.cc verb_fit_cylinder.cc
  verb_detect_holes.cc verb_calibrate_camera.cc verb_calibrate_hand_eye.cc verb_merge.cc
  verb_detect_features.cc verb_inspect.cc)
target_link_libraries(castbench PRIVATE castbench_tour castbench_circle castbench_plane
  castbench_cylinder castbench_datasets castbench_reports castbench_accuracy castbench_cloud_io
  castbench_generators castbench_holes castbench_segment castbench_features castbench_filter castbench_boundary
  castbench_normals castbench_calibration castbench_handeye castbench_registration
  castbench_inspect castbench_large_pages CLI11::CLI11
  nlohmann_json::nlohmann_json castbench_warnings)
