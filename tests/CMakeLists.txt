# Boost.Test suites registered with CTest. Labels: `unit` (fast, default), `cli` (programs run
# end to end, default), `validation` (slow physics cases, run on demand: ctest -L validation).
# The default suite is `ctest -LE validation`.
add_library(del_test_main STATIC test_main.cpp)
target_link_libraries(del_test_main PUBLIC Boost::unit_test_framework)
target_compile_definitions(del_test_main PUBLIC BOOST_TEST_DYN_LINK)

# del_add_test(<name> LABEL <unit|cli|validation> SOURCES <files...> [LIBS <del_x...>] [TIMEOUT s])
# LIBS names the libdel libraries the test needs (default: all of libdel); every test links
# del_test_support (tests/support). Programs a `cli` test runs are found in DEL_BIN_DIR; name
# them in DEPENDS so they are built first.
set(DEL_TEST_TIMEOUT_SCALE 1 CACHE STRING "factor on every test's timeout (sanitizer builds)")

function(del_add_test name)
  cmake_parse_arguments(T "" "LABEL;TIMEOUT" "SOURCES;LIBS;DEPENDS" ${ARGN})
  if(NOT T_LIBS)
    set(T_LIBS del)
  endif()
  add_executable(test_${name} ${T_SOURCES})
  target_link_libraries(test_${name} PRIVATE del_test_main del_test_support ${T_LIBS} del_warnings)
  if(T_DEPENDS)
    add_dependencies(test_${name} ${T_DEPENDS})
  endif()
  target_compile_definitions(test_${name} PRIVATE
    DEL_SOURCE_DIR="${CMAKE_SOURCE_DIR}" DEL_BIN_DIR="${CMAKE_BINARY_DIR}/bin")
  add_test(NAME ${name} COMMAND test_${name} --log_level=message --report_level=short)
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  # Instrumented builds (Makefile.runs sanitize) run some tests 20-30x slower.
  math(EXPR T_TIMEOUT "${T_TIMEOUT} * ${DEL_TEST_TIMEOUT_SCALE}")
  set_tests_properties(${name} PROPERTIES LABELS ${T_LABEL} TIMEOUT ${T_TIMEOUT})
endfunction()

# support first: what every test links (tests/support/CMakeLists.txt).
foreach(dir support advfront campaign corotational coupled coupling delrun docs flowrun fluid geometry import io motion
            parallel_mpi parallel_run partition post structure wing)
  add_subdirectory(${dir})
endforeach()
