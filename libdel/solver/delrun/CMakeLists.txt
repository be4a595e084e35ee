del_library(delrun DEPS del_core del_io del_solver del_flowrun del_coupled)
