add_library(castbench_circle fitter.cc registry.cc algebraic.cc
  kasa.cc pratt.cc taubin.cc hyper.cc geometric.cc ransac.cc
  kcr.cc fit3d.cc)
target_link_libraries(castbench_circle PUBLIC castbench_core castbench_plane
  PRIVATE Ceres::ceres castbench_warnings)
