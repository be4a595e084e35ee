# del_library(<part> [DEPS targets...]): the static library del_<part> from the *.cpp files of
# the calling folder.
function(del_library part)
  cmake_parse_arguments(L "" "" "DEPS" ${ARGN})
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
  if(NOT srcs)
    message(FATAL_ERROR "del_library(${part}): no *.cpp in ${CMAKE_CURRENT_SOURCE_DIR}")
  endif()
  add_library(del_${part} STATIC ${srcs})
  target_include_directories(del_${part} PUBLIC ${CMAKE_SOURCE_DIR} ${CMAKE_BINARY_DIR}/generated)
  target_link_libraries(del_${part} PUBLIC ${L_DEPS} PRIVATE del_warnings)
  target_compile_definitions(del_${part} PRIVATE $<$<CONFIG:Release>:CGAL_NDEBUG>)
endfunction()
