# Tests of the code generator: design.json, strict templates, amalgamation, the generated
# header's text, and the generated code itself (bit-exact equivalence with the runtime in
# closed loop, allocation-free update, two namespaces in one program, a compile matrix and a
# Cortex-M4F cross build). The headers are generated at build time by the rotorforge tool
# through rotorforge_generate_controller(), as a user's project would.
include(${PROJECT_SOURCE_DIR}/cmake/RotorforgeGenerate.cmake)

set(paper_spec ${PROJECT_SOURCE_DIR}/examples/paper.yaml)
rotorforge_generate_controller(gen_paper_double SPEC ${paper_spec} NAMESPACE paper_double SCALAR double
                               HEADER paper_double.hpp)
rotorforge_generate_controller(gen_paper_float SPEC ${paper_spec} NAMESPACE paper_float SCALAR float
                               HEADER paper_float.hpp)
rotorforge_generate_controller(gen_alt SPEC ${CMAKE_CURRENT_SOURCE_DIR}/alt_gains.yaml NAMESPACE alt_ctrl
                               HEADER alt_ctrl.hpp)
# The same design again, rendered from the design.json the first run wrote.
rotorforge_generate_controller(gen_paper_redo DESIGN ${gen_paper_double_DESIGN} NAMESPACE paper_double
                               HEADER paper_double.hpp)
