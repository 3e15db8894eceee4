add_executable(cli_tests cli_test.cpp plots_test.cpp cli_ux_test.cpp report_test.cpp mission_test.cpp
  simulate_design_test.cpp preset_design_test.cpp)
target_link_libraries(cli_tests PRIVATE rotorforge_spec nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(cli_tests PRIVATE ${ROTORFORGE_WARNINGS})
target_compile_definitions(cli_tests PRIVATE ROTORFORGE_EXE="$<TARGET_FILE:rotorforge>"
                                             ROTORFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_tests rotorforge rotorforge_docs)
target_compile_definitions(cli_tests PRIVATE ROTORFORGE_MAN_PAGE="${ROTORFORGE_MAN_PAGE}"
                                             ROTORFORGE_COMPLETION="${ROTORFORGE_COMPLETION}")
# The design tests run `rotorforge design` on the built-in spec (a few evaluations, every
# verification run, plots and report): 26 s in a Release build, several times that under
# AddressSanitizer.
set(ROTORFORGE_CLI_TEST_TIMEOUT 300)
if(ROTORFORGE_SANITIZE)
  set(ROTORFORGE_CLI_TEST_TIMEOUT 1200)
endif()
gtest_discover_tests(cli_tests PROPERTIES TIMEOUT ${ROTORFORGE_CLI_TEST_TIMEOUT})

# The figure scripts and the HTML report, as a library.
add_executable(report_tests report_unit_test.cpp)
target_link_libraries(report_tests PRIVATE rotorforge_report GTest::gtest_main)
target_compile_options(report_tests PRIVATE ${ROTORFORGE_WARNINGS})
gtest_discover_tests(report_tests)
