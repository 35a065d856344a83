# frontier_ad_generate(OUTPUT out.hpp SOURCE in.cpp FUNCTION f[,g...] [WRT p,...] [AUGMENT] [NAMESPACE ns]
#                      [FROM dir])
#
# Runs frontier-ad at build time. The command runs in the source tree (or FROM, for an input written into
# the build tree) with the input's path relative to it, so that the banner of the generated file is the same
# on every machine; it reruns when the input or the transformer changes.
function(frontier_ad_generate)
  cmake_parse_arguments(ARG "AUGMENT" "OUTPUT;SOURCE;NAMESPACE;FROM" "FUNCTION;WRT;CLANG_ARGS" ${ARGN})
  foreach(required OUTPUT SOURCE FUNCTION)
    if(NOT ARG_${required})
      message(FATAL_ERROR "frontier_ad_generate: ${required} is required")
    endif()
  endforeach()
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "frontier_ad_generate: unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  get_filename_component(source "${ARG_SOURCE}" ABSOLUTE)
  set(from "${PROJECT_SOURCE_DIR}")
  if(ARG_FROM)
    set(from "${ARG_FROM}")
  endif()
  file(RELATIVE_PATH relative "${from}" "${source}")
  list(JOIN ARG_FUNCTION "," functions)
  set(command $<TARGET_FILE:frontier-ad> ${relative} --function ${functions} -o ${ARG_OUTPUT})
  if(ARG_WRT)
    list(JOIN ARG_WRT "," wrt)
    list(APPEND command --wrt ${wrt})
  endif()
  if(ARG_AUGMENT)
    list(APPEND command --augment)
  endif()
  if(ARG_NAMESPACE)
    list(APPEND command --namespace ${ARG_NAMESPACE})
  endif()
  if(ARG_CLANG_ARGS)
    list(APPEND command -- ${ARG_CLANG_ARGS})
  endif()
  add_custom_command(
    OUTPUT ${ARG_OUTPUT}
    COMMAND ${command}
    DEPENDS frontier-ad ${source}
    WORKING_DIRECTORY ${from}
    COMMENT "frontier-ad ${relative} (${functions})"
    VERBATIM)
endfunction()
