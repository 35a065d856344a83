# add_workspace_mechanism(NAME name SOURCE file.cpp [FUNCTION ResidualW] [WRT v u])
# add_workspace_mechanism(NAME name URDF robot.urdf [TIP link] [BASE link] [OUTPUTS x y z] [WRT v u])
# add_workspace_mechanism(NAME name DH robot.dh.json [OUTPUTS x y z] [WRT v u])
# frontier_mechanism_library(TARGET target)
#
# With URDF or DH the mechanism file is written at build time by frontier-import (again when the description
# changes) into ${CMAKE_BINARY_DIR}/imported/NAME.cpp, and is then built like any other: TIP defaults to the
# only leaf link, BASE to the root, OUTPUTS to the coordinates of the tip point that move.
#
# add_workspace_mechanism runs frontier-ad --augment on the mechanism file at build time (again when the file
# or the transformer changes), writes an entry file that compiles the generated code together with the
# file's describe(), and records the mechanism; frontier_mechanism_library then builds every recorded
# mechanism and the registry (registered_mechanisms(), mechanism_model.hpp) into one static library.
#
# WRT names the Jacobians of the loop equations whose singularities are traced: v, the serial
# singularities and the workspace boundary (generated as NAME.hpp), and u, the parallel singularities
# (NAME_parallel.hpp). Both by default: a serial arm's parallel system simply has no solutions.
#
# The entry file includes the mechanism file inside a namespace of its own, after the headers a mechanism
# file may use, so that two mechanisms never clash at link time; a mechanism file therefore includes only
# those headers (checked here, with the line of the offending include).
include_guard(GLOBAL)
include(${CMAKE_CURRENT_LIST_DIR}/FrontierAD.cmake)

set(FRONTIER_MECHANISM_HEADERS cmath math.h algorithm array string vector utility frontier/mechanism.hpp)
set(_frontier_mechanisms_dir ${CMAKE_CURRENT_LIST_DIR})

# The mechanism file of a robot description, written at build time by frontier-import into `out_var`.
function(_frontier_import_mechanism name description tip base outputs out_var)
  set(imported ${CMAKE_BINARY_DIR}/imported/${name}.cpp)
  # Run from the source tree with the description's path relative to it, so that the file written (and the
  # code generated from it) does not depend on where the tree is.
  file(RELATIVE_PATH relative "${PROJECT_SOURCE_DIR}" "${description}")
  set(args ${relative} --name ${name} -o ${imported})
  if(tip)
    list(APPEND args --tip ${tip})
  endif()
  if(base)
    list(APPEND args --base ${base})
  endif()
  if(outputs)
    list(JOIN outputs "," joined)
    list(APPEND args --outputs ${joined})
  endif()
  file(MAKE_DIRECTORY ${CMAKE_BINARY_DIR}/imported)
  add_custom_command(OUTPUT ${imported} COMMAND frontier-import ${args} DEPENDS frontier-import ${description}
                     WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "frontier-import: ${name} from ${relative}"
                     VERBATIM)
  set(${out_var} ${imported} PARENT_SCOPE)
endfunction()

