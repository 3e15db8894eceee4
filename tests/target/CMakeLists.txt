# The generated float header on an emulated Cortex-M4F (docs/codegen.md, "On the target").
# A program built with cmake/Toolchain-cortex-m4f.cmake (firmware/, an external project)
# replays a recorded paper-I flight and an adversarial set under qemu-system-arm's
# mps2-an386 with semihosting; the host runs the same header on the same inputs and
# compares (compare_target.cpp, bound of command_bound.hpp). Tests:
#   target.cortex_m4f_replay          within the bound, status equal, cost budget met
#   target.cortex_m4f_same_trig       with one trigonometry on both sides: bit-identical
#   target.cortex_m4f_broken_header   a header with one gain changed by 0.1 % must fail
#   target.cortex_m4f_firmware_loop   examples/firmware_loop on the target: flies its vehicle
#                                     model to the reference, commands within [0, 1]
# Without arm-none-eabi-g++ or qemu-system-arm (scripts/setup.sh installs both) the tests
# are reported as skipped, saying which is missing.
include(${PROJECT_SOURCE_DIR}/cmake/RotorforgeGenerate.cmake)

find_program(ARM_GXX arm-none-eabi-g++)
find_program(ARM_NM arm-none-eabi-nm)
find_program(QEMU_SYSTEM_ARM qemu-system-arm)
set(missing "")
if(NOT ARM_GXX OR NOT ARM_NM)
  string(APPEND missing " arm-none-eabi-g++ (Debian gcc-arm-none-eabi)")
endif()
if(NOT QEMU_SYSTEM_ARM)
  string(APPEND missing " qemu-system-arm (Debian qemu-system-arm)")
endif()
set(target_tests cortex_m4f_replay cortex_m4f_same_trig cortex_m4f_broken_header cortex_m4f_firmware_loop)
if(missing)
  message(STATUS "target tests skipped: missing${missing}; run scripts/setup.sh")
  foreach(t ${target_tests})
    add_test(NAME target.${t}
             COMMAND ${CMAKE_COMMAND} -E echo "skipped: missing${missing}; run scripts/setup.sh")
    set_tests_properties(target.${t} PROPERTIES SKIP_REGULAR_EXPRESSION "skipped: missing")
  endforeach()
  return()
endif()

# The header under test (the paper's own setting, examples/paper-original.yaml: the law
# command_bound.cpp derives its bound for) and, from its design with k_1 (the roll switching gain) times 1.001,
# the broken one; both in namespace target_ctrl so that one program source serves both.
rotorforge_generate_controller(target_paper SPEC ${PROJECT_SOURCE_DIR}/examples/paper-original.yaml
                               NAMESPACE target_ctrl SCALAR float HEADER target_ctrl.hpp)
add_executable(perturb_design perturb_design.cpp)
target_link_libraries(perturb_design PRIVATE nlohmann_json::nlohmann_json)
set(broken_design ${CMAKE_CURRENT_BINARY_DIR}/broken_design.json)
add_custom_command(OUTPUT ${broken_design}
                   COMMAND perturb_design ${target_paper_DESIGN} ${broken_design} k 0 1.001
                   DEPENDS perturb_design ${target_paper_DESIGN}
                   COMMENT "target test: design with a changed gain")
rotorforge_generate_controller(target_broken DESIGN ${broken_design}
                               NAMESPACE target_ctrl SCALAR float HEADER target_ctrl.hpp)

# examples/firmware_loop's header, as the example generates it (namespace quad, float).
# The same design with the all-rotor observer block (tests/codegen's helper), for the
# FaultTolerantController's cost in bench/target_cost.sh.
set(ftc_header_dir "")
set(ftc_generate "")
if(TARGET rotorforge_with_rotor_observer)
  set(ftc_design ${CMAKE_CURRENT_BINARY_DIR}/ftc_design.json)
  add_custom_command(OUTPUT ${ftc_design}
                     COMMAND rotorforge_with_rotor_observer ${target_paper_DESIGN} ${ftc_design}
                     DEPENDS rotorforge_with_rotor_observer ${target_paper_DESIGN}
                     COMMENT "target test: design with the all-rotor observer")
  rotorforge_generate_controller(target_ftc DESIGN ${ftc_design}
                                 NAMESPACE target_ctrl SCALAR float HEADER target_ctrl.hpp)
  get_filename_component(ftc_header_dir ${target_ftc_HEADER} DIRECTORY)
  set(ftc_generate target_ftc_generate)
endif()

set(firmware_loop_dir ${PROJECT_SOURCE_DIR}/examples/firmware_loop)
rotorforge_generate_controller(quad SPEC ${firmware_loop_dir}/quad.yaml SCALAR float)
get_filename_component(firmware_loop_header_dir ${quad_HEADER} DIRECTORY)

