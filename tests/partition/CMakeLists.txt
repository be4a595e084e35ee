del_add_test(partition_slabs LABEL unit SOURCES test_partition.cpp LIBS del_parallel)
del_add_test(partition_report LABEL unit SOURCES test_partition_report.cpp LIBS del_parallel)
del_add_test(partition_cli LABEL cli SOURCES test_partition_cli.cpp LIBS del_parallel DEPENDS partition)
