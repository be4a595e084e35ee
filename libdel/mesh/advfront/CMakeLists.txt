# The advancing-front tetrahedral mesher (README.md). CGAL supplies the exact predicates and
# the 2-D constrained Delaunay triangulation of the tunnel walls.
del_library(advfront DEPS del_core del_io del_geometry del_mesh CGAL::CGAL)
# The advfront program's body, with its import and export modes (program/CMakeLists.txt).
add_subdirectory(program)
