# The Cortex-M4F programs of the target test, a project of its own built with
# cmake/Toolchain-cortex-m4f.cmake (tests/target/CMakeLists.txt adds it as an external
# project of the main build). Inputs:
#   HEADER_DIR         folder of the generated float header target_ctrl.hpp (namespace target_ctrl)
#   BROKEN_HEADER_DIR  the same from a spec with one gain changed (the test of the test)
#   FTC_HEADER_DIR     optional: the same design with the all-rotor observer block (its header
#                      has a FaultTolerantController)
#   REPLAY_DATA        the replay table written by record_replay
#   FIXED_TRIG         tests/target/fixed_trig.c, the trigonometry shared with the host
#   FIRMWARE_LOOP_DIR, FIRMWARE_LOOP_HEADER_DIR  examples/firmware_loop and its generated quad.hpp
# Programs (each with a map file):
#   replay.elf         the replay with newlib's libm
#   replay_fixed.elf   the replay with fixed_trig.c in place of libm's functions
#   replay_broken.elf  the replay of the broken header
#   replay_ftc.elf     the replay through the FaultTolerantController (with FTC_HEADER_DIR)
#   update_only.elf    control_step alone, for the code size of everything update() reaches
#   firmware_loop.elf  examples/firmware_loop (target_main.cpp) with this project's start-up
cmake_minimum_required(VERSION 3.16)
project(rotorforge_target CXX C)

set(common_options -O2 -std=c++14 -Wall -Wextra -Wpedantic -Wdouble-promotion -Werror)
set(link_script ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)

add_library(replay_table OBJECT ${REPLAY_DATA})
target_include_directories(replay_table PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_compile_options(replay_table PRIVATE -O1 -std=c++14)

function(replay_program name header_dir)
  add_executable(${name} replay_main.cpp startup.cpp $<TARGET_OBJECTS:replay_table> ${ARGN})
  set_target_properties(${name} PROPERTIES SUFFIX .elf)
  target_include_directories(${name} PRIVATE ${header_dir} ${CMAKE_CURRENT_SOURCE_DIR}/..)
  target_compile_options(${name} PRIVATE $<$<COMPILE_LANGUAGE:CXX>:${common_options}>
                                         $<$<COMPILE_LANGUAGE:C>:-O2 -Wall -Wextra -Werror>)
  target_link_options(${name} PRIVATE -nostartfiles -T${link_script} -Wl,-Map=${name}.map)
  target_link_libraries(${name} PRIVATE m)
  set_property(TARGET ${name} APPEND PROPERTY LINK_DEPENDS ${link_script})
endfunction()

replay_program(replay ${HEADER_DIR})
replay_program(replay_fixed ${HEADER_DIR} ${FIXED_TRIG})
replay_program(replay_broken ${BROKEN_HEADER_DIR})
# The replay through the FaultTolerantController (a header with the all-rotor observer), for
# bench/target_cost.sh's instruction count; no test compares its commands.
if(FTC_HEADER_DIR)
  replay_program(replay_ftc ${FTC_HEADER_DIR})
  target_compile_definitions(replay_ftc PRIVATE REPLAY_CONTROLLER=target_ctrl::FaultTolerantController)
endif()

add_executable(update_only update_only.cpp)
set_target_properties(update_only PROPERTIES SUFFIX .elf)
target_include_directories(update_only PRIVATE ${HEADER_DIR})
target_compile_options(update_only PRIVATE ${common_options})
target_link_options(update_only PRIVATE -nostartfiles -Wl,-e,control_step -Wl,-Map=update_only.map)
target_link_libraries(update_only PRIVATE m)

add_executable(firmware_loop ${FIRMWARE_LOOP_DIR}/target_main.cpp startup.cpp)
set_target_properties(firmware_loop PROPERTIES SUFFIX .elf)
target_include_directories(firmware_loop PRIVATE ${FIRMWARE_LOOP_DIR} ${FIRMWARE_LOOP_HEADER_DIR} ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_options(firmware_loop PRIVATE ${common_options})
target_link_options(firmware_loop PRIVATE -nostartfiles -T${link_script} -Wl,-Map=firmware_loop.map)
target_link_libraries(firmware_loop PRIVATE m)
set_property(TARGET firmware_loop APPEND PROPERTY LINK_DEPENDS ${link_script})
