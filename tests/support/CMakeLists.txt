# What the tests share: scratch folders (temp_dir.hpp), running programs (run_program.hpp: a
# program killed by a signal fails the test by the signal's name), the box meshes' Kuhn split
# (kuhn_tets.hpp), and the main of the MPI test programs (mpi_test.hpp). del_add_test links
# del_test_support into every test; del_add_mpi_test links del_test_mpi_main.
add_library(del_test_support STATIC temp_dir.cpp run_program.cpp)
target_include_directories(del_test_support PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(del_test_support PUBLIC del_test_main PRIVATE del_warnings)

add_library(del_test_mpi_main STATIC mpi_main.cpp)
target_include_directories(del_test_mpi_main PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(del_test_mpi_main PUBLIC del_parallel PRIVATE del_warnings)

# run_program's own test: a child that exits, or kills itself with SIGSEGV / SIGKILL.
add_executable(signal_child signal_child.cpp)
del_add_test(support_run_program LABEL unit SOURCES test_run_program.cpp LIBS del_core DEPENDS signal_child TIMEOUT 60)
target_compile_definitions(test_support_run_program PRIVATE SIGNAL_CHILD="$<TARGET_FILE:signal_child>")
