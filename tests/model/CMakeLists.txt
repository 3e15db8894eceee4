add_executable(model_tests plant_test.cpp errata_test.cpp mixer_test.cpp motor_lag_test.cpp plant_trig_test.cpp)
target_link_libraries(model_tests PRIVATE rotorforge_sim Eigen3::Eigen GTest::gtest_main)
target_compile_options(model_tests PRIVATE ${ROTORFORGE_WARNINGS})
gtest_discover_tests(model_tests)
# The test computes the plant's sines itself: the same rounding rule as the plant.
set_source_files_properties(plant_trig_test.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
