# Tests of Meccano_3: one program per stage (GoogleTest), plus runs of the command-line program.
# Without GoogleTest (libgtest-dev) or CGAL's data set (libcgal-demo) there is no test suite.
find_package(GTest QUIET)
if(NOT GTest_FOUND OR NOT EXISTS "${MECCANO_DATA_DIR}/armadillo.off")
  message(NOTICE "GoogleTest (libgtest-dev) or CGAL's data set (libcgal-demo) not found: the tests are left out")
  return()
endif()
include(GoogleTest)

# Every closed genus-zero mesh of CGAL's data set (what the input check accepts).
set(MECCANO_GENUS_ZERO_MODELS
  armadillo.off beam.off bear.off bear_bis.off blob-closed.off blobby-shuffled.off blobby.off
  bunny00.off cactus.off cheese-box.off corner.off corner_poly.off corner_with_sharp_edge.off
  cross.off cross_quad.off cube-meshed.off cube-shuffled.off cube.off cube4-shuffled.off
  cube_poly.off cube_quad.off dino.off dragknob.off ellipe0.003.off ellipsoid.off fandisk-box.off
  fandisk.off fandisk_large.off geosphere.off hand.off handle.off hedra.off homer.off
  horizons-domain.off icosahedron.off itemb.off larger_sphere.off oblong-shuffled.off oblong.off
  octahedron.off part.off prim.off pyramid.off quint_tris.off reference_tetrahedron.off
  retinal.off small_cube.off sphere.off sphere966.off spool.off star.off tet-shuffled.off
  tetrahedron.off translated-cube.off triceratops.off tripod.off u.off colored_tetra.ply
  sphere.ply sphere.stl)

# meccano_add_test(name [LARGE filter]): the tests of one program; those matching the GoogleTest
# filter given after LARGE get the label `large` (the whole data set: `ctest -L large`).
function(meccano_add_test name)
  cmake_parse_arguments(ARG "" "LARGE" "" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Meccano_3 GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
  string(REPLACE ";" "\\;" models "${MECCANO_GENUS_ZERO_MODELS}")
  # The data set's folder relative to the test's (the environment gives the absolute one): no path
  # of the build tree in the compiled objects, so that ccache serves a clone anywhere.
  file(RELATIVE_PATH data_dir "${CMAKE_CURRENT_BINARY_DIR}" "${MECCANO_DATA_DIR}")
  target_compile_definitions(${name} PRIVATE MECCANO_DATA_DIR="${data_dir}"
                                             "MECCANO_GENUS_ZERO_MODELS=\"${models}\"")
  set(environment ENVIRONMENT "MECCANO_DATA_DIR=${MECCANO_DATA_DIR}")
  if(ARG_LARGE)
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_FILTER "-${ARG_LARGE}" PROPERTIES LABELS "${name}" ${environment})
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 TEST_FILTER "${ARG_LARGE}" PROPERTIES LABELS "large" ${environment})
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 120 PROPERTIES LABELS "${name}" ${environment})
  endif()
endfunction()

meccano_add_test(test_surface_diagnosis)
meccano_add_test(test_mesh_quality)
meccano_add_test(test_nested_tetrahedral_mesh)
meccano_add_test(test_surface_partition)
meccano_add_test(test_refine_to_surface)
meccano_add_test(test_untangle_and_smooth)
meccano_add_test(test_meccano_mesh_adaptation)
meccano_add_test(test_meccano_mesh_3 LARGE "CGALData/*:Stress/*")

# Runs a program and checks its exit status, its output, and which files it wrote.
set(MECCANO_EXPECT_RUN "${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake")
set(MECCANO_CLI $<TARGET_FILE:meccano_mesh_3>)

# meccano_mesh_3 --check on CGAL's real inputs: the verdict and the exit status.
function(meccano_check_case file status regex)
  add_test(NAME cli_check_${file}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI}
                   "-DARGS=${MECCANO_DATA_DIR}/${file};--check"
                   -DEXPECTED_STATUS=${status} "-DEXPECTED_REGEX=${regex}"
                   -P ${MECCANO_EXPECT_RUN})
  set_tests_properties(cli_check_${file} PROPERTIES LABELS cli)
