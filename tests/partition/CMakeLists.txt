del_add_test(partition_slabs LABEL unit SOURCES test_partition.cpp LIBS del_parallel)
del_add_test(partition_report LABEL unit SOURCES test_partition_report.cpp LIBS del_parallel)
del_add_test(partition_cli LABEL cli SOURCES test_partition_cli.cpp LIBS del_parallel DEPENDS partition)

# Benchmark (not a test): the cost of one halo exchange on a real mesh, under mpirun
# (pipelines/bench_parallel.sh; make -f Makefile.runs bench).
add_executable(bench_halo bench_halo.cpp)
target_link_libraries(bench_halo PRIVATE del_parallel del_advfront del_io del_warnings)
set_target_properties(bench_halo PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Benchmark (not a test): slabs against recursive coordinate bisection, ghost share and work.
add_executable(bench_rcb bench_rcb.cpp)
target_link_libraries(bench_rcb PRIVATE del_parallel del_advfront del_io del_warnings)
set_target_properties(bench_rcb PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# Makefile.runs' NP / LAUNCH / GHOST rules, checked with make -n (nothing is run).
del_add_test(makefile_parallel LABEL cli SOURCES test_makefile_parallel.cpp LIBS del_core)
