add_library(rotorforge_runs STATIC run_scenario.cpp run_batch.cpp plausibility.cpp)
target_link_libraries(rotorforge_runs PUBLIC rotorforge_spec rotorforge_sim)
target_compile_options(rotorforge_runs PRIVATE ${ROTORFORGE_WARNINGS})
