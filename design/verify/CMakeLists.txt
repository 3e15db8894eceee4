# rotorforge_process_group: the processes work is split over (MPI ranks under a launcher, else
# this process alone). Its own small library because the tuner (design/tuning) splits its
# evaluations over the same group and rotorforge_verify sits above the tuning layer.
add_library(rotorforge_process_group STATIC launcher_env.cpp process_group_common.cpp)
target_include_directories(rotorforge_process_group PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorforge_process_group PRIVATE rotorforge_common)
target_compile_options(rotorforge_process_group PRIVATE ${ROTORFORGE_WARNINGS})
# ROTORFORGE_MPI (AUTO | ON | OFF, top-level CMakeLists.txt) decides ROTORFORGE_HAVE_MPI.
if(ROTORFORGE_HAVE_MPI)
  target_sources(rotorforge_process_group PRIVATE process_group_mpi.cpp)
  target_link_libraries(rotorforge_process_group PUBLIC MPI::MPI_CXX)
else()
  target_sources(rotorforge_process_group PRIVATE process_group_serial.cpp)
endif()

# rotorforge_verify: Monte Carlo campaigns (`rotorforge verify`): draws from counter streams,
# the runs on a thread pool (and over MPI ranks), draws.csv / summary.json and the plots.
add_library(rotorforge_verify STATIC draw_parameters.cpp campaign.cpp statistics.cpp campaign_output.cpp
            campaign_plots.cpp progress_meter.cpp)
target_include_directories(rotorforge_verify PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorforge_verify PUBLIC rotorforge_runs rotorforge_report rotorforge_tuning rotorforge_process_group
                      nlohmann_json::nlohmann_json)
target_compile_options(rotorforge_verify PRIVATE ${ROTORFORGE_WARNINGS})
