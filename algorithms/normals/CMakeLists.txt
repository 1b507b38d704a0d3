# PCL's headers stay inside normals.cc; only this library links PCL.
add_library(castbench_normals normals.cc)
target_include_directories(castbench_normals SYSTEM PRIVATE ${PCL_INCLUDE_DIRS})
target_link_libraries(castbench_normals PUBLIC castbench_core PRIVATE ${PCL_LIBRARIES}
  castbench_warnings)
