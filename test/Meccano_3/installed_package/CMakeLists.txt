# A project outside the source tree that uses the installed package as a user's would:
# cmake -S . -B B -DCMAKE_PREFIX_PATH=PREFIX -DEXAMPLE_SOURCE=.../mesh_a_file.cpp
cmake_minimum_required(VERSION 3.16)
project(Meccano_3_user LANGUAGES CXX)
find_package(Meccano_3 0.1 REQUIRED)
add_executable(mesh_a_file "${EXAMPLE_SOURCE}")
target_link_libraries(mesh_a_file PRIVATE CGAL::Meccano_3)
