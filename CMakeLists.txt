cmake_minimum_required(VERSION 3.25)
project(rotorforge VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Robust backstepping sliding-mode quadrotor control: design, tuning, code generation")

# The design tool is C++17; runtime/ is kept C++14-clean (checked by a test target).
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(ROTORFORGE_BUILD_TESTS "Build the GoogleTest suites" ON)
option(ROTORFORGE_BUILD_BENCH "Build the Google Benchmark programs" ON)
option(ROTORFORGE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(ROTORFORGE_FUZZ "Build the libFuzzer targets (needs clang)" OFF)

if(ROTORFORGE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(NLopt CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)
find_package(CSDP REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
# MPI for campaigns split over ranks (`rotorforge verify` under mpirun; docs/verification.md).
# AUTO: used when found; ON: required; OFF: built without (the tool then refuses to run
# under a launcher).
set(ROTORFORGE_MPI AUTO CACHE STRING "Use MPI for verification campaigns: AUTO, ON or OFF")
set_property(CACHE ROTORFORGE_MPI PROPERTY STRINGS AUTO ON OFF)
set(ROTORFORGE_HAVE_MPI OFF)
if(ROTORFORGE_MPI STREQUAL "ON")
  find_package(MPI REQUIRED COMPONENTS CXX)
  set(ROTORFORGE_HAVE_MPI ON)
elseif(ROTORFORGE_MPI STREQUAL "AUTO")
  find_package(MPI COMPONENTS CXX)
  set(ROTORFORGE_HAVE_MPI ${MPI_CXX_FOUND})
elseif(NOT ROTORFORGE_MPI STREQUAL "OFF")
  message(FATAL_ERROR "ROTORFORGE_MPI must be AUTO, ON or OFF, not ${ROTORFORGE_MPI}")
endif()
message(STATUS "rotorforge: MPI campaigns ${ROTORFORGE_HAVE_MPI}")
find_path(MUSTACHE_INCLUDE_DIR kainjow/mustache.hpp REQUIRED)

# Warnings for everything we compile ourselves.
set(ROTORFORGE_WARNINGS -Wall -Wextra -Wpedantic)

add_subdirectory(runtime)
add_subdirectory(design)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/codegen/CMakeLists.txt)
  add_subdirectory(codegen)
endif()

if(ROTORFORGE_BUILD_TESTS)
  enable_testing()
  find_package(GTest CONFIG REQUIRED)
  add_subdirectory(tests)
endif()
if(ROTORFORGE_BUILD_BENCH AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/bench/CMakeLists.txt)
  find_package(benchmark REQUIRED)
  add_subdirectory(bench)
endif()
if(ROTORFORGE_FUZZ AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/CMakeLists.txt)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/Install.cmake OPTIONAL)
