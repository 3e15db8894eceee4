# The built-in paper spec is examples/paper.yaml, embedded into the binary at build time.
set(ROTORFORGE_PAPER_SPEC ${PROJECT_SOURCE_DIR}/examples/paper.yaml)
set(EMBED_OUT ${CMAKE_CURRENT_BINARY_DIR}/builtin_spec.cpp)
add_custom_command(
  OUTPUT ${EMBED_OUT}
  COMMAND ${CMAKE_COMMAND} -DINPUT=${ROTORFORGE_PAPER_SPEC} -DOUTPUT=${EMBED_OUT}
          -P ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  DEPENDS ${ROTORFORGE_PAPER_SPEC} ${PROJECT_SOURCE_DIR}/cmake/EmbedText.cmake
  COMMENT "Embedding examples/paper.yaml")
add_library(rotorforge_spec STATIC key_table.cpp spec_loader.cpp single_document.cpp reference_loader.cpp vehicle_presets.cpp
            vehicle_plausibility.cpp verification_keys.cpp verification_loader.cpp ${EMBED_OUT})
target_include_directories(rotorforge_spec PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorforge_spec PUBLIC rotorforge_sim yaml-cpp)
target_compile_options(rotorforge_spec PRIVATE ${ROTORFORGE_WARNINGS})
