# rotorforge_codegen: design.json and the generated header (templates rendered with kainjow
# mustache). The templates and the runtime headers are embedded into the library at build
# time, so the tool generates exactly the runtime it was built with.
file(GLOB ROTORFORGE_EMBEDDED_FILES CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
     ${PROJECT_SOURCE_DIR}/runtime/*.hpp ${PROJECT_SOURCE_DIR}/templates/*.hpp.in)
list(SORT ROTORFORGE_EMBEDDED_FILES)
set(embedded_abs)
foreach(f ${ROTORFORGE_EMBEDDED_FILES})
  list(APPEND embedded_abs ${PROJECT_SOURCE_DIR}/${f})
endforeach()
string(REPLACE ";" "," embedded_list "${ROTORFORGE_EMBEDDED_FILES}")
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp)
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DROOT=${PROJECT_SOURCE_DIR} -DFILES=${embedded_list} -DOUTPUT=${embedded_cpp}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  DEPENDS ${embedded_abs} ${CMAKE_CURRENT_SOURCE_DIR}/embed_files.cmake
  COMMENT "Embedding the templates and runtime headers into the generator")

add_library(rotorforge_codegen STATIC
  amalgamate.cpp
  design.cpp
  design_file.cpp
  design_from_spec.cpp
  embedded_lookup.cpp
  fnv1a.cpp
  gain_fields.cpp
  generate.cpp
  header_data.cpp
  json_fields.cpp
  literals.cpp
  names.cpp
  observer_block.cpp
  observer_from_spec.cpp
  render_header.cpp
  rotor_observer_block.cpp
  status_bits.cpp
  strict_template.cpp
  ${embedded_cpp})
target_include_directories(rotorforge_codegen PUBLIC ${PROJECT_SOURCE_DIR} PRIVATE ${MUSTACHE_INCLUDE_DIR})
target_link_libraries(rotorforge_codegen PUBLIC rotorforge_spec rotorforge_lmi rotorforge_common
                      nlohmann_json::nlohmann_json yaml-cpp)
target_compile_options(rotorforge_codegen PRIVATE ${ROTORFORGE_WARNINGS})
add_library(rotorforge::codegen ALIAS rotorforge_codegen)
