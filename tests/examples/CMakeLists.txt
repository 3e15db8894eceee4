# The examples as a user builds them: rotorforge is installed into a prefix under the build
# tree, then each example is configured as a separate project against that prefix
# (find_package(rotorforge)), built (generating its header at build time) and run; its exit
# code is the test's verdict.
set(prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
add_test(NAME examples.install
         COMMAND ${CMAKE_COMMAND} -DSTEP=install -DPROJECT_BUILD=${PROJECT_BINARY_DIR} -DPREFIX=${prefix}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/example_test.cmake)
set_tests_properties(examples.install PROPERTIES FIXTURES_SETUP rotorforge_installed TIMEOUT 120)

# A sanitizer build's libraries need the sanitizer runtime in the examples too.
set(example_flags "")
if(ROTORFORGE_SANITIZE)
  set(example_flags "-fsanitize=address,undefined -fno-omit-frame-pointer")
endif()
foreach(example sil_flight takeoff_fault firmware_loop)
  add_test(NAME examples.${example}
           COMMAND ${CMAKE_COMMAND} -DSTEP=run -DPREFIX=${prefix}
                   -DSOURCE=${PROJECT_SOURCE_DIR}/examples/${example}
                   -DBUILD=${CMAKE_CURRENT_BINARY_DIR}/${example} -DEXECUTABLE=${example}
                   -DCXX=${CMAKE_CXX_COMPILER} "-DFLAGS=${example_flags}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/example_test.cmake)
  set_tests_properties(examples.${example} PROPERTIES FIXTURES_REQUIRED rotorforge_installed TIMEOUT 300)
endforeach()

# README.md's CMake snippet, verbatim, against the installed package without JSON or YAML
# libraries (tests/examples/readme_snippet.cmake).
add_test(NAME examples.readme_snippet
         COMMAND ${CMAKE_COMMAND} -DREADME=${PROJECT_SOURCE_DIR}/README.md -DTOOL=$<TARGET_FILE:rotorforge>
                 -DSPEC=${PROJECT_SOURCE_DIR}/examples/paper.yaml -DPREFIX=${prefix}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/readme_snippet -DCXX=${CMAKE_CXX_COMPILER}
                 "-DFLAGS=${example_flags}" -P ${CMAKE_CURRENT_SOURCE_DIR}/readme_snippet.cmake)
set_tests_properties(examples.readme_snippet PROPERTIES FIXTURES_REQUIRED rotorforge_installed TIMEOUT 300)

# The installed pkg-config file (tests/examples/pkg_config.cmake).
find_program(PKG_CONFIG_EXECUTABLE NAMES pkg-config pkgconf)
if(PKG_CONFIG_EXECUTABLE)
  add_test(NAME examples.pkg_config
           COMMAND ${CMAKE_COMMAND} -DPKG_CONFIG=${PKG_CONFIG_EXECUTABLE} -DPREFIX=${prefix}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/pkg_config -DCXX=${CMAKE_CXX_COMPILER}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/pkg_config.cmake)
  set_tests_properties(examples.pkg_config PROPERTIES FIXTURES_REQUIRED rotorforge_installed TIMEOUT 120)
endif()
