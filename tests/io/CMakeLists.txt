del_add_test(io_product LABEL unit SOURCES test_product.cpp LIBS del_io)
del_add_test(io_toml LABEL unit SOURCES test_toml_reader.cpp LIBS del_io)
del_add_test(io_history_writer LABEL unit SOURCES test_history_writer.cpp LIBS del_io)
del_add_test(io_schemas LABEL unit SOURCES test_schemas.cpp LIBS del_io del_advfront)
