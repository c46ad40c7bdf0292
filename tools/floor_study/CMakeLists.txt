# moto_floor_study: exploratory study of the realistic plant's convergence floor against `matched`
# (docs/realistic_plant.md, "Convergence floor"). Not part of ctest.
add_executable(moto_floor_study floor_study.cpp)
target_link_libraries(moto_floor_study PRIVATE moto::runs moto::reference_sim_internal moto::rider moto::warnings)
target_compile_definitions(moto_floor_study PRIVATE MOTO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
