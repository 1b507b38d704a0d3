include(GoogleTest)

add_executable(castbench_tests test_core.cc test_tour.cc test_readers.cc test_records.cc
  test_cylinder.cc)
target_compile_definitions(castbench_tests PRIVATE
  CASTBENCH_SHARED_DATA="${PROJECT_SOURCE_DIR}/../shared/data")
target_link_libraries(castbench_tests PRIVATE castbench_tour castbench_datasets
  castbench_accuracy castbench_reports castbench_cylinder castbench_normals GTest::gtest_main Threads::Threads castbench_warnings)
gtest_discover_tests(castbench_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)

add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh
  $<TARGET_FILE:castbench> ${PROJECT_SOURCE_DIR}/../shared/data)
set_tests_properties(cli PROPERTIES TIMEOUT 300)
