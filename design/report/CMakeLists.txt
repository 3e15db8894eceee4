add_library(rotorforge_report STATIC gnuplot.cpp trajectory_plots.cpp metrics_table.cpp)
target_include_directories(rotorforge_report PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorforge_report PUBLIC rotorforge_sim)
target_compile_options(rotorforge_report PRIVATE ${ROTORFORGE_WARNINGS})
