# CheckRuppertMesh.cmake — runs ruppert-mesh for one case and checks it.
#
#   cmake -DTOOL=<ruppert-mesh> -DCASE=<name> -DDATA_DIR=<Data> -DWORK_DIR=<dir>
#         -P CheckRuppertMesh.cmake
#
# Success cases check the exit status, the one-line statistics paragraph, the
# --stats JSON (fields present, typed, consistent with each other and with
# the mesh file written) and the output file's format. Failure cases check
# the contract for bad usage and bad input: non-zero status, nothing on
# stdout, exactly one line on stderr that names the problem.
cmake_minimum_required(VERSION 3.19) # string(JSON)

foreach(var TOOL CASE DATA_DIR WORK_DIR)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "CheckRuppertMesh.cmake needs -D${var}=...")
  endif()
endforeach()
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(fail)
  string(JOIN "" text ${ARGN})
  message(FATAL_ERROR "[${CASE}] ${text}\n  stdout: ${out}\n  stderr: ${err}")
endfunction()

# Runs the tool; sets rc, out, err in the caller.
macro(run)
  execute_process(COMMAND "${TOOL}" ${ARGN}
    WORKING_DIRECTORY "${WORK_DIR}"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
endmacro()

# A failure: non-zero exit, empty stdout, one stderr line matching `pattern`.
function(expect_one_line_failure pattern)
  if(rc EQUAL 0)
    fail("expected a non-zero exit status, got 0")
  endif()
  if(NOT rc MATCHES "^[0-9]+$")
    fail("the tool did not exit normally: ${rc}")
  endif()
  if(NOT out STREQUAL "")
    fail("expected nothing on stdout")
  endif()
  string(REGEX REPLACE "\n$" "" line "${err}")
  if(line STREQUAL "" OR line MATCHES "[\n\r]")
    fail("expected exactly one line on stderr")
  endif()
  if(NOT line MATCHES "^ruppert-mesh: ")
    fail("the stderr line should start with 'ruppert-mesh: '")
  endif()
  if(NOT line MATCHES "${pattern}")
    fail("the stderr line should match '${pattern}'")
  endif()
endfunction()

# Success: exit 0; stderr holds at most warning lines; stdout is empty
# (quiet) or one paragraph on one line.
function(expect_success quiet)
  if(NOT rc EQUAL 0)
    fail("expected exit status 0, got ${rc}")
  endif()
  string(REGEX REPLACE "ruppert-mesh: warning: [^\n]*\n" "" other_stderr "${err}")
  if(NOT other_stderr STREQUAL "")
    fail("unexpected stderr output")
  endif()
  if(quiet)
    if(NOT out STREQUAL "" OR NOT err STREQUAL "")
      fail("--quiet should print nothing")
    endif()
  else()
    string(REGEX REPLACE "\n$" "" paragraph "${out}")
    if(paragraph STREQUAL "" OR paragraph MATCHES "\n")
      fail("expected a one-paragraph summary on stdout")
    endif()
    if(NOT paragraph MATCHES "triangles" OR NOT paragraph MATCHES "Steiner")
      fail("the summary should give triangles and Steiner points")
    endif()
  endif()
endfunction()

# Reads the stats JSON into json_<key> variables (in the caller) and checks
# the fields every run must have, and how they relate.
macro(read_stats file)
  if(NOT EXISTS "${file}")
    fail("--stats did not write ${file}")
  endif()
  file(READ "${file}" stats_text)
  foreach(key
      input_vertices input_segments merged_duplicate_points dropped_zero_length_segments
      dropped_repeated_segments segment_intersections points_splitting_segments
      closed_loop_faces holes_from_nesting holes_from_seeds output_vertices triangles
      segment_split_vertices triangle_split_vertices intersection_vertices steiner_points
      min_angle max_angle triangles_below_bound_at_small_input_angles points_refused_at_protected_segments
      converged seconds)
    string(JSON json_type ERROR_VARIABLE json_error TYPE "${stats_text}" ${key})
    if(json_error)
      fail("stats JSON: ${json_error}")
    endif()
    if(key STREQUAL "converged")
      if(NOT json_type STREQUAL "BOOLEAN")
        fail("stats JSON: converged should be a boolean, is ${json_type}")
      endif()
    elseif(NOT json_type STREQUAL "NUMBER")
      fail("stats JSON: ${key} should be a number, is ${json_type}")
    endif()
    string(JSON json_${key} GET "${stats_text}" ${key})
  endforeach()
  if(NOT json_triangles GREATER 0)
    fail("stats JSON: no triangles")
  endif()
  if(json_output_vertices LESS 3)
    fail("stats JSON: fewer than 3 output vertices")
  endif()
  math(EXPR steiner_sum "${json_segment_split_vertices} + ${json_triangle_split_vertices}")
  if(NOT json_steiner_points EQUAL steiner_sum)
    fail("stats JSON: steiner_points ${json_steiner_points} is not segment + triangle splits ${steiner_sum}")
  endif()
  if(json_min_angle LESS 0 OR json_min_angle GREATER 60.000000001
      OR json_max_angle LESS 59.999999999 OR json_max_angle GREATER 180
      OR json_min_angle GREATER json_max_angle)
    fail("stats JSON: impossible angles ${json_min_angle} .. ${json_max_angle}")
  endif()
  if(json_seconds LESS 0)
    fail("stats JSON: negative seconds")
  endif()
endmacro()

# min_angle >= bound (1e-9 slack) unless the engine reports triangles held
# below it by small input angles.
# Meshes `input` at 25 degrees without and with the size options in ARGN:
# the sized mesh must have at least 10 times the triangles, keep the angle
# bound, and its stats must record `value` as options.<key>.
function(expect_size_refinement input key value)
  run(${input} plain.vtu -q 25 --stats plain.json --quiet)
  expect_success(TRUE)
  read_stats("${WORK_DIR}/plain.json")
  set(plain_triangles ${json_triangles})
  run(${input} sized.vtu -q 25 ${ARGN} --stats sized.json --quiet)
  expect_success(TRUE)
  read_stats("${WORK_DIR}/sized.json")
  string(JSON recorded GET "${stats_text}" options ${key})
  if(NOT recorded STREQUAL "${value}")
    fail("stats JSON: options.${key} should be ${value}, is ${recorded}")
  endif()
  math(EXPR at_least "10 * ${plain_triangles}")
  if(json_triangles LESS at_least)
    fail("${ARGN} should refine far beyond the angle bound alone: ${json_triangles} triangles "
      "against ${plain_triangles}")
  endif()
  expect_min_angle(25)
endfunction()

function(expect_min_angle bound)
  if(json_triangles_below_bound_at_small_input_angles EQUAL 0)
    if(json_min_angle LESS "${bound}")
      fail("min_angle ${json_min_angle} below the bound ${bound}")
    endif()
  endif()
endfunction()

# The .vtu's piece header must agree with the statistics.
function(expect_vtu file)
  if(NOT EXISTS "${file}")
    fail("no output file ${file}")
  endif()
  file(STRINGS "${file}" header REGEX "<VTKFile " LIMIT_COUNT 1) # after an optional <?xml ...?> line
  if(NOT header MATCHES "<VTKFile type=\"UnstructuredGrid\"")
    fail("${file} is not a VTK XML unstructured grid")
  endif()
  # Field data (the statistics) comes first; the piece header follows it.
  file(STRINGS "${file}" header REGEX "<Piece " LIMIT_COUNT 1)
  if(NOT header MATCHES "NumberOfPoints=\"${json_output_vertices}\" +NumberOfCells=\"${json_triangles}\"")
    fail("${file}: the piece header does not match ${json_output_vertices} points, ${json_triangles} cells")
  endif()
endfunction()

function(expect_legacy_vtk file)
  if(NOT EXISTS "${file}")
    fail("no output file ${file}")
  endif()
  file(STRINGS "${file}" header LIMIT_COUNT 5 LIMIT_INPUT 512)
  string(JOIN "\n" header ${header})
  if(NOT header MATCHES "^# vtk DataFile" OR NOT header MATCHES "DATASET UNSTRUCTURED_GRID")
    fail("${file} is not a legacy VTK unstructured grid")
  endif()
endfunction()

set(square_vtp [=[<?xml version="1.0"?>
<VTKFile type="PolyData" version="0.1" byte_order="LittleEndian" header_type="UInt64">
  <PolyData>
    <Piece NumberOfPoints="4" NumberOfVerts="0" NumberOfLines="1" NumberOfStrips="0" NumberOfPolys="0">
      <Points>
        <DataArray type="Float64" NumberOfComponents="3" format="ascii">0 0 0 2 0 0 2 1 0 0 1 0</DataArray>
      </Points>
      <Lines>
        <DataArray type="Int64" Name="connectivity" format="ascii">0 1 2 3 0</DataArray>
        <DataArray type="Int64" Name="offsets" format="ascii">5</DataArray>
      </Lines>
    </Piece>
  </PolyData>
</VTKFile>
]=])

set(square_legacy_vtk [=[# vtk DataFile Version 3.0
unit square as one polygon
ASCII
DATASET POLYDATA
POINTS 4 double
0 0 0
1 0 0
1 1 0
0 1 0
POLYGONS 1 5
4 0 1 2 3
]=])

set(letter_a "${DATA_DIR}/letter-a.poly")

if(CASE STREQUAL "stats-poly")
  run("${letter_a}" mesh.vtu -q 25 --stats stats.json)
  expect_success(FALSE)
  read_stats("${WORK_DIR}/stats.json")
  if(NOT json_input_vertices EQUAL 19 OR NOT json_input_segments EQUAL 19)
    fail("letter-a.poly has 19 vertices and 19 segments, the stats say "
      "${json_input_vertices} and ${json_input_segments}")
  endif()
  if(NOT json_converged)
    fail("letter-a.poly at 25 degrees should converge")
  endif()
  expect_min_angle(24.999999999)
  if(json_output_vertices LESS json_input_vertices)
    fail("fewer output vertices than input vertices")
  endif()
  expect_vtu("${WORK_DIR}/mesh.vtu")
  string(JSON options_min_angle GET "${stats_text}" options min_angle)
  if(NOT options_min_angle EQUAL 25)
    fail("stats JSON: options.min_angle should be 25, is ${options_min_angle}")
  endif()

elseif(CASE STREQUAL "stats-lake")
  set(lake "${DATA_DIR}/lake-like.poly")
  if(NOT EXISTS "${lake}")
    set(lake "${letter_a}")
  endif()
  run("${lake}" mesh.vtk --max-edge 0.5 --stats stats.json)
  expect_success(FALSE)
  read_stats("${WORK_DIR}/stats.json")
  expect_min_angle(19.999999999)
  expect_legacy_vtk("${WORK_DIR}/mesh.vtk")

elseif(CASE STREQUAL "circumcenters")
  # --circumcenters: Ruppert's circumcenters only; on lake-like at 30 degrees
  # they make more triangles than the default placement (21 861 against
  # 12 864 off-centers when written), both meeting the bound.
  set(lake "${DATA_DIR}/lake-like.poly")
  run("${lake}" off.vtu -q 30 --stats off.json --quiet)
  expect_success(TRUE)
  read_stats("${WORK_DIR}/off.json")
  expect_min_angle(16)
  set(off_triangles ${json_triangles})
  string(JSON off_flag GET "${stats_text}" options off_centers)
  run("${lake}" circ.vtu -q 30 --circumcenters --stats circ.json --quiet)
  expect_success(TRUE)
  read_stats("${WORK_DIR}/circ.json")
  expect_min_angle(16)
  string(JSON circ_flag GET "${stats_text}" options off_centers)
  if(NOT off_flag STREQUAL "ON" OR NOT circ_flag STREQUAL "OFF")
    fail("stats JSON: options.off_centers should be true by default and false with --circumcenters, "
      "is ${off_flag} and ${circ_flag}")
  endif()
  if(NOT json_triangles GREATER off_triangles)
    fail("--circumcenters should make more triangles than off-centers on lake-like at 30 degrees: "
      "${json_triangles} against ${off_triangles}")
  endif()

elseif(CASE STREQUAL "smooth")
  # --smooth 5: the same triangles, the minimum angle not lower, the mean
  # minimum angle higher, reported in the summary and the stats JSON.
  set(lake "${DATA_DIR}/lake-like.poly")
  run("${lake}" plain.vtu -q 30 --stats plain.json --quiet)
  expect_success(TRUE)
  read_stats("${WORK_DIR}/plain.json")
  set(plain_triangles ${json_triangles})
  set(plain_min_angle ${json_min_angle})
  string(JSON plain_has_smoothing ERROR_VARIABLE no_smoothing GET "${stats_text}" smoothing)
  if(NOT no_smoothing)
    fail("stats JSON without --smooth should have no smoothing object")
  endif()
  run("${lake}" smooth.vtu -q 30 --smooth 5 --stats smooth.json)
  expect_success(FALSE)
  if(NOT out MATCHES "Smoothing \\([0-9]+ sweeps\\) moved [1-9][0-9]* of [0-9]+ free vertices: min angle [0-9.]+ -> [0-9.]+, mean min angle")
    fail("the summary should report the smoothing")
  endif()
  read_stats("${WORK_DIR}/smooth.json")
  expect_min_angle(30)
  string(JSON smooth_option GET "${stats_text}" options smooth)
  string(JSON moved GET "${stats_text}" smoothing moved_vertices)
  string(JSON sweeps GET "${stats_text}" smoothing sweeps)
  string(JSON min_before GET "${stats_text}" smoothing before min_angle)
  string(JSON min_after GET "${stats_text}" smoothing after min_angle)
  string(JSON mean_before GET "${stats_text}" smoothing before mean_min_angle)
  string(JSON mean_after GET "${stats_text}" smoothing after mean_min_angle)
  string(JSON bins LENGTH "${stats_text}" smoothing after min_angle_histogram_5deg)
  if(NOT smooth_option EQUAL 5 OR NOT moved GREATER 0 OR sweeps LESS 1 OR sweeps GREATER 5 OR NOT bins EQUAL 12)
    fail("stats JSON: options.smooth ${smooth_option} (5), moved ${moved} (> 0), sweeps ${sweeps} (1..5), "
      "histogram bins ${bins} (12)")
  endif()
  if(NOT json_triangles EQUAL plain_triangles)
    fail("--smooth changed the triangle count: ${json_triangles} against ${plain_triangles}")
  endif()
  if(min_after LESS min_before OR json_min_angle LESS plain_min_angle OR NOT mean_after GREATER mean_before)
    fail("--smooth: min angle ${min_before} -> ${min_after} (output ${json_min_angle}, without ${plain_min_angle}), "
      "mean min angle ${mean_before} -> ${mean_after}")
  endif()
  run("${lake}" bad.vtu --smooth 101)
  expect_one_line_failure("--smooth: 101 is out of range")

elseif(CASE STREQUAL "coarsen")
  # --coarsen reaches the engine: off by default (nothing removed, the stats'
  # options.coarsen false); with it free Steiner points are merged away
  # (removed_steiner_points > 0), fewer triangles, the same angle bound. With
  # --no-relocation too: coarsening does not need relocation. (Measured at 30
  # degrees on curved-blob-s1-h8-256: 836 -> 822 triangles, 7 removed; with
  # --no-relocation 968 -> 912, 28 removed.)
  set(blob "${DATA_DIR}/curved-blob-s1-h8-256.poly")
  foreach(mode relocate no-relocation)
    set(extra "")
    if(mode STREQUAL "no-relocation")
      set(extra --no-relocation)
    endif()
    run("${blob}" plain.vtu -q 30 ${extra} --stats plain.json --quiet)
    expect_success(TRUE)
    read_stats("${WORK_DIR}/plain.json")
    set(plain_triangles ${json_triangles})
    string(JSON plain_removed GET "${stats_text}" removed_steiner_points)
    string(JSON plain_option GET "${stats_text}" options coarsen)
    run("${blob}" coarse.vtu -q 30 ${extra} --coarsen --stats coarse.json --quiet)
    expect_success(TRUE)
    read_stats("${WORK_DIR}/coarse.json")
    expect_min_angle(30)
    expect_vtu("${WORK_DIR}/coarse.vtu")
    string(JSON removed GET "${stats_text}" removed_steiner_points)
    string(JSON option GET "${stats_text}" options coarsen)
    if(NOT plain_removed EQUAL 0 OR plain_option OR NOT removed GREATER 0 OR NOT option
        OR NOT json_triangles LESS plain_triangles OR NOT json_converged)
      fail("${mode}: without --coarsen removed_steiner_points ${plain_removed} (0), options.coarsen ${plain_option} "
        "(false), ${plain_triangles} triangles; with it ${removed} (> 0), ${option} (true), ${json_triangles} "
        "triangles (fewer), converged ${json_converged}")
    endif()
  endforeach()

elseif(CASE STREQUAL "no-boundary-steiner")
  # --no-boundary-steiner: letter-a's boundary keeps its 19 input vertices;
  # the inside is still refined (with off-centers: the one interior point the
  # thin glyph allows; the default locally optimal points find each of theirs
  # behind the protected outline, TestRefinement.cxx); the cost is in the stats.
  run("${letter_a}" mesh.vtu -q 30 --no-boundary-steiner --placement off-center --stats stats.json --quiet)
  expect_success(TRUE)
  read_stats("${WORK_DIR}/stats.json")
  string(JSON mode GET "${stats_text}" options segment_splitting)
  if(NOT mode STREQUAL "not-on-boundary")
    fail("stats JSON: options.segment_splitting should be not-on-boundary, is ${mode}")
  endif()
  if(NOT json_segment_split_vertices EQUAL 0 OR json_triangle_split_vertices EQUAL 0)
    fail("--no-boundary-steiner on letter-a (all segments on the boundary): ${json_segment_split_vertices} "
      "segment splits (want 0), ${json_triangle_split_vertices} interior Steiner points (want some)")
  endif()
  if(json_points_refused_at_protected_segments EQUAL 0)
    fail("at 30 degrees some points must have been refused next to letter-a's boundary")
  endif()
  expect_vtu("${WORK_DIR}/mesh.vtu")
elseif(CASE STREQUAL "quadratic")
  # --quadratic: the same mesh as without (same statistics), written as
  # VTK_QUADRATIC_TRIANGLE (type 22) cells with one node per edge. letter-a's
  # mesh is one piece with one hole (its counter), so Euler's formula
  # V - E + (T + 2) = 2 gives E = V + T edges and 2V + T nodes.
  run("${letter_a}" linear.vtu -q 25 --stats linear.json --quiet)
  expect_success(TRUE)
  read_stats("${WORK_DIR}/linear.json")
  set(linear_triangles ${json_triangles})
  set(linear_vertices ${json_output_vertices})
  string(JSON linear_flag GET "${stats_text}" options quadratic)
  expect_vtu("${WORK_DIR}/linear.vtu")
  run("${letter_a}" quadratic.vtu -q 25 --quadratic --stats quadratic.json)
  expect_success(FALSE)
  read_stats("${WORK_DIR}/quadratic.json")
  string(JSON quadratic_flag GET "${stats_text}" options quadratic)
  if(NOT linear_flag STREQUAL "OFF" OR NOT quadratic_flag STREQUAL "ON")
    fail("stats JSON: options.quadratic should be false by default and true with --quadratic, "
      "is ${linear_flag} and ${quadratic_flag}")
  endif()
  if(NOT json_triangles EQUAL linear_triangles OR NOT json_output_vertices EQUAL linear_vertices)
    fail("--quadratic should not change the mesh: ${json_triangles} triangles on "
      "${json_output_vertices} vertices against ${linear_triangles} on ${linear_vertices}")
  endif()
  math(EXPR nodes "2 * ${json_output_vertices} + ${json_triangles}")
  math(EXPR midpoints "${nodes} - ${json_output_vertices}")
  if(NOT out MATCHES "as quadratic triangles on ${nodes} nodes \\(${midpoints} at edge midpoints\\)")
    fail("the summary should say 'as quadratic triangles on ${nodes} nodes (${midpoints} at edge midpoints)'")
  endif()
  file(STRINGS "${WORK_DIR}/quadratic.vtu" header REGEX "<Piece " LIMIT_COUNT 1)
  if(NOT header MATCHES "NumberOfPoints=\"${nodes}\" +NumberOfCells=\"${json_triangles}\"")
    fail("quadratic.vtu: the piece header should give ${nodes} points and ${json_triangles} cells: "
      "${header}")
  endif()

  # The legacy writer (binary): its text headers give the counts, and the
  # CELL_TYPES section is one big-endian int32 per cell, all 22.
  run("${letter_a}" quadratic.vtk -q 25 --quadratic --quiet)
  expect_success(TRUE)
  expect_legacy_vtk("${WORK_DIR}/quadratic.vtk")
  file(READ "${WORK_DIR}/quadratic.vtk" bytes HEX)
  string(HEX "POINTS ${nodes} double\n" points_header)
  string(FIND "${bytes}" "${points_header}" at)
  if(at LESS 0)
    fail("quadratic.vtk has no 'POINTS ${nodes} double' line")
  endif()
  string(HEX "\nCELL_TYPES ${json_triangles}\n" types_header)
  string(FIND "${bytes}" "${types_header}" at)
  if(at LESS 0)
    fail("quadratic.vtk has no 'CELL_TYPES ${json_triangles}' line")
  endif()
  string(LENGTH "${types_header}" header_length)
  math(EXPR at "${at} + ${header_length}")
  math(EXPR type_length "8 * ${json_triangles}")
  string(SUBSTRING "${bytes}" ${at} ${type_length} types)
  string(REPEAT "00000016" ${json_triangles} expected_types)
  if(NOT types STREQUAL expected_types)
    fail("quadratic.vtk: every cell type should be 22 (VTK_QUADRATIC_TRIANGLE)")
  endif()
  # 6 connectivity entries per cell (legacy format 5.1: OFFSETS, CONNECTIVITY).
  math(EXPR offsets "${json_triangles} + 1")
  math(EXPR connectivity "6 * ${json_triangles}")
  string(HEX "CELLS ${offsets} ${connectivity}\n" cells_header)
  string(FIND "${bytes}" "${cells_header}" at)
  if(at LESS 0)
    fail("quadratic.vtk has no 'CELLS ${offsets} ${connectivity}' line (6 nodes per cell)")
  endif()

elseif(CASE STREQUAL "size-array")
  # --size-array: a unit square whose vertex attribute (Attribute0 of the
  # .poly) asks for edges of 0.02 at x = 0 and 0.2 at x = 1.
  file(WRITE "${WORK_DIR}/square-sized.poly"
    "4 2 1 0\n1 0 0 0.02\n2 1 0 0.2\n3 1 1 0.2\n4 0 1 0.02\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n")
  expect_size_refinement(square-sized.poly size_array Attribute0 --size-array Attribute0)
  run(square-sized.poly bad.vtu --size-array NoSuchArray --quiet)
  if(rc EQUAL 0)
    fail("--size-array with an array the input does not have must fail")
  endif()

elseif(CASE STREQUAL "size-field")
  # --size-field: the same sizes as in size-array (0.02 at x = 0, 0.2 at
  # x = 1), now from a background image (legacy STRUCTURED_POINTS, 2 x 2
  # points over the unit square) instead of the input's attribute.
  file(WRITE "${WORK_DIR}/square.poly" "4 2 0 0\n1 0 0\n2 1 0\n3 1 1\n4 0 1\n4 0\n1 1 2\n2 2 3\n3 3 4\n4 4 1\n0\n")
  file(WRITE "${WORK_DIR}/background.vtk"
    "# vtk DataFile Version 3.0\nbackground sizes\nASCII\nDATASET STRUCTURED_POINTS\nDIMENSIONS 2 2 1\n"
    "ORIGIN 0 0 0\nSPACING 1 1 1\nPOINT_DATA 4\nSCALARS h double 1\nLOOKUP_TABLE default\n0.02 0.2 0.02 0.2\n")
  expect_size_refinement(square.poly size_field background.vtk --size-field background.vtk --size-array h)
  # Mistakes: no --size-array, an array the background lacks, no such file,
  # a file that is not a dataset format.
  run(square.poly bad.vtu --size-field background.vtk --quiet)
  expect_one_line_failure("needs --size-array NAME")
  run(square.poly bad.vtu --size-field background.vtk --size-array nothere --quiet)
  expect_one_line_failure("background.vtk: no point array named nothere")
  run(square.poly bad.vtu --size-field missing.vtk --size-array h --quiet)
  expect_one_line_failure("cannot open --size-field missing.vtk")
  run(square.poly bad.vtu --size-field square.poly --size-array h --quiet)
  expect_one_line_failure("expected a .vtu, .vti, .vtp, .vts, .vtr or .vtk file")

elseif(CASE STREQUAL "input-vtp")
  file(WRITE "${WORK_DIR}/square.vtp" "${square_vtp}")
  run(square.vtp mesh.vtu --conforming -a 0.05 --stats stats.json)
  expect_success(FALSE)
  read_stats("${WORK_DIR}/stats.json")
  if(NOT json_input_vertices EQUAL 4 OR NOT json_input_segments EQUAL 4)
    fail("the closed polyline square has 4 vertices and 4 segments, the stats say "
      "${json_input_vertices} and ${json_input_segments}")
  endif()
  # 2 x 1 rectangle, area bound 0.05: at least 2 / 0.05 = 40 triangles.
  if(json_triangles LESS 40)
    fail("an area bound of 0.05 on area 2 needs at least 40 triangles, got ${json_triangles}")
  endif()
  expect_vtu("${WORK_DIR}/mesh.vtu")

elseif(CASE STREQUAL "input-legacy-vtk")
  file(WRITE "${WORK_DIR}/square.vtk" "${square_legacy_vtk}")
  run(square.vtk mesh.vtk --domain box --stats stats.json)
  expect_success(FALSE)
  read_stats("${WORK_DIR}/stats.json")
  # The bounding square adds its 4 corners to the 4 input points.
  if(json_output_vertices LESS 8)
    fail("--domain box should add the 4 corners of the bounding square")
  endif()
  string(JSON domain GET "${stats_text}" options domain)
  if(NOT domain STREQUAL "box")
    fail("stats JSON: options.domain should be box, is ${domain}")
  endif()
  expect_legacy_vtk("${WORK_DIR}/mesh.vtk")

elseif(CASE STREQUAL "holes")
  # The hole rule: a .poly means what Triangle's -p makes of it (auto =
  # seeds), --holes nesting makes the inner square of two-surfaces.poly a
  # hole; the grid keeps all nine squares under both rules.
  foreach(rule auto nesting seeds)
    run("${DATA_DIR}/two-surfaces.poly" mesh-${rule}.vtu -q 25 --holes ${rule} --stats ${rule}.json)
    expect_success(FALSE)
    read_stats("${WORK_DIR}/${rule}.json")
    string(JSON applied GET "${stats_text}" hole_rule)
    string(JSON asked GET "${stats_text}" options hole_rule)
    if(NOT asked STREQUAL rule)
      fail("stats JSON: options.hole_rule should be ${rule}, is ${asked}")
    endif()
    set(expected_rule ${rule})
    set(expected_holes 0)
    if(rule STREQUAL "auto")
      set(expected_rule seeds)
    elseif(rule STREQUAL "nesting")
      set(expected_holes 1)
    endif()
    if(NOT applied STREQUAL expected_rule OR NOT json_holes_from_nesting EQUAL expected_holes)
      fail("--holes ${rule} on two-surfaces.poly: rule ${applied}, ${json_holes_from_nesting} holes from "
        "nesting; expected ${expected_rule}, ${expected_holes}")
    endif()
    string(FIND "${out}" "(hole rule: ${expected_rule})" at)
    if(at LESS 0)
      fail("the summary does not name the hole rule ${expected_rule}: ${out}")
    endif()
  endforeach()
  foreach(grid grid-3x3.poly grid-3x3.vtp)
    run("${DATA_DIR}/${grid}" grid.vtu --no-refine --stats grid.json)
    expect_success(FALSE)
    read_stats("${WORK_DIR}/grid.json")
    if(NOT json_triangles EQUAL 18 OR NOT json_closed_loop_faces EQUAL 9)
      fail("${grid}: ${json_triangles} triangles in ${json_closed_loop_faces} faces, expected 18 in 9")
    endif()
  endforeach()

elseif(CASE STREQUAL "too-large")
  # -a 1e-12 on letter-a (area 32.856): 3.3e13 size-bound triangles, 4.6e13
  # estimated, petabytes: refused before refining, one line naming the
  # estimate and the memory, exit 1, nothing written. Under an address-space
  # limit (prlimit, where there is one) so that a check that failed to refuse
  # ends in an out-of-memory line here instead of filling the machine.
  find_program(PRLIMIT prlimit)
  set(guard)
  if(PRLIMIT)
    set(guard "${PRLIMIT}" --as=8589934592)
  endif()
  execute_process(COMMAND ${guard} "${TOOL}" "${letter_a}" mesh.vtu -a 1e-12 --stats stats.json
    WORKING_DIRECTORY "${WORK_DIR}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  expect_one_line_failure(
    "letter-a.poly: the area bound asks for about [0-9.]+e13 triangles( \\(about [0-9.]+ [TPE]B\\))?; .*(are available|32-bit indices)")
  if(NOT rc EQUAL 1)
    fail("a request too large is an input error: exit status 1, got ${rc}")
  endif()
  if(EXISTS "${WORK_DIR}/mesh.vtu" OR EXISTS "${WORK_DIR}/stats.json")
    fail("nothing should be written")
  endif()

elseif(CASE STREQUAL "max-memory")
  # --max-memory: letter-a at 1e-4 (about 460 000 triangles, 42 MB at the
  # CLI's 95 bytes each) is refused under 1M, runs with none and with 2G;
  # the stats record the limit in bytes (0: the available memory, -1: none).
  run("${letter_a}" small.vtu -a 1e-4 --max-memory 1M)
  expect_one_line_failure("the area bound asks for about 4[0-9]+ triangles \\(about [0-9]+ MB\\); the memory limit is 1.0 MB")
  if(NOT rc EQUAL 1 OR EXISTS "${WORK_DIR}/small.vtu")
    fail("--max-memory 1M: exit status 1 and nothing written, got ${rc}")
  endif()
  foreach(limit none 2G 0)
    run("${letter_a}" mesh-${limit}.vtu -a 1e-4 --max-memory ${limit} --stats ${limit}.json --quiet)
    expect_success(TRUE)
    read_stats("${WORK_DIR}/${limit}.json")
    string(JSON recorded GET "${stats_text}" options max_memory)
    set(expected_bytes ${limit})
    if(limit STREQUAL "none")
      set(expected_bytes -1)
    elseif(limit STREQUAL "2G")
      set(expected_bytes 2147483648)
    endif()
    if(NOT recorded EQUAL expected_bytes OR NOT json_converged OR json_triangles LESS 400000)
      fail("--max-memory ${limit}: options.max_memory ${recorded} (want ${expected_bytes}), "
        "${json_triangles} triangles, converged ${json_converged}")
    endif()
    expect_vtu("${WORK_DIR}/mesh-${limit}.vtu")
  endforeach()
  # Sizes: plain bytes, K/M/G/T with an optional B; anything else is a usage error.
  run("${letter_a}" bytes.vtu -a 0.1 --max-memory=1048576000 --stats bytes.json --quiet)
  expect_success(TRUE)
  read_stats("${WORK_DIR}/bytes.json")
  string(JSON recorded GET "${stats_text}" options max_memory)
  if(NOT recorded EQUAL 1048576000)
    fail("--max-memory=1048576000: options.max_memory ${recorded}")
  endif()
  foreach(bad 12X lots 1.5.2G 2Q)
    run("${letter_a}" bad.vtu --max-memory "${bad}")
    expect_one_line_failure("--max-memory: '${bad}' is not a size")
    if(NOT rc EQUAL 2)
      fail("--max-memory '${bad}': a usage error, exit status 2, got ${rc}")
    endif()
  endforeach()
  # Below the table's -1 (none) or above its 2^53 bytes: out of range.
  foreach(bad -5M -2 9000T)
    run("${letter_a}" bad.vtu --max-memory "${bad}")
    expect_one_line_failure("--max-memory: ${bad} is out of range")
    if(NOT rc EQUAL 2)
      fail("--max-memory '${bad}': a usage error, exit status 2, got ${rc}")
    endif()
  endforeach()

elseif(CASE STREQUAL "threads")
  # -j 2 refines in two parts: about the same triangles as -j 1 (3%), the
  # same bounds (the verifier's checks of it are in TestParallelMesher).
  run("${DATA_DIR}/lake-like.poly" one.vtu -q 30 -a 0.0002 --stats one.json --quiet)
  expect_success(TRUE)
  read_stats("${WORK_DIR}/one.json")
  set(serial_triangles ${json_triangles})
  run("${DATA_DIR}/lake-like.poly" two.vtu -q 30 -a 0.0002 -j 2 --stats two.json --quiet)
  expect_success(TRUE)
  read_stats("${WORK_DIR}/two.json")
  string(JSON threads GET "${stats_text}" options threads)
  if(NOT threads EQUAL 2 OR NOT json_converged)
    fail("-j 2: options.threads ${threads}, converged ${json_converged}")
  endif()
  math(EXPR low "${serial_triangles} * 97 / 100")
  math(EXPR high "${serial_triangles} * 103 / 100")
  if(json_triangles LESS low OR json_triangles GREATER high)
    fail("-j 2: ${json_triangles} triangles, serial ${serial_triangles}")
  endif()
  run("${letter_a}" mesh.vtu -j 0)
  expect_one_line_failure("-j: 0 is out of range")

elseif(CASE STREQUAL "placement")
  # --placement: the placement reaches the engine (top-level placement, what
  # the filter applied) and the stats record what was asked (options);
  # --circumcenters is --placement circumcenter (the same mesh); the last of
  # two wins; a bad name is a usage error.
  foreach(where off-center circumcenter locally-optimal)
    run("${letter_a}" ${where}.vtu -q 28 -a 0.05 --placement ${where} --stats ${where}.json --quiet)
    expect_success(TRUE)
    read_stats("${WORK_DIR}/${where}.json")
    expect_min_angle(28)
    string(JSON applied GET "${stats_text}" placement)
    string(JSON asked GET "${stats_text}" options placement)
    string(JSON off_flag GET "${stats_text}" options off_centers)
    set(expected_flag ON)
    if(where STREQUAL "circumcenter")
      set(expected_flag OFF)
    endif()
    if(NOT applied STREQUAL where OR NOT asked STREQUAL where OR NOT off_flag STREQUAL expected_flag)
      fail("--placement ${where}: placement ${applied}, options.placement ${asked}, options.off_centers ${off_flag}")
    endif()
    expect_vtu("${WORK_DIR}/${where}.vtu")
    set(${where}_triangles ${json_triangles})
  endforeach()
  run("${letter_a}" synonym.vtu -q 28 -a 0.05 --circumcenters --stats synonym.json --quiet)
  expect_success(TRUE)
  read_stats("${WORK_DIR}/synonym.json")
  string(JSON applied GET "${stats_text}" placement)
  if(NOT applied STREQUAL "circumcenter" OR NOT json_triangles EQUAL circumcenter_triangles)
    fail("--circumcenters: placement ${applied} with ${json_triangles} triangles; --placement circumcenter "
      "made ${circumcenter_triangles}")
  endif()
  run("${letter_a}" last.vtu --circumcenters --placement=locally-optimal --stats last.json --quiet)
  expect_success(TRUE)
  read_stats("${WORK_DIR}/last.json")
  string(JSON applied GET "${stats_text}" placement)
  if(NOT applied STREQUAL "locally-optimal")
    fail("--circumcenters --placement=locally-optimal: the last wins, placement is ${applied}")
  endif()
  run("${letter_a}" bad.vtu --placement midpoint)
  expect_one_line_failure("--placement: 'midpoint' is not one of off-center, circumcenter, locally-optimal")
  if(NOT rc EQUAL 2)
    fail("--placement midpoint: a usage error, exit status 2, got ${rc}")
  endif()

elseif(CASE STREQUAL "max-angle")
  # --max-angle: the bound reaches the engine (max_angle_bound, what the
  # filter gave it; 0 without one); a bound the engine cannot meet (at or
  # below 60 degrees) is its one-line error with the input exit status; a
  # value that is not a number is a usage error.
  run("${letter_a}" plain.vtu -q 25 --stats plain.json --quiet)
  expect_success(TRUE)
  read_stats("${WORK_DIR}/plain.json")
  string(JSON bound GET "${stats_text}" max_angle_bound)
  string(JSON above GET "${stats_text}" triangles_above_max_angle_at_input_angles)
  if(NOT bound EQUAL 0 OR NOT above EQUAL 0)
    fail("without --max-angle: max_angle_bound ${bound} (want 0), triangles above it ${above} (want 0)")
  endif()
  run("${letter_a}" bounded.vtu -q 25 --max-angle 120 --stats bounded.json)
  expect_success(FALSE)
  read_stats("${WORK_DIR}/bounded.json")
  string(JSON bound GET "${stats_text}" max_angle_bound)
  string(JSON asked GET "${stats_text}" options max_angle)
  string(JSON above TYPE "${stats_text}" triangles_above_max_angle_at_input_angles)
  if(NOT bound EQUAL 120 OR NOT asked EQUAL 120 OR NOT above STREQUAL "NUMBER")
    fail("--max-angle 120: max_angle_bound ${bound}, options.max_angle ${asked}, "
      "triangles_above_max_angle_at_input_angles a ${above}")
  endif()
  if(NOT out MATCHES "\\(bound 25\\.00, at most 120\\.00\\)")
    fail("the summary should give both bounds: '(bound 25.00, at most 120.00)'")
  endif()
  expect_min_angle(25)
  expect_vtu("${WORK_DIR}/bounded.vtu")
  run("${letter_a}" bad.vtu --max-angle 50)
  expect_one_line_failure("maximum angle must be above 60 degrees")
  if(NOT rc EQUAL 1 OR EXISTS "${WORK_DIR}/bad.vtu")
    fail("--max-angle 50: the engine's error, exit status 1 and nothing written, got ${rc}")
  endif()
  run("${letter_a}" bad.vtu --max-angle wide)
  expect_one_line_failure("--max-angle: 'wide' is not a number")
  if(NOT rc EQUAL 2)
    fail("--max-angle wide: a usage error, exit status 2, got ${rc}")
  endif()

elseif(CASE STREQUAL "trace")
  # --trace: a CSV with the documented header and, once the engine samples,
  # one row of five whole or real numbers per sample, the Steiner points
  # growing up to the mesh's; an unwritable file is one line, exit status 1.
  set(lake "${DATA_DIR}/lake-like.poly")
  run("${lake}" mesh.vtu -q 30 --trace trace.csv --stats stats.json --quiet)
  expect_success(TRUE)
  read_stats("${WORK_DIR}/stats.json")
  string(JSON traced GET "${stats_text}" options trace)
  if(NOT traced STREQUAL "trace.csv")
    fail("stats JSON: options.trace should be trace.csv, is ${traced}")
  endif()
  if(NOT EXISTS "${WORK_DIR}/trace.csv")
    fail("--trace did not write trace.csv")
  endif()
  file(STRINGS "${WORK_DIR}/trace.csv" rows)
  list(POP_FRONT rows header)
  if(NOT header STREQUAL "steiner_points,triangles,min_angle_deg,encroached_queue,bad_queue")
    fail("trace.csv header: '${header}'")
  endif()
  set(previous 0)
  foreach(row IN LISTS rows)
    if(NOT row MATCHES "^([0-9]+),([0-9]+),([0-9.eE+-]+),([0-9]+),([0-9]+)$")
      fail("trace.csv row '${row}' is not five numbers")
    endif()
    set(steiner ${CMAKE_MATCH_1})
    if(steiner LESS previous OR steiner GREATER json_steiner_points)
      fail("trace.csv: steiner_points ${steiner} after ${previous} (the mesh has ${json_steiner_points})")
    endif()
    set(previous ${steiner})
  endforeach()
  run("${lake}" mesh.vtu --trace missing-directory/trace.csv)
  expect_one_line_failure("cannot write the trace file missing-directory/trace.csv")
  if(NOT rc EQUAL 1)
    fail("--trace into a missing directory: exit status 1, got ${rc}")
  endif()

elseif(CASE STREQUAL "refusals")
  # The refusals by cause and where the first happened: numbers, as many
  # places as refusals up to the 8 the engine records, each with a cause
  # the engine names; the summary mentions them when there are any.
  run("${DATA_DIR}/lake-like.poly" mesh.vtu -q 33 --stats stats.json)
  expect_success(FALSE)
  read_stats("${WORK_DIR}/stats.json")
  set(total 0)
  foreach(key refused_at_resolution_limit refused_thin_fan refused_boundary_rounding)
    string(JSON n GET "${stats_text}" ${key})
    if(NOT n MATCHES "^[0-9]+$")
      fail("stats JSON: ${key} should be a count, is ${n}")
    endif()
    math(EXPR total "${total} + ${n}")
  endforeach()
  string(JSON places LENGTH "${stats_text}" first_refusals)
  set(expected_places ${total})
  if(total GREATER 8)
    set(expected_places 8)
  endif()
  if(NOT places EQUAL expected_places)
    fail("stats JSON: ${places} first_refusals for ${total} refusals (want ${expected_places})")
  endif()
  if(places GREATER 0)
    math(EXPR last "${places} - 1")
    foreach(i RANGE ${last})
      string(JSON x GET "${stats_text}" first_refusals ${i} x)
      string(JSON y GET "${stats_text}" first_refusals ${i} y)
      string(JSON cause GET "${stats_text}" first_refusals ${i} cause)
      if(NOT cause MATCHES "^(resolution-limit|thin-fan|boundary-rounding)$" OR NOT x MATCHES "^[-0-9.eE+]+$"
          OR NOT y MATCHES "^[-0-9.eE+]+$")
        fail("stats JSON: first_refusals[${i}] is (${x}, ${y}) ${cause}")
      endif()
    endforeach()
    if(NOT out MATCHES "; ${total} splits? refused \\([^)]*first at \\(")
      fail("the summary should say '${total} splits refused (...; first at (x, y))'")
    endif()
  elseif(out MATCHES "refused")
    fail("no refusals, but the summary mentions some")
  endif()

elseif(CASE STREQUAL "bad-holes")
  run("${letter_a}" mesh.vtu --holes parity)
  expect_one_line_failure("--holes: 'parity' is not one of auto, nesting, seeds")

elseif(CASE STREQUAL "help")
  run(--help)
  if(NOT rc EQUAL 0 OR NOT err STREQUAL "")
    fail("--help should exit 0 and print nothing on stderr")
  endif()
  foreach(word "usage: ruppert-mesh INPUT OUTPUT" "-q" "-a" "--max-edge" "-S" "--domain" "--holes" "--threads"
      "--conforming" "--circumcenters" "--no-boundary-steiner" "--no-segment-steiner" "--quadratic" "--smooth"
      "--stats" "--quiet" "--max-memory")
    string(FIND "${out}" "${word}" at)
    if(at LESS 0)
      fail("--help does not mention ${word}")
    endif()
  endforeach()

elseif(CASE STREQUAL "quiet")
  run("${letter_a}" mesh.vtu --quiet -a 0.001 -S 5 --stats stats.json)
  expect_success(TRUE)
  read_stats("${WORK_DIR}/stats.json")
  if(json_steiner_points GREATER 5)
    fail("-S 5: ${json_steiner_points} Steiner points")
  endif()
  if(json_converged)
    fail("-S 5 with -a 0.001 cannot converge")
  endif()

elseif(CASE STREQUAL "bad-option")
  run("${letter_a}" mesh.vtu --bogus)
  expect_one_line_failure("unknown option --bogus")

elseif(CASE STREQUAL "missing-value")
  run("${letter_a}" mesh.vtu -q)
  expect_one_line_failure("-q needs a value")

elseif(CASE STREQUAL "bad-number")
  run("${letter_a}" mesh.vtu -a abc)
  expect_one_line_failure("-a: 'abc' is not a number")

elseif(CASE STREQUAL "out-of-range")
  run("${letter_a}" mesh.vtu -q 50)
  expect_one_line_failure("-q: 50 is out of range")

elseif(CASE STREQUAL "wrong-arguments")
  run("${letter_a}")
  expect_one_line_failure("expected INPUT and OUTPUT")

elseif(CASE STREQUAL "bad-extension")
  run("${letter_a}" mesh.txt)
  expect_one_line_failure("mesh.txt: unsupported extension")

elseif(CASE STREQUAL "missing-input")
  run(no-such-file.poly mesh.vtu)
  expect_one_line_failure("no-such-file.poly")
  if(EXISTS "${WORK_DIR}/mesh.vtu")
    fail("no output should be written")
  endif()

elseif(CASE STREQUAL "malformed-input")
  file(WRITE "${WORK_DIR}/broken.poly" "3 2 0 0\n0 0 0\n1 1 zero\n2 0 1\n0 0\n0\n")
  run(broken.poly mesh.vtu)
  expect_one_line_failure("broken.poly:3: ")
  if(EXISTS "${WORK_DIR}/mesh.vtu")
    fail("no output should be written")
  endif()

elseif(CASE STREQUAL "degenerate-input")
  file(WRITE "${WORK_DIR}/collinear.poly" "3 2 0 0\n0 0 0\n1 1 1\n2 2 2\n2 0\n0 0 1\n1 1 2\n0\n")
  run(collinear.poly mesh.vtu)
  expect_one_line_failure(".")

else()
  message(FATAL_ERROR "unknown CASE ${CASE}")
endif()
