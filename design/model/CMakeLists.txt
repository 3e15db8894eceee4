add_library(rotorforge_model STATIC plant.cpp motor_lag.cpp vehicle_cases.cpp authority.cpp)
target_include_directories(rotorforge_model PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorforge_model PUBLIC rotorforge_runtime)
target_compile_options(rotorforge_model PRIVATE ${ROTORFORGE_WARNINGS})
