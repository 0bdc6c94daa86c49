# The fuzz target of the input layer (the readers and the diagnosis), a project of its own since it
# needs Clang's libFuzzer (Debian's clang-14 and libfuzzer-14-dev):
#   CXX=clang++-14 cmake -S test/Meccano_3/fuzz -B build-fuzz && cmake --build build-fuzz
#   build-fuzz/fuzz_surface_diagnosis -runs=N -seed=1 NEW_DIR SEED_DIRS...
cmake_minimum_required(VERSION 3.16)
project(Meccano_3_fuzz LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "the fuzz target needs Clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}")
endif()
# ccache with the paths under the project's folder hashed relative to it, and not the build folder
# (the debug information's one), so that a clone at another path reuses the object.
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  get_filename_component(project_root "${CMAKE_CURRENT_SOURCE_DIR}/../../.." ABSOLUTE)
  set(CMAKE_CXX_COMPILER_LAUNCHER env "CCACHE_BASEDIR=${project_root}" CCACHE_NOHASHDIR=1 "${CCACHE_PROGRAM}")
endif()
find_package(CGAL 5.5 REQUIRED)
add_executable(fuzz_surface_diagnosis fuzz_surface_diagnosis.cpp)
target_include_directories(fuzz_surface_diagnosis PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../../../include)
target_link_libraries(fuzz_surface_diagnosis PRIVATE CGAL::CGAL)
# Not float-cast-overflow: CGAL 5.5's OFF reader casts a colour component read as a double to an
# unsigned char unchecked (File_scanner_OFF.h), which the fuzzer reaches in its first seconds; GCC's
# -fsanitize=undefined, the tests' sanitizer build, leaves that check out too.
target_compile_options(fuzz_surface_diagnosis PRIVATE -O1 -g -fsanitize=fuzzer,address,undefined
                                                      -fno-sanitize=float-cast-overflow -fno-sanitize-recover=undefined)
target_link_options(fuzz_surface_diagnosis PRIVATE -fsanitize=fuzzer,address,undefined)
