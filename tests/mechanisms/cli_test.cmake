# The frontier command line end to end: each case runs the real program and checks its exit status, its
# message and the files it leaves. Run by CTest as `cmake -DFRONTIER=... -DWORK=... -P cli_test.cmake`.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
# The failures found, as one text: a run's output may hold semicolons, which would split a list.
set(failures "")
function(fail text)
  set(failures "${failures}\n---\n${text}" PARENT_SCOPE)
endfunction()

# A run whose status the checks below decide, kept as ${name}_status and ${name}_output (stdout, then
# stderr). Whatever it is, every line it prints on stderr starts with "frontier: " or is indented under one:
# a message of several lines (or several messages) never leaves a line that does not say where it is from.
function(run name)
  execute_process(COMMAND ${FRONTIER} ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err
                  WORKING_DIRECTORY ${WORK})
  string(REGEX REPLACE "\n(frontier: | )[^\n]*" "" unprefixed "\n${err}")
  if(NOT unprefixed MATCHES "^\n*$")
    fail("${name}: stderr lines without 'frontier: ' and not indented:${unprefixed}")
  endif()
  set(${name}_status "${status}" PARENT_SCOPE)
  set(${name}_output "${out}${err}" PARENT_SCOPE)
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

# A run that must end with `expected_status` and print (on stdout or stderr) something matching `pattern`.
function(expect name expected_status pattern)
  run(${name} ${ARGN})
  if(NOT ${name}_status EQUAL expected_status)
    fail("${name}: exit ${${name}_status}, expected ${expected_status}\n${${name}_output}")
  elseif(NOT "${${name}_output}" MATCHES "${pattern}")
    fail("${name}: output does not match '${pattern}':\n${${name}_output}")
  endif()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

# A run refused with `expected_status` and a message matching `pattern` leaves no output folder (it is made
# only when there is something to write in it): ${WORK}/${name}, passed as --out right after the command.
function(expect_refused name expected_status pattern command)
  expect(${name} ${expected_status} "${pattern}" ${command} --out ${WORK}/${name} ${ARGN})
  if(EXISTS ${WORK}/${name})
    fail("${name}: the refused run left its output folder behind")
  endif()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

# The text of a file that a run wrote, or "" if it is missing (expect_files reports that).
function(read_output var path)
  set(text "")
  if(EXISTS ${path})
    file(READ ${path} text)
  endif()
  set(${var} "${text}" PARENT_SCOPE)
endfunction()