function(add_workspace_mechanism)
  cmake_parse_arguments(ARG "" "NAME;SOURCE;FUNCTION;URDF;DH;TIP;BASE" "WRT;OUTPUTS" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "add_workspace_mechanism: unknown arguments: ${ARG_UNPARSED_ARGUMENTS} "
                        "(expected NAME, SOURCE or URDF or DH, FUNCTION, TIP, BASE, OUTPUTS, WRT)")
  endif()
  if(NOT ARG_NAME)
    message(FATAL_ERROR "add_workspace_mechanism: NAME is required")
  endif()
  if(NOT ARG_NAME MATCHES "^[a-z][a-z0-9_]*$")
    message(FATAL_ERROR "add_workspace_mechanism: NAME '${ARG_NAME}' must be lower case letters, digits and _, "
                        "starting with a letter (it becomes a C++ namespace and a command-line word)")
  endif()
  if(ARG_NAME MATCHES "_parallel$")
    message(FATAL_ERROR "add_workspace_mechanism: NAME '${ARG_NAME}' may not end in _parallel (the name of "
                        "a mechanism's parallel-singularity system)")
  endif()
  set(given)
  foreach(kind SOURCE URDF DH)
    if(ARG_${kind})
      list(APPEND given ${kind})
    endif()
  endforeach()
  list(LENGTH given count)
  if(NOT count EQUAL 1)
    message(FATAL_ERROR "add_workspace_mechanism(${ARG_NAME}): give one of SOURCE, URDF and DH")
  endif()
  if((ARG_TIP OR ARG_BASE) AND NOT ARG_URDF)
    message(FATAL_ERROR "add_workspace_mechanism(${ARG_NAME}): TIP and BASE apply to URDF only")
  endif()
  if(ARG_OUTPUTS AND ARG_SOURCE)
    message(FATAL_ERROR "add_workspace_mechanism(${ARG_NAME}): OUTPUTS applies to URDF and DH (a mechanism "
                        "file declares its own)")
  endif()
  get_filename_component(source "${ARG_SOURCE}${ARG_URDF}${ARG_DH}" ABSOLUTE)
  if(NOT EXISTS "${source}")
    message(FATAL_ERROR "add_workspace_mechanism(${ARG_NAME}): ${given} ${source} does not exist")
  endif()
  set(description "${source}")
  set(from_build_tree)
  if(NOT ARG_SOURCE)
    _frontier_import_mechanism(${ARG_NAME} "${source}" "${ARG_TIP}" "${ARG_BASE}" "${ARG_OUTPUTS}" source)
    set(from_build_tree FROM ${CMAKE_BINARY_DIR})  # the banner then names imported/NAME.cpp
  endif()
  if(NOT ARG_FUNCTION)
    set(ARG_FUNCTION ResidualW)
  endif()
  if(NOT ARG_WRT)
    set(ARG_WRT v u)
  endif()
  foreach(w IN LISTS ARG_WRT)
    if(NOT w MATCHES "^(u|v)$")
      message(FATAL_ERROR "add_workspace_mechanism(${ARG_NAME}): WRT takes v (workspace boundary, serial "
                          "singularities) and u (parallel singularities), not '${w}'")
    endif()
  endforeach()
  list(REMOVE_DUPLICATES ARG_WRT)
  get_property(known GLOBAL PROPERTY FRONTIER_MECHANISM_NAMES)
  if("${ARG_NAME}" IN_LIST known)
    message(FATAL_ERROR "add_workspace_mechanism: a mechanism called '${ARG_NAME}' is already added")
  endif()

  # Only the headers that the entry file includes first may appear in a mechanism file (an imported one
  # is written with those only).
  set(lines)
  if(ARG_SOURCE)
    file(STRINGS "${source}" lines)
  endif()
  set(line_number 0)
  foreach(line IN LISTS lines)
    math(EXPR line_number "${line_number} + 1")
    if(line MATCHES "^[ \t]*#[ \t]*include[ \t]*[<\"]([^>\"]+)[>\"]")
      if(NOT CMAKE_MATCH_1 IN_LIST FRONTIER_MECHANISM_HEADERS)
        list(JOIN FRONTIER_MECHANISM_HEADERS ", " allowed)
        message(FATAL_ERROR "${source}:${line_number}: error: a mechanism file may include only ${allowed}; "
                            "'${CMAKE_MATCH_1}' is not one of them")
      endif()
    endif()
  endforeach()

  # One generated header per system; the entry file passes nullptr for a system that is not generated.
  set(dir ${CMAKE_BINARY_DIR}/generated)
  set(FRONTIER_NAME ${ARG_NAME})
  set(FRONTIER_FUNCTION ${ARG_FUNCTION})
  set(FRONTIER_SOURCE ${source})
  file(RELATIVE_PATH FRONTIER_SOURCE_RELATIVE "${PROJECT_SOURCE_DIR}" "${description}")
  set(FRONTIER_GENERATED_INCLUDES)
  set(FRONTIER_SERIAL nullptr)
  set(FRONTIER_PARALLEL nullptr)
  set(headers)
  foreach(w IN LISTS ARG_WRT)
    if(w STREQUAL "v")
      set(system ${ARG_NAME})
    else()
      set(system ${ARG_NAME}_parallel)
    endif()
    frontier_ad_generate(OUTPUT ${dir}/${system}.hpp SOURCE ${source} FUNCTION ${ARG_FUNCTION} AUGMENT WRT ${w}
                         NAMESPACE frontier::mechanisms::${system} ${from_build_tree}
                         CLANG_ARGS -I${PROJECT_SOURCE_DIR}/runtime/include)
    list(APPEND headers ${dir}/${system}.hpp)
    string(APPEND FRONTIER_GENERATED_INCLUDES "#include \"${system}.hpp\"\n")
    set(FRONTIER_GENERATED frontier::mechanisms::${system})
    set(FRONTIER_SIZES ${FRONTIER_GENERATED}::${ARG_FUNCTION}_sizes)  # the same in either system
    # Forwarding references: the scalar outputs (RWtXi, nXi) are references that must reach the caller.
    set(lambda "[](auto&&... args) -> decltype(${FRONTIER_GENERATED}::${ARG_FUNCTION}_d(std::forward<decltype(args)>(args)...)) {\n        return ${FRONTIER_GENERATED}::${ARG_FUNCTION}_d(std::forward<decltype(args)>(args)...);\n      }")
    if(w STREQUAL "v")
      set(FRONTIER_SERIAL "${lambda}")
    else()
      set(FRONTIER_PARALLEL "${lambda}")
    endif()
  endforeach()
  set(FRONTIER_PREINCLUDES)
  foreach(h IN LISTS FRONTIER_MECHANISM_HEADERS)
    if(h MATCHES "/")
      string(APPEND FRONTIER_PREINCLUDES "#include \"${h}\"\n")
    else()
      string(APPEND FRONTIER_PREINCLUDES "#include <${h}>\n")
    endif()
  endforeach()
  configure_file(${_frontier_mechanisms_dir}/templates/mechanism_entry.cpp.in ${dir}/${ARG_NAME}_entry.cpp @ONLY)
  set_property(GLOBAL APPEND PROPERTY FRONTIER_MECHANISM_NAMES ${ARG_NAME})
  set_property(GLOBAL APPEND PROPERTY FRONTIER_MECHANISM_HEADERS_BUILT ${headers})
  set_property(GLOBAL APPEND PROPERTY FRONTIER_MECHANISM_ENTRIES ${dir}/${ARG_NAME}_entry.cpp)
