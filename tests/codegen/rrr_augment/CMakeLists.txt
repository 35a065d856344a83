# --augment on the paper's planar RRR arm: the generated boundary system against the analytic Jacobian.
frontier_add_test(rrr_augment_test SOURCES rrr_augment_test.cpp LIBRARIES frontier::mechanisms)
target_include_directories(rrr_augment_test PRIVATE ${PROJECT_SOURCE_DIR}/mechanisms)

# generated/ must be exactly what frontier-ad writes now, for the mechanisms the build has now.
frontier_generated_header_names(generated_names)
add_test(NAME generated_up_to_date
         COMMAND ${CMAKE_COMMAND} -DFROM=${CMAKE_BINARY_DIR}/generated -DTO=${PROJECT_SOURCE_DIR}/generated
                 -DNAMES=${generated_names} -DMODE=check -P ${PROJECT_SOURCE_DIR}/cmake/SyncGenerated.cmake)

# --augment --wrt u: the parallel-singularity variant, differentiated with respect to the outputs.
frontier_ad_generate(OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/rrr_wrt_u.hpp SOURCE ${PROJECT_SOURCE_DIR}/mechanisms/rrr.cpp
                     FUNCTION ResidualW WRT u AUGMENT NAMESPACE rrr_wrt_u
                     CLANG_ARGS -I${PROJECT_SOURCE_DIR}/runtime/include)
add_custom_target(rrr_wrt_u_header DEPENDS ${CMAKE_CURRENT_BINARY_DIR}/rrr_wrt_u.hpp)
add_dependencies(rrr_augment_test rrr_wrt_u_header)
target_include_directories(rrr_augment_test PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
