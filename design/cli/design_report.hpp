// report.md of `rotorforge design`: the vehicle; the observer (matrices, certificate
// margins, poles, and the paper's (61) for comparison); the tuning (cost before and after,
// per scenario); the final gains; the metrics of BSMC against standard backstepping on both
// plants; fault estimation with both laws; links to the figures beside it.
#pragma once

#include <string>

#include "codegen/generate.hpp"
#include "design/cli/design_verification.hpp"
#include "design/lmi/design_observer.hpp"
#include "design/observer/observer_selection.hpp"
#include "design/spec/spec.hpp"
#include "design/tuning/law_choice.hpp"
#include "design/tuning/tuner.hpp"

namespace rotorforge::cli {

struct DesignReport {
  const spec::Spec* spec = nullptr;
  const observer::ObserverDesign* observer = nullptr;  // null: no observer
  const observer::ObserverSelection* selection = nullptr;  // null: Gamma and alpha as given
  std::string selection_plot;                               // its figure, empty without gnuplot
  const observer::ObserverSelection* rotor_selection = nullptr;  // the all-rotor observer's Gamma per channel
  const tuning::TuningResult* tuning = nullptr;        // the shipped law's; null: --no-tune
  const tuning::LawChoice* laws = nullptr;             // both laws' tunings; null: --no-tune
  std::string convergence_plot;
  codegen::OutputFiles design_files;
  Verification verification;
  std::string plausibility;              // the figures of design/runs/plausibility.hpp
  std::vector<std::string> unflyable;    // unflyable_runs() of the verification
  std::string campaign;                  // the Monte Carlo section (design --verify-draws), Markdown
  double wall_time_s = 0;  // the one line that differs between identical runs
};

std::string design_report_markdown(const DesignReport& r);

}  // namespace rotorforge::cli
