del_add_test(advfront_mesher LABEL unit SOURCES test_mesher.cpp LIBS del_advfront TIMEOUT 120)
del_add_test(advfront_cli LABEL cli SOURCES test_cli.cpp LIBS del_advfront DEPENDS advfront TIMEOUT 120)
del_add_test(advfront_tunnel LABEL cli SOURCES test_tunnel.cpp LIBS del_io DEPENDS advfront wingmesh TIMEOUT 120)
del_add_test(advfront_parts LABEL unit SOURCES test_parts.cpp LIBS del_advfront TIMEOUT 60)
