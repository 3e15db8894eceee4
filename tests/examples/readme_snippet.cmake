# cmake -DREADME=<README.md> -DTOOL=<rotorforge> -DSPEC=<spec> -DPREFIX=<install prefix>
#       -DWORK=<folder> -DCXX=<compiler> [-DFLAGS=<flags>] -P readme_snippet.cmake
# Builds README.md's CMake snippet verbatim as a user would: the fenced blocks after the
# markers `<!-- readme-snippet: CMakeLists.txt -->` and `<!-- readme-snippet: main.cpp -->`
# become the project's two files, design.json is written by `rotorforge generate SPEC`, and
# the project is configured against the installed package with nlohmann_json and yaml-cpp
# hidden (a header-only consumer needs neither), built and run.
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${err}")
  endif()
endfunction()

# The text of the first ``` fence after MARKER, into OUT.
function(snippet text marker out)
  string(FIND "${text}" "<!-- readme-snippet: ${marker} -->" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "README.md has no `<!-- readme-snippet: ${marker} -->`")
  endif()
  string(SUBSTRING "${text}" ${at} -1 rest)
  string(FIND "${rest}" "```" open)
  string(SUBSTRING "${rest}" ${open} -1 rest)
  string(FIND "${rest}" "\n" eol)  # end of the ```lang line
  math(EXPR eol "${eol} + 1")
  string(SUBSTRING "${rest}" ${eol} -1 rest)
  string(FIND "${rest}" "```" close)
  if(close EQUAL -1)
    message(FATAL_ERROR "README.md: the snippet ${marker} has no closing fence")
  endif()
  string(SUBSTRING "${rest}" 0 ${close} body)
  set(${out} "${body}" PARENT_SCOPE)
endfunction()

file(READ "${README}" readme)
snippet("${readme}" "CMakeLists.txt" cmake_text)
snippet("${readme}" "main.cpp" cpp_text)
file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}/src")
file(WRITE "${WORK}/src/CMakeLists.txt" "${cmake_text}")
file(WRITE "${WORK}/src/main.cpp" "${cpp_text}")
run("rotorforge generate" ${TOOL} -q generate ${SPEC} -o ${WORK}/design)
file(COPY_FILE "${WORK}/design/design.json" "${WORK}/src/design.json")

run("configure" ${CMAKE_COMMAND} -S "${WORK}/src" -B "${WORK}/build" -DCMAKE_PREFIX_PATH=${PREFIX}
    -DCMAKE_CXX_COMPILER=${CXX} -DCMAKE_BUILD_TYPE=Release "-DCMAKE_CXX_FLAGS=${FLAGS}"
    "-DCMAKE_EXE_LINKER_FLAGS=${FLAGS}"
    -DCMAKE_DISABLE_FIND_PACKAGE_nlohmann_json=ON -DCMAKE_DISABLE_FIND_PACKAGE_yaml-cpp=ON)
run("build" ${CMAKE_COMMAND} --build "${WORK}/build")
run("firmware" "${WORK}/build/firmware")
