del_library(solver DEPS del_core del_io del_fluid del_structure del_corotational del_coupling del_motion del_parallel)
# The flow-only run of delrun (rigid wing) is a library of its own: libdel/solver/flow/.
add_subdirectory(flow)
# The coupled run of delrun (wing and air in one time step, checkpoints, resume): libdel/solver/coupled/.
add_subdirectory(coupled)
# delrun's three modes behind one call (the mode chosen from the inputs): libdel/solver/delrun/.
add_subdirectory(delrun)
