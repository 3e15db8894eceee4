#include "design/tuning/ipopt_refinement.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>
#include <algorithm>
#include <exception>

#include "design/tuning/finite_differences.hpp"
#include "design/tuning/ipopt_status.hpp"

namespace rotorforge::tuning {

namespace {

using Ipopt::Index;
using Ipopt::Number;

// The TNLP of the refinement. Function values and derivatives are cached by point: Ipopt
// asks for f, g and their derivatives at the same x in separate calls.
class RefinementProblem : public Ipopt::TNLP {
 public:
  RefinementProblem(const Evaluator& ev, const DecisionSpace& space, std::vector<double> x0,
                    const RefinementSettings& s, const std::function<void(int, double)>& on_iteration)
      : ev_(ev), x0_(std::move(x0)), lb_(space.lower()), ub_(space.upper()), s_(s), on_iteration_(on_iteration) {
    scenarios_ = static_cast<Index>(ev.scenario_count());
    m_ = s.peak_rotor_speed_limit > 0 ? 2 * scenarios_ : scenarios_;
  }

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag, IndexStyleEnum& style) override {
    n = static_cast<Index>(x0_.size());
    m = m_;
    nnz_jac_g = n * m;  // dense: every gain moves every run
    nnz_h_lag = 0;      // limited-memory Hessian
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index n, Number* x_l, Number* x_u, Index m, Number* g_l, Number* g_u) override {
    for (Index i = 0; i < n; ++i) {
      x_l[i] = lb_[static_cast<std::size_t>(i)];
      x_u[i] = ub_[static_cast<std::size_t>(i)];
    }
    // Constraints as ratios to their limits, so both kinds are of order one.
    for (Index j = 0; j < m; ++j) {
      g_l[j] = -2e19;  // beyond nlp_lower_bound_inf: no lower bound
      g_u[j] = 1.0;
    }
    return true;
  }

  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = x0_[static_cast<std::size_t>(i)];
    return true;
  }

  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    return guarded([&] { f = point(n, x).cost; });
  }

  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    return guarded([&] { constraints(point(n, x), g, m); });
  }

  bool eval_grad_f(Index n, const Number* x, bool, Number* grad) override {
    return guarded([&] {
      const Derivatives& d = derivatives(n, x);
      std::copy(d.grad_f.begin(), d.grad_f.end(), grad);
    });
  }

  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* rows, Index* cols, Number* values) override {
    if (!values) {
      for (Index j = 0, k = 0; j < m; ++j)
        for (Index i = 0; i < n; ++i, ++k) {
          rows[k] = j;
          cols[k] = i;
        }
      return true;
    }
    return guarded([&] {
      const Derivatives& d = derivatives(n, x);
      std::copy(d.jac_g.begin(), d.jac_g.end(), values);
    });
  }

  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    final_x_.assign(x, x + n);
    for (std::size_t i = 0; i < final_x_.size(); ++i) final_x_[i] = std::clamp(final_x_[i], lb_[i], ub_[i]);
    final_cost_ = obj;
  }

  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj, Number, Number, Number, Number, Number,
                             Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    if (on_iteration_ && iter > 0) on_iteration_(iter, obj);
    return true;
  }

  const std::vector<double>& final_x() const { return final_x_; }
  double final_cost() const { return final_cost_; }
  int iterations() const { return iterations_; }
  long point_evaluations() const { return points_; }
  long gradient_evaluations() const { return gradients_; }
  const std::exception_ptr& error() const { return error_; }

 private:
  struct Derivatives {
    std::vector<double> x, grad_f, jac_g;  // jac_g row-major, m x n
  };

  // Runs f; an exception (a failed simulation) is kept for the caller and Ipopt is told the
  // evaluation failed, instead of unwinding through Ipopt.
  template <class F>
  bool guarded(F&& f) {
    try {
      f();
      return true;
    } catch (...) {
      if (!error_) error_ = std::current_exception();
      return false;
    }
  }

  std::vector<double> clamped(Index n, const Number* x) const {
    std::vector<double> v(x, x + n);
    // Ipopt may relax the bounds by a hair; the simulations see the box.
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::clamp(v[i], lb_[i], ub_[i]);
    return v;
  }

  const PointResult& point(Index n, const Number* x) {
    std::vector<double> v = clamped(n, x);
    if (!have_point_ || v != point_x_) {
      point_ = ev_.evaluate(v);
      point_x_ = std::move(v);
      have_point_ = true;
      ++points_;
    }
    return point_;
  }

  void constraints(const PointResult& r, Number* g, Index m) const {
    for (Index s = 0; s < scenarios_; ++s) {
      const ScenarioCost& c = r.scenarios[static_cast<std::size_t>(s)];
      g[s] = c.max_tilt / s_.peak_tilt_limit;
      if (m > scenarios_) g[scenarios_ + s] = c.max_rotor_speed / s_.peak_rotor_speed_limit;
    }
  }

  const Derivatives& derivatives(Index n, const Number* x) {
    std::vector<double> v = clamped(n, x);
    if (have_derivatives_ && v == derivatives_.x) return derivatives_;
    const PointResult& center = point(n, x);
    std::vector<double> center_g(static_cast<std::size_t>(m_));
    constraints(center, center_g.data(), m_);

    const Probes probes = make_probes(v, lb_, ub_, kDifferenceStep);
    const std::vector<PointResult> results = ev_.evaluate_batch(probes.points);
    ++gradients_;
    std::vector<double> f(results.size());
    for (std::size_t k = 0; k < results.size(); ++k) f[k] = results[k].cost;
    derivatives_.grad_f = difference_quotients(probes, f, center.cost);

    derivatives_.jac_g.assign(static_cast<std::size_t>(m_) * v.size(), 0.0);
    std::vector<double> gk(static_cast<std::size_t>(m_));
    std::vector<std::vector<double>> g_of_probe(results.size());
    for (std::size_t k = 0; k < results.size(); ++k) {
      constraints(results[k], gk.data(), m_);
      g_of_probe[k] = gk;
    }
    for (Index j = 0; j < m_; ++j) {
      std::vector<double> gj(results.size());
      for (std::size_t k = 0; k < results.size(); ++k) gj[k] = g_of_probe[k][static_cast<std::size_t>(j)];
      const std::vector<double> row = difference_quotients(probes, gj, center_g[static_cast<std::size_t>(j)]);
      std::copy(row.begin(), row.end(), derivatives_.jac_g.begin() + static_cast<long>(j) * n);
    }
    derivatives_.x = std::move(v);
    have_derivatives_ = true;
    return derivatives_;
  }

  const Evaluator& ev_;
  std::vector<double> x0_, lb_, ub_;
  RefinementSettings s_;
  const std::function<void(int, double)>& on_iteration_;
  Index scenarios_ = 0, m_ = 0;
  PointResult point_;
  std::vector<double> point_x_;
  bool have_point_ = false, have_derivatives_ = false;
  Derivatives derivatives_;
  std::vector<double> final_x_;
  double final_cost_ = 0;
  int iterations_ = 0;
  long points_ = 0, gradients_ = 0;
  std::exception_ptr error_;
};

}  // namespace

RefinementReport refine_with_ipopt(const Evaluator& smoothed, const DecisionSpace& space,
                                   const std::vector<double>& x0, const RefinementSettings& settings,
                                   const std::function<void(int, double)>& on_iteration) {
  Ipopt::SmartPtr<RefinementProblem> problem = new RefinementProblem(smoothed, space, x0, settings, on_iteration);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("sb", "yes");
  app->Options()->SetIntegerValue("max_iter", settings.iterations);
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");

  RefinementReport report;
  report.start_cost = smoothed.evaluate(x0).cost;
  Ipopt::ApplicationReturnStatus status = app->Initialize("");  // "": no ipopt.opt file is read
  if (status == Ipopt::Solve_Succeeded) status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(problem)));
  if (problem->error()) std::rethrow_exception(problem->error());
  report.status = ipopt_status_name(status);
  report.iterations = problem->iterations();
  report.point_evaluations = problem->point_evaluations();
  report.gradient_evaluations = problem->gradient_evaluations();
  report.x = problem->final_x().empty() ? x0 : problem->final_x();
  report.final_cost = problem->final_x().empty() ? report.start_cost : problem->final_cost();
  return report;
}

}  // namespace rotorforge::tuning
