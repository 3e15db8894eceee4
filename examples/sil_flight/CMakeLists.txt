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

# The controller header, generated at build time (regenerated when its input changes):
# namespace sil, double precision. From a saved design when SIL_DESIGN names one (the
# design.json of `rotorforge design`, tuned gains and all: scripts/main.sh flies the design
# it has just made), otherwise from the paper's spec with the spec's own gains.
set(SIL_DESIGN "" CACHE FILEPATH "design.json to fly (empty: generate from examples/paper.yaml)")
if(SIL_DESIGN)
  rotorforge_generate_controller(sil_controller DESIGN ${SIL_DESIGN} NAMESPACE sil SCALAR double)
else()
  rotorforge_generate_controller(sil_controller SPEC ${CMAKE_CURRENT_SOURCE_DIR}/../paper.yaml
                                 NAMESPACE sil SCALAR double)
endif()

add_executable(sil_flight main.cpp)
target_include_directories(sil_flight PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(sil_flight PRIVATE sil_controller rotorforge::sim)
target_compile_options(sil_flight PRIVATE -Wall -Wextra -Wpedantic)
