# Coupling data of the wing (surface-node hosts, quadrature points) and the wing product itself.
del_library(coupling DEPS del_core del_io del_geometry del_mesh)
