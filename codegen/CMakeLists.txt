# frontier-ad: the Clang libtooling source transformer.
find_package(Clang REQUIRED CONFIG HINTS /usr/lib/llvm-14/lib/cmake/clang)
if(NOT LLVM_PACKAGE_VERSION VERSION_GREATER_EQUAL 14)
  message(FATAL_ERROR "frontier-ad needs LLVM/Clang 14 or newer, found ${LLVM_PACKAGE_VERSION}")
endif()

# The parser needs Clang's resource directory (its own <stddef.h>, ...) to parse <cmath> from anywhere.
set(FRONTIER_CLANG_RESOURCE_DIR "${LLVM_LIBRARY_DIR}/clang/${LLVM_PACKAGE_VERSION}" CACHE INTERNAL "")
if(NOT EXISTS "${FRONTIER_CLANG_RESOURCE_DIR}/include/stddef.h")
  message(FATAL_ERROR "Clang's resource directory was not found at ${FRONTIER_CLANG_RESOURCE_DIR}; "
                      "install libclang-common-14-dev (scripts/install-deps does)")
endif()

add_library(frontier_ad_lib STATIC
  lib/activity.cpp
  lib/derivative_rules.cpp
  lib/tangent_generator.cpp
  lib/transformer.cpp)
target_include_directories(frontier_ad_lib PUBLIC lib)
target_include_directories(frontier_ad_lib SYSTEM PUBLIC ${LLVM_INCLUDE_DIRS} ${CLANG_INCLUDE_DIRS})
target_compile_definitions(frontier_ad_lib PUBLIC ${LLVM_DEFINITIONS_LIST} FRONTIER_VERSION="${PROJECT_VERSION}")
# LLVM is built without RTTI; classes derived from its classes must be too.
target_compile_options(frontier_ad_lib PUBLIC -fno-rtti)
target_link_libraries(frontier_ad_lib PUBLIC clang-cpp LLVM PRIVATE frontier::compile_options)

add_executable(frontier-ad tool/frontier_ad.cpp)
target_compile_definitions(frontier-ad PRIVATE FRONTIER_CLANG_RESOURCE_DIR="${FRONTIER_CLANG_RESOURCE_DIR}")
target_link_libraries(frontier-ad PRIVATE frontier_ad_lib frontier::compile_options)
