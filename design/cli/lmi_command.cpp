#include "design/cli/lmi_command.hpp"

#include <unistd.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "design/cli/lmi_heartbeat.hpp"
#include "design/common/errors.hpp"
#include "design/common/output_dir.hpp"
#include "design/lmi/design_observer.hpp"
#include "design/lmi/observer_json.hpp"

namespace rotorforge::cli {

namespace {

namespace fs = std::filesystem;

std::string format_pole(const std::complex<double>& z) {
  std::ostringstream s;
  s << std::setprecision(6) << z.real();
  if (z.imag() != 0.0) s << (z.imag() > 0 ? " + " : " - ") << std::abs(z.imag()) << "i";
  return s.str();
}

void print_margins(std::ostream& out, const observer::Certificate& c) {
  out << std::setprecision(4) << "  margins: min eig(P) " << c.min_eig_P << ", max eig of (51) "
      << c.lyapunov_max_eig << ", ||E^T P - F C||/||P|| " << c.equality_residual
      << ", spectral abscissa of A - L C " << c.spectral_abscissa << "\n  poles of A - L C:";
  for (std::size_t i = 0; i < c.poles.size(); ++i)
    out << (i ? ", " : " ") << format_pole(c.poles[i]);
  out << "\n";
}

void print_verdict(std::ostream& out, const observer::Certificate& c) {
  if (c.passed)
    out << "  certificate: passed (" << c.conditions.size() << " conditions)\n";
  else
    out << "  certificate: FAILED at " << c.first_failure << ": " << c.reason << "\n";
}

}  // namespace

int run_lmi_design(const observer::ObserverProblem& problem, const std::string& out_dir,
                   bool json_stdout, bool quiet) {
  // Exclusive and all-or-nothing like every command's output (output_dir.hpp); created
  // before the solve so that a bad -o fails at once.
  OutputDir out(out_dir);
  observer::ObserverDesign d;
  try {
    LmiHeartbeat beat("lmi", static_cast<long>(problem.A.rows()), !quiet);
    d = observer::design_observer(problem, beat.options());
  } catch (const NoSolution& e) {
    std::cerr << "rotorforge lmi: no observer for model " << problem.model << ": " << e.what()
              << "\n";
    return 1;
  }
  const std::string text = observer::design_to_json(d).dump(2) + "\n";
  out.stage("observer.json", text);
  out.commit();
  std::cerr << std::setprecision(6) << "rotorforge lmi: model " << d.problem.model << ", law "
            << observer::law_name(d.problem.law) << ", objective "
            << observer::objective_name(d.problem.objective.kind) << " = " << d.objective_value
            << "\n"
            << std::setprecision(3) << "  solved in " << d.solve_seconds * 1e3 << " ms ("
            << d.solver_calls << " CSDP call" << (d.solver_calls == 1 ? "" : "s") << ")\n";
  print_margins(std::cerr, d.certificate);
  if (d.problem.objective.kind == observer::ObjectiveKind::hinf)
    std::cerr << std::setprecision(6) << "  H-infinity: L2 gain from measurement noise to e_x <= "
              << d.certificate.hinf_gain << " (bounded real lemma, certified)\n";
  print_verdict(std::cerr, d.certificate);
  std::cerr << "  wrote " << (fs::path(out_dir) / "observer.json").string() << "\n";
  if (json_stdout) std::cout << text;
  return 0;
}

int run_lmi_check(const std::string& json_file, bool json_stdout) {
  const observer::CheckInput in = observer::read_check_input(json_file);
  const observer::Certificate c = observer::certify(in.problem, in.gains, in.objective_value);
  std::cerr << "rotorforge lmi --check " << json_file << " (law "
            << observer::law_name(in.problem.law) << ", objective "
            << observer::objective_name(in.problem.objective.kind) << ")\n";
  if (std::isfinite(c.min_eig_P)) print_margins(std::cerr, c);
  print_verdict(std::cerr, c);
  if (json_stdout) std::cout << observer::certificate_to_json(c).dump(2) << "\n";
  return c.passed ? 0 : 1;
}

}  // namespace rotorforge::cli
