# Reliability: bad input through the CLI (docs/bad-input.md, one test per row), commands that
# are never non-finite, parser regressions from fuzzing, determinism, numerical health.

# Property test of the runtime's output guards: millions of hostile samples in total.
# Sanitized builds run fewer (each update is far slower there); the properties are the same.
if(ROTORFORGE_SANITIZE)
  set(ROTORFORGE_PROPERTY_SAMPLES 200000)
else()
  set(ROTORFORGE_PROPERTY_SAMPLES 1200000)
endif()
add_executable(reliability_property_tests command_finiteness_test.cpp)
target_link_libraries(reliability_property_tests PRIVATE rotorforge_runtime GTest::gtest_main)
target_include_directories(reliability_property_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(reliability_property_tests PRIVATE ${ROTORFORGE_WARNINGS})
target_compile_definitions(reliability_property_tests PRIVATE ROTORFORGE_PROPERTY_SAMPLES=${ROTORFORGE_PROPERTY_SAMPLES})
gtest_discover_tests(reliability_property_tests PROPERTIES TIMEOUT 120)

# The rotorforge executable as a user runs it: bad input (docs/bad-input.md), determinism,
# divergence reporting.
add_executable(reliability_cli_tests bad_input_cases.cpp bad_input_test.cpp determinism_test.cpp
                                     divergence_report_test.cpp hardening_cli_test.cpp output_signals_test.cpp)
target_link_libraries(reliability_cli_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest_main)
target_include_directories(reliability_cli_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(reliability_cli_tests PRIVATE ${ROTORFORGE_WARNINGS})
target_compile_definitions(reliability_cli_tests PRIVATE ROTORFORGE_EXE="$<TARGET_FILE:rotorforge>"
                                                         ROTORFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(reliability_cli_tests rotorforge)
gtest_discover_tests(reliability_cli_tests PROPERTIES TIMEOUT 300)

# OutputDir as a unit: unique staging, the lock, an all-or-nothing commit (class 4); what spec
# text may become in generated files (classes 1 and 2).
add_executable(reliability_output_dir_tests output_dir_test.cpp text_checks_test.cpp)
target_link_libraries(reliability_output_dir_tests PRIVATE rotorforge_common rotorforge_report GTest::gtest_main)
target_include_directories(reliability_output_dir_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(reliability_output_dir_tests PRIVATE ${ROTORFORGE_WARNINGS})
target_compile_definitions(reliability_output_dir_tests PRIVATE ROTORFORGE_EXE="$<TARGET_FILE:rotorforge>")
gtest_discover_tests(reliability_output_dir_tests PROPERTIES TIMEOUT 60)

# The parsers on the fuzz corpora, the fuzzers' findings (regressions/) and hostile inputs.
add_executable(reliability_parser_tests parser_contract_test.cpp)
target_link_libraries(reliability_parser_tests PRIVATE rotorforge_spec rotorforge_sim GTest::gtest_main)
target_include_directories(reliability_parser_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(reliability_parser_tests PRIVATE ${ROTORFORGE_WARNINGS})
target_compile_definitions(reliability_parser_tests PRIVATE ROTORFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
if(TARGET rotorforge_lmi)
  target_link_libraries(reliability_parser_tests PRIVATE rotorforge_lmi)
  target_compile_definitions(reliability_parser_tests PRIVATE ROTORFORGE_HAVE_LMI)
endif()
if(TARGET rotorforge_codegen)
  target_link_libraries(reliability_parser_tests PRIVATE rotorforge_codegen)
  target_compile_definitions(reliability_parser_tests PRIVATE ROTORFORGE_HAVE_CODEGEN)
endif()
gtest_discover_tests(reliability_parser_tests PROPERTIES TIMEOUT 120)

# The same property for the generated headers (float and double), generated at build time by
# `rotorforge generate` as a user's project would (cmake/RotorforgeGenerate.cmake).
if(TARGET rotorforge_codegen AND EXISTS ${PROJECT_SOURCE_DIR}/cmake/RotorforgeGenerate.cmake)
  include(${PROJECT_SOURCE_DIR}/cmake/RotorforgeGenerate.cmake)
  set(hostile_spec ${CMAKE_CURRENT_SOURCE_DIR}/hostile_generated.yaml)
  rotorforge_generate_controller(hostile_double SPEC ${hostile_spec} NAMESPACE hostile_double SCALAR double)
  rotorforge_generate_controller(hostile_float SPEC ${hostile_spec} NAMESPACE hostile_float SCALAR float)
  add_executable(reliability_generated_property_tests generated_command_finiteness_test.cpp)
  target_link_libraries(reliability_generated_property_tests PRIVATE hostile_double hostile_float rotorforge_spec
                        GTest::gtest_main)
  target_include_directories(reliability_generated_property_tests PRIVATE ${PROJECT_SOURCE_DIR})
  target_compile_options(reliability_generated_property_tests PRIVATE ${ROTORFORGE_WARNINGS})
  target_compile_definitions(reliability_generated_property_tests PRIVATE
    ROTORFORGE_PROPERTY_SAMPLES=${ROTORFORGE_PROPERTY_SAMPLES}
    ROTORFORGE_HOSTILE_SPEC="${hostile_spec}")
  gtest_discover_tests(reliability_generated_property_tests PROPERTIES TIMEOUT 120)
endif()
