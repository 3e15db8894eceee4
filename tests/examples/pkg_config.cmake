# cmake -DPKG_CONFIG=<pkg-config> -DPREFIX=<install prefix> -DWORK=<folder> -DCXX=<compiler>
#       -P pkg_config.cmake
# The installed pkg-config file, used as a Makefile user would: its Cflags compile a program
# on the runtime headers, and its `rotorforge` variable names a generator that runs.
function(run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc}):\n${out}\n${err}")
  endif()
  set(out "${out}" PARENT_SCOPE)
endfunction()

file(GLOB_RECURSE pc_files "${PREFIX}/*/rotorforge.pc")
list(LENGTH pc_files n)
if(NOT n EQUAL 1)
  message(FATAL_ERROR "expected one installed rotorforge.pc under ${PREFIX}, found ${n}")
endif()
get_filename_component(pc_dir "${pc_files}" DIRECTORY)
set(ENV{PKG_CONFIG_PATH} "${pc_dir}")
set(ENV{PKG_CONFIG_LIBDIR} "${pc_dir}")  # this package only, none of the system's

run("pkg-config --modversion" ${PKG_CONFIG} --modversion rotorforge)
message("rotorforge.pc: version ${out}")
run("pkg-config --cflags" ${PKG_CONFIG} --cflags rotorforge)
separate_arguments(cflags UNIX_COMMAND "${out}")
run("pkg-config --variable=rotorforge" ${PKG_CONFIG} --variable=rotorforge rotorforge)
set(tool "${out}")
run("the generator named by the pkg-config file" ${tool} --version)
message("generator: ${out}")

file(REMOVE_RECURSE "${WORK}")
file(MAKE_DIRECTORY "${WORK}")
file(WRITE "${WORK}/main.cpp" [=[
#include "runtime/controller.hpp"
int main() {
  rotorforge::ControllerConfig<double> c{};
  c.vehicle = rotorforge::paper_vehicle<double>();
  c.gains = rotorforge::default_gains<double>();
  c.sample_period = 0.001;
  c.max_rotor_speed = 1924.0;
  c.max_tilt = 0.5;
  c.min_vertical_acceleration = 0.981;
  rotorforge::Controller<double> ctrl(c);
  const double x[12] = {};
  const rotorforge::Reference<double> r{};
  return ctrl.update(x, r).status == 0u ? 0 : 1;
}
]=])
run("compile with the pkg-config Cflags" ${CXX} -std=c++14 ${cflags} "${WORK}/main.cpp" -o "${WORK}/main")
run("the program" "${WORK}/main")
message("compiled and ran with: ${cflags}")
