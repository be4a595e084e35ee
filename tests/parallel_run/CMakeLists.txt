# delrun under mpiexec against the serial run, bit for bit (docs/architecture.md, "Parallel design").
del_add_test(parallel_delrun LABEL cli SOURCES test_parallel_delrun.cpp LIBS del_io
             DEPENDS wingmesh advfront modes partition delrun TIMEOUT 600)
target_compile_definitions(test_parallel_delrun PRIVATE DEL_MPIEXEC="${MPIEXEC_EXECUTABLE}")
