# The git revision for `rotorforge --version`, read when CMake configures.
execute_process(COMMAND git describe --always --dirty --abbrev=12
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE ROTORFORGE_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE ROTORFORGE_GIT_RESULT)
if(NOT ROTORFORGE_GIT_RESULT EQUAL 0 OR ROTORFORGE_GIT_REVISION STREQUAL "")
  set(ROTORFORGE_GIT_REVISION "unknown")
endif()
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/design/common/version.hpp @ONLY)
add_library(rotorforge_common STATIC output_dir.cpp setting_names.cpp text_checks.cpp bounded_read.cpp)
target_include_directories(rotorforge_common PUBLIC ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
target_link_libraries(rotorforge_common PUBLIC Threads::Threads)
target_compile_options(rotorforge_common PRIVATE ${ROTORFORGE_WARNINGS})