endfunction()

function(frontier_mechanism_library)
  cmake_parse_arguments(ARG "" "TARGET" "" ${ARGN})
  if(NOT ARG_TARGET)
    message(FATAL_ERROR "frontier_mechanism_library: TARGET is required")
  endif()
  get_property(names GLOBAL PROPERTY FRONTIER_MECHANISM_NAMES)
  get_property(headers GLOBAL PROPERTY FRONTIER_MECHANISM_HEADERS_BUILT)
  get_property(entries GLOBAL PROPERTY FRONTIER_MECHANISM_ENTRIES)
  set(FRONTIER_DECLARATIONS)
  set(FRONTIER_CALLS)
  foreach(name IN LISTS names)
    string(APPEND FRONTIER_DECLARATIONS "MechanismModel make_${name}();\n")
    string(APPEND FRONTIER_CALLS "      make_${name}(),\n")
  endforeach()
  set(registry ${CMAKE_BINARY_DIR}/generated/mechanism_registry.cpp)
  configure_file(${_frontier_mechanisms_dir}/templates/mechanism_registry.cpp.in ${registry} @ONLY)
  add_library(${ARG_TARGET} STATIC ${entries} ${registry} ${headers})
  target_include_directories(${ARG_TARGET} PUBLIC ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(${ARG_TARGET} PUBLIC frontier::runtime PRIVATE frontier::compile_options)
  set(FRONTIER_MECHANISMS ${names} PARENT_SCOPE)
endfunction()

# The file names of the headers generated for every mechanism added so far, '|'-separated, into `out`: the
# NAMES of SyncGenerated.cmake.
function(frontier_generated_header_names out)
  get_property(headers GLOBAL PROPERTY FRONTIER_MECHANISM_HEADERS_BUILT)
  set(names)
  foreach(header IN LISTS headers)
    get_filename_component(name ${header} NAME)
    list(APPEND names ${name})
  endforeach()
  list(JOIN names "|" names)
  set(${out} "${names}" PARENT_SCOPE)
endfunction()