endfunction()
meccano_check_case(knot1.off 4 "nonzero_genus.*genus 1")
meccano_check_case(elephant.off 4 "nonzero_genus.*genus 3")
meccano_check_case(mushroom.off 4 "not_closed.*64 border edges")
meccano_check_case(lion.off 4 "not_closed.*205 border edges")
meccano_check_case(bones.off 4 "several_components.*26 connected components.*self-intersecting")
meccano_check_case(cow.off 4 "self_intersecting.*pairs of intersecting faces")
meccano_check_case(camel.off 4 "self_intersecting.*pairs of intersecting faces")
meccano_check_case(diplodocus.off 4 "self_intersecting")
meccano_check_case(elephant-with-holes.off 4 "not_closed")
meccano_check_case(pig.stl 4 "non_manifold.*vertices whose faces form several fans")
meccano_check_case(degtri_sliding.off 4 "not_closed.*faces of zero area")
meccano_check_case(b9.ply 3 "empty_input")
meccano_check_case(cube_quad.off 0 "triangulated 6 polygons.*accepted")
meccano_check_case(tetrahedron.off 0 "faced inward: reversed.*accepted")

# Every closed genus-zero mesh of CGAL's data set is accepted.
foreach(model IN LISTS MECCANO_GENUS_ZERO_MODELS)
  add_test(NAME cli_accepts_${model}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI} "-DARGS=${MECCANO_DATA_DIR}/${model};--check"
                   -DEXPECTED_STATUS=0 "-DEXPECTED_REGEX=accepted: closed manifold surface"
                   -P ${MECCANO_EXPECT_RUN})
  set_tests_properties(cli_accepts_${model} PROPERTIES LABELS cli)
endforeach()

# A refused input writes nothing, whatever outputs were asked for.
add_test(NAME cli_refused_input_writes_nothing
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI}
                 "-DARGS=${MECCANO_DATA_DIR}/knot1.off;-o;knot1.mesh;--vtu;knot1.vtu;--stats;knot1.json;--parameterization;knot1_cube.mesh"
                 -DEXPECTED_STATUS=4 "-DEXPECTED_REGEX=nonzero_genus"
                 "-DABSENT_FILES=knot1.mesh;knot1.vtu;knot1.json;knot1_cube.mesh"
                 -DWORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}/cli_refused
                 -P ${MECCANO_EXPECT_RUN})
add_test(NAME cli_unreadable_input
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI} "-DARGS=/nonexistent.off;-o;out.mesh"
                 -DEXPECTED_STATUS=3 "-DEXPECTED_REGEX=unreadable_input" "-DABSENT_FILES=out.mesh"
                 -DWORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}/cli_unreadable
                 -P ${MECCANO_EXPECT_RUN})
add_test(NAME cli_usage_error
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI} "-DARGS=--tolerance;-1;x.off"
                 -DEXPECTED_STATUS=2 "-DEXPECTED_REGEX=usage|tolerance" -P ${MECCANO_EXPECT_RUN})
add_test(NAME cli_cubes_usage_error
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI} "-DARGS=--cubes;0,1,1;x.off"
                 -DEXPECTED_STATUS=2 "-DEXPECTED_REGEX=--cubes must be three whole numbers" -P ${MECCANO_EXPECT_RUN})
# The optimizer's work bound reaches the library: with none, the tangles the relocation leaves stay.
add_test(NAME cli_max_work
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI} "-DARGS=${MECCANO_DATA_DIR}/sphere.off;--max-work;0;-o;sphere.mesh"
                 -DEXPECTED_STATUS=5 "-DEXPECTED_REGEX=inverted_tetrahedra: [0-9]+ tetrahedra are left inverted"
                 "-DABSENT_FILES=sphere.mesh" -DWORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}/cli_max_work
                 -P ${MECCANO_EXPECT_RUN})
