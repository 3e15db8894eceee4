# The runtime fault observer (runtime/fault_observer.hpp) on the linear take-off model.
add_executable(rotorforge_observer_tests fault_observer_test.cpp)
target_link_libraries(rotorforge_observer_tests PRIVATE rotorforge_lmi rotorforge_runtime GTest::gtest_main)
target_compile_options(rotorforge_observer_tests PRIVATE ${ROTORFORGE_WARNINGS})
gtest_discover_tests(rotorforge_observer_tests)

# The all-rotor fault observer and fault-tolerant flight with it (needs the simulator).
add_executable(rotorforge_rotor_fault_tests rotor_fault_test.cpp)
target_link_libraries(rotorforge_rotor_fault_tests PRIVATE rotorforge_runs rotorforge_lmi GTest::gtest_main)
target_include_directories(rotorforge_rotor_fault_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(rotorforge_rotor_fault_tests PRIVATE ${ROTORFORGE_WARNINGS})
gtest_discover_tests(rotorforge_rotor_fault_tests)

# Compile-only: the observer under the generated header's strict flags, float and double.
add_library(rotorforge_fault_observer_strict OBJECT fault_observer_strict.cpp)
target_link_libraries(rotorforge_fault_observer_strict PRIVATE rotorforge_runtime)
set_target_properties(rotorforge_fault_observer_strict PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
target_compile_options(rotorforge_fault_observer_strict PRIVATE
  -Wall -Wextra -Wpedantic -Wdouble-promotion -Werror -fno-exceptions -fno-rtti)
add_dependencies(rotorforge_observer_tests rotorforge_fault_observer_strict)

# The choice of Gamma and the decay rate by simulated estimation cost (design/observer).
add_executable(rotorforge_observer_selection_tests observer_selection_test.cpp)
target_link_libraries(rotorforge_observer_selection_tests PRIVATE rotorforge_observer GTest::gtest_main)
target_compile_options(rotorforge_observer_selection_tests PRIVATE ${ROTORFORGE_WARNINGS})
gtest_discover_tests(rotorforge_observer_selection_tests)

# The selection's runs against the fault scenarios' flights (design/runs).
add_executable(rotorforge_selection_flight_tests selection_flight_test.cpp)
target_link_libraries(rotorforge_selection_flight_tests PRIVATE rotorforge_observer rotorforge_runs GTest::gtest_main)
target_compile_options(rotorforge_selection_flight_tests PRIVATE ${ROTORFORGE_WARNINGS})
gtest_discover_tests(rotorforge_selection_flight_tests)
