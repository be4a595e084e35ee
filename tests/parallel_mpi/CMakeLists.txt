# MPI tests: programs on the shared MPI main (tests/support/mpi_test.hpp) run under mpiexec. CI
# runs as root, which Open MPI refuses unless told; --oversubscribe lets 4 ranks run on 2 cores.
set(del_mpi_env "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1")

# del_add_mpi_test(<program> LIBS <libs...> RANKS <n...> [TIMEOUT s]): one ctest per rank count,
# named mpi_<program>_np<n>.
function(del_add_mpi_test program)
  cmake_parse_arguments(T "" "TIMEOUT" "LIBS;RANKS" ${ARGN})
  add_executable(test_${program} test_${program}.cpp)
  target_link_libraries(test_${program} PRIVATE del_test_mpi_main ${T_LIBS} del_warnings)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 60)
  endif()
  foreach(np ${T_RANKS})
    add_test(NAME ${program}_np${np}
             COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe $<TARGET_FILE:test_${program}>)
    set_tests_properties(${program}_np${np} PROPERTIES LABELS unit TIMEOUT ${T_TIMEOUT} ENVIRONMENT "${del_mpi_env}")
  endforeach()
endfunction()

del_add_mpi_test(mpi_halo LIBS del_parallel RANKS 2 3 4)
del_add_mpi_test(mpi_reduction LIBS del_parallel RANKS 2 3 4)
del_add_mpi_test(mpi_flow LIBS del_parallel del_fluid RANKS 2 3 TIMEOUT 120)

# The local-mesh builder needs no MPI: a plain Boost.Test unit test.
del_add_test(local_mesh LABEL unit SOURCES test_local_mesh.cpp LIBS del_parallel)
