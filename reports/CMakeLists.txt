add_library(castbench_reports markdown.cc tour_tables.cc cylinder_tables.cc hole_tables.cc paper.cc
  normals_tables.cc calibration_tables.cc inspect_report.cc inspect_tables.cc
  inspect_suite_tables.cc svg.cc figures.cc)
target_link_libraries(castbench_reports PUBLIC castbench_bench_records castbench_datasets
  castbench_tour castbench_cylinder castbench_accuracy castbench_generators castbench_holes
  castbench_inspect
  PRIVATE castbench_warnings)
