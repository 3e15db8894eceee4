#include "design/cli/design_report.hpp"

#include <array>
#include <cmath>
#include <complex>
#include <cstdio>
#include <sstream>

#include <Eigen/Eigenvalues>

#include "design/cli/observer_selection_report.hpp"
#include "design/cli/rotor_fault_report.hpp"
#include "design/common/setting_names.hpp"
#include "design/lmi/builtin_models.hpp"
#include "design/common/text_checks.hpp"
#include "design/report/metrics_table.hpp"
#include "design/report/number_text.hpp"

namespace rotorforge::cli {

namespace {

std::string num(double v, const char* fmt = "%.4g") { return report::number_text(v, fmt); }

std::string matrix(const Eigen::MatrixXd& m) {
  std::string s = "[";
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    s += i ? "; " : "";
    for (Eigen::Index j = 0; j < m.cols(); ++j) s += (j ? ", " : "") + num(m(i, j), "%.6g");
  }
  return s + "]";
}

std::string poles(const Eigen::VectorXcd& p) {
  std::string s;
  for (Eigen::Index i = 0; i < p.size(); ++i) {
    s += i ? ", " : "";
    s += num(p[i].real());
    if (std::fabs(p[i].imag()) > 1e-12) s += (p[i].imag() > 0 ? " + " : " - ") + num(std::fabs(p[i].imag())) + "i";
  }
  return s;
}

double min_damping(const Eigen::VectorXcd& p) {
  double z = 1.0;
  for (Eigen::Index i = 0; i < p.size(); ++i) z = std::min(z, -p[i].real() / std::abs(p[i]));
  return z;
}

// Every entry of a per-axis list, not only the first.
std::string triple(const double (&v)[3]) { return num(v[0]) + ", " + num(v[1]) + ", " + num(v[2]); }

void vehicle_section(std::ostringstream& o, const spec::Spec& s) {
  const VehicleParams<double>& v = s.vehicle;
  o << "## Vehicle\n\n| m [kg] | l [m] | kappa [N s^2/rad^2] | tau [N m s^2/rad^2] | Jx, Jy, Jz [kg m^2] | J_r [kg m^2] | "
       "rotational drag d_phi, d_theta, d_psi [N m s/rad] | translational drag d_x, d_y, d_z [N s/m] |\n"
    << "| --- | --- | --- | --- | --- | --- | --- | --- |\n| " << num(v.mass) << " | " << num(v.arm_length) << " | "
    << num(v.thrust_coefficient) << " | " << num(v.drag_torque_coefficient) << " | " << num(v.inertia[0]) << ", "
    << num(v.inertia[1]) << ", " << num(v.inertia[2]) << " | " << num(v.rotor_inertia) << " | "
    << triple(v.rotational_drag) << " | " << triple(v.translational_drag) << " |\n\n"
    << "Rotor limits: " << (s.controller.max_rotor_speed > 0 ? "[" + num(s.controller.min_rotor_speed) + ", " + num(s.controller.max_rotor_speed) + "] rad/s" : std::string("none"))
    << ". Plant actuators in every table below: "
    << (s.ideal_actuators ? "**ideal** (any Omega^2, negative too, as in the paper)"
                          : "**clipped** (the prioritised allocation's rotor speeds, within the limits)")
    << "; motor lag: "
    << (s.motor_lag ? "**on**, first-order with T_m = " + num(v.motor_time_constant) + " s" : std::string("off"))
    << "; controller sample period " << num(s.controller.sample_period) << " s."
    << (s.preset.empty() ? std::string() : " Vehicle preset `" + s.preset + "` (docs/vehicles.md).") << "\n\n";
}

void observer_section(std::ostringstream& o, const observer::ObserverDesign& d) {
  const observer::Certificate& c = d.certificate;
  o << "## Fault-estimation observer (Section IV)\n\n"
    << "Model `" << d.problem.model << "`, law `" << observer::law_name(d.problem.law) << "`, objective `"
    << observer::objective_name(d.problem.objective.kind) << "` = " << num(d.objective_value) << ", solved by CSDP in "
    << num(1e3 * d.solve_seconds) << " ms (" << d.solver_calls << " calls).\n\n"
    << "| matrix | value |\n| --- | --- |\n"
    << "| A | " << matrix(d.problem.A) << " |\n| C | " << matrix(d.problem.C) << " |\n| E | " << matrix(d.problem.E)
    << " |\n| P | " << matrix(d.P) << " |\n| Y | " << matrix(d.Y) << " |\n| F | " << matrix(d.F) << " |\n| L = P^-1 Y | "
    << matrix(d.L) << " |\n| Gamma | " << matrix(d.problem.Gamma) << " |\n\n";
  o << "**Certificate** (Eigen, independent of the solver): " << (c.passed ? "passed" : "FAILED: " + c.reason)
    << ". min eig(P) = " << num(c.min_eig_P) << "; max eig(PA + A^T P - YC - C^T Y^T) = " << num(c.lyapunov_max_eig)
    << "; ||E^T P - FC|| / ||P|| = " << num(c.equality_residual) << "; spectral abscissa of A - LC = "
    << num(c.spectral_abscissa) << ".\n\n";
  const Eigen::MatrixXd acl = d.problem.A - d.L * d.problem.C;
  const Eigen::VectorXcd ours = acl.eigenvalues();
  // The paper's (61), on the printed A of (59) (ERRATA item 12).
  const Eigen::MatrixXd a_printed = observer::takeoff_printed_problem().A;
  const Eigen::VectorXcd paper = (a_printed - observer::paper_gain_L()).eigenvalues();
  o << "| observer | poles of A - LC | least damping ratio |\n| --- | --- | ---: |\n"
    << "| this design | " << poles(ours) << " | " << num(min_damping(ours), "%.3f") << " |\n"
    << "| paper (61), printed A, C = I | " << poles(paper) << " | " << num(min_damping(paper), "%.3f") << " |\n\n"
    << "The paper's gain certifies against its printed (59) with P = I, but its poles are lightly damped; the "
       "design here places them in the damped region the spec asks for.\n\n";
}

void tuning_section(std::ostringstream& o, const tuning::TuningResult& t, const std::string& plot) {
  o << "## Tuning\n\n" << t.evaluations << " cost evaluations (budget " << t.budget << "), " << t.simulations
    << " simulations, " << t.threads << " threads, seed " << t.seed << ".\n\n";
  for (const auto& st : t.stages)
    o << "- " << st.stage << " stage: " << st.algorithm << " (" << st.nlopt_name << "), " << st.evaluations
      << " evaluations, stopped: " << st.stop_reason << ", best cost " << num(st.best_cost) << "\n";
  o << "- Ipopt refinement: "
    << (t.ipopt.ran ? (t.ipopt.status + ", " + (t.ipopt.accepted ? "accepted, cost " + num(t.ipopt.cost_before) + " -> " +
                                                                       num(t.ipopt.cost_after)
                                                                 : std::string("not accepted (no lower feasible cost)")))
                    : "skipped: " + t.ipopt.skipped_because)
    << "\n\n| scenario | cost at the start gains | cost at the tuned gains |\n| --- | ---: | ---: |\n";
  for (std::size_t i = 0; i < t.final.scenarios.size(); ++i) {
    const double before = i < t.start.scenarios.size() ? t.start.scenarios[i].cost : NAN;
    o << "| " << t.final.scenarios[i].scenario << " | " << num(before) << " | " << num(t.final.scenarios[i].cost) << " |\n";
  }
  o << "| **aggregate** | " << num(t.start.cost) << " | " << num(t.final.cost) << " |\n\n";
  // The cost's terms (tuning_cost.hpp), summed over the scenarios, at the start and final gains.
  auto terms = [](const tuning::PointResult& p) {
    double tr = 0, ch = 0, sa = 0, ti = 0;
    for (const tuning::ScenarioCost& c : p.scenarios) { tr += c.tracking; ch += c.chattering; sa += c.saturation; ti += c.tilt; }
    return std::array<double, 4>{tr, ch, sa, ti};
  };
  const auto a = terms(t.start), b = terms(t.final);
  o << "Start gains: " << (t.start_from_rule ? "the pole-placement rule (tuning.start: rule)" : "the spec's")
    << (t.tie_xy ? "; y-channel gains tied to the x channel's (symmetric vehicle)" : "") << ".\n\n"
    << "| cost term (sum over scenarios) | start | final |\n| --- | ---: | ---: |\n"
    << "| tracking (ISE) | " << num(a[0]) << " | " << num(b[0]) << " |\n"
    << "| chattering (TV per step / authority) | " << num(a[1]) << " | " << num(b[1]) << " |\n"
    << "| rotor requests beyond the limits after the transient | " << num(a[2]) << " | " << num(b[2]) << " |\n"
    << "| tilt | " << num(a[3]) << " | " << num(b[3]) << " |\n\n";
  if (!plot.empty()) o << "![tuning convergence](" << plot << ")\n\n";
}

// Which attitude law ships, and the tuned cost of each (law_choice.hpp).
void law_section(std::ostringstream& o, const tuning::LawChoice& c) {
  o << "### Attitude law\n\n" << c.reason << "\n\n| law | cost at the start gains | tuned cost | evaluations | wall time [s] | "
       "shipped |\n| --- | ---: | ---: | ---: | ---: | --- |\n";
  for (std::size_t i = 0; i < c.results.size(); ++i) {
    const tuning::TuningResult& t = c.results[i];
    o << "| " << runs::to_string(t.controller) << " | " << num(t.start.cost) << " | " << num(t.final.cost) << " | "
      << t.evaluations << " | " << num(t.wall_time_s, "%.1f") << " | " << (i == c.chosen ? "yes" : "no") << " |\n";
  }
  o << "\nThe verification below flies each law with its own tuned gains.\n\n";
}

void gains_section(std::ostringstream& o, const spec::Spec& s, const ControllerGains<double>& g,
                   const tuning::TuningResult* t) {
  auto list = [](const double* v, int n) {
    std::string r;
    for (int i = 0; i < n; ++i) r += (i ? ", " : "") + num(v[i]);
    return r;
  };
  const ControllerGains<double>& g0 = t ? t->start_gains : s.controller.gains;
  o << "## Gains\n\n| gain | start | final |\n| --- | --- | --- |\n"
    << "| c [1/s] | " << list(g0.c, 3) << " | " << list(g.c, 3) << " |\n"
    << "| k [rad/s^2] | " << list(g0.k, 3) << " | " << list(g.k, 3) << " |\n"
    << "| eta [1/s] | " << list(g0.eta, 3) << " | " << list(g.eta, 3) << " |\n"
    << "| rho [1/s] | " << list(g0.rho, 6) << " | " << list(g.rho, 6) << " |\n"
    << "| integral [1/s^2] | " << list(g0.integral, 3) << " | " << list(g.integral, 3) << " |\n"
    << "| k_bs [1/s] | " << list(g0.k_bs, 3) << " | " << list(g.k_bs, 3) << " |\n"
    << "| boundary layer [rad/s] | " << num(g0.boundary_layer) << " | " << num(g.boundary_layer) << " |\n"
    << "| command filter [rad/s] | " << num(g0.filter_frequency) << " | " << num(g.filter_frequency) << " |\n"
    << "| feedforward filter [rad/s] | " << num(g0.feedforward_frequency) << " | " << num(g.feedforward_frequency)
    << " |\n\n";
}

}  // namespace

