# The LMI layer, the certificate, the observer design, its JSON/YAML, and the lmi command's
# functions (design/cli/lmi_command.cpp is compiled in here; the CLI executable links it too).
add_executable(rotorforge_lmi_tests
  lmi_layer_test.cpp
  certificate_test.cpp
  design_observer_test.cpp
  observer_json_test.cpp
  observer_yaml_test.cpp
  lmi_command_test.cpp
  discrete_certificate_test.cpp
  hinf_certificate_test.cpp
  ${PROJECT_SOURCE_DIR}/design/cli/lmi_command.cpp
  ${PROJECT_SOURCE_DIR}/design/cli/lmi_heartbeat.cpp
)
target_link_libraries(rotorforge_lmi_tests PRIVATE rotorforge_lmi GTest::gtest_main)
target_compile_options(rotorforge_lmi_tests PRIVATE ${ROTORFORGE_WARNINGS})
# The observer block's documentation is checked against the key table it was written from.
target_compile_definitions(rotorforge_lmi_tests PRIVATE
  ROTORFORGE_OBSERVER_DOC="${PROJECT_SOURCE_DIR}/docs/observer.md")
gtest_discover_tests(rotorforge_lmi_tests)
