# moto::estimator_io — validated file input and output (vehicle, sensor-set, scenario, campaign
# files; CSV logs and input records; gains), all on TomlReader and InputError.
# A separate target so that moto::estimator stays Eigen-only.
add_library(moto_estimator_io
  src/toml_reader.cpp
  src/vehicle_loader.cpp
  src/vehicle_geometry.cpp
  src/atomic_file.cpp
  src/sensor_loader.cpp
  src/path_resolve.cpp
  src/log_csv.cpp
  src/input_file.cpp
  src/finite_output.cpp
  src/realistic_params_loader.cpp
  src/campaign_loader.cpp
  src/input_record.cpp
  src/scenario_loader.cpp
  src/scenario_danger_keys.cpp
  src/vehicle_hash.cpp  # gains-file provenance (vehicle_hash.hpp): Boost.CRC, header-only
)
add_library(moto::estimator_io ALIAS moto_estimator_io)
target_include_directories(moto_estimator_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# realistic_params_loader.cpp fills moto::sim::RealisticParams, whose header (Eigen only) lives in
# reference_sim; its users link moto::realistic_sim, which provides that include path to them.
target_include_directories(moto_estimator_io PRIVATE ${PROJECT_SOURCE_DIR}/reference_sim/include)
# toml++ is PRIVATE: the public headers never include it (see toml_reader.hpp).
target_link_libraries(moto_estimator_io
  PUBLIC moto::estimator
  PRIVATE tomlplusplus::tomlplusplus moto::warnings)
target_compile_features(moto_estimator_io PUBLIC cxx_std_17)
target_sources(moto_estimator_io PRIVATE src/weights_loader.cpp src/gain_io.cpp src/gain_header.cpp src/json_reader.cpp
  src/c_header_emit.cpp src/schedule_header.cpp)  # C headers (docs/observer.md sec. 7)
target_sources(moto_estimator_io PRIVATE src/augmentation_loader.cpp src/augmented_gain_io.cpp)  # docs/observer.md sec. 11
target_link_libraries(moto_estimator_io PRIVATE nlohmann_json::nlohmann_json)  # gain_io.cpp, json_reader.cpp (header-only)
