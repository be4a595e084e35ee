del_add_test(post_classify LABEL unit SOURCES test_classify.cpp LIBS del_post)
del_add_test(post_modal_energy LABEL unit SOURCES test_modal_energy.cpp LIBS del_post)
del_add_test(post_cli LABEL cli SOURCES test_post_cli.cpp LIBS del_io nlohmann_json::nlohmann_json DEPENDS modal-ke classify)

# A made-up run with a known answer, through the project's own writers (used by the pipeline
# test and by the README's post-processing example).
add_executable(synthetic_run synthetic_run.cpp)
target_link_libraries(synthetic_run PRIVATE del_io del_warnings)
set_target_properties(synthetic_run PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
add_test(NAME post_pipeline COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/post_pipeline.sh ${CMAKE_BINARY_DIR}/bin ${CMAKE_SOURCE_DIR})
set_tests_properties(post_pipeline PROPERTIES LABELS cli TIMEOUT 300)
add_dependencies(test_post_cli synthetic_run)

# Benchmark (not a test): make -f Makefile.runs bench runs every bin/bench_* program.
add_executable(bench_post bench_post.cpp)
target_link_libraries(bench_post PRIVATE del_post del_warnings)
set_target_properties(bench_post PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
del_add_test(post_modal_ke_run LABEL cli SOURCES test_modal_ke_run.cpp LIBS del_io DEPENDS wingmesh modes delrun modal-ke)
del_add_test(post_classify_noise LABEL unit SOURCES test_classify_noise.cpp LIBS del_post)
