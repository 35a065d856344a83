# The Python module's tests (pytest), one CTest test per file, run against the module in build/python and
# the frontier program beside it (whose documents they compare with the module's).
execute_process(COMMAND ${Python_EXECUTABLE} -c "import pytest, numpy, matplotlib" RESULT_VARIABLE missing
                ERROR_QUIET)
if(missing)
  message(FATAL_ERROR "The Python tests need pytest, numpy and matplotlib for ${Python_EXECUTABLE} (Debian: "
                      "python3-pytest python3-numpy python3-matplotlib); run scripts/install-deps")
endif()
file(GLOB test_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.py)
list(SORT test_files)
foreach(file IN LISTS test_files)
  get_filename_component(name ${file} NAME_WE)
  add_test(NAME python.${name}
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${file}
           WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  set_tests_properties(python.${name} PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${FRONTIER_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;FRONTIER_CLI=$<TARGET_FILE:frontier>;MPLBACKEND=Agg")
endforeach()
