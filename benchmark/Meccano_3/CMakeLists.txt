# Benchmarks of Meccano_3: speed, memory and comparisons, never run as timed tests.
add_executable(measure_mesh measure_mesh.cpp)
target_link_libraries(measure_mesh PRIVATE CGAL::Meccano_3)
