# The advfront program's body (run_advfront.hpp; tools/advfront.cpp only declares its options).
# Its --import and --export modes need libdel/mesh/import, which builds on del_advfront, so the
# body is a library of its own above both; the umbrella `del` that the programs link carries it.
del_library(advfront_program DEPS del_core del_io del_advfront)
target_link_libraries(del_advfront_program PUBLIC del_meshimport)
target_link_libraries(del INTERFACE del_advfront_program)
