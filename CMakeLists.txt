cmake_minimum_required(VERSION 3.22)
# C is enabled because PCL's CMake config pulls in VTK, whose targets need MPI::MPI_C.
project(castbench VERSION 0.1.0 LANGUAGES C CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(CASTBENCH_WERROR "Treat warnings as errors" OFF)
option(CASTBENCH_BUILD_TESTS "Build the GoogleTest suites" ON)
option(CASTBENCH_BUILD_BENCHMARKS "Build the Google Benchmark suites" ON)
option(CASTBENCH_FUZZ "Build the libFuzzer targets in fuzz/ (clang only; scripts/fuzz.sh)" OFF)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

add_library(castbench_warnings INTERFACE)
target_compile_options(castbench_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
  -Wnon-virtual-dtor -Wold-style-cast -Wcast-align -Woverloaded-virtual -Wconversion
  -Wno-sign-conversion $<$<BOOL:${CASTBENCH_WERROR}>:-Werror>)

# Dependencies: all from Debian packages (scripts/install-deps.sh).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(TBB REQUIRED)
find_package(Ceres REQUIRED)
find_package(NLopt REQUIRED)
find_package(CGAL REQUIRED)
find_package(MPI COMPONENTS C REQUIRED)   # before PCL: VTK's targets reference MPI
find_package(PCL 1.12 REQUIRED COMPONENTS common io search kdtree features filters
             sample_consensus segmentation)
# OpenCV 4.6, the calibration peer: Debian's libopencv-calib3d-dev ships no CMake config (that
# comes with the much larger libopencv-dev), so the target is made here. Link it only from the
# .cc files that wrap OpenCV (castbench_opencv is PRIVATE everywhere).
find_path(OPENCV_INCLUDE_DIR opencv2/calib3d.hpp PATH_SUFFIXES opencv4 REQUIRED)
find_library(OPENCV_CALIB3D_LIBRARY opencv_calib3d REQUIRED)
find_library(OPENCV_CORE_LIBRARY opencv_core REQUIRED)
add_library(castbench_opencv INTERFACE)
target_include_directories(castbench_opencv SYSTEM INTERFACE ${OPENCV_INCLUDE_DIR})
target_link_libraries(castbench_opencv INTERFACE ${OPENCV_CALIB3D_LIBRARY} ${OPENCV_CORE_LIBRARY})

add_subdirectory(algorithms)
add_subdirectory(datasets)
add_subdirectory(generators)
add_subdirectory(reports)
add_subdirectory(benchmarks)
add_subdirectory(apps)
if(CASTBENCH_FUZZ)
  add_subdirectory(fuzz)
endif()

if(CASTBENCH_BUILD_TESTS)
  enable_testing()
  find_package(GTest REQUIRED)
  add_subdirectory(tests)
endif()
