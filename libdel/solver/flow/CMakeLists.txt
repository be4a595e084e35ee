del_library(flowrun DEPS del_core del_io del_fluid del_parallel del_advfront)
