# rotorforge_generate_controller(<name> DESIGN <file> | SPEC <file>
#                                [NAMESPACE <ns>] [SCALAR float|double] [HEADER <file name>])
#
# Generates a controller header at build time with `rotorforge generate` and makes <name>
# an INTERFACE library whose include directory holds it:
#
#   rotorforge_generate_controller(quad DESIGN ${CMAKE_CURRENT_SOURCE_DIR}/design.json SCALAR float)
#   target_link_libraries(firmware PRIVATE quad)      # then: #include "quad.hpp", quad::Controller
#
# DESIGN ships a saved design (the design.json of `rotorforge design`: tuned gains, observer);
# SPEC renders a spec's own, untuned gains. The C++ namespace is NAMESPACE, by default <name>
# (so <name> must then be a C++ identifier); the header is HEADER, by default <name>.hpp;
# SCALAR overrides the design's scalar. The header is regenerated whenever its input or the
# rotorforge tool changes. Code that links <name> is compiled with -ffp-contract=off (GCC,
# Clang). Sets <name>_HEADER (the header's full path) and, with SPEC, <name>_DESIGN (the
# design.json the header was rendered from, written beside it) in the caller's scope.
#
# Inside the rotorforge build the tool is the `rotorforge` target; in a project that found
# an installed rotorforge with find_package(rotorforge) it is rotorforge::rotorforge. The
# consumer needs no JSON or YAML library: generation happens in the tool.
function(rotorforge_generate_controller target)
  cmake_parse_arguments(PARSE_ARGV 1 ARG "" "SPEC;DESIGN;NAMESPACE;SCALAR;HEADER" "")
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "rotorforge_generate_controller(${target}): unknown arguments ${ARG_UNPARSED_ARGUMENTS}")
  endif()
  if((ARG_SPEC AND ARG_DESIGN) OR (NOT ARG_SPEC AND NOT ARG_DESIGN))
    message(FATAL_ERROR "rotorforge_generate_controller(${target}): give exactly one of SPEC <file> or DESIGN <file>")
  endif()
  if(ARG_SCALAR AND NOT ARG_SCALAR MATCHES "^(float|double)$")
    message(FATAL_ERROR "rotorforge_generate_controller(${target}): SCALAR must be float or double, got ${ARG_SCALAR}")
  endif()

  if(TARGET rotorforge::rotorforge)
    set(tool rotorforge::rotorforge)
  elseif(TARGET rotorforge)
    set(tool rotorforge)
  else()
    message(FATAL_ERROR "rotorforge_generate_controller(${target}): no rotorforge tool; call find_package(rotorforge) first")
  endif()

  if(ARG_SPEC)
    set(input ${ARG_SPEC})
  else()
    set(input ${ARG_DESIGN})
  endif()
  get_filename_component(input ${input} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
  if(NOT ARG_HEADER)
    set(ARG_HEADER ${target}.hpp)
  endif()
  if(NOT ARG_NAMESPACE)
    set(ARG_NAMESPACE ${target})
  endif()

  set(out_dir ${CMAKE_CURRENT_BINARY_DIR}/rotorforge_generated/${target})
  set(header ${out_dir}/${ARG_HEADER})
  set(outputs ${header})
  if(ARG_SPEC)
    list(APPEND outputs ${out_dir}/design.json)
  endif()
  set(options --header ${ARG_HEADER} --namespace ${ARG_NAMESPACE})
  if(ARG_SCALAR)
    list(APPEND options --scalar ${ARG_SCALAR})
  endif()

  add_custom_command(
    OUTPUT ${outputs}
    COMMAND ${tool} -q generate ${input} -o ${out_dir} ${options}
    DEPENDS ${input} ${tool} $<TARGET_FILE:${tool}>
    COMMENT "rotorforge: generating ${ARG_HEADER} for ${target}"
    VERBATIM)
  add_custom_target(${target}_generate DEPENDS ${outputs})
  add_library(${target} INTERFACE)
  target_include_directories(${target} INTERFACE ${out_dir})
  target_compile_features(${target} INTERFACE cxx_std_14)
  # No fused multiply-add: GCC and Clang contract a * b + c into one rounding wherever the
  # target has FMA (a Cortex-M4F does, an x86-64 baseline does not), which would make the
  # same header compute different bits on the two (docs/codegen.md, "On the target").
  target_compile_options(${target} INTERFACE
    $<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang,AppleClang,IntelLLVM>:-ffp-contract=off>)
  # Followed transitively: whatever links ${target} waits for the header.
  add_dependencies(${target} ${target}_generate)

  set(${target}_HEADER ${header} PARENT_SCOPE)
  if(ARG_SPEC)
    set(${target}_DESIGN ${out_dir}/design.json PARENT_SCOPE)
  endif()
endfunction()
