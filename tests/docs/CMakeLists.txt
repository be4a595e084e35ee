# The docs against the code: every citation exists (fast, default suite), and every product
# page of docs/ matches a real file made by the programs on the tiny FX-35 chain.
del_add_test(doc_citations LABEL unit SOURCES test_citations.cpp LIBS del_core TIMEOUT 60)
del_add_test(schema_pages LABEL cli SOURCES test_schema_pages.cpp LIBS del_io nlohmann_json::nlohmann_json
             DEPENDS wingmesh modes advfront partition delrun modal-ke classify TIMEOUT 180)
