# cmake -DTETGEN=... -DMEASURE=... -DPYTHON=... -DSCRIPT=... -DINPUT=model.off -DFLAGS=-pYQ
#       -DWORK=dir -P quality_against_numpy.cmake
# Meshes INPUT with TetGen, measures the mesh with the package's toolkit (measure_mesh) and checks
# the figures against an independent numpy computation.
file(MAKE_DIRECTORY "${WORK}")
get_filename_component(name "${INPUT}" NAME_WE)
file(COPY "${INPUT}" DESTINATION "${WORK}")
get_filename_component(file "${INPUT}" NAME)
execute_process(COMMAND ${TETGEN} ${FLAGS} ${file} WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "tetgen failed (${status})")
endif()
execute_process(COMMAND ${MEASURE} ${name}.1.ele WORKING_DIRECTORY "${WORK}"
                OUTPUT_FILE ${name}.json RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "measure_mesh failed (${status})")
endif()
execute_process(COMMAND ${PYTHON} ${SCRIPT} ${name}.1 ${name}.json WORKING_DIRECTORY "${WORK}"
                RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the toolkit's figures differ from numpy's")
endif()
