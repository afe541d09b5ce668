# Benchmarks: run time against error, scaling, stress. Built, not run by ctest.

# MLS shape functions: microseconds per point for values+gradients(+Hessians), linear and
# quadratic basis, box and spherical cubic spline, 30^3 lattice.
add_executable(bench_shape_function_cost shape_function_cost.cpp)
target_link_libraries(bench_shape_function_cost PRIVATE ispg_framework ispg_warnings)

# Neighbour search: cell list build + query at 1e5/1e6 particles, unsorted vs cell-sorted.
add_executable(bench_neighbour_search neighbour_search.cpp)
target_link_libraries(bench_neighbour_search PRIVATE ispg_framework ispg_warnings)

# Linear solvers: iterations and seconds per configuration, with and without preconditioner reuse.
add_executable(bench_solver_iterations solver_iterations.cpp)
target_link_libraries(bench_solver_iterations PRIVATE ispg_framework ispg_warnings)

# Output layer: seconds and MB/s for particle output, NaN check, checkpoint write/read at 1e5/1e6.
add_executable(bench_output_cost output_cost.cpp)
target_link_libraries(bench_output_cost PRIVATE ispg_framework ispg_warnings)

# Free-surface detection: microseconds per particle on a jittered 50^3 cube, vs the neighbour search.
add_executable(bench_free_surface_detection free_surface_detection.cpp)
target_link_libraries(bench_free_surface_detection PRIVATE ispg_physics ispg_framework ispg_warnings)

# Voronoi cell volumes (CGAL): microseconds per particle on a jittered 20^3 cube, vs a neighbour search.
add_executable(bench_voronoi_cell_volumes voronoi_cell_volumes.cpp)
target_link_libraries(bench_voronoi_cell_volumes PRIVATE ispg_geometry ispg_framework ispg_warnings)