add_test(NAME cli_max_work_usage_error
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI} "-DARGS=--max-work;-1;x.off"
                 -DEXPECTED_STATUS=2 "-DEXPECTED_REGEX=--max-work must be a non-negative number, not '-1'" -P ${MECCANO_EXPECT_RUN})
add_test(NAME cli_tolerance_retries_usage_error
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI} "-DARGS=--tolerance-retries;11;x.off"
                 -DEXPECTED_STATUS=2 "-DEXPECTED_REGEX=--tolerance-retries must be a whole number from 0 to 10, not '11'"
                 -P ${MECCANO_EXPECT_RUN})
add_test(NAME cli_retry_tolerance_factor_usage_error
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI} "-DARGS=--retry-tolerance-factor;1;x.off"
                 -DEXPECTED_STATUS=2 "-DEXPECTED_REGEX=--retry-tolerance-factor must be below 1, not '1'"
                 -P ${MECCANO_EXPECT_RUN})
add_test(NAME cli_quality_rounds_usage_error
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI} "-DARGS=--quality-rounds;-1;x.off"
                 -DEXPECTED_STATUS=2 "-DEXPECTED_REGEX=--quality-rounds must be a whole number from 0 to 100000, not '-1'"
                 -P ${MECCANO_EXPECT_RUN})
# A failed run says where it failed and writes its report, but no mesh.
add_test(NAME cli_failure_writes_its_report_and_no_mesh
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI}
                 "-DARGS=${MECCANO_DATA_DIR}/sphere.off;--max-level;6;-o;sphere.mesh;--stats;sphere.json"
                 -DEXPECTED_STATUS=5 "-DEXPECTED_REGEX=refinement_limit_reached: the boundary is still [0-9.]+ times the tolerance away"
                 "-DABSENT_FILES=sphere.mesh" "-DPRESENT_FILES=sphere.json"
                 -DWORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}/cli_failure
                 -P ${MECCANO_EXPECT_RUN})
# A box meccano of one's own.
add_test(NAME cli_box_meccano
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI}
                 "-DARGS=${MECCANO_DATA_DIR}/bear_bis.off;--relative-tolerance;0.004;--cubes;2,1,1"
                 -DEXPECTED_STATUS=0 "-DEXPECTED_REGEX=meccano a box of 2 x 1 x 1 cubes.*0 after optimization"
                 -P ${MECCANO_EXPECT_RUN})
# The option's former spelling still writes the parameterization.
add_test(NAME cli_former_parametrization_option
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI}
                 "-DARGS=${MECCANO_DATA_DIR}/bear_bis.off;--relative-tolerance;0.004;--parametrization;bear_cube.mesh"
                 -DEXPECTED_STATUS=0 "-DPRESENT_FILES=bear_cube.mesh"
                 -DWORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}/cli_former_option -P ${MECCANO_EXPECT_RUN})
set_tests_properties(cli_refused_input_writes_nothing cli_unreadable_input cli_usage_error cli_cubes_usage_error
                     cli_max_work cli_max_work_usage_error cli_failure_writes_its_report_and_no_mesh cli_box_meccano
                     cli_former_parametrization_option PROPERTIES LABELS cli)

# The fault campaign: malformed files, extreme scales, outputs that would clobber, a full disk, a
# memory limit, unbounded repairs, signals. Each case writes its own input (hardening_case.cmake).
foreach(case obj_index_zero obj_index_past_the_last ply_index_negative ply_index_out_of_range
             off_counts_beyond_the_file off_face_count_beyond_the_file ply_header_malformed scale_and_offset output_is_the_input
             outputs_name_one_file full_disk one_output_fails memory_limit repair_rounds_bounded signals)
  add_test(NAME cli_hardening_${case}
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI} -DDATA_DIR=${MECCANO_DATA_DIR}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/hardening/${case} -DCASE=${case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/hardening_case.cmake)
  set_tests_properties(cli_hardening_${case} PROPERTIES LABELS cli TIMEOUT 300)
endforeach()

