# Software-in-the-loop flight with a generated controller: a project of its own that uses an
# installed rotorforge. Build it with
#   cmake -S examples/sil_flight -B build-sil -DCMAKE_PREFIX_PATH=<rotorforge install prefix>
#   cmake --build build-sil && build-sil/sil_flight
cmake_minimum_required(VERSION 3.20)
project(sil_flight LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

find_package(rotorforge 0.1 REQUIRED)

# The controller header, generated at build time from the paper's spec (regenerated when
# the spec changes): namespace sil, double precision.
rotorforge_generate_controller(sil_controller SPEC ${CMAKE_CURRENT_SOURCE_DIR}/../paper.yaml
                               NAMESPACE sil SCALAR double)

add_executable(sil_flight main.cpp)
target_include_directories(sil_flight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sil_flight PRIVATE sil_controller rotorforge::sim)
target_compile_options(sil_flight PRIVATE -Wall -Wextra -Wpedantic)
