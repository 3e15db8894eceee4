# STEP=install: cmake -DSTEP=install -DPROJECT_BUILD=<rotorforge build> -DPREFIX=<dir> -P ...
#   installs rotorforge into a fresh PREFIX.
# STEP=run: cmake -DSTEP=run -DPREFIX=<dir> -DSOURCE=<example> -DBUILD=<dir> -DEXECUTABLE=<name>
#           -DCXX=<compiler> [-DFLAGS=<extra compile and link flags>] -P ...
#   configures SOURCE against PREFIX, builds it and runs EXECUTABLE; fails when any step does.
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${err}")
  endif()
  if(err)
    message("${err}")
  endif()
endfunction()

if(STEP STREQUAL "install")
  file(REMOVE_RECURSE "${PREFIX}")
  run("cmake --install" ${CMAKE_COMMAND} --install "${PROJECT_BUILD}" --prefix "${PREFIX}")
elseif(STEP STREQUAL "run")
  file(REMOVE_RECURSE "${BUILD}")
  run("configure" ${CMAKE_COMMAND} -S "${SOURCE}" -B "${BUILD}" -DCMAKE_PREFIX_PATH=${PREFIX}
      -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS=${FLAGS}"
      "-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}")
  run("build" ${CMAKE_COMMAND} --build "${BUILD}" -j 2)
  run("${EXECUTABLE}" "${BUILD}/${EXECUTABLE}")
else()
  message(FATAL_ERROR "STEP must be install or run")
endif()