# Meshing writes every output asked for; the mesh and its parameterization are valid meshes.
set(MECCANO_CLI_MESH_DIR ${CMAKE_CURRENT_BINARY_DIR}/cli_mesh)
add_test(NAME cli_meshes_and_writes_every_output
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI}
                 "-DARGS=${MECCANO_DATA_DIR}/bear_bis.off;--relative-tolerance;0.003;--hausdorff;-o;bear.mesh;--vtu;bear.vtu;--msh;bear.msh;--tetgen;bear;--correspondence;bear.csv;--stats;bear.json;--parameterization;bear_cube.mesh;--patches;bear_patches.ply;--flattened;bear_flat.off"
                 -DEXPECTED_STATUS=0 "-DEXPECTED_REGEX=0 after optimization.*Hausdorff distance"
                 "-DPRESENT_FILES=bear.mesh;bear.vtu;bear.msh;bear.node;bear.ele;bear.face;bear.csv;bear.json;bear_cube.mesh;bear_patches.ply;bear_flat.off"
                 -DWORKING_DIRECTORY=${MECCANO_CLI_MESH_DIR}
                 -P ${MECCANO_EXPECT_RUN})
set_tests_properties(cli_meshes_and_writes_every_output PROPERTIES LABELS cli FIXTURES_SETUP cli_mesh)
# Without --hausdorff the distance is not measured: the tolerance is said to hold by construction, with
# the refinement's bound.
add_test(NAME cli_tolerance_met_by_construction
         COMMAND ${CMAKE_COMMAND} -DPROGRAM=${MECCANO_CLI}
                 "-DARGS=${MECCANO_DATA_DIR}/bear_bis.off;--relative-tolerance;0.003;--stats;bear.json"
                 -DEXPECTED_STATUS=0 "-DEXPECTED_REGEX=Tolerance [0-9.e-]+ .0.003 of the bounding-box diagonal.; met by construction .parametric measure [0-9.e-]+ after the refinement, kept within the tolerance by the sliding"
                 "-DPRESENT_FILES=bear.json" -DWORKING_DIRECTORY=${CMAKE_CURRENT_BINARY_DIR}/cli_by_construction
                 -P ${MECCANO_EXPECT_RUN})
set_tests_properties(cli_tolerance_met_by_construction PROPERTIES LABELS cli)
foreach(file bear.mesh bear_cube.mesh)
  add_test(NAME cli_output_${file}_is_valid
           COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:measure_mesh> "-DARGS=${MECCANO_CLI_MESH_DIR}/${file}"
                   -DEXPECTED_STATUS=0 "-DEXPECTED_REGEX=\"inverted\": 0,[^}]*\"degenerate\": 0,"
                   -P ${MECCANO_EXPECT_RUN})
  set_tests_properties(cli_output_${file}_is_valid PROPERTIES LABELS cli FIXTURES_REQUIRED cli_mesh)
endforeach()

