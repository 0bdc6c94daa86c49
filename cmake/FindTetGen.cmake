# TetGen's library (Debian's libtet1.5-dev), for the comparison with TetGen: sets TetGen_FOUND and
# the imported target TetGen::TetGen (with TETLIBRARY defined, as tetgen.h wants for a library).
find_library(TetGen_LIBRARY NAMES tet)
find_path(TetGen_INCLUDE_DIR tetgen.h)
include(FindPackageHandleStandardArgs)
find_package_handle_standard_args(TetGen REQUIRED_VARS TetGen_LIBRARY TetGen_INCLUDE_DIR)
if(TetGen_FOUND AND NOT TARGET TetGen::TetGen)
  add_library(TetGen::TetGen UNKNOWN IMPORTED)
  set_target_properties(TetGen::TetGen PROPERTIES IMPORTED_LOCATION "${TetGen_LIBRARY}"
                        INTERFACE_INCLUDE_DIRECTORIES "${TetGen_INCLUDE_DIR}" INTERFACE_COMPILE_DEFINITIONS TETLIBRARY)
endif()
mark_as_advanced(TetGen_LIBRARY TetGen_INCLUDE_DIR)
