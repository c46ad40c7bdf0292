# Tests of moto::estimator_io (file formats and path resolution), mirroring estimator/io/src.
moto_add_test(NAME path_resolve_test SOURCES path_resolve_test.cpp LIBS moto::estimator_io)
moto_add_test(NAME toml_reader_test SOURCES toml_reader_test.cpp LIBS moto::estimator_io)
moto_add_test(NAME vehicle_loader_test SOURCES vehicle_loader_test.cpp LIBS moto::estimator_io)
moto_add_test(NAME sensor_loader_test SOURCES sensor_loader_test.cpp LIBS moto::estimator_io)
moto_add_test(NAME weights_loader_test SOURCES weights_loader_test.cpp LIBS moto::estimator_io)
moto_add_test(NAME gain_io_test SOURCES gain_io_test.cpp LIBS moto::estimator_io)
moto_add_test(NAME log_csv_test SOURCES log_csv_test.cpp LIBS moto::estimator_io)
moto_add_test(NAME augmentation_io_test SOURCES augmentation_io_test.cpp LIBS moto::estimator_io)