# The mesh files read back by Gmsh (python3-gmsh) and meshio (python3-meshio), with the same counts;
# the boundary correspondence against the input file.
find_program(MECCANO_DEBIAN_PYTHON3 NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(MECCANO_DEBIAN_PYTHON3)
  execute_process(COMMAND ${MECCANO_DEBIAN_PYTHON3} -c "import gmsh, meshio, numpy" RESULT_VARIABLE import_status
                  OUTPUT_QUIET ERROR_QUIET)
endif()
if(MECCANO_DEBIAN_PYTHON3 AND import_status EQUAL 0)
  add_test(NAME cli_outputs_read_back_by_gmsh_and_meshio
           COMMAND ${MECCANO_DEBIAN_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/read_back_outputs.py ${MECCANO_CLI_MESH_DIR} bear
                   ${MECCANO_DATA_DIR}/bear_bis.off)
  set_tests_properties(cli_outputs_read_back_by_gmsh_and_meshio PROPERTIES LABELS cli FIXTURES_REQUIRED cli_mesh)
else()
  message(NOTICE "python3-gmsh or python3-meshio not found: the mesh files are not read back by Gmsh and meshio")
endif()

# The package's headers keep their functions short (at most 80 lines, lambdas included).
if(MECCANO_DEBIAN_PYTHON3)
  add_test(NAME include_functions_at_most_80_lines
           COMMAND ${MECCANO_DEBIAN_PYTHON3} ${PROJECT_SOURCE_DIR}/benchmark/Meccano_3/longest_functions.py
                   ${PROJECT_SOURCE_DIR}/include --limit 80)
endif()

# The examples run (on CGAL's data set, extracted into the build tree).
foreach(example mesh_a_file named_parameters volume_parameterization untangle_a_mesh adaptive_refinement)
  add_test(NAME example_${example} COMMAND ${example} WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(example_${example} PROPERTIES ENVIRONMENT "CGAL_DATA_DIR=${CMAKE_BINARY_DIR}/data")
  set_tests_properties(example_${example} PROPERTIES LABELS example)
endforeach()

# The Python module, with Debian's pytest (and meshio for the round trip).
if(TARGET meccano)
  execute_process(COMMAND ${MECCANO_DEBIAN_PYTHON3} -c "import pytest, meshio, numpy" RESULT_VARIABLE import_status
                  OUTPUT_QUIET ERROR_QUIET)
  if(import_status EQUAL 0)
    add_test(NAME python_module
             COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${MECCANO_PYTHON_MODULE_DIR} MECCANO_DATA_DIR=${MECCANO_DATA_DIR}
                     ${MECCANO_DEBIAN_PYTHON3} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python_module PROPERTIES LABELS python)
  else()
    message(NOTICE "python3-pytest or python3-meshio not found: the Python module is not tested")
  endif()
endif()

# A project outside the tree builds and runs against the installed package (`cmake --install`).
find_program(MECCANO_CCACHE ccache)
add_test(NAME installed_package_builds_a_user_project
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/installed_package
                 -DUSER_PROJECT=${CMAKE_CURRENT_SOURCE_DIR}/installed_package
                 -DEXAMPLE_SOURCE=${PROJECT_SOURCE_DIR}/examples/Meccano_3/mesh_a_file.cpp
                 -DINPUT=${MECCANO_DATA_DIR}/sphere.off -DCXX=${CMAKE_CXX_COMPILER} -DLAUNCHER=${MECCANO_CCACHE}
                 -DBASEDIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/installed_package.cmake)
set_tests_properties(installed_package_builds_a_user_project PROPERTIES LABELS install TIMEOUT 900)

# The quality toolkit against an independent numpy computation, on TetGen's mesh of the armadillo.
find_program(MECCANO_TETGEN tetgen)
if(MECCANO_TETGEN AND MECCANO_DEBIAN_PYTHON3)
  add_test(NAME quality_matches_numpy_on_tetgen_armadillo
           COMMAND ${CMAKE_COMMAND} -DTETGEN=${MECCANO_TETGEN} -DMEASURE=$<TARGET_FILE:measure_mesh>
                   -DPYTHON=${MECCANO_DEBIAN_PYTHON3} -DSCRIPT=${CMAKE_CURRENT_SOURCE_DIR}/independent_quality.py
                   -DINPUT=${MECCANO_DATA_DIR}/armadillo.off -DFLAGS=-pYQ
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/tetgen_armadillo
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/quality_against_numpy.cmake)
  set_tests_properties(quality_matches_numpy_on_tetgen_armadillo PROPERTIES LABELS quality)
else()
  message(NOTICE "tetgen or Debian's python3 not found: the quality toolkit is not checked against numpy")
endif()

# The comparison's claims (TetGen through libtet, Mesh_3).
if(TARGET TetGen::TetGen)
  meccano_add_test(test_comparison)
  target_include_directories(test_comparison PRIVATE ${PROJECT_SOURCE_DIR}/benchmark/Meccano_3)
  target_link_libraries(test_comparison PRIVATE TetGen::TetGen)
else()
  message(NOTICE "TetGen's library (libtet1.5-dev) not found: the comparison's claims are not tested")
endif()
