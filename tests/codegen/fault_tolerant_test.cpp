// The generated header's FaultTolerantController (templates/fault_tolerant_controller.hpp.in):
// the design's rotor_observer block in design.json, its checks before anything is written,
// and the class itself, flown on the rotor-1 loss: the double header gives the very commands
// of the design side's RotorFaultController (design/runs/rotor_fault_controller.hpp), the
// float header stays within a stated bound of it.
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <functional>
#include <sstream>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>

#include "codegen/design_file.hpp"
#include "codegen/generate.hpp"
#include "codegen/render_header.hpp"
#include "design/cli/common_options.hpp"
#include "design/common/errors.hpp"
#include "design/runs/rotor_fault_controller.hpp"
#include "design/runs/rotor_observer_design.hpp"
#include "design/runs/run_scenario.hpp"
#include "design/sim/simulator.hpp"
#include "examples/sil_flight/in_the_loop.hpp"
#include "rotor_double.hpp"
#include "rotor_float.hpp"

namespace rotorforge::testing {
namespace {

using Json = nlohmann::ordered_json;

const spec::Spec& ftc_spec() {
  static const spec::Spec s = spec::load_spec(ROTORFORGE_SOURCE_DIR "/examples/paper.yaml");
  return s;
}

std::string ftc_slurp(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream ss;
  ss << f.rdbuf();
  return ss.str();
}

// The design the rotor_double and rotor_float headers were generated from.
const codegen::Design& ftc_design() {
  static const codegen::Design d = codegen::read_design_json(ftc_slurp(ROTOR_DESIGN), ROTOR_DESIGN);
  return d;
}

// The rotor-loss scenario flown with compensation: rotor 1 loses 40 % at t = 5 s.
const sim::Scenario& ftc_loss_scenario() {
  static const spec::Spec builtin = spec::load_spec("");
  return runs::scenario_by_name(builtin, "helix-rotor1-loss-40-ftc");
}

// The generated FaultTolerantController flies; the design side's RotorFaultController, with
// the block's gains, runs in lockstep on the same states and references.
struct FtcLockstep {
  rotor_double::FaultTolerantController generated;
  runs::RotorFaultController design_side;
  long steps = 0, command_mismatches = 0, estimate_mismatches = 0;

