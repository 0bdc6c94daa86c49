# The Python module `meccano` (pybind11 from Debian's pybind11-dev, for Debian's python3), built into
# build/python. Left out with a notice when pybind11 or the Python headers are missing, and in the
# sanitizer build (an extension built with AddressSanitizer cannot be loaded by a plain interpreter).
if(MECCANO_SANITIZE)
  message(NOTICE "The Python module is not built with MECCANO_SANITIZE")
  return()
endif()
set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter of the module (Debian's)")
find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
set(PYBIND11_FINDPYTHON ON)
if(Python_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(NOT pybind11_FOUND)
  message(NOTICE "pybind11-dev or python3-dev not found: the Python module meccano is not built")
  return()
endif()
pybind11_add_module(meccano NO_EXTRAS meccano_module.cpp) # no link-time optimization: it doubles the build
target_link_libraries(meccano PRIVATE CGAL::Meccano_3)
target_include_directories(meccano PRIVATE ${PROJECT_SOURCE_DIR}/examples/Meccano_3) # the command's report
set_target_properties(meccano PROPERTIES LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}/python")
set(MECCANO_PYTHON_MODULE_DIR "${CMAKE_BINARY_DIR}/python" PARENT_SCOPE)
