add_library(castbench_plane fitter.cc registry.cc least_squares.cc ransac.cc)
target_link_libraries(castbench_plane PUBLIC castbench_core PRIVATE castbench_warnings)
