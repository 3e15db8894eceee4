# Tests of the runtime layer: switching, filters, desired attitude, the control laws and the
# complete controller flown on a test-only plant (test_plant.hpp).
add_executable(rotorforge_runtime_tests
  switching_test.cpp
  command_filter_test.cpp
  control_filter_test.cpp
  desired_attitude_test.cpp
  attitude_laws_test.cpp
  position_backstepping_test.cpp
  controller_tracking_test.cpp
  controller_safety_test.cpp
  controller_allocation_test.cpp
  allocation_test.cpp
  robustness_terms_test.cpp
  reference_bounds_test.cpp
  body_rates_test.cpp
  motor_outputs_test.cpp
  feedforward_split_test.cpp
  thrust_scaling_test.cpp
  input_fault_compensation_test.cpp
  shared_heading_test.cpp)
target_link_libraries(rotorforge_runtime_tests PRIVATE rotorforge_runtime Eigen3::Eigen GTest::gtest_main)
target_include_directories(rotorforge_runtime_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(rotorforge_runtime_tests PRIVATE ${ROTORFORGE_WARNINGS})
gtest_discover_tests(rotorforge_runtime_tests)

# Every runtime header compiles on its own, as C++14, for float and double, with the flags
# the generated header promises; its templates are instantiated explicitly so that the
# warnings inside them are checked too. A failure here fails the build of the tests.
set(ROTORFORGE_RUNTIME_HEADERS
  types vehicle mixer switching command_filter control_filter desired_attitude
  attitude_smc attitude_backstepping position_backstepping gains reference_bounds controller
  rotor_geometry allocation reference_ramp yaw_governor euler_kinematics
  motor_outputs rotor_fault_estimator)
set(standalone_sources)
foreach(header ${ROTORFORGE_RUNTIME_HEADERS})
  foreach(SCALAR float double)
    set(HEADER ${header})
    set(out ${CMAKE_CURRENT_BINARY_DIR}/standalone/${header}_${SCALAR}.cpp)
    configure_file(standalone_header.cpp.in ${out} @ONLY)
    list(APPEND standalone_sources ${out})
  endforeach()
endforeach()
add_library(rotorforge_runtime_standalone OBJECT ${standalone_sources})
target_include_directories(rotorforge_runtime_standalone PRIVATE ${PROJECT_SOURCE_DIR})
# Never a unity build: each header must compile on its own, in a file of its own.
set_target_properties(rotorforge_runtime_standalone PROPERTIES
  CXX_STANDARD 14 CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF UNITY_BUILD OFF)
target_compile_options(rotorforge_runtime_standalone PRIVATE
  -Wall -Wextra -Wpedantic -Wdouble-promotion -Werror -fno-exceptions -fno-rtti)
add_dependencies(rotorforge_runtime_tests rotorforge_runtime_standalone)