std::string design_report_markdown(const DesignReport& r) {
  std::ostringstream o;
  const spec::Spec& s = *r.spec;
  o << "# rotorforge design report\n\nSpec: " << markdown_text(s.file) << ". Design: [design.json](design.json); header: ["
    << s.codegen.header << "](" << s.codegen.header << ") (namespace `" << s.codegen.name_space << "`, "
    << s.codegen.scalar << ").\n\n";
  vehicle_section(o, s);
  if (!r.plausibility.empty()) o << "### Plausibility\n\n```\n" << r.plausibility << "```\n\n";
  if (r.observer) observer_section(o, *r.observer);
  if (r.selection) o << observer_selection_markdown(*r.selection, r.selection_plot);
  if (r.tuning) tuning_section(o, *r.tuning, r.convergence_plot);
  if (r.laws && r.laws->results.size() > 1) law_section(o, *r.laws);
  else o << "## Tuning\n\nSkipped (`--no-tune`): the spec's gains are the design's.\n\n";
  gains_section(o, s, r.tuning ? r.tuning->gains : s.controller.gains, r.tuning);

  const Verification& v = r.verification;
  o << "## Verification\n\nEvery scenario flown again with the final gains, on the design plant (eq. 9) and on the "
       "rigid-body plant ((2b) and (4) exactly); errors over ["
    << num(s.simulation.window[0]) << ", " << num(s.simulation.window[1]) << "] s. " << v.diverged_runs << " of "
    << v.rows.size() << " runs diverged.\n\n"
    << report::metrics_table(v.rows) << "\n";
  if (!v.chattering.empty()) {
    o << "### Chattering against the sign law\n\nTotal variation of U1..U3 over the window (each axis over its torque "
         "authority), the shipped switching function (`"
      << switching_name(s.controller.switching)
      << "`) against the sign law of (19) at the same gains, design plant:\n\n| scenario | shipped | sign | ratio |\n"
         "| --- | ---: | ---: | ---: |\n";
    std::string filtered;
    for (const ChatteringRow& c : v.chattering) {
      o << "| " << c.scenario << " | " << num(c.shipped) << " | " << num(c.sign) << " | " << num(100 * c.ratio(), "%.3g")
        << " % |\n";
      const sim::Scenario* sc = sim::find_scenario(s.scenarios, c.scenario);
      if (sc && sc->control_filter) filtered += (filtered.empty() ? "" : ", ") + c.scenario;
    }
    o << "\n";
    // Both columns of a run with the control filter are the filter's output: b/(s+b) has
    // already removed most of the sign law's switching, so that ratio says little about the
    // switching function.
    if (!filtered.empty())
      o << "With the control filter (" << filtered << ") both columns are the output of its b/(s+b) filter, which "
           "already smooths the sign law's switching: that ratio compares two filtered signals, not the switching "
           "functions.\n\n";
  }
  if (!v.faults.empty()) {
    o << "### Fault estimation (Section V.B)\n\nThe shipped law flies the design's observer (design.json); the other law "
         "the spec's observer block as given. The `-noisy` runs add the spec's observer.measurement_noise to y.\n\n"
         "| scenario | law | RMS f - f_hat (t >= 10 s) | max | RMS altitude error [m] | "
         "settling times [s] |\n| --- | --- | ---: | ---: | ---: | --- |\n";
    for (const FaultEstimationRow& f : v.faults) {
      std::string st;
      for (double t : f.settling_times) st += (st.empty() ? "" : ", ") + (std::isfinite(t) ? num(t, "%.3f") : "never");
      o << "| " << f.scenario << " | " << f.law << " | " << num(f.rms_error) << " | " << num(f.max_error) << " | "
        << num(f.rms_altitude_error) << " | " << (st.empty() ? "-" : st) << " |\n";
    }
    o << "\n";
  }
  if (r.rotor_selection) o << rotor_gamma_markdown(*r.rotor_selection);
  o << rotor_fault_section(v.rows);
  if (r.unflyable.empty()) {
    o << "Flyable: no run of the tuning set diverged, and no noise-free one asked the rotors beyond their limits after t = "
      << num(s.simulation.transient) << " s.\n\n";
  } else {
    o << "**Not flyable** (`design` exits 1 unless `--allow-unflyable`):\n\n";
    for (const std::string& u : r.unflyable) o << "- " << u << "\n";
    o << "\n";
  }
  if (v.certificate_checked)
    o << "Observer certificate re-checked from design.json's own matrices: "
      << (v.certificate_passed ? "passed" : "FAILED: " + v.certificate_reason) << ".\n\n";
  o << r.campaign;
  if (!v.plots.empty()) {
    o << "## Figures\n\n";
    for (const std::string& p : v.plots) o << "![" << p << "](" << p << ")\n\n";
  }
  o << "---\nWall time of this run: " << num(r.wall_time_s, "%.1f") << " s.\n";
  return o.str();
}

}  // namespace rotorforge::cli
