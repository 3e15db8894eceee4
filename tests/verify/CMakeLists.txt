# Campaigns: counter streams, statistics, the verification block, draws that replay, and the
# `rotorforge verify` command (also under mpirun when MPI is built in).
add_executable(verify_tests counter_rng_test.cpp statistics_test.cpp campaign_test.cpp campaign_motor_lag_test.cpp batch_engine_test.cpp
                            verify_cli_test.cpp)
target_link_libraries(verify_tests PRIVATE rotorforge_verify rotorforge_cli nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(verify_tests PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/tests/cli)
target_compile_options(verify_tests PRIVATE ${ROTORFORGE_WARNINGS})
target_compile_definitions(verify_tests PRIVATE ROTORFORGE_EXE="$<TARGET_FILE:rotorforge>"
                                                ROTORFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(verify_tests rotorforge)
gtest_discover_tests(verify_tests PROPERTIES TIMEOUT 300)
# The job split and the all-gather the tuner splits its evaluations with.
add_executable(process_group_tests process_group_test.cpp)
target_link_libraries(process_group_tests PRIVATE rotorforge_process_group GTest::gtest_main)
target_compile_options(process_group_tests PRIVATE ${ROTORFORGE_WARNINGS})
gtest_discover_tests(process_group_tests PROPERTIES TIMEOUT 60)
if(ROTORFORGE_HAVE_MPI)
  # Under mpirun the all-gather crosses 3 ranks.
  add_test(NAME process_group_all_gather_under_mpirun
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpirun.sh ${MPIEXEC_EXECUTABLE} 3 $<TARGET_FILE:process_group_tests>)
  set_tests_properties(process_group_all_gather_under_mpirun PROPERTIES TIMEOUT 120)
  target_compile_definitions(verify_tests PRIVATE ROTORFORGE_TEST_HAVE_MPI)
  # draws.csv and summary.json the same bytes for 1, 2 and 3 ranks as for one process.
  add_test(NAME verify_mpi_ranks_merge_byte_identically
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_campaign_test.sh $<TARGET_FILE:rotorforge> ${MPIEXEC_EXECUTABLE}
                   ${PROJECT_SOURCE_DIR})
  set_tests_properties(verify_mpi_ranks_merge_byte_identically PROPERTIES TIMEOUT 300)
endif()
