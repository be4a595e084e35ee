# One thin main per program (tools/<program>.cpp): parse options, open files, call libdel,
# write results. Every tools/*.cpp becomes a program of that name in <build>/bin.
#
# What the programs share (tools/common): the command-line frame, the flow-run options (declared on the
# header-only struct of del_flowrun), the plots. The numerics in libdel neither parse command
# lines nor plot.
add_library(del_cli STATIC common/cli.cpp common/flow_options.cpp common/plot.cpp)
target_link_libraries(del_cli PUBLIC del_io CLI11::CLI11 PRIVATE del_warnings)
# The last place plot scripts are looked for (after $DEL_PIPELINES_DIR and an installed tree).
target_compile_definitions(del_cli PRIVATE DEL_SOURCE_PIPELINES_DIR="${PROJECT_SOURCE_DIR}/pipelines")

# The libdel libraries each program needs (programs not listed link all of libdel).
set(classify_LIBS del_post)
set(modal-ke_LIBS del_post)
set(partition_LIBS del_parallel del_advfront)
set(delrun_LIBS del del_delrun)
# Sources a program has besides its main.
set(delrun_SOURCES common/delrun_options.cpp)

# `programs`: every program and nothing else (Makefile.runs builds it for the runs; the test
# suite is built by the default target).
add_custom_target(programs)
file(GLOB tool_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${tool_sources})
  get_filename_component(tool ${src} NAME_WE)
  add_executable(${tool} ${src} ${${tool}_SOURCES})
  if(NOT DEFINED ${tool}_LIBS)
    set(${tool}_LIBS del)
  endif()
  target_link_libraries(${tool} PRIVATE del_cli ${${tool}_LIBS} del_warnings)
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
  add_dependencies(programs ${tool})
endforeach()
