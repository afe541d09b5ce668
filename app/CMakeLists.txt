# The `ispg` command-line program.
add_executable(ispg main.cpp)
target_link_libraries(ispg PRIVATE ispg_physics ispg_geometry ispg_framework ispg_warnings)
