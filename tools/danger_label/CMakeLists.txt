# moto_danger_label: the plant-truth label of danger scenario files, as `moto danger` labels them, with no
# monitor and no estimator (docs/danger.md, "Held-out protocol"). Not part of ctest.
add_executable(moto_danger_label danger_label.cpp)
target_link_libraries(moto_danger_label PRIVATE moto::danger_bench moto::runs moto::rider moto::warnings)
