del_library(mesh DEPS del_core del_io del_geometry CGAL::CGAL)
# The advancing-front volume mesher is a library of its own: libdel/mesh/advfront/.
add_subdirectory(advfront)
# Import of volume meshes made elsewhere (Gmsh, SU2) into mesh.h5: libdel/mesh/import/.
add_subdirectory(import)
