add_library(castbench_bench_records records.cc)
target_include_directories(castbench_bench_records PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(castbench_bench_records PUBLIC nlohmann_json::nlohmann_json
  PRIVATE castbench_warnings)

add_library(castbench_accuracy tour_accuracy.cc cylinder_accuracy.cc holes_accuracy.cc holes_anywhere.cc
  normals_accuracy.cc calibration_accuracy.cc segmentation_accuracy.cc registration_accuracy.cc
  fit4cad_holes.cc
  inspect_accuracy.cc)
target_link_libraries(castbench_accuracy PUBLIC castbench_bench_records castbench_tour
  castbench_cylinder castbench_datasets castbench_holes castbench_normals castbench_segment
  castbench_registration castbench_inspect
  PRIVATE castbench_generators castbench_circle castbench_calibration castbench_handeye
  castbench_warnings)

if(CASTBENCH_BUILD_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(castbench_speed speed_main.cc speed_tour.cc speed_fit.cc speed_generate.cc
    speed_cylinder.cc speed_holes.cc speed_normals.cc speed_calibration.cc speed_handeye.cc
    speed_segment.cc speed_registration.cc)
  target_link_libraries(castbench_speed PRIVATE castbench_tour castbench_circle castbench_plane
    castbench_datasets castbench_generators castbench_cloud_io castbench_cylinder
    castbench_normals castbench_accuracy castbench_holes castbench_filter castbench_boundary
    castbench_spatial castbench_calibration castbench_handeye castbench_segment castbench_features
    castbench_registration castbench_large_pages benchmark::benchmark castbench_warnings)
  add_executable(castbench_guard guard.cc)
  target_link_libraries(castbench_guard PRIVATE nlohmann_json::nlohmann_json castbench_warnings)
endif()