# Every file named is in `dir` but those named after NOT, which are not, and no temporary file is left
# beside them (each is written atomically).
function(expect_files name dir)
  set(wanted TRUE)
  foreach(f ${ARGN})
    if(f STREQUAL "NOT")
      set(wanted FALSE)
    elseif(wanted AND NOT EXISTS ${dir}/${f})
      fail("${name} did not write ${f}")
    elseif(NOT wanted AND EXISTS ${dir}/${f})
      fail("${name} wrote ${f}, which it has nothing to put in")
    endif()
  endforeach()
  file(GLOB leftovers ${dir}/*.tmp-*)
  if(leftovers)
    fail("${name}: temporary files left: ${leftovers}")
  endif()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

# A value from a JSON document; a malformed document or a missing key is a failure and gives "".
function(json_get var name json)
  string(JSON value ERROR_VARIABLE error GET "${json}" ${ARGN})
  if(error)
    fail("${name}: ${error}")
    set(value "")
  endif()
  set(${var} "${value}" PARENT_SCOPE)
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

# CMake's math() knows only 64-bit integers, so numbers are compared as integer counts of 1e-12.
# string(JSON) gives a number as %.17g, without an exponent from 1e-4 up: every number compared here.
function(to_pico var text)
  if(text MATCHES "^(-?)([0-9]+)(\\.([0-9]*))?$")
    string(SUBSTRING "${CMAKE_MATCH_4}000000000000" 0 12 fraction)
    math(EXPR value "${CMAKE_MATCH_1}(${CMAKE_MATCH_2} * 1000000000000 + ${fraction})")
  else()
    set(value "")
  endif()
  set(${var} "${value}" PARENT_SCOPE)
endfunction()

# The decimal text of a count of 1e-12, for messages.
function(from_pico var value)
  set(sign "")
  if(value LESS 0)
    set(sign "-")
    math(EXPR value "-(${value})")
  endif()
  math(EXPR whole "${value} / 1000000000000")
  # A leading 1 keeps the zeros after the point.
  math(EXPR fraction "${value} % 1000000000000 + 1000000000000")
  string(SUBSTRING "${fraction}" 1 12 fraction)
  set(${var} "${sign}${whole}.${fraction}" PARENT_SCOPE)
endfunction()

# |text - expected| <= tolerance, the two last in units of 1e-12.
function(expect_near what text expected tolerance)
  to_pico(value "${text}")
  if(value STREQUAL "")
    fail("${what} is '${text}', not a plain decimal number")
  else()
    math(EXPR difference "${value} - (${expected})")
    if(difference LESS 0)
      math(EXPR difference "-(${difference})")
    endif()
    if(difference GREATER tolerance)
      from_pico(expected_text ${expected})
      from_pico(tolerance_text ${tolerance})
      fail("${what} is ${text}, expected ${expected_text} within ${tolerance_text}")
    endif()
  endif()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

# An incomplete result is still written, and says so: the status is 1 (with "incomplete" on stderr) exactly
# when the written document records a failure (at the keys given after `json`, if there), 0 otherwise.
function(expect_status_follows_document name json)
  string(JSON incomplete ERROR_VARIABLE missing GET "${json}" ${ARGN})
  if(missing)
    set(incomplete "")
  endif()
  if(incomplete)
    if(NOT ${name}_status EQUAL 1 OR NOT "${${name}_output}" MATCHES "frontier: incomplete: ")
      string(CONCAT message "${name}: the document records a failure, but exit ${${name}_status}, expected 1 "
             "and 'frontier: incomplete:'\n${${name}_output}")
      fail("${message}")
    endif()
  elseif(NOT ${name}_status EQUAL 0)
    fail("${name}: exit ${${name}_status}, expected 0\n${${name}_output}")
  endif()
  set(failures "${failures}" PARENT_SCOPE)
endfunction()

expect(list 0 "rrr.*planar RRR" list)
expect(help 0 "boundary" --help)
expect(command_help 0 "Usage: [^\n]*frontier slices .*--z" slices --help)
if(command_help_output MATCHES "error")
  fail("slices --help printed an error:\n${command_help_output}")
endif()

# What CLI11 rejects is a command line error like any other: one line with the prefix, what to do, status 2.
set(see_boundary_help "; run 'frontier boundary --help' for the usage\n$")
expect_refused(unknown_option 2 "^frontier: error: [^\n]*not expected: --bogus${see_boundary_help}"
               boundary rrr --bogus)
expect_refused(missing_value 2 "^frontier: error: --z: [^\n]*missing; run 'frontier slices --help'"
               slices orthoglide --z)
expect_refused(missing_name 2 "^frontier: error: name is required${see_boundary_help}" boundary)
expect(no_command 2 "^frontier: error: no command given; the commands are list, boundary, .*'frontier --help")
expect(unknown_command 2 "^frontier: error: 'bogus' is not a command; the commands are list, boundary" bogus)

expect_refused(unknown_mechanism 3 "no mechanism called 'scara'.*rrr" boundary scara)
expect_refused(unknown_parameter 3 "no parameter 'l9'.*l1, l2, l3" boundary rrr --param l9=2)
expect_refused(bad_number 2 "not a finite number" boundary rrr --param l1=4x)
expect_refused(bad_order 2 "^frontier: error: --order: [^\n]*1 to 60${see_boundary_help}"
               boundary rrr --order 0)
file(WRITE ${WORK}/a-file "not a folder")
expect(unwritable_output 4 "not a folder; give another --out" boundary rrr --out ${WORK}/a-file)
# Checked before the computation, and nothing is created on the way.
expect(output_below_a_file 4 "cannot create the output folder .*a-file is not a folder" boundary rrr
       --out ${WORK}/a-file/sub)
# A declared start is a hint: at other parameters it solves nothing, and starts are searched for as if
# none were declared, which the notes say.
expect(start_off_the_boundary 0 "workspace area" boundary rrr --param l1=5 --out ${WORK}/rrr-l1-5)
file(READ ${WORK}/rrr-l1-5/boundary.json l1_5_doc)
if(NOT l1_5_doc MATCHES "declared start point does not solve the boundary system at these parameters")
  fail("boundary rrr --param l1=5: no note that the declared start was not used")
endif()

expect(boundary 0 "branches.*bifurcation points.*max residual" boundary rrr --quiet --out ${WORK}/rrr)
# The area's sensitivities, printed and written beside the area.
expect(sensitivities 0 "d area / d l1 +3\\.26483[0-9]*\nd area / d l2 +5\\.44139[0-9]*" boundary rr --sensitivities
       --quiet --out ${WORK}/rr-sensitivities)
file(READ ${WORK}/rr-sensitivities/boundary.json rr_sensitivities_doc)
if(NOT rr_sensitivities_doc MATCHES "\"sensitivities\": {")
  fail("boundary rr --sensitivities: no workspace.sensitivities in boundary.json")
endif()
expect_files("boundary rrr" ${WORK}/rrr boundary.json branches.csv boundary.svg)

# The 3-D commands refuse what does not apply before they compute anything, with status 2 and what to do,
# and leave no output folder behind.
expect_refused(slices_of_a_planar_mechanism 2
               "slices cut a workspace with three outputs. 'rrr' has 2.*boundary rrr" slices rrr --z 0.5)
expect_refused(slices_bad_level 2
               "^frontier: error: Could not convert: --z = abc; run 'frontier slices --help'"
               slices orthoglide --z abc)
expect_refused(unknown_kind 2 "^frontier: error: --kind: bogus not in \\{serial,parallel,both\\}; run"
               singularities fivebar --kind bogus)
# Orthoglide's serial singularities are surfaces: they are traced only in slices.
expect_refused(surfaces_without_levels 2
               "serial singularities of 'orthoglide' are surfaces: give slice levels"
               singularities orthoglide)
# Both systems of the five-bar are refused, each on a line of its own, before either is traced.
string(CONCAT both_curves "^frontier: error: the serial singularities of 'fivebar' are curves: slice levels"
       "[^\n]*only to surfaces\nfrontier: error: the parallel singularities of 'fivebar' are curves")
expect_refused(curves_with_levels 2 "${both_curves}" singularities fivebar --z 0.5)
expect_refused(surface_of_a_planar_mechanism 2
               "boundary surface needs three outputs. 'rrr' has 2.*boundary rrr" surface rrr)

# Two z slices of the Orthoglide, the intersection of three capsules of radius 1 around [0, 2 e_i]. For
# z >= 1/sqrt(2) the slice of the z capsule is the unit disk and those of the x and y capsules are bands of
# half-width r = sqrt(1 - z^2) ending in disks of radius r at the origin: they meet in the square [0, r]^2
# and three quarter disks, of area r^2 (1 + 3 pi / 4). The engine traces that boundary exactly (to 1e-9).
expect(slices 0 "slices +2\n.*written to" slices orthoglide --z 0.8,0.99 --quiet --out ${WORK}/ortho)
# z levels only: no figure of phi slices.
expect_files("slices orthoglide" ${WORK}/ortho slices.json slices.csv slices.svg NOT slices_phi.svg)
read_output(json ${WORK}/ortho/slices.json)
if(json)
  string(JSON count ERROR_VARIABLE error LENGTH "${json}" slices)
  if(NOT count EQUAL 2)
    fail("slices.json: ${count} slices, expected 2 ${error}")
  else()
    set(i 0)
    foreach(z_percent 80 99)  # the levels in units of 0.01
      json_get(slice slices.json "${json}" slices ${i} slice)
      json_get(family slices.json "${slice}" family)
      json_get(level slices.json "${slice}" level)
      json_get(area slices.json "${json}" slices ${i} workspace area)
      if(NOT family STREQUAL "z")
        fail("slices.json: slice ${i} is of family '${family}', expected z")
      endif()
      math(EXPR expected_level "${z_percent} * 10000000000")
      expect_near("slice ${i}: level" "${level}" ${expected_level} 1000)
      # 1e12 (1 + 3 pi / 4) = 3356194490192, times r^2 = (10000 - z_percent^2) / 10000.
      math(EXPR expected_area "(10000 - ${z_percent} * ${z_percent}) * 3356194490192 / 10000")
      expect_near("slice ${i} (z = 0.${z_percent}): area" "${area}" ${expected_area} 1000000)
      math(EXPR i "${i} + 1")
    endforeach()
  endif()
endif()
# One header, then the branch samples of both slices, each row tagged with its system, family and level.
read_output(csv ${WORK}/ortho/slices.csv)
if(csv)
  if(NOT csv MATCHES "^system,slice,level,branch,")
    fail("slices.csv does not begin with its header")
  endif()
  string(REGEX MATCHALL "\nserial,z,[^,\n]*," tags "${csv}")
  list(REMOVE_DUPLICATES tags)
  list(LENGTH tags tag_count)
  if(NOT tag_count EQUAL 2)
    fail("slices.csv has rows for ${tag_count} levels, expected 2: ${tags}")
  endif()
endif()

# Two phi slices (the planes through the z axis at 0 and 45 degrees) run and write their files. The plane
# y = 0 cuts the workspace in the unit disk (the capsule around the y axis, which the other two contain
# there), whose rim is a curve of singular points of the boundary system (leg 2 at its limit and orthogonal
# to its axis at once): that slice completes, with the area pi to 1e-6. On the plane x = y legs 1 and 2 are
# orthogonal to their axes together on one curve, where each joint sits at a double root that moves along
# it: that slice completes too, with the area 3 pi / 4 + sqrt(2) (pi / 8 + 1 / 4) of its chords (the disk
# |P| <= 1 where x < 0 or z < 0, the band x^2 + y^2 <= 1 cut by the capsules' cylinder r^2 / 2 + z^2 <= 1).
run(phi_slice slices orthoglide --phi 0,45 --quiet --out ${WORK}/phi)
expect_files("slices --phi" ${WORK}/phi slices.json slices.csv slices_phi.svg NOT slices.svg)
read_output(json ${WORK}/phi/slices.json)
if(json)
  string(JSON phi_count ERROR_VARIABLE missing LENGTH "${json}" slices)
  if(missing OR NOT phi_count EQUAL 2)
    fail("slices --phi 0,45: ${phi_count} slices in slices.json, expected 2")
  endif()
  json_get(family "slices --phi" "${json}" slices 0 slice family)
  json_get(level "slices --phi" "${json}" slices 0 slice level)
  if(NOT family STREQUAL "phi" OR NOT level EQUAL 0)
    fail("slices --phi 0: the slice is '${family}' at ${level}, expected phi at 0")
  endif()
  set(phi_area_0 3141592653590)
  set(phi_area_1 3265108248055)
  foreach(k 0 1)
    string(JSON failure ERROR_VARIABLE missing GET "${json}" slices ${k} failure)
    if(NOT missing)
      fail("slices --phi, slice ${k}: incomplete: ${failure}")
    endif()
    json_get(area "slices --phi" "${json}" slices ${k} workspace area)
    expect_near("slices --phi, slice ${k}: area" "${area}" ${phi_area_${k}} 1000000)
  endforeach()
else()
  fail("slices --phi: exit ${phi_slice_status}\n${phi_slice_output}")
endif()

# Both kinds of singularity of the five-bar: planar curves, one document per system.
expect(singularities 0 "mechanism +fivebar.*written to" singularities fivebar --quiet --out ${WORK}/fivebar)
expect_files("singularities fivebar" ${WORK}/fivebar singularities.json singularities.csv singularities.svg)
read_output(json ${WORK}/fivebar/singularities.json)
if(json)
  foreach(system serial parallel)
    string(JSON count ERROR_VARIABLE error LENGTH "${json}" ${system})
    if(NOT count EQUAL 1)
      fail("singularities.json: '${system}' has ${count} documents, expected 1 ${error}")
      continue()
    endif()
    json_get(name singularities.json "${json}" ${system} 0 system)
    string(JSON branches ERROR_VARIABLE error LENGTH "${json}" ${system} 0 branches)
    if(NOT name STREQUAL system OR NOT branches GREATER 0)
      fail("singularities.json: '${system}' holds '${name}' with ${branches} branches")
    endif()
  endforeach()
endif()
read_output(csv ${WORK}/fivebar/singularities.csv)
if(csv AND (NOT csv MATCHES "\nserial,none," OR NOT csv MATCHES "\nparallel,none,"))
  fail("singularities.csv lacks the rows of one of the systems")
endif()

# A platform with more legs than outputs has no parallel system to trace (R_u^T xi = 0 everywhere): refused
# with the reason, and nothing written.
expect_refused(parallel_of_more_legs_than_outputs 3 "'stewart' has more loop equations \\(6\\) than outputs \\(3\\)"
               singularities stewart --kind parallel --z 2)

# The 2R arm's outputs are its joint-driven end-effector: R_u is the identity, never singular. Asking for
# its parallel singularities finds none, is complete, and says why the set is empty.
expect(no_parallel_singularities 0 "no joint-space sample projects onto the parallel system.*none at all"
       singularities rr --kind parallel --out ${WORK}/rr-parallel)
expect_files("singularities rr --kind parallel" ${WORK}/rr-parallel singularities.json singularities.csv)
read_output(json ${WORK}/rr-parallel/singularities.json)
if(json)
  string(JSON branches ERROR_VARIABLE error LENGTH "${json}" parallel 0 branches)
  string(JSON serial ERROR_VARIABLE not_traced GET "${json}" serial)
  if(NOT branches EQUAL 0 OR NOT not_traced)
    string(CONCAT message "singularities rr --kind parallel: ${branches} parallel branches (expected 0), "
           "serial traced: ${serial}")
    fail("${message}")
  endif()
endif()

# The boundary surface from the fewest levels allowed, 3, of the elbow (a few seconds; the Orthoglide's, whose
# extent is bisected to 1e-6 at both poles, takes ten times as long and is orthoglide_test's). Whatever its
# status, the document says it, hence the status rule above.
run(surface surface elbow --levels 3 --quiet --out ${WORK}/surface)
expect_files("surface elbow" ${WORK}/surface surface.json surface.ply surface.obj surface.svg
             interior.ply interior.obj)
if(EXISTS ${WORK}/surface/surface.json AND EXISTS ${WORK}/surface/surface.ply)
  file(READ ${WORK}/surface/surface.json json)
  expect_status_follows_document(surface "${json}" failures)
  json_get(vertices surface.json "${json}" outer vertices)
  json_get(triangles surface.json "${json}" outer triangles)
  # A well-formed ASCII PLY header, then exactly the vertices and triangles it announces, as surface.json.
  file(STRINGS ${WORK}/surface/surface.ply ply)
  list(JOIN ply "\n" ply_text)
  list(FIND ply "end_header" header_end)
  string(REGEX MATCH "\nelement vertex ([0-9]+)\n" vertex_line "${ply_text}")
  set(n "${CMAKE_MATCH_1}")
  string(REGEX MATCH "\nelement face ([0-9]+)\n" face_line "${ply_text}")
  set(m "${CMAKE_MATCH_1}")
  if(NOT ply_text MATCHES "^ply\nformat ascii 1.0\n" OR header_end LESS 0 OR NOT n GREATER 0
     OR NOT m GREATER 0)
    list(SUBLIST ply 0 10 head)
    list(JOIN head "\n" head)
    fail("surface.ply: a malformed header (vertices '${n}', faces '${m}'):\n${head}")
  else()
    # After the header: n lines of three numbers, then m lines "3 i j k", and nothing else.
    set(number "-?[0-9.]+(e[-+][0-9]+)?")
    math(EXPR first "${header_end} + 1")
    math(EXPR after_vertices "${first} + ${n}")
    list(SUBLIST ply ${first} ${n} vertex_lines)
    list(FILTER vertex_lines INCLUDE REGEX "^${number} ${number} ${number}$")
    list(LENGTH vertex_lines vertex_count)
    list(SUBLIST ply ${after_vertices} -1 rest)
    list(LENGTH rest rest_count)
    list(FILTER rest INCLUDE REGEX "^3 [0-9]+ [0-9]+ [0-9]+$")
    list(LENGTH rest face_count)
    if(NOT vertex_count EQUAL n OR NOT face_count EQUAL m OR NOT rest_count EQUAL m)
      string(CONCAT message "surface.ply announces ${n} vertices and ${m} faces, but its header is followed "
             "by ${vertex_count} vertex lines, then ${face_count} faces in ${rest_count} lines")
      fail("${message}")
    endif()
    if(NOT n EQUAL vertices OR NOT m EQUAL triangles)
      string(CONCAT message "surface.ply has ${n} vertices and ${m} faces, surface.json says ${vertices} and "
             "${triangles}")
      fail("${message}")
    endif()
  endif()
  # The OBJ holds the same mesh.
  file(STRINGS ${WORK}/surface/surface.obj obj_vertices REGEX "^v ")
  file(STRINGS ${WORK}/surface/surface.obj obj_faces REGEX "^f ")
  list(LENGTH obj_vertices obj_n)
  list(LENGTH obj_faces obj_m)
  if(NOT obj_n EQUAL vertices OR NOT obj_m EQUAL triangles)
    string(CONCAT message "surface.obj has ${obj_n} vertices and ${obj_m} faces, surface.json says "
           "${vertices} and ${triangles}")
    fail("${message}")
  endif()
else()
  fail("surface elbow: exit ${surface_status}\n${surface_output}")
endif()

# The parallel-singularity surface: open sheets in parallel.ply and parallel.obj, no outer boundary files,
# and a surface.json that says which system it is and counts the sheets' vertices as the PLY has them.
run(parallel_surface surface orthoglide --kind parallel --levels 3 --quiet --out ${WORK}/parallel_surface)
expect_files("surface --kind parallel" ${WORK}/parallel_surface surface.json parallel.ply parallel.obj
             surface.svg NOT surface.ply surface.obj interior.ply interior.obj)
read_output(json ${WORK}/parallel_surface/surface.json)
if(json)
  expect_status_follows_document(parallel_surface "${json}" failures)
  json_get(system "surface --kind parallel" "${json}" system)
  json_get(vertices "surface --kind parallel" "${json}" sheets vertices)
  if(NOT system STREQUAL "parallel")
    fail("surface --kind parallel: surface.json says system '${system}'")
  endif()
  file(STRINGS ${WORK}/parallel_surface/parallel.ply announced REGEX "^element vertex ")
  if(NOT announced STREQUAL "element vertex ${vertices}" OR vertices LESS 100)
    fail("parallel.ply announces '${announced}', surface.json counts ${vertices} vertices")
  endif()
else()
  fail("surface orthoglide --kind parallel: exit ${parallel_surface_status}\n${parallel_surface_output}")
endif()

# The volume's sensitivities, printed and written beside the volume: the torus's dV/da = 2 pi^2 b^2 =
# 11.103304951 (a = 2, b = 0.75), to 1e-6.
expect(surface_sensitivities 0 "d volume / d a +11\\.10330[0-9]*" surface torus --levels 3 --sensitivities --quiet
       --out ${WORK}/surface_sensitivities)
read_output(json ${WORK}/surface_sensitivities/surface.json)
if(json)
  json_get(d_volume "surface torus --sensitivities" "${json}" volume_sensitivities a)
  expect_near("surface torus: d volume / d a" "${d_volume}" 11103304951225 11103305)
endif()

# Slices are computed on every core and reported in order: the same table whatever the number of jobs.
expect(slices_one_job 0 "slices +2" slices orthoglide --z 0.8,0.9 --jobs 1 --quiet --out ${WORK}/slices_jobs1)
expect(slices_two_jobs 0 "slices +2" slices orthoglide --z 0.8,0.9 --jobs 2 --quiet --out ${WORK}/slices_jobs2)
read_output(slices_jobs1 ${WORK}/slices_jobs1/slices.csv)
read_output(slices_jobs2 ${WORK}/slices_jobs2/slices.csv)
if(NOT slices_jobs1 STREQUAL slices_jobs2 OR slices_jobs1 STREQUAL "")
  fail("slices --jobs 1 and --jobs 2 wrote different slices.csv")
endif()

# Sweeps: the same table whatever the number of jobs (the seconds column aside), and the shards of a grid
# together are the whole grid, the header in the first shard only.
function(sweep_rows file out)
  file(STRINGS ${file} rows)
  set(kept "")
  foreach(row IN LISTS rows)
    string(REGEX REPLACE ",(ok|incomplete|error),[0-9.]+," ",\\1,," row "${row}")
    list(APPEND kept "${row}")
  endforeach()
  list(SORT kept)
  set(${out} "${kept}" PARENT_SCOPE)
endfunction()
expect(sweep_one_job 0 "designs +3 \\(shard 1/1\\), 3 complete" sweep rrr --param l1=3:5:3 --jobs 1
       --out ${WORK}/sweep1)
expect(sweep_two_jobs 0 "designs +3 \\(shard 1/1\\), 3 complete" sweep rrr --param l1=3:5:3 --jobs 2
       --out ${WORK}/sweep2)
expect_files("sweep rrr" ${WORK}/sweep2 sweep.csv sweep.svg)
sweep_rows(${WORK}/sweep1/sweep.csv one_job)
sweep_rows(${WORK}/sweep2/sweep.csv two_jobs)
if(NOT one_job STREQUAL two_jobs)
  fail("sweep: --jobs 1 and --jobs 2 differ:\n${one_job}\n${two_jobs}")
endif()
expect(sweep_shard_1 0 "designs +2 \\(shard 1/2\\)" sweep rrr --param l1=3:5:3 --shard 1/2 --out ${WORK}/shard1)
expect(sweep_shard_2 0 "designs +1 \\(shard 2/2\\)" sweep rrr --param l1=3:5:3 --shard 2/2 --out ${WORK}/shard2)
file(READ ${WORK}/shard1/sweep.csv shard_1)
file(READ ${WORK}/shard2/sweep.csv shard_2)
file(WRITE ${WORK}/shards.csv "${shard_1}${shard_2}")
sweep_rows(${WORK}/shards.csv shards)
if(NOT shards STREQUAL one_job)
  fail("sweep: the shards together are not the whole grid:\n${shards}\n${one_job}")
endif()
expect_refused(sweep_bad_range 2 "LO:HI:N" sweep rrr --param l1=3:5)
expect_refused(sweep_unknown_parameter 3 "l9" sweep rrr --param l9=1:2:2)

# The optimiser on a problem whose optimum is known: the 2R arm's area (b1 - a1) l1 l2 (cos a2 - cos b2) with
# l1 + l2 = 1.6 is largest at l1 = l2 = 0.8, area 0.64 pi sqrt(3) = 3.48249478; from (0.7, 0.9).
expect(optimize 0 "l1 +0\\.(7999999|8000000)[0-9]*\nl2 +0\\.(7999999|8000000)[0-9]*\nworkspace area +3\\.4824947[0-9]*" optimize rr
       --vary l1=0.2:1.6 --vary l2=0.4:1.8 --sum l1+l2=1.6 --out ${WORK}/optimize)
read_output(optimize_doc ${WORK}/optimize/optimize.json)
if(NOT optimize_doc MATCHES "\"history\": \\[" OR NOT optimize_doc MATCHES "\"sensitivities\": {")
  fail("optimize rr: optimize.json has no history or sensitivities")
endif()
expect_refused(optimize_bad_bounds 2 "LO must be below HI" optimize rr --vary l1=2:1)

# Spatial mechanisms are swept and optimised by their volume. The torus's volume 2 pi^2 a b^2 at a = 2 and
# b = 0.5, 0.75: 9.8696044011, 22.2066099025; its gradient column d_volume_d_b = 4 pi^2 a b.
expect(sweep_volume 0 "designs +2 \\(shard 1/1\\), 2 complete" sweep torus --param b=0.5:0.75:2 --levels 3
       --out ${WORK}/sweep_volume)
read_output(sweep_volume_csv ${WORK}/sweep_volume/sweep.csv)
if(NOT sweep_volume_csv MATCHES "^b,volume,d_volume_d_a,d_volume_d_b,status"
   OR NOT sweep_volume_csv MATCHES "\n0\\.5,9\\.86960(3|4)[0-9]*,[0-9.]+,39\\.47841[0-9]*,ok"
   OR NOT sweep_volume_csv MATCHES "\n0\\.75,22\\.206609(8|9)[0-9]*,[0-9.]+,59\\.21762[0-9]*,ok")
  fail("sweep torus: sweep.csv is not the torus's volumes and gradients:\n${sweep_volume_csv}")
endif()
# Largest torus with a + b = 2.5, b <= 1 <= a: 2 pi^2 a b^2 grows with b along the budget up to b = 2S/3, so
# the optimum is the corner b = 1, a = 1.5, volume 3 pi^2 = 29.6088132.
expect(optimize_volume 0 "a +1\\.(5|4999999)[0-9]*\nb +(1|0\\.9999999[0-9]*)\nworkspace volume +29\\.60881[0-9]*"
       optimize torus --maximize volume --vary a=1:3 --vary b=0.2:1 --sum a+b=2.5 --levels 3
       --out ${WORK}/optimize_volume)
expect_refused(optimize_area_of_a_solid 2 "has a volume, not area" optimize torus --maximize area --vary a=1:3)

if(NOT failures STREQUAL "")
  message(FATAL_ERROR "${failures}")
endif()