  FtcLockstep(const ControllerConfig<double>& c, const runs::RotorObserverGains& g, bool compensate)
      : design_side(c, g, compensate) {
    generated.set_compensation(compensate);
  }
  Command<double> update(const double (&x)[12], const Reference<double>& r) {
    const rotor_double::Command g = generated.update(x, rotorforge::reference_cast<rotor_double::Reference>(r));
    const Command<double> d = design_side.update(x, r);
    ++steps;
    if (std::memcmp(g.u, d.u, sizeof g.u) != 0 ||
        std::memcmp(g.rotor_speed_squared, d.rotor_speed_squared, sizeof g.rotor_speed_squared) != 0 ||
        g.status != d.status)
      ++command_mismatches;
    if (std::memcmp(generated.input_fault_estimates(), design_side.input_fault_estimates().data(),
                    4 * sizeof(double)) != 0)
      ++estimate_mismatches;
    return in_the_loop::to_simulator(g);
  }
};

void expect_lockstep(bool compensate) {
  // GIVEN the paper spec's controller and the design's shipped all-rotor observer
  const spec::Spec& s = ftc_spec();
  const codegen::Design& d = ftc_design();
  ASSERT_TRUE(d.rotor_observer.has_value());
  const runs::RotorObserverGains g = cli::rotor_observer_gains(*d.rotor_observer);
  const sim::Scenario& sc = ftc_loss_scenario();
  ASSERT_FALSE(sc.control_filter);
  FtcLockstep both(s.controller_config(AttitudeLaw::kSlidingMode, false), g, compensate);
  ASSERT_TRUE(both.design_side.configured());
  // WHEN the generated class flies the rotor-1 40 % loss in closed loop
  const sim::SimulationResult r = sim::simulate(sc, s.vehicle, both, runs::simulation_options(s, runs::RunOptions{}));
  // THEN every command and every estimate is bit-identical to the design side's
  EXPECT_FALSE(r.metrics.divergence.diverged) << r.metrics.divergence.reason;
  EXPECT_EQ(both.steps, std::lround(sc.duration / s.controller.sample_period) + 1);
  EXPECT_EQ(both.command_mismatches, 0) << "of " << both.steps << " steps";
  EXPECT_EQ(both.estimate_mismatches, 0) << "of " << both.steps << " steps";
  std::printf("[ measured ] FaultTolerantController (compensation %s), rotor 1 at 60 %%: %ld steps, %ld command "
              "and %ld estimate mismatches; RMS position error %.9g m\n",
              compensate ? "on" : "off", both.steps, both.command_mismatches, both.estimate_mismatches,
              r.metrics.rms_position_error);
}

TEST(FaultTolerantHeader, DoubleHeaderIsBitIdenticalToTheDesignSideOnTheRotorLoss) { expect_lockstep(true); }

TEST(FaultTolerantHeader, DoubleHeaderIsBitIdenticalToTheDesignSideWhenOnlyWatching) { expect_lockstep(false); }

TEST(FaultTolerantHeader, TheShippedBlockIsTheObserverTheDesignSideDesignsForTheVehicle) {
  // The block is what rotor_observer_for designs (the scenarios' own observer when no design
  // is given): flying --design and flying the spec use the same numbers.
  const codegen::Design& d = ftc_design();
  ASSERT_TRUE(d.rotor_observer.has_value());
  const runs::RotorObserverGains shipped = cli::rotor_observer_gains(*d.rotor_observer);
  const runs::RotorObserverDesign& own = runs::rotor_observer_for(ftc_spec(), ftc_spec().controller.sample_period);
  EXPECT_EQ(std::memcmp(shipped.L.data(), own.gains.L.data(), sizeof(double) * 64), 0);
  EXPECT_EQ(std::memcmp(shipped.gamma_f.data(), own.gains.gamma_f.data(), sizeof(double) * 32), 0);
  EXPECT_EQ(d.rotor_observer->decay_rate, own.decay_rate);
  EXPECT_LT(d.rotor_observer->spectral_radius, 1.0);
}

TEST(FaultTolerantHeader, ANonFiniteStateIsIgnoredByTheObserverAndResetClearsTheEstimates) {
  // GIVEN the generated class after 2 s of the compensated rotor loss (estimates non-zero)
  const spec::Spec& s = ftc_spec();
  sim::Scenario sc = ftc_loss_scenario();
  sc.rotor_loss.time = 0.5;
  sc.duration = 2.0;
  struct Flown {
    rotor_double::FaultTolerantController ctrl;
    Command<double> update(const double (&x)[12], const Reference<double>& r) {
      return in_the_loop::to_simulator(ctrl.update(x, rotorforge::reference_cast<rotor_double::Reference>(r)));
    }
  } f;
  (void)sim::simulate(sc, s.vehicle, f, runs::simulation_options(s, runs::RunOptions{}));
  double before[4];
  for (int i = 0; i < 4; ++i) before[i] = f.ctrl.input_fault_estimates()[i];
  ASSERT_GT(std::fabs(before[3]), 0.0);
  // WHEN a state with a NaN arrives
  double x[12] = {};
  x[kZ] = 1.0;
  x[kTheta] = std::nan("");
  const rotor_double::Command c = f.ctrl.update(x, rotor_double::Reference{});
  // THEN the command is the safe one, and the estimates hold, finite
  EXPECT_NE(c.status & rotor_double::kStatusNonFiniteInput, 0u);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(f.ctrl.input_fault_estimates()[i], before[i]) << i;
  // and reset() clears them, keeping the compensation setting
  f.ctrl.set_compensation(false);
  f.ctrl.reset();
  for (int i = 0; i < 4; ++i) EXPECT_EQ(f.ctrl.input_fault_estimates()[i], 0.0) << i;
  EXPECT_FALSE(f.ctrl.compensation());
}

// The float header's RMS position error on the compensated rotor loss stays within 0.1 mm
// of the double header's (the bound of the plain controller's float test, equivalence_test.cpp).
constexpr double kFtcFloatRmsBound = 1e-4;

template <class Ftc, class Ref, class S>
struct FtcFlown {
  Ftc ctrl;
  std::array<double, 4> estimate{};
  Command<double> update(const double (&x)[12], const Reference<double>& r) {
    S xs[12];
    for (int i = 0; i < 12; ++i) xs[i] = static_cast<S>(x[i]);
    const Command<double> c = in_the_loop::to_simulator(ctrl.update(xs, rotorforge::reference_cast<Ref>(r)));
    for (int i = 0; i < 4; ++i) estimate[i] = static_cast<double>(ctrl.input_fault_estimates()[i]);
    return c;
  }
  const std::array<double, 4>& input_fault_estimates() const { return estimate; }
};

TEST(FaultTolerantHeader, FloatHeaderFliesTheRotorLossWithinTheBoundOfTheDoubleHeader) {
  const spec::Spec& s = ftc_spec();
  const sim::Scenario& sc = ftc_loss_scenario();
  const sim::SimulationOptions so = runs::simulation_options(s, runs::RunOptions{});
  FtcFlown<rotor_double::FaultTolerantController, rotor_double::Reference, double> d;
  FtcFlown<rotor_float::FaultTolerantController, rotor_float::Reference, float> f;
  const sim::SimulationResult rd = sim::simulate(sc, s.vehicle, d, so);
  const sim::SimulationResult rf = sim::simulate(sc, s.vehicle, f, so);
  ASSERT_FALSE(rf.metrics.divergence.diverged) << rf.metrics.divergence.reason;
  ASSERT_TRUE(rf.metrics.input_faults.present);
  std::printf("[ measured ] rotor 1 at 60 %%, compensated: RMS position error double %.9g m, float %.9g m, "
              "difference %.3g m; thrust-channel estimate RMS error double %.6g, float %.6g m/s^2\n",
              rd.metrics.rms_position_error, rf.metrics.rms_position_error,
              rf.metrics.rms_position_error - rd.metrics.rms_position_error, rd.metrics.input_faults.rms_error[3],
              rf.metrics.input_faults.rms_error[3]);
  EXPECT_NEAR(rf.metrics.rms_position_error, rd.metrics.rms_position_error, kFtcFloatRmsBound);
  // and the float estimates settle as the double ones do (within 5 % in 1.5 s, rotor_fault_test.cpp)
  for (int i = 1; i < 4; ++i) EXPECT_LE(rf.metrics.input_faults.settling_time[i], 1.5) << "channel " << i + 1;
}

TEST(FaultTolerantHeader, WithoutTheBlockTheHeaderHasNoFaultTolerantController) {
  // GIVEN the paper design without a rotor_observer block (the paper_double header) and with it
  codegen::Design without = ftc_design();
  without.rotor_observer.reset();
  const std::string plain = codegen::render_header(without, "design.json").text;
  const std::string with = codegen::render_header(ftc_design(), "design.json").text;
  // THEN only the design with the block has the class and the estimator's code
  EXPECT_EQ(plain.find("FaultTolerantController"), std::string::npos);
  EXPECT_EQ(plain.find("RotorFaultEstimator"), std::string::npos);
  EXPECT_NE(with.find("class FaultTolerantController"), std::string::npos);
  EXPECT_NE(with.find("class RotorFaultEstimator"), std::string::npos);
  // and without it the text is byte for byte the header generated at build time from the
  // same design (paper_double.hpp, which never had a block)
  EXPECT_EQ(plain, ftc_slurp(PAPER_DOUBLE_HEADER));
  // and the template's two places of the class give nothing without the block, not even an
  // empty line: rendering with them cut out of the template gives the same bytes
  codegen::FileSet files = codegen::embedded_files();
  std::string& t = files.at("templates/controller_header.hpp.in");
  for (const std::string tag : {"{{rotor_api_comment}}", "{{rotor_observer_class}}"}) {
    const std::size_t at = t.find(tag);
    ASSERT_NE(at, std::string::npos) << tag;
    t.erase(at, tag.size());
  }
  EXPECT_EQ(codegen::render_header(without, "design.json", files).text, plain);
}

// The numbers of `static constexpr Scalar <name>[<size>] = { ... };` in a header's
// RotorObserverConstants, parsed as the compiler would (strtod, or strtof for the f suffix).
template <class S>
std::vector<S> ftc_baked(const std::string& header, const std::string& name) {
  const std::size_t block = header.find("struct RotorObserverConstants");
  const std::size_t at = header.find("static constexpr Scalar " + name + "[", block);
  std::vector<S> out;
  if (block == std::string::npos || at == std::string::npos) return out;
  const std::size_t open = header.find('{', at), close = header.find("};", at);
  std::istringstream entries(header.substr(open + 1, close - open - 1));
  for (std::string item; std::getline(entries, item, ',');) {
    const std::size_t first = item.find_first_not_of(" \n");
    if (first == std::string::npos) continue;
    const char* text = item.c_str() + first;
    if constexpr (std::is_same_v<S, float>) out.push_back(std::strtof(text, nullptr));
    else out.push_back(std::strtod(text, nullptr));
  }
  return out;
}

TEST(FaultTolerantHeader, EveryBakedMatrixEntryParsesBackToTheDesignsBits) {
  const codegen::RotorObserverBlock& o = *ftc_design().rotor_observer;
  const std::string dbl = ftc_slurp(ROTOR_DOUBLE_HEADER), flt = ftc_slurp(ROTOR_FLOAT_HEADER);
  const std::pair<const char*, const codegen::Matrix*> mats[] = {{"kA", &o.A}, {"kB", &o.B}, {"kC", &o.C},
                                                                 {"kE", &o.E}, {"kL", &o.L}, {"kGammaF", &o.GammaF}};
  for (const auto& [name, m] : mats) {
    const std::vector<double> d = ftc_baked<double>(dbl, name);
    const std::vector<float> f = ftc_baked<float>(flt, name);
    ASSERT_EQ(d.size(), m->data.size()) << name;
    ASSERT_EQ(f.size(), m->data.size()) << name;
    for (std::size_t i = 0; i < d.size(); ++i) {
      EXPECT_EQ(std::memcmp(&d[i], &m->data[i], sizeof(double)), 0) << name << "[" << i << "]";
      const float nearest = static_cast<float>(m->data[i]);
      EXPECT_EQ(std::memcmp(&f[i], &nearest, sizeof(float)), 0) << name << "[" << i << "]";
    }
  }
}

TEST(FaultTolerantHeader, TheBlockRoundTripsThroughDesignJsonBitForBit) {
  const codegen::Design& d = ftc_design();
  const std::string text = codegen::write_design_json(d);
  const codegen::Design back = codegen::read_design_json(text, "design.json");
  ASSERT_TRUE(back.rotor_observer.has_value());
  EXPECT_EQ(codegen::write_design_json(back), text);
  for (const auto& [a, b] : {std::pair{&d.rotor_observer->A, &back.rotor_observer->A},
                             std::pair{&d.rotor_observer->B, &back.rotor_observer->B},
                             std::pair{&d.rotor_observer->C, &back.rotor_observer->C},
                             std::pair{&d.rotor_observer->E, &back.rotor_observer->E},
                             std::pair{&d.rotor_observer->L, &back.rotor_observer->L},
                             std::pair{&d.rotor_observer->GammaF, &back.rotor_observer->GammaF}}) {
    ASSERT_EQ(a->data.size(), b->data.size());
    EXPECT_EQ(std::memcmp(a->data.data(), b->data.data(), a->data.size() * sizeof(double)), 0);
  }
  EXPECT_EQ(back.rotor_observer->sigma, d.rotor_observer->sigma);
  EXPECT_EQ(back.rotor_observer->law, d.rotor_observer->law);
  EXPECT_EQ(back.rotor_observer->decay_rate, d.rotor_observer->decay_rate);
  EXPECT_EQ(back.rotor_observer->spectral_radius, d.rotor_observer->spectral_radius);
  const Json j = Json::parse(text);
  EXPECT_EQ(j["format_version"], codegen::kDesignFormatVersion);
  EXPECT_EQ(j["rotor_observer"]["A"].size(), 8u);
  EXPECT_EQ(j["rotor_observer"]["GammaF"][0].size(), 8u);
  // The per-channel Gammas and their selection come back as written, and GammaF's rows are
  // those Gammas times F (rows of F = E^T P have the scale of P, normalised to 1 on E^T P E).
  ASSERT_EQ(back.rotor_observer->Gamma.size(), 4u);
  EXPECT_EQ(back.rotor_observer->Gamma, d.rotor_observer->Gamma);
  EXPECT_EQ(back.rotor_observer->selection, d.rotor_observer->selection);
  EXPECT_EQ(j["rotor_observer"]["selection"]["channels"].size(), 4u);
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_EQ(j["rotor_observer"]["selection"]["channels"][i]["gamma"], j["rotor_observer"]["Gamma"][i]);
}

// The field named when the design text with `edit` applied is rejected ("" if accepted).
std::string ftc_rejected_field(const std::function<void(Json&)>& edit) {
  Json j = Json::parse(codegen::write_design_json(ftc_design()));
  edit(j["rotor_observer"]);
  try {
    codegen::read_design_json(j.dump(2), "design.json");
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), "design.json");
    return e.field();
  }
  return "";
}

