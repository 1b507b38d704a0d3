include(GoogleTest)

add_executable(castbench_tests test_core.cc test_tour.cc test_readers.cc test_records.cc
  test_plane.cc test_circle.cc test_generators.cc test_cloud_io.cc test_cylinder.cc
  test_filter.cc test_boundary.cc test_holes.cc test_segment.cc)
target_compile_definitions(castbench_tests PRIVATE
  CASTBENCH_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
target_link_libraries(castbench_tests PRIVATE castbench_tour castbench_plane castbench_circle
  castbench_cylinder castbench_segment castbench_normals castbench_filter castbench_boundary castbench_holes castbench_datasets castbench_cloud_io castbench_generators
  nlohmann_json::nlohmann_json castbench_accuracy castbench_reports GTest::gtest_main
  Threads::Threads castbench_warnings)
gtest_discover_tests(castbench_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh
  $<TARGET_FILE:castbench> ${PROJECT_SOURCE_DIR}/../shared/data)
set_tests_properties(cli PROPERTIES TIMEOUT 300)

# The full-size specimen (1280 x 1024 pixels): same bytes with 1 and 2 threads, another seed
# other bytes, and about the paper's 920,688 points on the part. Slow: ctest -L slow.
add_test(NAME generate_full_specimen COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generate_full_test.sh
  $<TARGET_FILE:castbench>)
set_tests_properties(generate_full_specimen PROPERTIES LABELS slow TIMEOUT 600)

if(CASTBENCH_BUILD_BENCHMARKS)
  add_test(NAME guard COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/guard_test.sh
    $<TARGET_FILE:castbench_guard>)
endif()