add_dependencies(gen_paper_redo_generate gen_paper_double_generate)
# The paper design with the all-rotor observer block `rotorforge design` ships, and its
# headers (the FaultTolerantController), double and float.
add_executable(rotorforge_with_rotor_observer with_rotor_observer.cpp)
target_link_libraries(rotorforge_with_rotor_observer PRIVATE rotorforge_cli)
target_include_directories(rotorforge_with_rotor_observer PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(rotorforge_with_rotor_observer PRIVATE ${ROTORFORGE_WARNINGS})
set(rotor_design ${CMAKE_CURRENT_BINARY_DIR}/rotor_design/design.json)
add_custom_command(
  OUTPUT ${rotor_design}
  COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/rotor_design
  COMMAND rotorforge_with_rotor_observer ${gen_paper_double_DESIGN} ${rotor_design}
  DEPENDS rotorforge_with_rotor_observer ${gen_paper_double_DESIGN}
  COMMENT "Adding the all-rotor observer to the paper design"
  VERBATIM)
rotorforge_generate_controller(gen_rotor_double DESIGN ${rotor_design} NAMESPACE rotor_double SCALAR double
                               HEADER rotor_double.hpp)
rotorforge_generate_controller(gen_rotor_float DESIGN ${rotor_design} NAMESPACE rotor_float SCALAR float
                               HEADER rotor_float.hpp)

add_executable(rotorforge_codegen_tests
  amalgamate_test.cpp
  design_file_test.cpp
  equivalence_test.cpp
  fault_tolerant_test.cpp
  generate_cli_test.cpp
  header_numbers_test.cpp
  header_text_test.cpp
  literals_test.cpp
  names_test.cpp
  strict_template_test.cpp)
target_link_libraries(rotorforge_codegen_tests PRIVATE rotorforge_codegen rotorforge_runs rotorforge_lmi rotorforge_cli
                      gen_paper_double gen_paper_float gen_rotor_double gen_rotor_float GTest::gtest_main)
target_include_directories(rotorforge_codegen_tests PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(rotorforge_codegen_tests PRIVATE ${ROTORFORGE_WARNINGS})
target_compile_definitions(rotorforge_codegen_tests PRIVATE
  ROTORFORGE_EXE="$<TARGET_FILE:rotorforge>"
  ROTORFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  PAPER_DOUBLE_HEADER="${gen_paper_double_HEADER}"
  PAPER_DOUBLE_DESIGN="${gen_paper_double_DESIGN}"
  PAPER_FLOAT_HEADER="${gen_paper_float_HEADER}"
  PAPER_REDO_HEADER="${gen_paper_redo_HEADER}"
  ROTOR_DOUBLE_HEADER="${gen_rotor_double_HEADER}"
  ROTOR_FLOAT_HEADER="${gen_rotor_float_HEADER}"
  ROTOR_DESIGN="${rotor_design}")
add_dependencies(rotorforge_codegen_tests rotorforge gen_paper_redo)
gtest_discover_tests(rotorforge_codegen_tests PROPERTIES TIMEOUT 120)

# update() allocates nothing: its own program, since it replaces the global operator new.
add_executable(rotorforge_codegen_alloc_test allocation_test.cpp)
target_link_libraries(rotorforge_codegen_alloc_test PRIVATE gen_paper_double gen_paper_float GTest::gtest_main)
target_compile_options(rotorforge_codegen_alloc_test PRIVATE ${ROTORFORGE_WARNINGS})
gtest_discover_tests(rotorforge_codegen_alloc_test)

# Two generated namespaces in one C++14 program: one translation unit each and one with both.
add_executable(rotorforge_codegen_two_namespaces
  two_namespaces_main.cpp two_namespaces_paper.cpp two_namespaces_alt.cpp)
target_link_libraries(rotorforge_codegen_two_namespaces PRIVATE gen_paper_double gen_alt GTest::gtest_main)
target_include_directories(rotorforge_codegen_two_namespaces PRIVATE ${PROJECT_SOURCE_DIR})
set_target_properties(rotorforge_codegen_two_namespaces PROPERTIES CXX_STANDARD 14 CXX_EXTENSIONS OFF)
target_compile_options(rotorforge_codegen_two_namespaces PRIVATE ${ROTORFORGE_WARNINGS} -Wdouble-promotion -Werror)
gtest_discover_tests(rotorforge_codegen_two_namespaces)

# Compile matrix: each generated header alone (no include path but its own folder), as
# C++14 and C++17, with the flags the header contract promises. A failure fails the build.
set(matrix_targets)
foreach(entry "gen_paper_double;paper_double;1;0" "gen_paper_float;paper_float;1;0" "gen_alt;alt_ctrl;0;0"
              "gen_rotor_double;rotor_double;1;1" "gen_rotor_float;rotor_float;1;1")
  list(GET entry 0 gen)
  list(GET entry 1 ns)
  list(GET entry 2 has_observer)
  list(GET entry 3 has_rotor_observer)
  foreach(std 14 17)
    set(t ${gen}_compile_cxx${std})
    add_library(${t} OBJECT compile_check.cpp)
    target_link_libraries(${t} PRIVATE ${gen})
    target_compile_definitions(${t} PRIVATE GENERATED_HEADER="${ns}.hpp" GENERATED_NAMESPACE=${ns}
                                            GENERATED_HAS_OBSERVER=${has_observer}
                                            GENERATED_HAS_ROTOR_OBSERVER=${has_rotor_observer})
    set_target_properties(${t} PROPERTIES CXX_STANDARD ${std} CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
    target_compile_options(${t} PRIVATE -Wall -Wextra -Wpedantic -Wdouble-promotion -Werror -fno-exceptions -fno-rtti)
    list(APPEND matrix_targets ${t})
  endforeach()
endforeach()
add_custom_target(rotorforge_codegen_compile_matrix DEPENDS ${matrix_targets})
add_dependencies(rotorforge_codegen_tests ${matrix_targets})

# Cortex-M4F: the float header cross-compiled with the embedded toolchain, reporting the
# code size and the stack use of update().
find_program(ARM_GXX arm-none-eabi-g++)
find_program(ARM_SIZE arm-none-eabi-size)
if(ARM_GXX AND ARM_SIZE)
  get_filename_component(float_header_dir ${gen_paper_float_HEADER} DIRECTORY)
  add_test(NAME codegen.cortex_m4f_cross_build
           COMMAND ${CMAKE_COMMAND} -DCXX=${ARM_GXX} -DSIZE=${ARM_SIZE}
                   -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/arm_update.cpp
                   -DINCLUDE=${float_header_dir}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cortex_m4f
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/cross_build.cmake)
  set_tests_properties(codegen.cortex_m4f_cross_build PROPERTIES TIMEOUT 120)
endif()
