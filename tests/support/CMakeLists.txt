# Oracles that the end-to-end tests check Frontier's figures against: exact areas computed without any
# continuation (area_oracles.hpp), and their own tests.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
add_library(frontier_test_oracles STATIC area_oracles.cpp)
target_include_directories(frontier_test_oracles PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(frontier_test_oracles PUBLIC Eigen3::Eigen PRIVATE frontier::compile_options)
add_library(frontier::test_oracles ALIAS frontier_test_oracles)

frontier_add_test(area_oracles_test SOURCES area_oracles_test.cpp LIBRARIES frontier::test_oracles)
