# cmake -DPROGRAM=meccano_mesh_3 -DDATA_DIR=dir -DWORK=dir -DCASE=name -P hardening_case.cmake
# One case of the fault campaign of the command-line program: the malformed or extreme input is
# written here, the program run on it, and its exit status, its words and the files it left checked.
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")

# run(status regex args...): runs the program in WORK and checks its exit status and output.
function(run expected regex)
  execute_process(COMMAND ${PROGRAM} ${ARGN} WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE status
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${PROGRAM} ${ARGN}: ${status}\n${out}${err}")
  if(NOT "${status}" STREQUAL "${expected}")
    message(FATAL_ERROR "exit status ${status}, expected ${expected}")
  endif()
  if(NOT "${out}${err}" MATCHES "${regex}")
    message(FATAL_ERROR "output does not match '${regex}'")
  endif()
  set(output "${out}${err}" PARENT_SCOPE)
endfunction()

function(expect_absent)
  foreach(f IN LISTS ARGN)
    if(EXISTS "${WORK}/${f}")
      message(FATAL_ERROR "${f} was written")
    endif()
  endforeach()
  file(GLOB temporaries "${WORK}/.*tmp*")
  if(temporaries)
    message(FATAL_ERROR "temporary files left: ${temporaries}")
  endif()
endfunction()

function(expect_content file content)
  file(READ "${WORK}/${file}" now)
  if(NOT now STREQUAL content)
    message(FATAL_ERROR "${file} was changed")
  endif()
endfunction()

# An octahedron with its vertices at +-s on the axes; its x coordinates are `x_plus`, `x_minus`
# and `x_zero` (to move it).
function(write_octahedron file s x_plus x_minus x_zero)
  file(WRITE "${WORK}/${file}" "OFF\n6 8 0\n${x_plus} 0 0\n${x_minus} 0 0\n${x_zero} ${s} 0\n${x_zero} -${s} 0\n"
       "${x_zero} 0 ${s}\n${x_zero} 0 -${s}\n3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n")
endfunction()
function(write_scaled_octahedron file s)
  write_octahedron(${file} ${s} ${s} -${s} 0)
endfunction()

set(ply_header "ply\nformat ascii 1.0\nelement vertex 4\nproperty float x\nproperty float y\nproperty float z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n")
set(obj_points "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\n")
# A file with a face index out of range is refused, the face and the index named, nothing written.
function(expect_index_refused file content)
  file(WRITE "${WORK}/${file}" "${content}")
  run(3 "unreadable_input\\): face [0-9]+ refers to point -?[0-9]+, which does not exist \\(4 points" ${file} -o out.mesh)
  expect_absent(out.mesh)
endfunction()

if(CASE STREQUAL "obj_index_zero")
  expect_index_refused(in.obj "${obj_points}f 0 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n")
elseif(CASE STREQUAL "obj_index_past_the_last")
  expect_index_refused(in.obj "${obj_points}f 1 3 2\nf 1 2 5\nf 1 4 3\nf 2 3 4\n")
elseif(CASE STREQUAL "ply_index_negative")
  expect_index_refused(in.ply "${ply_header}3 0 2 1\n3 0 1 -3\n3 0 3 2\n3 1 2 3\n")
elseif(CASE STREQUAL "ply_index_out_of_range")
  expect_index_refused(in.ply "${ply_header}3 0 2 1\n3 0 1 4\n3 0 3 400000\n3 1 2 3\n")
elseif(CASE STREQUAL "off_counts_beyond_the_file")
  file(WRITE "${WORK}/in.off" "OFF\n1000000000 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
  run(3 "unreadable_input.*header announces 1000000000 points, 4 faces, more than its [0-9]+ bytes" in.off -o out.mesh)
  expect_absent(out.mesh)
elseif(CASE STREQUAL "off_face_count_beyond_the_file")
  # A face's own count (the reader would size the face by it first); the last line has no newline.
  file(WRITE "${WORK}/in.off" "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3000000000 0 1 3\n3 0 3 2\n3 1 2 3")
  run(3 "unreadable_input.*face 1 announces 3000000000 vertices" in.off -o out.mesh)
  expect_absent(out.mesh)
  file(WRITE "${WORK}/fine.off" "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3")
  run(0 "accepted" fine.off --check)
elseif(CASE STREQUAL "ply_header_malformed")
  # expect_ply_header_refused(file, header line replaced, by, what the refusal says)
  function(expect_ply_header_refused file from to regex)
    string(REPLACE "${from}" "${to}" header "${ply_header}")
    file(WRITE "${WORK}/${file}" "${header}3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
    run(3 "unreadable_input.*${regex}" ${file})
  endfunction()
  expect_ply_header_refused(in.ply "element face 4" "element face 2000000000"
                            "header announces 4 vertex records, 2000000000 face elements")
  # An element of no property and a negative count (found by the fuzzer: CGAL's reader looped over
  # 2^64 empty items), one of no property counted beyond the file.
  expect_ply_header_refused(negative.ply "element face 4" "element ve0 -1 0\nelement face 4"
                            "header announces -1 ve0 elements")
  expect_ply_header_refused(empty.ply "element face 4" "element empty 1000000\nelement face 4"
                            "header announces 4 vertex records, 1000000 empty elements")
  # A property before any element (also the fuzzer's: CGAL's reader took the last of no element).
  expect_ply_header_refused(orphan.ply "element vertex 4" "elemen vertex 4" "header has a property before any element")
  # Integer coordinates (the fuzzer's: CGAL's reader takes them as floating-point unchecked), also
  # as a list; integers elsewhere in a vertex are fine.
  expect_ply_header_refused(int.ply "property float x" "property int32 x" "vertex coordinate x is of type int32")
  expect_ply_header_refused(list.ply "property float z" "property list uchar float z" "vertex coordinate z is of type list")
  string(REPLACE "property float z\n" "property float z\nproperty int32 w\n" header "${ply_header}")
  string(REPLACE "0 0 0\n1 0 0\n0 1 0\n0 0 1\n" "0 0 0 7\n1 0 0 7\n0 1 0 7\n0 0 1 7\n" header "${header}")
  file(WRITE "${WORK}/extra.ply" "${header}3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n")
  run(0 "accepted" extra.ply --check)
elseif(CASE STREQUAL "scale_and_offset")
  # Solids of extreme sizes are meshed in a unit box: scaled by 2^1000 and 2^-1000 (printed exactly),
  # the same mesh; extreme scales and offsets mesh as well as the unit solid.
  write_scaled_octahedron(large.off 1.0715086071862673e+301)
  write_scaled_octahedron(small.off 9.3326361850321888e-302)
  run(0 "0 after optimization" large.off)
  string(REGEX MATCH "[0-9]+ tetrahedra.*Mean ratio: min [0-9.]+, mean [0-9.]+" large "${output}")
  run(0 "0 after optimization" small.off)
  string(REGEX MATCH "[0-9]+ tetrahedra.*Mean ratio: min [0-9.]+, mean [0-9.]+" small "${output}")
  if(NOT large STREQUAL small)
    message(FATAL_ERROR "2^1000: '${large}', 2^-1000: '${small}'")
  endif()
  write_scaled_octahedron(e300.off 1e300)
  write_scaled_octahedron(e-300.off 1e-300)
  write_scaled_octahedron(e140.off 1e140)
  write_octahedron(offset.off 1 1000000000001 999999999999 1000000000000)
  write_scaled_octahedron(unit.off 1)
  foreach(f unit.off e300.off e-300.off e140.off offset.off)
    run(0 "0 after optimization.*Mean ratio: min 0\\.[1-9]" ${f} --stats ${f}.json)
  endforeach()
elseif(CASE STREQUAL "output_is_the_input")
  write_scaled_octahedron(in.off 1)
  file(READ "${WORK}/in.off" before)
  foreach(option -o --vtu --parameterization --stats --patches --flattened)
    run(2 "${option} 'in.off' is the input file" in.off ${option} in.off)
    expect_content(in.off "${before}")
  endforeach()
  file(CREATE_LINK "${WORK}/in.off" "${WORK}/link.off" SYMBOLIC)
  run(2 "is the input file" in.off -o link.off)
  expect_content(in.off "${before}")
elseif(CASE STREQUAL "outputs_name_one_file")
  write_scaled_octahedron(in.off 1)
  run(2 "-o and --vtu name the same file" in.off -o out.mesh --vtu out.mesh)
  expect_absent(out.mesh)
  run(2 "-o needs a value, not '--quiet'" in.off -o --quiet)
  expect_absent(--quiet)
  # An empty argument (run() would drop it).
  execute_process(COMMAND ${PROGRAM} in.off -o "" WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status STREQUAL "2" OR NOT err MATCHES "-o needs a value, not ''")
    message(FATAL_ERROR "-o '': exit status ${status}, ${err}")
  endif()
  run(2 "--stats needs a value" in.off --stats)
elseif(CASE STREQUAL "full_disk")
  write_scaled_octahedron(in.off 1)
  run(5 "output_failed: could not write /dev/full" in.off --quiet -o /dev/full)
  run(5 "output_failed: could not write /dev/full" in.off --quiet --stats /dev/full)
elseif(CASE STREQUAL "one_output_fails")
  # The other outputs are not written, and what was there is left as it was.
  write_scaled_octahedron(in.off 1)
  file(WRITE "${WORK}/out.mesh" "kept")
  run(5 "output_failed: cannot create .*no file written" in.off --quiet -o out.mesh --stats out.json --vtu missing/out.vtu)
  expect_content(out.mesh "kept")
  expect_absent(out.json)
elseif(CASE STREQUAL "memory_limit")
  write_scaled_octahedron(in.off 1)
  run(5 "refinement_limit_reached: more than [0-9]+ tetrahedra would be needed.*memory limit is 0.01 GiB" in.off
      --relative-tolerance 1e-7 --max-level 1000 --max-memory 0.01 -o out.mesh)
  expect_absent(out.mesh)
  run(2 "--max-memory must be a positive number" in.off --max-memory -1)
elseif(CASE STREQUAL "repair_rounds_bounded")
  # A prism on regular 100-gon caps (the rotation by 2 pi / 100 in fixed point), of thin wedges: the
  # repairs asked for are bounded in work.
  set(n 100)
  math(EXPR last "${n} - 1")
  set(x 1000000000)
  set(y 0)
  set(bottom "${n}")
  set(top "${n}")
  set(low "")
  set(high "")
  set(sides "")
  foreach(i RANGE ${last})
    string(APPEND low "${x}e-9 ${y}e-9 0\n")
    string(APPEND high "${x}e-9 ${y}e-9 1\n")
    math(EXPR next_x "(998026728 * ${x} - 62790520 * ${y}) / 1000000000")
    math(EXPR y "(62790520 * ${x} + 998026728 * ${y}) / 1000000000")
    set(x ${next_x})
    math(EXPR j "(${i} + 1) % ${n}")
    math(EXPR i2 "${i} + ${n}")
    math(EXPR j2 "${j} + ${n}")
    math(EXPR r "${last} - ${i}")
    string(APPEND bottom " ${r}")
    string(APPEND top " ${i2}")
    string(APPEND sides "4 ${i} ${j} ${j2} ${i2}\n")
  endforeach()
  math(EXPR nv "2 * ${n}")
  math(EXPR nf "${n} + 2")
  file(WRITE "${WORK}/prism.off" "OFF\n${nv} ${nf} 0\n${low}${high}${bottom}\n${top}\n${sides}")
  # A clear answer, a mesh or a failure that says so, within the test's time limit.
  execute_process(COMMAND ${PROGRAM} prism.off --repair-rounds 100000 --relative-tolerance 0.01
                  WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${status}: ${out}${err}")
  if(NOT ((status STREQUAL "0" AND out MATCHES "0 after optimization") OR
          (status STREQUAL "5" AND err MATCHES "inverted_tetrahedra: [0-9]+ tetrahedra are left inverted")))
    message(FATAL_ERROR "exit status ${status}: neither a mesh nor a failure that says why")
  endif()
elseif(CASE STREQUAL "signals")
  # SIGINT, SIGTERM and SIGHUP at several points of a run: early (a 20th of the meshing), in the
  # middle, and at the moment each output's temporary appears (watched for, not timed: on a loaded
  # machine a timed shot misses the writing). A run the signal stops exits 128 + the signal, says
  # where it was, leaves the files that were there as they were and no temporary; one that finished
  # first wrote complete files.
  set(args ${DATA_DIR}/armadillo.off -o out.mesh --vtu out.vtu --stats out.json)
  run(0 "total [0-9]+\\.[0-9][0-9]" ${args})
  string(REGEX MATCH "total ([0-9]+)\\.([0-9][0-9])" _ "${output}")
  math(EXPR meshed "${CMAKE_MATCH_1} * 1000 + ${CMAKE_MATCH_2} * 10")
  function(expect_complete) # by how the files end (the VTU's binary data hold NULs: not read whole)
    foreach(f "out.mesh;\nEnd\n$" "out.vtu;</VTKFile>\n$")
      list(GET f 0 name)
      list(GET f 1 ending)
      file(SIZE "${WORK}/${name}" size)
      math(EXPR from "${size} - 12")
      file(READ "${WORK}/${name}" last OFFSET ${from})
      if(NOT last MATCHES "${ending}")
        message(FATAL_ERROR "a finished run left ${name} incomplete")
      endif()
    endforeach()
    if(NOT EXISTS "${WORK}/out.json")
      message(FATAL_ERROR "a finished run left no out.json")
    endif()
  endfunction()
  expect_complete()
  # signal_when.sh SIGNAL PATTERN program args...: the program replaces the shell (its signals as
  # they were; a background job of a script would ignore SIGINT), while a watcher sends the signal
  # once a file matching PATTERN exists, or gives up when the program has ended.
  file(WRITE "${WORK}/signal_when.sh" [=[
signal=$1 pattern=$2
shift 2
program=$$
(
  while read -r state < /proc/$program/stat 2>/dev/null; do
    case "$state" in *") Z "*) exit 0 ;; esac
    for f in $pattern; do
      if [ -e "$f" ]; then kill -s "$signal" $program; exit 0; fi
    done
  done
) > /dev/null 2>&1 &
exec "$@"
]=])
  set(stopped_while_writing 0)
  foreach(shot "INT;130;${meshed}/20" "TERM;143;${meshed}/2" "HUP;129;.out.mesh.tmp-*" "INT;130;.out.vtu.tmp-*"
               "TERM;143;.out.json.tmp-*")
    list(GET shot 0 signal)
    list(GET shot 1 expected)
    list(GET shot 2 at)
    if(at MATCHES "tmp")
      set(command sh signal_when.sh ${signal} "${at}")
      set(writing TRUE)
    else()
      math(EXPR at "${at}")
      math(EXPR seconds "${at} / 1000")
      math(EXPR milliseconds "1000 + ${at} % 1000")
      string(SUBSTRING "${milliseconds}" 1 3 milliseconds)
      set(at "${seconds}.${milliseconds} s")
      set(command timeout --preserve-status -s ${signal} ${seconds}.${milliseconds})
      set(writing FALSE)
    endif()
    file(WRITE "${WORK}/out.mesh" "kept")
    file(WRITE "${WORK}/out.vtu" "kept")
    file(REMOVE "${WORK}/out.json")
    execute_process(COMMAND ${command} ${PROGRAM} ${args}
                    WORKING_DIRECTORY "${WORK}" RESULT_VARIABLE status ERROR_VARIABLE err OUTPUT_QUIET)
    string(REGEX MATCH "stopped by SIG[A-Z]+ [^;]*; no file written" said "${err}")
    message("SIG${signal} at ${at}: ${status}, ${said}")
    if(status STREQUAL expected AND said MATCHES "^stopped by SIG${signal} ")
      expect_content(out.mesh "kept")
      expect_content(out.vtu "kept")
      expect_absent(out.json)
      if(said MATCHES "while writing the files")
        math(EXPR stopped_while_writing "${stopped_while_writing} + 1")
      endif()
    elseif(status STREQUAL "0" AND writing)
      expect_complete()
    else()
      message(FATAL_ERROR "SIG${signal}: exit status ${status}, expected ${expected} and the line saying so: ${err}")
    endif()
  endforeach()
  # The temporary of out.mesh appears before out.vtu's long write: that shot cannot miss.
  if(stopped_while_writing EQUAL 0)
    message(FATAL_ERROR "no signal arrived while the files were written")
  endif()
else()
  message(FATAL_ERROR "unknown case ${CASE}")
endif()
