# rotorforge_tuning: gain auto-tuning by simulated tracking cost (NLopt global + local
# stages, Ipopt constrained refinement), simulations on a thread pool and over the ranks of
# a process group (design/verify/process_group.hpp, built in design/verify).
add_library(rotorforge_tuning STATIC
  start_gains.cpp
  thread_pool.cpp
  decision_space.cpp
  scenario_set.cpp
  tuning_cost.cpp
  evaluator.cpp
  tracked_objective.cpp
  nlopt_stages.cpp
  finite_differences.cpp
  ipopt_status.cpp
  ipopt_refinement.cpp
  law_choice.cpp
  tuner.cpp
  tuning_output.cpp
  progress_line.cpp)
target_include_directories(rotorforge_tuning PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorforge_tuning
  PUBLIC rotorforge_runs rotorforge_common rotorforge_process_group nlohmann_json::nlohmann_json
  PRIVATE rotorforge_report NLopt::nlopt PkgConfig::IPOPT Threads::Threads)
target_compile_options(rotorforge_tuning PRIVATE ${ROTORFORGE_WARNINGS})
