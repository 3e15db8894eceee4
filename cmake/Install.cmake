# `cmake --install`: the rotorforge tool, the runtime headers, the simulator libraries an
# application needs to fly a generated controller in the loop (rotorforge_common,
# rotorforge_model, rotorforge_sim and their headers), a pkg-config file, and a CMake package
# so that another project can
#     find_package(rotorforge 0.1 REQUIRED)
#     rotorforge_generate_controller(my_ctrl SPEC quad.yaml)
#     target_link_libraries(app PRIVATE my_ctrl rotorforge::sim)
# Everything is exported as rotorforge::<name> (runtime, common, model, sim, and the tool
# rotorforge::rotorforge). Included last by the top-level CMakeLists.txt.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(ROTORFORGE_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/rotorforge)
set(ROTORFORGE_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/rotorforge)
set(ROTORFORGE_EXPORTED_LIBRARIES rotorforge_runtime rotorforge_common rotorforge_model rotorforge_sim)

# The libraries' include directories point into the source and build trees; an installed
# package must point into the install tree instead. Each plain directory is kept for the
# build tree only, and the install tree's include/rotorforge is added.
foreach(lib IN LISTS ROTORFORGE_EXPORTED_LIBRARIES)
  string(REPLACE "rotorforge_" "" export_name ${lib})
  set_target_properties(${lib} PROPERTIES EXPORT_NAME ${export_name})
  get_target_property(dirs ${lib} INTERFACE_INCLUDE_DIRECTORIES)
  if(NOT dirs)
    set(dirs)
  endif()
  set(wrapped)
  foreach(d IN LISTS dirs)
    if(d MATCHES "^\\$<")
      list(APPEND wrapped "${d}")
    else()
      list(APPEND wrapped "$<BUILD_INTERFACE:${d}>")
    endif()
  endforeach()
  list(APPEND wrapped "$<INSTALL_INTERFACE:${ROTORFORGE_INSTALL_INCLUDEDIR}>")
  list(REMOVE_DUPLICATES wrapped)
  set_target_properties(${lib} PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${wrapped}")
endforeach()

install(TARGETS ${ROTORFORGE_EXPORTED_LIBRARIES} EXPORT rotorforgeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS rotorforge EXPORT rotorforgeTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# The bash completion and the man page the build wrote from the tool (design/cli).
install(FILES ${ROTORFORGE_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME rotorforge)
if(ROTORFORGE_MAN_PAGE)
  install(FILES ${ROTORFORGE_MAN_PAGE} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()

# Headers, with their repository paths ("runtime/controller.hpp", "design/sim/simulator.hpp").
install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/ DESTINATION ${ROTORFORGE_INSTALL_INCLUDEDIR}/runtime
        FILES_MATCHING PATTERN "*.hpp")
foreach(layer common model sim)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/design/${layer}/ DESTINATION ${ROTORFORGE_INSTALL_INCLUDEDIR}/design/${layer}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(FILES ${PROJECT_BINARY_DIR}/design/common/generated/design/common/version.hpp
        DESTINATION ${ROTORFORGE_INSTALL_INCLUDEDIR}/design/common)

install(EXPORT rotorforgeTargets NAMESPACE rotorforge:: DESTINATION ${ROTORFORGE_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/rotorforgeConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/rotorforgeConfig.cmake
                              INSTALL_DESTINATION ${ROTORFORGE_INSTALL_CMAKEDIR}
                              PATH_VARS CMAKE_INSTALL_DATADIR)
# 0.x: a minor version may change the design.json format or the header, so only the same
# major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/rotorforgeConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/rotorforgeConfig.cmake ${PROJECT_BINARY_DIR}/rotorforgeConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/RotorforgeGenerate.cmake
        DESTINATION ${ROTORFORGE_INSTALL_CMAKEDIR})
install(FILES ${PROJECT_SOURCE_DIR}/examples/paper.yaml DESTINATION ${CMAKE_INSTALL_DATADIR}/rotorforge)

# pkg-config: `pkg-config --cflags rotorforge` for the runtime headers, `--variable=rotorforge`
# for the generator. The prefix is found from the file's own folder, so an install with
# `cmake --install --prefix P` anywhere works.
set(ROTORFORGE_PC_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
file(RELATIVE_PATH ROTORFORGE_PC_TO_PREFIX /prefix/${ROTORFORGE_PC_DIR} /prefix)
configure_file(${PROJECT_SOURCE_DIR}/cmake/rotorforge.pc.in ${PROJECT_BINARY_DIR}/rotorforge.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/rotorforge.pc DESTINATION ${ROTORFORGE_PC_DIR})
