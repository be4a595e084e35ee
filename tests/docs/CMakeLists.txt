# The docs against the code: every citation exists (fast, default suite), and every product
# page of docs/ matches a real file made by the programs on the tiny FX-35 chain.
del_add_test(doc_citations LABEL unit SOURCES test_citations.cpp LIBS del_core TIMEOUT 60)
del_add_test(schema_pages LABEL cli SOURCES test_schema_pages.cpp LIBS del_io nlohmann_json::nlohmann_json
             DEPENDS wingmesh modes advfront partition delrun modal-ke classify TIMEOUT 180)
# The C++ files follow .clang-format (skipped, not passed, where clang-format is missing).
add_test(NAME code_format COMMAND bash ${CMAKE_SOURCE_DIR}/pipelines/check-format.sh ${CMAKE_SOURCE_DIR})
set_tests_properties(code_format PROPERTIES LABELS unit TIMEOUT 120 SKIP_RETURN_CODE 77)
