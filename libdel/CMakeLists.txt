# libdel: all numerics of the toolchain, one folder per concern (see each folder's README.md).
# Each folder is its own static library `del_<folder>` (sources globbed, so adding a file needs
# no edit here) that links only the folders below it; `del` is the umbrella target.
include(DelLibrary.cmake)

add_library(del INTERFACE)
foreach(part core io geometry mesh structure fluid coupling motion parallel solver post)
  add_subdirectory(${part})
endforeach()
foreach(lib core io geometry mesh advfront meshimport structure corotational fluid coupling motion parallel solver flowrun coupled post)
  target_link_libraries(del INTERFACE del_${lib})
endforeach()
