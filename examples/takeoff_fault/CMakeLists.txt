# Fault-tolerant take-off with a generated controller and fault-estimation observer: a
# project of its own that uses an installed rotorforge. Build it with
#   cmake -S examples/takeoff_fault -B build-takeoff -DCMAKE_PREFIX_PATH=<rotorforge prefix>
#   cmake --build build-takeoff && build-takeoff/takeoff_fault
cmake_minimum_required(VERSION 3.20)
project(takeoff_fault LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(rotorforge 0.1 REQUIRED)

# examples/paper.yaml has an observer block, so its header has a FaultObserver (Section IV,
# designed by the LMI of Theorem 4.1 when the header is generated).
rotorforge_generate_controller(takeoff_controller SPEC ${CMAKE_CURRENT_SOURCE_DIR}/../paper.yaml
                               NAMESPACE takeoff SCALAR double)

add_executable(takeoff_fault main.cpp)
# in_the_loop.hpp: the simulator adapter shared with the sil_flight example.
target_include_directories(takeoff_fault PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../sil_flight)
target_link_libraries(takeoff_fault PRIVATE takeoff_controller rotorforge::sim)
target_compile_options(takeoff_fault PRIVATE -Wall -Wextra -Wpedantic)
