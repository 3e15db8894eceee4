configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/design/common/version.hpp @ONLY)
add_library(rotorforge_common STATIC output_dir.cpp setting_names.cpp)
target_include_directories(rotorforge_common PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_compile_options(rotorforge_common PRIVATE ${ROTORFORGE_WARNINGS})
