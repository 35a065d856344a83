# Runs frontier-ad twice on INPUT with ARGS: both outputs must be byte-identical (determinism) and equal to
# EXPECTED (the reviewed golden text).
foreach(run 1 2)
  execute_process(COMMAND ${TOOL} ${INPUT} ${ARGS} -o ${ACTUAL}.${run} RESULT_VARIABLE status ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "frontier-ad failed on ${INPUT}:\n${err}")
  endif()
endforeach()
file(SHA256 ${ACTUAL}.1 first)
file(SHA256 ${ACTUAL}.2 second)
if(NOT first STREQUAL second)
  message(FATAL_ERROR "two runs of frontier-ad on ${INPUT} gave different output: it must be deterministic")
endif()
file(SHA256 ${EXPECTED} expected)
if(NOT first STREQUAL expected)
  file(READ ${ACTUAL}.1 actual_text)
  message(FATAL_ERROR "frontier-ad's output for ${INPUT} differs from ${EXPECTED}.\nIt now writes:\n${actual_text}\n"
                      "If the change is intended, run the update_golden target and review the diff.")
endif()
