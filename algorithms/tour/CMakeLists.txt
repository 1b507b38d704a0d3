add_library(castbench_tour
  instance.cc problem.cc solver.cc registry.cc
  enumerate.cc nearest_neighbor.cc held_karp.cc
  one_tree.cc branch_bound.cc
  local_search.cc
  auto_select.cc)
target_link_libraries(castbench_tour PUBLIC castbench_core PRIVATE castbench_warnings)
