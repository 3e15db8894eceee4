# The design tool: model, simulator, spec, LMI, tuning, CLI. Each layer is a folder with a
# small library; the rotorforge executable links them all.
set(ROTORFORGE_DESIGN_LAYERS common model sim spec runs lmi observer tuning report verify cli)
foreach(layer ${ROTORFORGE_DESIGN_LAYERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt)
    add_subdirectory(${layer})
  endif()
endforeach()
