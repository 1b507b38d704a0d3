add_subdirectory(core)
add_subdirectory(tour)
add_subdirectory(normals)
add_subdirectory(cylinder)
