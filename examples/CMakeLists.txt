# Small programs that show the pieces at work; scripts/run-main runs them.
add_executable(rrr_boundary_system rrr_boundary_system.cpp)
target_link_libraries(rrr_boundary_system PRIVATE frontier::mechanisms frontier::compile_options)
