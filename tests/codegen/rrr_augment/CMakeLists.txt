# --augment on the paper's planar RRR arm: the generated boundary system against the analytic Jacobian.
frontier_add_test(rrr_augment_test SOURCES rrr_augment_test.cpp LIBRARIES frontier::mechanisms)
target_include_directories(rrr_augment_test PRIVATE ${PROJECT_SOURCE_DIR}/mechanisms)

# generated/ must be exactly what frontier-ad writes now.
add_test(NAME generated_up_to_date
         COMMAND ${CMAKE_COMMAND} -DFROM=${CMAKE_BINARY_DIR}/generated -DTO=${PROJECT_SOURCE_DIR}/generated
                 -DMODE=check -P ${PROJECT_SOURCE_DIR}/cmake/SyncGenerated.cmake)
