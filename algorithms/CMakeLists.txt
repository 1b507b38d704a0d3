add_subdirectory(core)
add_subdirectory(tour)
add_subdirectory(plane)
add_subdirectory(circle)
