# libFuzzer targets for the parsers that read user files (-DROTORFORGE_FUZZ=ON, clang only;
# the `sanitize` preset of CMakePresets.json configures build-sanitize this way, for the tests
# and scripts/fuzz.sh).
# Each target links -fsanitize=fuzzer,address,undefined; the libraries it exercises get the
# same sanitizers and coverage instrumentation when configured with the preset's
# CMAKE_CXX_FLAGS (-fsanitize=fuzzer-no-link) and ROTORFORGE_SANITIZE=ON.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "ROTORFORGE_FUZZ needs clang for libFuzzer; configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ (or use `cmake --preset sanitize`)")
endif()

set(ROTORFORGE_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
set(ROTORFORGE_FUZZ_TARGETS)

# rotorforge_fuzz_target(<corpus name> <source> <libraries...>) -> executable fuzz_<corpus name>
function(rotorforge_fuzz_target name source)
  add_executable(fuzz_${name} ${source})
  target_include_directories(fuzz_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(fuzz_${name} PRIVATE ${ARGN})
  target_compile_options(fuzz_${name} PRIVATE ${ROTORFORGE_WARNINGS} ${ROTORFORGE_FUZZ_FLAGS})
  target_link_options(fuzz_${name} PRIVATE ${ROTORFORGE_FUZZ_FLAGS})
  set(ROTORFORGE_FUZZ_TARGETS ${ROTORFORGE_FUZZ_TARGETS} fuzz_${name} PARENT_SCOPE)
endfunction()

rotorforge_fuzz_target(spec_loader spec_loader_fuzz.cpp rotorforge_spec)
rotorforge_fuzz_target(input_csv input_csv_fuzz.cpp rotorforge_sim)
if(TARGET rotorforge_lmi)
  rotorforge_fuzz_target(observer_block observer_block_fuzz.cpp rotorforge_spec rotorforge_lmi)
endif()
if(TARGET rotorforge_codegen)
  rotorforge_fuzz_target(design_json design_json_fuzz.cpp rotorforge_codegen)
endif()

add_custom_target(fuzz_targets DEPENDS ${ROTORFORGE_FUZZ_TARGETS})
