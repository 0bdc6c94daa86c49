# The example programs of Meccano_3; meccano_mesh_3 is the command-line front end.
add_executable(meccano_mesh_3 meccano_mesh_3.cpp)
target_link_libraries(meccano_mesh_3 PRIVATE CGAL::Meccano_3)
install(TARGETS meccano_mesh_3 RUNTIME DESTINATION bin)

# Short examples of the API; the test suite runs each of them.
foreach(example mesh_a_file named_parameters volume_parameterization untangle_a_mesh adaptive_refinement)
  add_executable(${example} ${example}.cpp)
  target_link_libraries(${example} PRIVATE CGAL::Meccano_3)
  # CGAL::data_file_path() finds CGAL's data set extracted into the build tree: from the example's
  # folder, or where the environment's CGAL_DATA_DIR says. A relative path keeps the build tree's
  # place out of the compiled object (ccache serves a clone anywhere).
  file(RELATIVE_PATH data_dir "${CMAKE_CURRENT_BINARY_DIR}" "${CMAKE_BINARY_DIR}/data")
  target_compile_definitions(${example} PRIVATE CGAL_DATA_DIR="${data_dir}")
endforeach()