TEST(FaultTolerantHeader, BadBlocksAreRejectedNamingTheField) {
  struct Row {
    const char* why;
    std::function<void(Json&)> edit;
    const char* field;
  };
  const Row rows[] = {
      {"missing L", [](Json& b) { b.erase("L"); }, "rotor_observer.L"},
      {"missing certificate", [](Json& b) { b.erase("certificate"); }, "rotor_observer.certificate"},
      {"missing decay rate", [](Json& b) { b["certificate"].erase("decay_rate"); },
       "rotor_observer.certificate.decay_rate"},
      {"unknown key", [](Json& b) { b["gamma"] = 1.0; }, "rotor_observer.gamma"},
      {"missing Gamma", [](Json& b) { b.erase("Gamma"); }, "rotor_observer.Gamma"},
      {"Gamma a number", [](Json& b) { b["Gamma"] = 1.0; }, "rotor_observer.Gamma"},
      {"Gamma with 3 channels", [](Json& b) { b["Gamma"].erase(3); }, "rotor_observer.Gamma"},
      {"Gamma not positive", [](Json& b) { b["Gamma"][2] = 0.0; }, "rotor_observer.Gamma[2]"},
      {"selection of another Gamma", [](Json& b) { b["selection"]["channels"][1]["gamma"] = 1.0; },
       "rotor_observer.selection.channels[1].gamma"},
      {"selection with 3 channels", [](Json& b) { b["selection"]["channels"].erase(3); },
       "rotor_observer.selection.channels"},
      {"selection unknown key", [](Json& b) { b["selection"]["cost"] = 1.0; }, "rotor_observer.selection.cost"},
      {"selection channel unknown key", [](Json& b) { b["selection"]["channels"][0]["alpha"] = 1.0; },
       "rotor_observer.selection.channels[0].alpha"},
      {"selection error negative", [](Json& b) { b["selection"]["channels"][3]["noisy_rms_error"] = -1.0; },
       "rotor_observer.selection.channels[3].noisy_rms_error"},
      {"selection noise of 6 outputs", [](Json& b) { b["selection"]["measurement_noise"].erase(0); },
       "rotor_observer.selection.measurement_noise"},
      {"A with 7 rows", [](Json& b) { b["A"].erase(b["A"].size() - 1); }, "rotor_observer.A"},
      {"B with 5 columns",
       [](Json& b) {
         for (auto& row : b["B"]) row.push_back(0.0);
       },
       "rotor_observer.B"},
      {"ragged GammaF", [](Json& b) { b["GammaF"][2].erase(0); }, "rotor_observer.GammaF[2]"},
      {"NaN (JSON null) in L", [](Json& b) { b["L"][3][4] = nullptr; }, "rotor_observer.L[3][4]"},
      {"NaN as text in E", [](Json& b) { b["E"][1][0] = "NaN"; }, "rotor_observer.E[1][0]"},
      {"law unknown", [](Json& b) { b["law"] = "slow"; }, "rotor_observer.law"},
      {"sigma zero", [](Json& b) { b["sigma"] = 0.0; }, "rotor_observer.sigma"},
      {"other sample period", [](Json& b) { b["sample_period"] = 0.002; }, "rotor_observer.sample_period"},
      {"unstable sampled map", [](Json& b) { b["certificate"]["spectral_radius"] = 1.0; },
       "rotor_observer.certificate.spectral_radius"},
  };
  for (const Row& r : rows) EXPECT_EQ(ftc_rejected_field(r.edit), r.field) << r.why;
  EXPECT_EQ(ftc_rejected_field([](Json&) {}), "");
  // The selection record is optional (a block made elsewhere need not carry it).
  EXPECT_EQ(ftc_rejected_field([](Json& b) { b.erase("selection"); }), "");
}

