# The control laws: header-only, standard headers only. Include as "runtime/<file>.hpp".
add_library(rotorforge_runtime INTERFACE)
target_include_directories(rotorforge_runtime INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:include/rotorforge>)
target_compile_features(rotorforge_runtime INTERFACE cxx_std_14)
add_library(rotorforge::runtime ALIAS rotorforge_runtime)
