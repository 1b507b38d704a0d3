include(GoogleTest)

# The public data sets (a git worktree elsewhere: -DCASTBENCH_SHARED_DATA_DIR=/path/shared/data).
set(CASTBENCH_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH "shared/data")

add_executable(castbench_tests test_core.cc test_tour.cc test_readers.cc test_records.cc
  test_plane.cc test_circle.cc test_generators.cc test_cloud_io.cc test_cylinder.cc
  test_filter.cc test_boundary.cc test_holes.cc test_normals.cc
  test_generators_anywhere.cc test_calibration_camera.cc test_handeye.cc
  test_reader_mutations.cc test_shards.cc test_report_figures.cc test_segment.cc test_inspect.cc
  test_registration.cc test_svg.cc)
target_compile_definitions(castbench_tests PRIVATE
  CASTBENCH_SHARED_DATA="${CASTBENCH_SHARED_DATA_DIR}"
  CASTBENCH_FIXTURES="${CMAKE_CURRENT_SOURCE_DIR}/fixtures")
target_link_libraries(castbench_tests PRIVATE castbench_tour castbench_plane castbench_circle
  castbench_cylinder castbench_segment castbench_normals castbench_filter castbench_boundary
  castbench_holes castbench_calibration castbench_handeye castbench_handeye_reference
  castbench_registration castbench_inspect
  castbench_datasets castbench_cloud_io castbench_generators
  nlohmann_json::nlohmann_json castbench_accuracy castbench_reports GTest::gtest_main
  Threads::Threads castbench_large_pages castbench_warnings)
# Sanitizer builds run several times slower (the cli script took more than 900 s under ASan):
# the sanitize preset scales every timeout.
set(CASTBENCH_TIMEOUT_SCALE 1 CACHE STRING "Multiplier of the tests' timeouts")
foreach(t 60 300 600 900)
  math(EXPR TIMEOUT_${t} "${t} * ${CASTBENCH_TIMEOUT_SCALE}")
endforeach()
gtest_discover_tests(castbench_tests DISCOVERY_TIMEOUT ${TIMEOUT_60} PROPERTIES TIMEOUT ${TIMEOUT_300})

add_test(NAME cli_handeye COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_handeye_test.sh
  $<TARGET_FILE:castbench>)
set_tests_properties(cli_handeye PROPERTIES TIMEOUT ${TIMEOUT_300})

add_test(NAME cli_inspect COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_inspect_test.sh
  $<TARGET_FILE:castbench>)
set_tests_properties(cli_inspect PROPERTIES TIMEOUT ${TIMEOUT_600})

add_test(NAME cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh
  $<TARGET_FILE:castbench> ${CASTBENCH_SHARED_DATA_DIR})
set_tests_properties(cli PROPERTIES TIMEOUT ${TIMEOUT_900})  # ~120 verb runs: 3.5 min on 2 busy cores

# Every verb that writes output: the same bytes with 1 and 2 threads (timings aside).
add_test(NAME determinism COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.sh
  $<TARGET_FILE:castbench> ${CASTBENCH_SHARED_DATA_DIR})
set_tests_properties(determinism PROPERTIES TIMEOUT ${TIMEOUT_600})

# The full-size specimen (1280 x 1024 pixels): same bytes with 1 and 2 threads, another seed
# other bytes, and about the paper's 920,688 points on the part. Slow: ctest -L slow.
add_test(NAME generate_full_specimen COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/generate_full_test.sh
  $<TARGET_FILE:castbench>)
set_tests_properties(generate_full_specimen PROPERTIES LABELS slow TIMEOUT ${TIMEOUT_600})

if(CASTBENCH_BUILD_BENCHMARKS)
  add_test(NAME guard COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/guard_test.sh
    $<TARGET_FILE:castbench_guard>)
endif()
