# Google Benchmark programs (bench/run.sh runs them all and writes bench/RESULTS.md).
# One executable per subject; the helpers they share live in rotorforge_bench_common.
add_library(rotorforge_bench_common STATIC paper_setup.cpp recorded_flight.cpp)
target_include_directories(rotorforge_bench_common PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorforge_bench_common PUBLIC rotorforge_runs)
target_compile_options(rotorforge_bench_common PRIVATE ${ROTORFORGE_WARNINGS})

# Every program counts heap allocations (allocation_counter.cpp replaces operator new).
function(rotorforge_bench name)
  add_executable(${name} ${ARGN} allocation_counter.cpp)
  target_link_libraries(${name} PRIVATE rotorforge_bench_common benchmark::benchmark)
  target_compile_options(${name} PRIVATE ${ROTORFORGE_WARNINGS})
  list(APPEND ROTORFORGE_BENCH_TARGETS ${name})
  set(ROTORFORGE_BENCH_TARGETS ${ROTORFORGE_BENCH_TARGETS} PARENT_SCOPE)
endfunction()

rotorforge_bench(bench_controller bench_controller.cpp)
rotorforge_bench(bench_plant bench_plant.cpp)

# The paper's controller as the user ships it: headers generated at build time from the
# built-in spec (examples/paper.yaml) by the rotorforge tool, in double and in float.
if(TARGET rotorforge AND TARGET rotorforge_codegen AND EXISTS ${PROJECT_SOURCE_DIR}/cmake/RotorforgeGenerate.cmake)
  include(${PROJECT_SOURCE_DIR}/cmake/RotorforgeGenerate.cmake)
  rotorforge_generate_controller(bench_paper_double SPEC ${PROJECT_SOURCE_DIR}/examples/paper.yaml
                                 NAMESPACE bench_paper_double SCALAR double)
  rotorforge_generate_controller(bench_paper_float SPEC ${PROJECT_SOURCE_DIR}/examples/paper.yaml
                                 NAMESPACE bench_paper_float SCALAR float)
  target_link_libraries(bench_controller PRIVATE bench_paper_double bench_paper_float)
  target_compile_definitions(bench_controller PRIVATE ROTORFORGE_BENCH_GENERATED_HEADER=1)
endif()
rotorforge_bench(bench_simulation bench_simulation.cpp)
if(TARGET rotorforge_verify)
  # The batched engine against the scalar one, on a campaign's draws and on the paper's case.
  rotorforge_bench(bench_batch bench_batch.cpp)
  target_link_libraries(bench_batch PRIVATE rotorforge_verify)
  target_compile_definitions(bench_batch PRIVATE ROTORFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(TARGET rotorforge_tuning)
  rotorforge_bench(bench_tuning bench_tuning.cpp)
  target_link_libraries(bench_tuning PRIVATE rotorforge_tuning)
endif()

if(TARGET rotorforge_lmi)
  add_library(rotorforge_bench_observer STATIC observer_problems.cpp)
  target_link_libraries(rotorforge_bench_observer PUBLIC rotorforge_lmi)
  target_compile_options(rotorforge_bench_observer PRIVATE ${ROTORFORGE_WARNINGS})
  rotorforge_bench(bench_lmi bench_lmi.cpp)
  target_link_libraries(bench_lmi PRIVATE rotorforge_bench_observer)
  # The inputs of the Python comparisons (bench/compare/), from the same sources.
  add_executable(export_bench_inputs export_bench_inputs.cpp)
  target_link_libraries(export_bench_inputs PRIVATE rotorforge_bench_common rotorforge_bench_observer
                        nlohmann_json::nlohmann_json)
  target_compile_options(export_bench_inputs PRIVATE ${ROTORFORGE_WARNINGS})
  target_compile_definitions(export_bench_inputs PRIVATE ROTORFORGE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  list(APPEND ROTORFORGE_BENCH_TARGETS export_bench_inputs)
endif()

# `cmake --build <dir> --target rotorforge_benchmarks` builds every program above.
add_custom_target(rotorforge_benchmarks DEPENDS ${ROTORFORGE_BENCH_TARGETS})
