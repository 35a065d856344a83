# A copy of the source tree gets one more mechanism file; configuring and building `frontier` there must
# make it appear in `frontier list`, without editing any CMake file. Then a mechanism file that includes a
# header it may not must stop the configuration with file:line. The copy uses the transformer of this build.
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK}/src)
foreach(item CMakeLists.txt cmake cli codegen import runtime mechanisms examples)
  file(COPY ${SOURCE}/${item} DESTINATION ${WORK}/src)
endforeach()
file(WRITE ${WORK}/src/mechanisms/probe_arm.cpp [=[
// A test mechanism: a planar 2R arm with free joints, added to a copy of the tree.
#include <cmath>

#include "frontier/mechanism.hpp"

void ResidualW(const double u[2], const double v[2], double RW[2]) {
  RW[0] = u[0] - (2 * cos(v[0]) + cos(v[0] + v[1]));
  RW[1] = u[1] - (2 * sin(v[0]) + sin(v[0] + v[1]));
}

frontier::MechanismSpec describe() {
  frontier::MechanismSpec m;
  m.description = "probe arm added by new_mechanism_test";
  m.outputs = {"x", "y"};
  m.joints = {frontier::free_joint("q1"), frontier::free_joint("q2")};
  return m;
}
]=])

set(configure ${CMAKE_COMMAND} -S ${WORK}/src -B ${WORK}/build -G ${GENERATOR} -DCMAKE_BUILD_TYPE=Release
    -DFRONTIER_AD_EXECUTABLE=${FRONTIER_AD} -DFRONTIER_BUILD_TESTS=OFF -DFRONTIER_BUILD_BENCHMARKS=OFF
    -DFRONTIER_BUILD_PYTHON=OFF)
execute_process(COMMAND ${configure} RESULT_VARIABLE status OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "configuring the copy failed:\n${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${WORK}/build --target frontier RESULT_VARIABLE status
                OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "building the copy failed:\n${out}${err}")
endif()
execute_process(COMMAND ${WORK}/build/cli/frontier list RESULT_VARIABLE status OUTPUT_VARIABLE out)
if(NOT status EQUAL 0 OR NOT out MATCHES "probe_arm +2 +2 +probe arm added")
  message(FATAL_ERROR "frontier list in the copy does not show probe_arm:\n${out}")
endif()

file(WRITE ${WORK}/src/mechanisms/bad_include.cpp "#include <cmath>\n#include <iostream>\nvoid ResidualW(const double u[1], const double v[1], double RW[1]) { RW[0] = u[0] - v[0]; }\n")
execute_process(COMMAND ${configure} RESULT_VARIABLE status OUTPUT_QUIET ERROR_VARIABLE err)
# (CMake wraps the message's lines, so the location and the text are matched apart.)
if(status EQUAL 0 OR NOT err MATCHES "bad_include.cpp:2:[ \n]+error: a mechanism file may include only")
  message(FATAL_ERROR "a forbidden include was not reported at its line:\n${err}")
endif()
