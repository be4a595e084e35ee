# One thin main per program (tools/<program>.cpp): parse options, open files, call libdel,
# write results. Every tools/*.cpp becomes a program of that name in <build>/bin.
add_library(del_cli STATIC common/cli.cpp)
target_link_libraries(del_cli PUBLIC del_io CLI11::CLI11 PRIVATE del_warnings)

# The libdel libraries each program needs (programs not listed link all of libdel).
set(classify_LIBS del_post)
set(modal-ke_LIBS del_post)
set(partition_LIBS del_parallel del_advfront)

file(GLOB tool_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${tool_sources})
  get_filename_component(tool ${src} NAME_WE)
  add_executable(${tool} ${src})
  if(NOT DEFINED ${tool}_LIBS)
    set(${tool}_LIBS del)
  endif()
  target_link_libraries(${tool} PRIVATE del_cli ${${tool}_LIBS} del_warnings)
  set_target_properties(${tool} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endforeach()
