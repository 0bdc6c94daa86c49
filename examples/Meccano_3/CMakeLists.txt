# The example programs of Meccano_3; meccano_mesh_3 is the command-line front end.
add_executable(meccano_mesh_3 meccano_mesh_3.cpp)
target_link_libraries(meccano_mesh_3 PRIVATE CGAL::Meccano_3)
install(TARGETS meccano_mesh_3 RUNTIME DESTINATION bin)
