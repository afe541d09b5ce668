# The `ispg` command-line program.
add_executable(ispg main.cpp command_line.cpp help_text.cpp)
target_include_directories(ispg PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(ispg PRIVATE ispg_physics ispg_geometry ispg_framework ispg_warnings)
