# Benchmarks of Meccano_3: speed, memory and comparisons, never run as timed tests.
# measure_mesh also serves the tests; a sanitizer build (MECCANO_SANITIZE) needs nothing else here.
add_executable(measure_mesh measure_mesh.cpp)
target_link_libraries(measure_mesh PRIVATE CGAL::Meccano_3)
target_include_directories(measure_mesh PRIVATE ${PROJECT_SOURCE_DIR}/examples/Meccano_3) # the command's report
if(MECCANO_SANITIZE)
  return()
endif()
add_executable(benchmark_uniform_bisection benchmark_uniform_bisection.cpp)
target_link_libraries(benchmark_uniform_bisection PRIVATE CGAL::Meccano_3)
add_executable(benchmark_stages benchmark_stages.cpp)
target_link_libraries(benchmark_stages PRIVATE CGAL::Meccano_3)
add_executable(benchmark_adaptivity benchmark_adaptivity.cpp)
target_link_libraries(benchmark_adaptivity PRIVATE CGAL::Meccano_3)
add_executable(compare_relocations compare_relocations.cpp)
target_link_libraries(compare_relocations PRIVATE CGAL::Meccano_3)
add_executable(rounding_spread rounding_spread.cpp)
target_link_libraries(rounding_spread PRIVATE CGAL::Meccano_3)
target_include_directories(rounding_spread PRIVATE ${PROJECT_SOURCE_DIR}/test/Meccano_3/include) # the stress family
add_executable(voxel_polycubes voxel_polycubes.cpp)
target_link_libraries(voxel_polycubes PRIVATE CGAL::Meccano_3)
# The comparison with TetGen and CGAL Mesh_3.
if(TARGET TetGen::TetGen)
  add_executable(compare_meshers compare_meshers.cpp)
  target_link_libraries(compare_meshers PRIVATE CGAL::Meccano_3 TetGen::TetGen)
endif()
