# A firmware-style loop around a generated float controller: quaternion + gyro in, normalised
# motor commands through the thrust curve out, the time of each update printed. A project of
# its own on an installed rotorforge; only the generated header is compiled into it (no JSON
# or YAML library):
#   cmake -S examples/firmware_loop -B build-fw -DCMAKE_PREFIX_PATH=<rotorforge install prefix>
#   cmake --build build-fw && build-fw/firmware_loop
# The same loop runs on an emulated Cortex-M4F in the test suite (tests/target, target_main.cpp).
cmake_minimum_required(VERSION 3.20)
project(firmware_loop LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 14)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(rotorforge 0.1 REQUIRED)
# Namespace quad (the target's name), float.
rotorforge_generate_controller(quad SPEC ${CMAKE_CURRENT_SOURCE_DIR}/quad.yaml SCALAR float)

add_executable(firmware_loop main.cpp)
target_link_libraries(firmware_loop PRIVATE quad)
target_compile_options(firmware_loop PRIVATE -Wall -Wextra -Wpedantic -Wdouble-promotion)
