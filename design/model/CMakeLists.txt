add_library(rotorforge_model STATIC plant.cpp motor_lag.cpp vehicle_cases.cpp authority.cpp)
target_include_directories(rotorforge_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorforge_model PUBLIC rotorforge_runtime)
target_compile_options(rotorforge_model PRIVATE ${ROTORFORGE_WARNINGS})
# The batched engine's lanes must round as the scalar plant does (plant_equations.hpp): no
# fused multiply-add where the compiler would choose differently for scalars and vectors.
# Every translation unit that instantiates them says so (here, design/sim's simulator.cpp and
# batch_plant.cpp); with the default x86-64 target there is no FMA and the flag changes nothing.
set_source_files_properties(plant.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
