#include "design/cli/design_verification.hpp"

#include "codegen/design_file.hpp"
#include "design/cli/common_options.hpp"
#include "design/common/errors.hpp"
#include "design/common/text_checks.hpp"
#include "design/lmi/certificate.hpp"
#include "design/lmi/observer_problem.hpp"
#include "design/report/trajectory_plots.hpp"
#include "design/tuning/tuner.hpp"

namespace rotorforge::cli {

namespace {

Eigen::MatrixXd to_eigen(const codegen::Matrix& m) {
  Eigen::MatrixXd e(m.rows, m.cols);
  for (int i = 0; i < m.rows; ++i)
    for (int j = 0; j < m.cols; ++j) e(i, j) = m.data[static_cast<std::size_t>(i * m.cols + j)];
  return e;
}

// Where a run's trace streams to: `name` inside the staging folder, and nowhere else.
std::string trace_path(const std::string& dir, const std::string& name) {
  if (const std::string p = plain_file_name_problem(name); !p.empty())
    throw InputError(dir + "/" + name, 0, "-o", "refusing to write outside the output folder: " + p);
  return dir + "/" + name;
}

// The scenarios whose figures the report shows: the paper's Figs. 3-8, the built-in
// missions, and every scenario the spec defines or redefines itself.
bool plotted(const spec::Spec& s, const sim::Scenario& sc) {
  const std::string& name = sc.name;
  if (name == "paper-I" || name == "paper-II" || name == "paper-II-filtered" || name == "paper-III" ||
      name == "climb-step-fault-ftc" || name == "takeoff-hover-land" || name == "waypoint-square" || name == "figure8")
    return true;
  // A scenario of the spec's own `scenarios:` list (its name is not a built-in, or the
  // spec's text names it).
  if (!sim::find_scenario(sim::builtin_scenarios(), name)) return true;
  return s.text.find("name: " + name) != std::string::npos;
}

bool in_tuning_set(const spec::Spec& s, const std::string& name) {
  for (const std::string& n : s.tuning.scenarios)
    if (n == name) return true;
  return false;
}

double scaled_variation(const sim::Metrics& m, const std::array<double, 3>& authority) {
  double tv = 0;
  for (int i = 0; i < 3; ++i) tv += m.total_variation[i] / authority[i];
  return tv;
}

// The sliding-mode runs of the noise-free tuning scenarios flown once more with sign
// switching: how much of the sign law's chattering the shipped switching function leaves.
std::vector<ChatteringRow> chattering_against_sign(const spec::Spec& final_spec, const std::vector<sim::Metrics>& rows) {
  std::vector<ChatteringRow> out;
  if (final_spec.controller.switching == Switching::kSign) return out;
  spec::Spec sign_spec = final_spec;
  sign_spec.controller.switching = Switching::kSign;
  const std::array<double, 3> a = tuning::chattering_scale(final_spec);
  for (const sim::Metrics& m : rows) {
    if (m.controller != "bsmc" || m.plant != model::to_string(model::PlantModel::kDesign)) continue;
    const sim::Scenario* sc = sim::find_scenario(final_spec.scenarios, m.scenario);
    if (!sc || sc->noise.enabled || sc->plant || !in_tuning_set(final_spec, m.scenario)) continue;
    runs::RunOptions ro;
    ro.controller = runs::ControllerKind::kBsmc;
    ro.plant = model::PlantModel::kDesign;
    const sim::SimulationResult r = runs::run_scenario(sign_spec, *sc, ro);
    out.push_back({m.scenario, scaled_variation(m, a), scaled_variation(r.metrics, a)});
  }
  return out;
}

}  // namespace

Verification verify_design(const spec::Spec& final_spec, const std::string& design_json,
                           const runs::TakeoffObserverGains* observer, const std::string& plot_dir,
                           runs::ControllerKind shipped, const ControllerGains<double>* other_gains) {
  Verification v;
  spec::Spec other_spec = final_spec;
  if (other_gains) other_spec.controller.gains = *other_gains;
  auto spec_for = [&](runs::ControllerKind k) -> const spec::Spec& { return k == shipped ? final_spec : other_spec; };
  for (const sim::Scenario& sc : final_spec.scenarios) {
    std::vector<report::TraceFile> traces;
    for (model::PlantModel plant : {model::PlantModel::kDesign, model::PlantModel::kRigidBody}) {
      // A scenario with its own plant (the linear take-off) is flown once.
      if (sc.plant && plant != model::PlantModel::kDesign) continue;
      for (runs::ControllerKind k : {runs::ControllerKind::kBsmc, runs::ControllerKind::kBackstepping}) {
        runs::RunOptions ro;
        ro.controller = k;
        ro.plant = plant;
        ro.record_trace = plotted(final_spec, sc) && plant == model::PlantModel::kDesign;
        ro.observer = sc.fault.kind != sim::FaultSpec::Kind::kNone ? observer : nullptr;
        const std::string csv = sc.name + "_" + runs::to_string(k) + ".csv";
        if (ro.record_trace) ro.trace_file = trace_path(plot_dir, csv);
        const sim::SimulationResult r = runs::run_scenario(spec_for(k), sc, ro);
        v.rows.push_back(r.metrics);
        if (r.metrics.divergence.diverged) ++v.diverged_runs;
        if (ro.record_trace) traces.push_back({k == runs::ControllerKind::kBsmc ? "BSMC" : "standard backstepping", csv});
      }
    }
    report::PlotSettings ps;
    ps.max_rotor_speed = final_spec.controller.max_rotor_speed;
    for (const std::string& f : report::plot_trajectories(plot_dir, sc.name, sc.name + ": " + sc.description, traces, ps))
      v.plots.push_back(f);
  }

  v.chattering = chattering_against_sign(spec_for(runs::ControllerKind::kBsmc), v.rows);

  // Fault estimation, both laws, on the linear take-off model (Figs. 9-10), noise-free and with
  // the spec's measurement noise on the observer's y.
  if (observer) {
    for (const char* name :
         {"takeoff-step-fault", "takeoff-sine-fault", "takeoff-step-fault-noisy", "takeoff-sine-fault-noisy"}) {
      const sim::Scenario* sc = sim::find_scenario(final_spec.scenarios, name);
      if (!sc) continue;
      std::vector<report::TraceFile> traces;
      for (const char* law : {"adaptive", "fast"}) {
        runs::RunOptions ro;
        const std::string csv = std::string(name) + "_" + law + ".csv";
        ro.trace_file = trace_path(plot_dir, csv);
        // The shipped observer for its own law (the design's, selected or as given); the
        // other law as the spec's observer block designs it.
        const bool shipped_law = (observer->law == FaultLaw::kFast) == (std::string(law) == "fast");
        const sim::SimulationResult r =
            run_with_observer(final_spec, *sc, ro, shipped_law ? "" : law, shipped_law ? observer : nullptr);
        FaultEstimationRow row{name, law, r.metrics.fault_rms_error, r.metrics.fault_max_error,
                               r.metrics.rms_altitude_error, r.metrics.fault_settling_times};
        v.faults.push_back(row);
        traces.push_back({std::string(law) + " law", csv});
      }
      for (const std::string& f : report::plot_fault(plot_dir, name, std::string(name) + ": fault and its estimate", traces))
        v.plots.push_back(f);
    }
  }

  // The certificate, again, from what design.json holds.
  const codegen::Design d = codegen::read_design_json(design_json, "design.json");
  if (d.observer) {
    v.certificate_checked = true;
    observer::ObserverProblem p;
    p.A = to_eigen(d.observer->A);
    p.B = to_eigen(d.observer->B);
    p.C = to_eigen(d.observer->C);
    p.E = to_eigen(d.observer->E);
    p.Gamma = to_eigen(d.observer->Gamma);
    p.sigma = d.observer->sigma;
    p.law = *observer::law_from_name(d.observer->law);
    p.objective.kind = observer::ObjectiveKind::feasibility;
    p.sample_period = d.observer->sample_period;  // and the discrete observer the header runs
    observer::ObserverGains gains{to_eigen(d.observer->P), to_eigen(d.observer->Y), to_eigen(d.observer->F),
                                  to_eigen(d.observer->L)};
    const observer::Certificate c = observer::certify(p, gains, 0.0);
    v.certificate_passed = c.passed;
    v.certificate_reason = c.reason;
  }
  return v;
}

std::vector<std::string> unflyable_runs(const Verification& v, const spec::Spec& spec, runs::ControllerKind shipped) {
  std::vector<std::string> out;
  for (const sim::Metrics& m : v.rows) {
    if (m.controller != runs::to_string(shipped)) continue;
    bool in_set = false;
    for (const std::string& n : spec.tuning.scenarios) in_set = in_set || n == m.scenario;
    if (!in_set) continue;
    const sim::Scenario* sc = sim::find_scenario(spec.scenarios, m.scenario);
    char buf[320];
    if (m.divergence.diverged) {
      std::snprintf(buf, sizeof buf, "%s (%s plant) diverged at t = %.3g s: %s", m.scenario.c_str(), m.plant.c_str(),
                    m.divergence.time, m.divergence.reason.c_str());
      out.push_back(buf);
    } else if (sc && !sc->noise.enabled && m.saturation_fraction_after_transient > 0) {
      std::snprintf(buf, sizeof buf,
                    "%s (%s plant): %.3g %% of the steps after t = %.3g s ask the rotors beyond their limits (last at "
                    "t = %.3g s)",
                    m.scenario.c_str(), m.plant.c_str(), 100 * m.saturation_fraction_after_transient,
                    spec.simulation.transient, m.last_saturation_time);
      out.push_back(buf);
    }
  }
  return out;
}

}  // namespace rotorforge::cli
