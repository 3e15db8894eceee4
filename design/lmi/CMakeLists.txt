# rotorforge_lmi: the LMI layer (rotorforge::lmi, CSDP backend) and the observer design of
# Section IV, Theorem 4.1, on top of it (rotorforge::observer).
add_library(rotorforge_lmi
  affine_expr.cpp
  problem.cpp
  standard_form.cpp
  solver_status.cpp
  csdp_backend.cpp
  solve.cpp
  observer_problem.cpp
  condition.cpp
  structural_checks.cpp
  certificate.cpp
  discrete_certificate.cpp
  design_lmis.cpp
  design_observer.cpp
  builtin_models.cpp
  rotor_fault_model.cpp
  observer_json.cpp
  observer_yaml.cpp
)
target_include_directories(rotorforge_lmi PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(rotorforge_lmi
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp rotorforge_runtime
  PRIVATE CSDP::CSDP)
target_compile_options(rotorforge_lmi PRIVATE ${ROTORFORGE_WARNINGS})
add_library(rotorforge::lmi ALIAS rotorforge_lmi)
# errors.hpp lives in design/common; link its library when that layer defines one.
if(TARGET rotorforge_common)
  target_link_libraries(rotorforge_lmi PUBLIC rotorforge_common)
endif()
