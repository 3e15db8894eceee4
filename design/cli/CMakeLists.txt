set(ROTORFORGE_CLI_SOURCES common_options.cpp simulate_command.cpp spec_command.cpp compare_command.cpp
    did_you_mean_cli.cpp completion_command.cpp)
foreach(f lmi_command.cpp lmi_heartbeat.cpp lmi_subcommand.cpp tune_subcommand.cpp generate_subcommand.cpp design_subcommand.cpp
        design_verification.cpp design_report.cpp rotor_fault_report.cpp observer_selection_report.cpp verify_subcommand.cpp verify_input.cpp verify_campaign.cpp campaign_report.cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
    list(APPEND ROTORFORGE_CLI_SOURCES ${f})
  endif()
endforeach()
add_library(rotorforge_cli STATIC ${ROTORFORGE_CLI_SOURCES})
target_link_libraries(rotorforge_cli PUBLIC rotorforge_runs rotorforge_report rotorforge_verify rotorforge_common CLI11::CLI11 nlohmann_json::nlohmann_json)
# Layers link in when their folder has a CMakeLists.txt (target names resolve at generate time).
foreach(layer design/lmi design/observer design/tuning codegen)
  if(EXISTS ${PROJECT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    get_filename_component(name ${layer} NAME)
    target_link_libraries(rotorforge_cli PUBLIC rotorforge_${name})
  endif()
endforeach()
target_compile_options(rotorforge_cli PRIVATE ${ROTORFORGE_WARNINGS})

add_executable(rotorforge main.cpp)
target_link_libraries(rotorforge PRIVATE rotorforge_cli)
# Commands whose layer is present are registered (each lands with its layer).
foreach(cmd lmi tune generate design verify)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${cmd}_subcommand.cpp)
    string(TOUPPER ${cmd} CMD)
    target_compile_definitions(rotorforge PRIVATE ROTORFORGE_HAVE_${CMD}_COMMAND)
  endif()
endforeach()
target_compile_options(rotorforge PRIVATE ${ROTORFORGE_WARNINGS})

# The bash completion script and the man page, written from the built tool itself, so that
# they list exactly its commands and options; `cmake --install` installs both.
set(ROTORFORGE_COMPLETION ${CMAKE_CURRENT_BINARY_DIR}/rotorforge.bash-completion CACHE INTERNAL "bash completion file")
add_custom_command(OUTPUT ${ROTORFORGE_COMPLETION}
                   COMMAND rotorforge completion bash > ${ROTORFORGE_COMPLETION}
                   DEPENDS rotorforge COMMENT "Writing the bash completion of rotorforge")
set(ROTORFORGE_DOC_OUTPUTS ${ROTORFORGE_COMPLETION})
find_program(HELP2MAN help2man)
if(HELP2MAN)
  set(ROTORFORGE_MAN_PAGE ${CMAKE_CURRENT_BINARY_DIR}/rotorforge.1 CACHE INTERNAL "man page")
  add_custom_command(OUTPUT ${ROTORFORGE_MAN_PAGE}
                     COMMAND ${HELP2MAN} --no-info --section=1
                             "--name=design, tune and generate quadrotor sliding-mode controllers"
                             --include=${CMAKE_CURRENT_SOURCE_DIR}/man_page.h2m
                             --output=${ROTORFORGE_MAN_PAGE} $<TARGET_FILE:rotorforge>
                     DEPENDS rotorforge ${CMAKE_CURRENT_SOURCE_DIR}/man_page.h2m COMMENT "Writing the man page of rotorforge (help2man)")
  list(APPEND ROTORFORGE_DOC_OUTPUTS ${ROTORFORGE_MAN_PAGE})
else()
  message(STATUS "help2man not found: no man page (scripts/setup.sh installs it)")
endif()
add_custom_target(rotorforge_docs ALL DEPENDS ${ROTORFORGE_DOC_OUTPUTS})