TEST(FaultTolerantHeader, TheGeneratorChecksTheBlockAndWritesNothingOnBadInput) {
  // A Design made in code (not read from a file) with a bad block: render_header refuses it
  // before rendering, naming the field, and generated_files gives nothing to write.
  auto field_of = [](const codegen::Design& d) {
    try {
      (void)codegen::generated_files(d, "made.json", true);
    } catch (const InputError& e) {
      return e.field();
    }
    return std::string();
  };
  codegen::Design nan = ftc_design();
  nan.rotor_observer->L.data[9] = std::nan("");
  EXPECT_EQ(field_of(nan), "rotor_observer.L[1][1]");
  codegen::Design small = ftc_design();
  small.rotor_observer->GammaF.rows = 3;
  small.rotor_observer->GammaF.data.resize(24);
  EXPECT_EQ(field_of(small), "rotor_observer.GammaF");
  codegen::Design inf = ftc_design();
  inf.rotor_observer->sigma = HUGE_VAL;
  EXPECT_EQ(field_of(inf), "rotor_observer.sigma");
  codegen::Design tiny = ftc_design();
  tiny.codegen.scalar = "float";
  tiny.rotor_observer->A.data[1] = 1e-60;  // not a float
  EXPECT_EQ(field_of(tiny), "rotor_observer.A[0][1]");
  EXPECT_EQ(field_of(ftc_design()), "");
}

}  // namespace
}  // namespace rotorforge::testing
