add_library(rotorforge_sim STATIC reference.cpp noise.cpp fault.cpp scenario.cpp metrics.cpp input_fault_metrics.cpp
            trace.cpp simulator.cpp input_replay.cpp metrics_json.cpp
            csv_columns.cpp min_snap.cpp polynomial_trajectory.cpp waypoint_reference.cpp
            smoothing_spline.cpp sample_reference.cpp builtin_missions.cpp wind.cpp sensor_noise.cpp batch_plant.cpp)
target_link_libraries(rotorforge_sim PUBLIC rotorforge_model rotorforge_common nlohmann_json::nlohmann_json)
# Eigen (header-only) solves the minimum-snap and smoothing-spline systems. Only the data
# reference headers (min_snap.hpp and those that include it) need it; the installed package
# does not require it of applications that fly scenarios through simulator.hpp.
target_link_libraries(rotorforge_sim PUBLIC $<BUILD_INTERFACE:Eigen3::Eigen>)
target_compile_options(rotorforge_sim PRIVATE ${ROTORFORGE_WARNINGS})
# They instantiate the plant's equations (design/model/CMakeLists.txt: no contraction).
set_source_files_properties(simulator.cpp batch_plant.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
# The batched plant's AVX2 group, chosen at run time on CPUs that have AVX2 (batch_plant.cpp);
# the default x86-64 target stays the rest of the program's.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-mavx2 ROTORFORGE_CXX_HAS_MAVX2)
if(ROTORFORGE_CXX_HAS_MAVX2 AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_sources(rotorforge_sim PRIVATE batch_group_avx2.cpp)
  set_source_files_properties(batch_group_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-ffp-contract=off")
  set_source_files_properties(batch_plant.cpp PROPERTIES COMPILE_DEFINITIONS ROTORFORGE_HAVE_AVX2_GROUP)
endif()
# Random123 (Debian librandom123-dev, header-only): the counter-based streams of the
# Monte Carlo draws (counter_rng.hpp).
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
target_include_directories(rotorforge_sim PUBLIC $<BUILD_INTERFACE:${RANDOM123_INCLUDE_DIR}>)
