// The float header on a Cortex-M4F (tests/codegen/cross_build.cmake): one control step and
// one observer step in functions of their own, so that their code size and stack use can be
// read from the object file and the -fstack-usage report.
#include "paper_float.hpp"

paper_float::Controller g_controller;
paper_float::FaultObserver g_observer;

__attribute__((noinline)) paper_float::Command control_step(const float (&x)[12], const paper_float::Reference& r) {
  return g_controller.update(x, r);
}

__attribute__((noinline)) float observer_step(const float* y, const float* u) {
  g_observer.update(y, u);
  return g_observer.fault_estimate()[0];
}

int main() {
  volatile float z = 0.0f;
  float x[12] = {};
  x[10] = z;
  paper_float::Reference r{};
  r.position[2] = 1.0f;
  const paper_float::Command c = control_step(x, r);
  const float y[2] = {x[10], x[11]};
  const float u[1] = {c.u[3] - 9.81f};
  return observer_step(y, u) > 0.0f ? 1 : 0;
}
