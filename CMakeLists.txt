# Meccano_3: a header-only CGAL-style package. This file builds its examples, tests and benchmarks.
cmake_minimum_required(VERSION 3.16)
project(Meccano_3 VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# CGAL headers are heavy: reuse compiled objects across clean builds when ccache is there, also
# those of a clone at another path (paths under the source folder are hashed relative to it).
find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER env "CCACHE_BASEDIR=${CMAKE_SOURCE_DIR}" "${CCACHE_PROGRAM}")
endif()

# A build with AddressSanitizer and UndefinedBehaviorSanitizer for the tests (CI runs one, with
# Clang: GCC takes several times as long on CGAL's headers with them); the benchmarks but
# measure_mesh are left out of it, and -O1 keeps the compilation quick.
option(MECCANO_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
if(MECCANO_SANITIZE)
  add_compile_options(-O1 -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
find_package(TBB QUIET)
include(CGAL_TBB_support)

add_library(Meccano_3 INTERFACE)
add_library(CGAL::Meccano_3 ALIAS Meccano_3)
target_include_directories(Meccano_3 INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_compile_features(Meccano_3 INTERFACE cxx_std_17)
target_link_libraries(Meccano_3 INTERFACE CGAL::CGAL CGAL::Eigen3_support)
set(MECCANO_WITH_TBB FALSE)
if(TARGET CGAL::TBB_support)
  target_link_libraries(Meccano_3 INTERFACE CGAL::TBB_support)
  set(MECCANO_WITH_TBB TRUE)
endif()

# `cmake --install build --prefix P`: the headers, the command-line program, and the CMake package
# (`find_package(Meccano_3)` with P in CMAKE_PREFIX_PATH gives CGAL::Meccano_3).
install(DIRECTORY include/ DESTINATION include)
install(TARGETS Meccano_3 EXPORT Meccano_3Targets)
install(EXPORT Meccano_3Targets NAMESPACE CGAL:: DESTINATION lib/cmake/Meccano_3)
include(CMakePackageConfigHelpers)
configure_package_config_file(cmake/Meccano_3Config.cmake.in "${CMAKE_BINARY_DIR}/Meccano_3Config.cmake"
                              INSTALL_DESTINATION lib/cmake/Meccano_3)
write_basic_package_version_file("${CMAKE_BINARY_DIR}/Meccano_3ConfigVersion.cmake" COMPATIBILITY SameMinorVersion
                                 ARCH_INDEPENDENT)
install(FILES "${CMAKE_BINARY_DIR}/Meccano_3Config.cmake" "${CMAKE_BINARY_DIR}/Meccano_3ConfigVersion.cmake"
        DESTINATION lib/cmake/Meccano_3)

# CGAL's real data set (Debian package libcgal-demo), extracted into the build tree, never committed.
set(MECCANO_CGAL_DATA_ARCHIVE "/usr/share/doc/libcgal-dev/data.tar.gz" CACHE FILEPATH
    "CGAL's data set (libcgal-demo)")
set(MECCANO_DATA_DIR "${CMAKE_BINARY_DIR}/data/meshes")
if(EXISTS "${MECCANO_CGAL_DATA_ARCHIVE}" AND NOT EXISTS "${MECCANO_DATA_DIR}/armadillo.off")
  message(STATUS "Extracting CGAL's meshes from ${MECCANO_CGAL_DATA_ARCHIVE}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf "${MECCANO_CGAL_DATA_ARCHIVE}" data/meshes
                  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}" RESULT_VARIABLE untar_result)
  if(NOT untar_result EQUAL 0)
    message(FATAL_ERROR "Could not extract ${MECCANO_CGAL_DATA_ARCHIVE}")
  endif()
endif()
if(NOT EXISTS "${MECCANO_DATA_DIR}/armadillo.off")
  message(NOTICE "CGAL's data set (Debian's libcgal-demo) not found: the tests are left out")
endif()

# TetGen's library (Debian's libtet1.5-dev), for the comparison benchmark and its tests.
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
find_package(TetGen QUIET)
if(NOT TetGen_FOUND)
  message(NOTICE "TetGen's library (libtet1.5-dev) not found: no comparison with TetGen")
endif()

# The manual (Debian's doxygen): `cmake --build build --target meccano_doc`, into build/doc/html.
find_package(Doxygen QUIET)
if(DOXYGEN_FOUND)
  set(MECCANO_SOURCE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  set(MECCANO_DOC_OUTPUT "${CMAKE_BINARY_DIR}/doc")
  configure_file(doc/Meccano_3/Doxyfile.in "${CMAKE_BINARY_DIR}/doc/Doxyfile" @ONLY)
  add_custom_target(meccano_doc COMMAND ${DOXYGEN_EXECUTABLE} "${CMAKE_BINARY_DIR}/doc/Doxyfile"
                    WORKING_DIRECTORY "${CMAKE_BINARY_DIR}/doc" COMMENT "Building the Meccano_3 manual")
endif()

enable_testing()
add_subdirectory(examples/Meccano_3)
add_subdirectory(python)
add_subdirectory(test/Meccano_3)
add_subdirectory(benchmark/Meccano_3)