# The replay table, recorded from the host flight of the same header.
add_executable(record_replay record_replay.cpp)
target_link_libraries(record_replay PRIVATE rotorforge_runs target_paper)
target_include_directories(record_replay PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_options(record_replay PRIVATE ${ROTORFORGE_WARNINGS})
set(replay_data ${CMAKE_CURRENT_BINARY_DIR}/replay_data.cpp)
add_custom_command(OUTPUT ${replay_data}
                   COMMAND record_replay ${PROJECT_SOURCE_DIR}/examples/paper-original.yaml ${replay_data}
                   DEPENDS record_replay ${PROJECT_SOURCE_DIR}/examples/paper-original.yaml
                   COMMENT "target test: recording the replay table")
add_custom_target(target_replay_data DEPENDS ${replay_data})

# The host side of the comparison: libm's trigonometry, and fixed_trig.c in its place.
foreach(variant compare_target compare_target_fixed)
  add_executable(${variant} compare_target.cpp command_bound.cpp ${replay_data})
  target_link_libraries(${variant} PRIVATE target_paper)
  target_include_directories(${variant} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${variant} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${ROTORFORGE_WARNINGS}> -ffp-contract=off)
endforeach()
target_sources(compare_target_fixed PRIVATE fixed_trig.c)

# The instruction-counting QEMU plugin of bench/.
add_library(qemu_insn_count MODULE ${PROJECT_SOURCE_DIR}/bench/qemu_insn_count.c)
set_target_properties(qemu_insn_count PROPERTIES C_VISIBILITY_PRESET hidden PREFIX lib)
# Loaded into QEMU, which is not instrumented: no sanitizer or coverage runtime in it.
target_compile_options(qemu_insn_count PRIVATE -fno-sanitize=all)
target_link_options(qemu_insn_count PRIVATE -fno-sanitize=all)

# The Cortex-M4F programs.
include(ExternalProject)
get_filename_component(header_dir ${target_paper_HEADER} DIRECTORY)
get_filename_component(broken_header_dir ${target_broken_HEADER} DIRECTORY)
set(firmware_dir ${CMAKE_CURRENT_BINARY_DIR}/firmware)
ExternalProject_Add(target_firmware
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/firmware
  BINARY_DIR ${firmware_dir}
  CMAKE_ARGS -DCMAKE_TOOLCHAIN_FILE=${PROJECT_SOURCE_DIR}/cmake/Toolchain-cortex-m4f.cmake
             -DCMAKE_BUILD_TYPE=Release
             -DHEADER_DIR=${header_dir} -DBROKEN_HEADER_DIR=${broken_header_dir}
             -DREPLAY_DATA=${replay_data} -DFIXED_TRIG=${CMAKE_CURRENT_SOURCE_DIR}/fixed_trig.c
             -DFIRMWARE_LOOP_DIR=${firmware_loop_dir} -DFIRMWARE_LOOP_HEADER_DIR=${firmware_loop_header_dir}
             -DFTC_HEADER_DIR=${ftc_header_dir}
  BUILD_ALWAYS ON
  INSTALL_COMMAND ""
  DEPENDS target_paper_generate target_broken_generate target_replay_data quad_generate ${ftc_generate})
add_custom_target(rotorforge_target_tests ALL
                  DEPENDS target_firmware compare_target compare_target_fixed qemu_insn_count)

set(run ${CMAKE_COMMAND} -DQEMU=${QEMU_SYSTEM_ARM} -DNM=${ARM_NM})
add_test(NAME target.cortex_m4f_replay
         COMMAND ${run} -DELF=${firmware_dir}/replay.elf -DCOMPARE=$<TARGET_FILE:compare_target>
                 -DPLUGIN=$<TARGET_FILE:qemu_insn_count> -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run_replay
                 "-DARGS=--budget;--summary;${CMAKE_CURRENT_BINARY_DIR}/run_replay/summary.json"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_target.cmake)
add_test(NAME target.cortex_m4f_same_trig
         COMMAND ${run} -DELF=${firmware_dir}/replay_fixed.elf -DCOMPARE=$<TARGET_FILE:compare_target_fixed>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run_fixed -DARGS=--bit-identical
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_target.cmake)
add_test(NAME target.cortex_m4f_broken_header
         COMMAND ${run} -DELF=${firmware_dir}/replay_broken.elf -DCOMPARE=$<TARGET_FILE:compare_target>
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run_broken -DEXPECT=mismatch
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_target.cmake)
add_test(NAME target.cortex_m4f_firmware_loop
         COMMAND ${CMAKE_COMMAND} -DQEMU=${QEMU_SYSTEM_ARM} -DELF=${firmware_dir}/firmware_loop.elf
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/run_firmware_loop
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_firmware_loop.cmake)
foreach(t ${target_tests})
  set_tests_properties(target.${t} PROPERTIES TIMEOUT 150 LABELS target)
endforeach()
