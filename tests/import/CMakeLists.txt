# Import of Gmsh / SU2 volume meshes into mesh.h5 (libdel/mesh/import, advfront --import).
del_add_test(import_unit LABEL unit SOURCES test_import_unit.cpp LIBS del_meshimport TIMEOUT 60)
del_add_test(import_cli LABEL cli SOURCES test_import_cli.cpp LIBS del_meshimport DEPENDS wingmesh advfront delrun TIMEOUT 180)
del_add_test(import_gmsh LABEL cli SOURCES test_import_gmsh.cpp LIBS del_io DEPENDS wingmesh advfront delrun TIMEOUT 300)
# Without gmsh its one test case is skipped (a Boost.Test precondition): ctest shows it Skipped.
set_tests_properties(import_gmsh PROPERTIES SKIP_REGULAR_EXPRESSION "1 test case out of 1 skipped")
del_add_test(import_large LABEL validation SOURCES test_import_large.cpp LIBS del_meshimport DEPENDS advfront TIMEOUT 300)
