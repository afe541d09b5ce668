# Physics modules: one folder per module, registered in physics/registry.cpp.
file(GLOB_RECURSE ISPG_PHYSICS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(ispg_physics ${ISPG_PHYSICS_SOURCES})
target_link_libraries(ispg_physics PUBLIC ispg_framework ispg_geometry PRIVATE ispg_warnings)
