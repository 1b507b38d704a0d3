# libFuzzer targets for every reader (CASTBENCH_FUZZ=ON, clang only; scripts/fuzz.sh builds and
# runs them). Each target parses its input from memory and accepts only two outcomes: a parsed
# result that satisfies the reader's contract, or a datasets::FormatError. Anything else (a
# crash, a sanitizer report, another exception, a hang, an out-of-memory) is a finding.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CASTBENCH_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
endif()

# The readers built again with coverage instrumentation (the project's own libraries are not
# instrumented unless CMAKE_CXX_FLAGS carries -fsanitize=fuzzer-no-link, as scripts/fuzz.sh sets).
add_library(castbench_fuzz_text STATIC ${PROJECT_SOURCE_DIR}/datasets/tsplib.cc
  ${PROJECT_SOURCE_DIR}/datasets/point_file.cc ${PROJECT_SOURCE_DIR}/datasets/file_text.cc)
target_link_libraries(castbench_fuzz_text PUBLIC castbench_tour)
add_library(castbench_fuzz_cloud STATIC ${PROJECT_SOURCE_DIR}/datasets/ply_pcd.cc
  ${PROJECT_SOURCE_DIR}/datasets/point_cloud.cc)
target_link_libraries(castbench_fuzz_cloud PUBLIC castbench_fuzz_text PRIVATE ${PCL_LIBRARIES})
target_include_directories(castbench_fuzz_cloud SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_compile_definitions(castbench_fuzz_cloud PRIVATE ${PCL_DEFINITIONS})

foreach(t fuzz_tsplib fuzz_xyz fuzz_nist_ds fuzz_ply fuzz_pcd)
  add_executable(${t} ${t}.cc)
  if(t MATCHES "ply|pcd")
    target_link_libraries(${t} PRIVATE castbench_fuzz_cloud)
  else()
    target_link_libraries(${t} PRIVATE castbench_fuzz_text)
  endif()
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()

# The JSON readers: the calibration session (calibrate), and inspect's poses.json and
# calibration file.
add_library(castbench_fuzz_json STATIC ${PROJECT_SOURCE_DIR}/datasets/json_fields.cc
  ${PROJECT_SOURCE_DIR}/datasets/calibration_session.cc
  ${PROJECT_SOURCE_DIR}/datasets/inspect_session.cc)
target_link_libraries(castbench_fuzz_json PUBLIC castbench_fuzz_text nlohmann_json::nlohmann_json)
foreach(t fuzz_session fuzz_inspect_poses fuzz_inspect_calibration)
  add_executable(${t} ${t}.cc)
  target_link_libraries(${t} PRIVATE castbench_fuzz_json)
  target_compile_options(${t} PRIVATE -fsanitize=fuzzer)
  target_link_options(${t} PRIVATE -fsanitize=fuzzer)
endforeach()
