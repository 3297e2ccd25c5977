furrow_add_test(dmp_io_test SOURCES dmp_io_test.cc LIBS furrow_experiments)
furrow_add_test(cli_dmp_test SOURCES cli_dmp_test.cc LIBS furrow_experiments)
add_dependencies(cli_dmp_test furrow)
