# Tests of the tuning layer: the pieces on hand-made inputs, the tuner end to end on
# scenarios of a few seconds, and the `rotorforge tune` command.
add_executable(rotorforge_tuning_tests
  thread_pool_test.cpp
  decision_space_test.cpp
  scenario_set_test.cpp
  tuning_cost_test.cpp
  finite_differences_test.cpp
  tuner_search_test.cpp
  tuner_failure_test.cpp
  tuner_output_test.cpp
  law_choice_test.cpp)
target_link_libraries(rotorforge_tuning_tests PRIVATE rotorforge_tuning rotorforge_cli GTest::gtest_main)
target_include_directories(rotorforge_tuning_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(rotorforge_tuning_tests PRIVATE ${ROTORFORGE_WARNINGS})
gtest_discover_tests(rotorforge_tuning_tests PROPERTIES TIMEOUT 120)

add_executable(rotorforge_tune_command_tests tune_command_test.cpp)
target_link_libraries(rotorforge_tune_command_tests PRIVATE rotorforge_spec nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(rotorforge_tune_command_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(rotorforge_tune_command_tests PRIVATE ${ROTORFORGE_WARNINGS})
target_compile_definitions(rotorforge_tune_command_tests PRIVATE ROTORFORGE_EXE="$<TARGET_FILE:rotorforge>")
add_dependencies(rotorforge_tune_command_tests rotorforge)
gtest_discover_tests(rotorforge_tune_command_tests PROPERTIES TIMEOUT 120)
if(ROTORFORGE_HAVE_MPI)
  target_compile_definitions(rotorforge_tune_command_tests PRIVATE ROTORFORGE_TEST_HAVE_MPI)
  # The shell test's spec is short_spec.hpp's, printed by this helper.
  add_executable(rotorforge_print_short_spec print_short_spec.cpp)
  target_link_libraries(rotorforge_print_short_spec PRIVATE rotorforge_spec)
  target_include_directories(rotorforge_print_short_spec PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(rotorforge_print_short_spec PRIVATE ${ROTORFORGE_WARNINGS})
  # tune under 1, 2 and 3 ranks (and design under 2) writes what one process writes, byte for byte.
  add_test(NAME tune_mpi_ranks_match_one_process
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_tune_test.sh $<TARGET_FILE:rotorforge> ${MPIEXEC_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR} $<TARGET_FILE:rotorforge_print_short_spec>)
  set_tests_properties(tune_mpi_ranks_match_one_process PROPERTIES TIMEOUT 300)
endif()
