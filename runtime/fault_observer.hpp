// The adaptive fault-estimation observer of Section IV, discrete-time, fixed sizes, no heap.
//
// Observer (46):  dx^/dt = A x^ + B u + E f^ - L e_y,   e_y = C x^ - y   (47)
// Fault laws:     adaptive (49):  df^/dt = -Gamma F e_y            (constant faults)
//                 fast (PI):      df^/dt = -Gamma F (de_y/dt + sigma e_y)
// The fast law (Zhang, Jiang, Cocquempot, IJCAS 6(3), 2008) is run in its integrated form
//     f^(t) = phi(t) - Gamma F e_y(t),   dphi/dt = -sigma Gamma F e_y,
// which needs no derivative of the measurement. Both laws are therefore
//     f^ = phi - Kp e_y,  dphi/dt = -Ki e_y,
// with (Kp, Ki) = (0, Gamma F) for (49) and (Gamma F, sigma Gamma F) for the fast law, and the
// observer is one linear system in z = [x^; phi] driven by w = [u; y]:
//     dz/dt = Ac z + Bc w,  Ac = [[A - L' C, E], [-Ki C, 0]],  Bc = [[B, L'], [0, Ki]],
//     L' = L + E Kp.
//
// Discretisation (exact): over each sample period h the input u is held (it is held by
// whoever applies it) and the measurement y is extrapolated linearly from its last two
// samples, y(t_k + s) = y_k + s (y_k - y_k-1) / h (a predictive first-order hold). Holding y
// instead would make the observer see the measurement h/2 late on average, which biases the
// fast law's direct term Gamma F e_y by about Gamma F (dy/dt) h / 2 whenever y moves (0.7 % of
// the fault during the take-off climb at 1 kHz). For these inputs the ODE's solution over one
// period is, exactly (variation of constants),
//     z+ = z + D z + G w + H dy,   dy = y_k - y_k-1,
//     D = exp(h Ac) - I = hAc phi1(hAc),   G = phi1(hAc) h Bc,   H = phi2(hAc) h Bc_y,
// with phi1(X) = sum_i X^i / (i+1)!, phi2(X) = sum_i X^i / (i+2)! and Bc_y the y columns of Bc.
// configure() evaluates them once, in double whatever T is, by scaling and squaring: the
// series at X / 2^s (||X / 2^s|| <= 1/8, 13 terms, truncation below 1e-22) and s doublings
//     D(2X) = 2 D + D^2,  phi1(2X) = phi1 + D phi1 / 2,  phi2(2X) = (2 phi2 + phi1 + D phi2) / 4
// (from exp(2X) = exp(X)^2). The discrete error dynamics that run are then those of the
// continuous design sampled exactly, e+ = exp(h Ac) e for a constant fault, whatever h: the
// design tool certifies that map (spectral radius < 1 and a discrete Lyapunov matrix), not
// only its continuous limit. D (rather than I + D) is stored so that in float the small
// per-step increment is not rounded against the state. An update is one
// (N+R) x (N+R+M+2P) product.
//
// Time convention: update(y_k, u_k) takes the measurement at t_k; afterwards
// state_estimate() and fault_estimate() are x^(t_k) and f^(t_k), and the internal state has
// advanced to t_{k+1}.
//
// Bad samples never latch the observer. A sample with a non-finite entry,
// or one beyond sample_limit() in magnitude, is ignored: the estimates hold, the next slope
// starts afresh, and status() has kObserverSampleRejected. When an update leaves the internal
// state non-finite or beyond state_limit(), or the fault estimate beyond fault_limit(), the
// observer restarts by itself from x^ = 0, f^ = 0 at the next sample and status() has
// kObserverRestarted; the fault estimate it reports is always finite and within
// fault_limit(). The limits (default kDefaultLimit = 1e6 in the model's units, far above a
// vehicle's altitude, speed or thrust fault and far below float overflow of the products)
// are set with set_limits().
#ifndef ROTORFORGE_RUNTIME_FAULT_OBSERVER_HPP
#define ROTORFORGE_RUNTIME_FAULT_OBSERVER_HPP

#include <cmath>
#include <cstdint>

namespace rotorforge {

enum class FaultLaw : std::uint8_t { kAdaptive = 0, kFast = 1 };

// Bits of FaultObserver::status(), about the last update().
enum FaultObserverStatus : std::uint32_t {
  kObserverOk = 0u,
  // The sample had a non-finite entry or one beyond sample_limit(): it was ignored.
  kObserverSampleRejected = 1u << 0,
  // The state left state_limit() or the fault estimate fault_limit() (or became non-finite):
  // the observer restarted from x^ = 0, f^ = 0.
  kObserverRestarted = 1u << 1
};

template <class T, int N, int M, int P, int R>
class FaultObserver {
  static_assert(N > 0 && M > 0 && P > 0 && R > 0,
                "FaultObserver: every dimension must be positive");

 public:
  static constexpr int kStates = N;
  static constexpr int kInputs = M;
  static constexpr int kOutputs = P;
  static constexpr int kFaults = R;
  static constexpr double kDefaultLimit = 1e6;

  FaultObserver() noexcept { clear_all(); }

  // Row-major arrays: a[N*N], b[N*M], c[P*N], e[N*R], l[N*P], gamma_f[R*P] (= Gamma F).
  // sigma: the fast law's integral weight (unused by the adaptive law); dt: sample period [s].
  // Returns false, and leaves the observer unconfigured, for dt <= 0, a non-finite entry, the
  // fast law with sigma <= 0, or a discretisation that is not finite in T. The limits are
  // kept.
  bool configure(const T* a, const T* b, const T* c, const T* e, const T* l, const T* gamma_f,
                 T sigma, T dt, FaultLaw law) noexcept {
    clear_all();
    if (!(dt > T(0)) || !std::isfinite(dt) || !std::isfinite(sigma)) return false;
    if (law == FaultLaw::kFast && !(sigma > T(0))) return false;
    if (!all_finite(a, N * N) || !all_finite(b, N * M) || !all_finite(c, P * N) ||
        !all_finite(e, N * R) || !all_finite(l, N * P) || !all_finite(gamma_f, R * P))
      return false;

    const double h = static_cast<double>(dt);
    const double ki_scale = law == FaultLaw::kFast ? static_cast<double>(sigma) : 1.0;
    double kp[R][P];
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < P; ++j) {
        kp[i][j] = law == FaultLaw::kFast ? static_cast<double>(gamma_f[i * P + j]) : 0.0;
        kp_[i][j] = static_cast<T>(kp[i][j]);
      }
    for (int i = 0; i < P; ++i)
      for (int j = 0; j < N; ++j) c_[i][j] = c[i * N + j];

    // L' = L + E Kp.
    double lp[N][P];
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < P; ++j) {
        double s = static_cast<double>(l[i * P + j]);
        for (int k = 0; k < R; ++k) s += static_cast<double>(e[i * R + k]) * kp[k][j];
        lp[i][j] = s;
      }
    // h Ac and h Bc as in the header comment.
    Square ha{};
    double hb[K][W] = {};
    for (int i = 0; i < N; ++i) {
      for (int j = 0; j < N; ++j) {
        double s = static_cast<double>(a[i * N + j]);
        for (int k = 0; k < P; ++k) s -= lp[i][k] * static_cast<double>(c[k * N + j]);
        ha.v[i][j] = h * s;
      }
      for (int j = 0; j < R; ++j) ha.v[i][N + j] = h * static_cast<double>(e[i * R + j]);
      for (int j = 0; j < M; ++j) hb[i][j] = h * static_cast<double>(b[i * M + j]);
      for (int j = 0; j < P; ++j) hb[i][M + j] = h * lp[i][j];
    }
    for (int i = 0; i < R; ++i) {
      for (int j = 0; j < N; ++j) {
        double s = 0.0;
        for (int k = 0; k < P; ++k)
          s += ki_scale * static_cast<double>(gamma_f[i * P + k]) * static_cast<double>(c[k * N + j]);
        ha.v[N + i][j] = -h * s;
      }
      for (int j = 0; j < P; ++j) hb[N + i][M + j] = h * ki_scale * static_cast<double>(gamma_f[i * P + j]);
    }
    Square d{}, phi1{}, phi2{};
    if (!exponential_maps(ha, d, phi1, phi2)) return false;
    for (int i = 0; i < K; ++i) {
      for (int j = 0; j < K; ++j) d_[i][j] = static_cast<T>(d.v[i][j]);
      for (int j = 0; j < W; ++j) {
        double s = 0.0;
        for (int k = 0; k < K; ++k) s += phi1.v[i][k] * hb[k][j];
        g_[i][j] = static_cast<T>(s);
      }
      for (int j = 0; j < P; ++j) {
        double s = 0.0;
        for (int k = 0; k < K; ++k) s += phi2.v[i][k] * hb[k][M + j];
        h_[i][j] = static_cast<T>(s);
      }
    }
    if (!all_finite(&d_[0][0], K * K) || !all_finite(&g_[0][0], K * W) || !all_finite(&h_[0][0], K * P)) {
      clear_all();
      return false;
    }
    dt_ = dt;
    configured_ = true;
    reset();
    return true;
  }

  // Bounds of the plausibility checks (see the header comment); each must be > 0 and finite,
  // else the call changes nothing and returns false.
  bool set_limits(T sample_limit, T state_limit, T fault_limit) noexcept {
    if (!positive_finite(sample_limit) || !positive_finite(state_limit) || !positive_finite(fault_limit))
      return false;
    sample_limit_ = sample_limit;
    state_limit_ = state_limit;
    fault_limit_ = fault_limit;
    return true;
  }

  // Estimates x^ = 0, f^ = 0.
  void reset() noexcept {
    for (int i = 0; i < K; ++i) z_[i] = T(0);
    for (int i = 0; i < R; ++i) f_init_[i] = T(0);
    finish_reset();
  }

  // Estimates x^ = x0 (N entries), f^ = f0 (R entries) at the next update.
  void reset(const T* x0, const T* f0) noexcept {
    for (int i = 0; i < N; ++i) z_[i] = x0[i];
    for (int i = 0; i < R; ++i) f_init_[i] = f0[i];
    finish_reset();
  }

  // y: P measurements at t_k; u: M inputs applied over [t_k, t_k+1).
  void update(const T* y, const T* u) noexcept {
    status_ = kObserverOk;
    if (!configured_) return;
    if (!within(y, P, sample_limit_) || !within(u, M, sample_limit_)) {
      status_ = kObserverSampleRejected;
      have_previous_y_ = false;  // the next slope must not span the ignored sample
      return;
    }
    T ey[P];
    for (int i = 0; i < P; ++i) {
      T s = -y[i];
      for (int j = 0; j < N; ++j) s += c_[i][j] * z_[j];
      ey[i] = s;
    }
    if (first_) {
      // f^(t_0) = f0: phi_0 = f0 + Kp e_y(t_0), the f^(0) of the integrated fast law.
      for (int i = 0; i < R; ++i) {
        T s = f_init_[i];
        for (int j = 0; j < P; ++j) s += kp_[i][j] * ey[j];
        z_[N + i] = s;
      }
      first_ = false;
    }
    T f[R];
    bool plausible = true;
    for (int i = 0; i < R; ++i) {
      T s = z_[N + i];
      for (int j = 0; j < P; ++j) s -= kp_[i][j] * ey[j];
      f[i] = s;
      plausible = plausible && std::fabs(s) <= fault_limit_;  // false for NaN as well
    }
    if (!plausible) {
      restart();
      return;
    }
    for (int i = 0; i < N; ++i) x_out_[i] = z_[i];
    for (int i = 0; i < R; ++i) f_out_[i] = f[i];
    T w[W];
    for (int i = 0; i < M; ++i) w[i] = u[i];
    for (int i = 0; i < P; ++i) w[M + i] = y[i];
    T dy[P];
    for (int i = 0; i < P; ++i) {
      dy[i] = have_previous_y_ ? y[i] - y_prev_[i] : T(0);  // no slope before two samples
      y_prev_[i] = y[i];
    }
    have_previous_y_ = true;
    T dz[K];
    for (int i = 0; i < K; ++i) {
      T s = T(0);
      for (int j = 0; j < K; ++j) s += d_[i][j] * z_[j];
      for (int j = 0; j < W; ++j) s += g_[i][j] * w[j];
      for (int j = 0; j < P; ++j) s += h_[i][j] * dy[j];
      dz[i] = s;
    }
    for (int i = 0; i < K; ++i) z_[i] += dz[i];
    if (!within(z_, K, state_limit_)) restart();
  }

  const T* fault_estimate() const noexcept { return f_out_; }
  const T* state_estimate() const noexcept { return x_out_; }
  bool configured() const noexcept { return configured_; }
  T sample_period() const noexcept { return dt_; }
  // FaultObserverStatus bits of the last update().
  std::uint32_t status() const noexcept { return status_; }
  // Restarts since configure() (kObserverRestarted).
  std::uint32_t restarts() const noexcept { return restarts_; }
  T sample_limit() const noexcept { return sample_limit_; }
  T state_limit() const noexcept { return state_limit_; }
  T fault_limit() const noexcept { return fault_limit_; }

 private:
  static constexpr int K = N + R;  // z = [x^; phi]
  static constexpr int W = M + P;  // w = [u; y]

  struct Square {
    double v[K][K];
  };

  static bool all_finite(const T* v, int n) noexcept {
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(v[i])) return false;
    return true;
  }

  static bool positive_finite(T v) noexcept { return v > T(0) && std::isfinite(v); }

  // Every entry finite and |v_i| <= limit (false for NaN, whose comparisons fail).
  static bool within(const T* v, int n, T limit) noexcept {
    for (int i = 0; i < n; ++i)
      if (!(std::fabs(v[i]) <= limit)) return false;
    return true;
  }

  static void multiply(const Square& x, const Square& y, Square& out) noexcept {
    for (int i = 0; i < K; ++i)
      for (int j = 0; j < K; ++j) {
        double s = 0.0;
        for (int k = 0; k < K; ++k) s += x.v[i][k] * y.v[k][j];
        out.v[i][j] = s;
      }
  }

  // D = exp(X) - I, phi1(X), phi2(X) by scaling and squaring (header comment). False when X
  // is not finite or too large to scale (||X|| beyond 2^60: h |lambda| of that size is no
  // sampled observer).
  static bool exponential_maps(const Square& x, Square& d, Square& phi1, Square& phi2) noexcept {
    double norm = 0.0;  // infinity norm
    for (int i = 0; i < K; ++i) {
      double row = 0.0;
      for (int j = 0; j < K; ++j) row += std::fabs(x.v[i][j]);
      if (!(row <= 1e300)) return false;
      norm = row > norm ? row : norm;
    }
    int squarings = 0;
    double scale = 1.0;
    while (norm * scale > 0.125) {
      scale *= 0.5;
      if (++squarings > 60) return false;
    }
    Square xs{};
    for (int i = 0; i < K; ++i)
      for (int j = 0; j < K; ++j) xs.v[i][j] = x.v[i][j] * scale;
    // phi2 = sum_{i=0..12} X^i / (i+2)! by Horner: acc <- (I + X acc) / (t+2) for
    // t = 12, ..., 0 gives 1/2 I + X/3! + X^2/4! + ...; then phi1 = I + X phi2, D = X phi1.
    constexpr int kTerms = 13;
    Square acc{}, tmp{};
    for (int term = kTerms - 1; term >= 0; --term) {
      multiply(xs, acc, tmp);
      const double c = 1.0 / static_cast<double>(term + 2);
      for (int i = 0; i < K; ++i)
        for (int j = 0; j < K; ++j) acc.v[i][j] = c * ((i == j ? 1.0 : 0.0) + tmp.v[i][j]);
    }
    phi2 = acc;
    multiply(xs, phi2, tmp);
    for (int i = 0; i < K; ++i)
      for (int j = 0; j < K; ++j) phi1.v[i][j] = (i == j ? 1.0 : 0.0) + tmp.v[i][j];
    multiply(xs, phi1, d);
    for (int s = 0; s < squarings; ++s) {
      // phi2(2X) = (2 phi2 + phi1 + D phi2) / 4, phi1(2X) = phi1 + D phi1 / 2, D(2X) = 2 D + D^2.
      multiply(d, phi2, tmp);
      for (int i = 0; i < K; ++i)
        for (int j = 0; j < K; ++j) phi2.v[i][j] = 0.25 * (2.0 * phi2.v[i][j] + phi1.v[i][j] + tmp.v[i][j]);
      multiply(d, phi1, tmp);
      for (int i = 0; i < K; ++i)
        for (int j = 0; j < K; ++j) phi1.v[i][j] += 0.5 * tmp.v[i][j];
      multiply(d, d, tmp);
      for (int i = 0; i < K; ++i)
        for (int j = 0; j < K; ++j) d.v[i][j] = 2.0 * d.v[i][j] + tmp.v[i][j];
    }
    return true;
  }

  void restart() noexcept {
    reset();
    status_ |= kObserverRestarted;
    ++restarts_;
  }

  void finish_reset() noexcept {
    for (int i = N; i < K; ++i) z_[i] = f_init_[i - N];
    for (int i = 0; i < N; ++i) x_out_[i] = z_[i];
    for (int i = 0; i < R; ++i) f_out_[i] = f_init_[i];
    for (int i = 0; i < P; ++i) y_prev_[i] = T(0);
    have_previous_y_ = false;
    first_ = true;
  }

  void clear_all() noexcept {
    for (int i = 0; i < K; ++i) {
      for (int j = 0; j < K; ++j) d_[i][j] = T(0);
      for (int j = 0; j < W; ++j) g_[i][j] = T(0);
      z_[i] = T(0);
    }
    for (int i = 0; i < K; ++i)
      for (int j = 0; j < P; ++j) h_[i][j] = T(0);
    for (int i = 0; i < P; ++i) {
      for (int j = 0; j < N; ++j) c_[i][j] = T(0);
      y_prev_[i] = T(0);
    }
    for (int i = 0; i < R; ++i) {
      for (int j = 0; j < P; ++j) kp_[i][j] = T(0);
      f_init_[i] = T(0);
      f_out_[i] = T(0);
    }
    for (int i = 0; i < N; ++i) x_out_[i] = T(0);
    dt_ = T(0);
    configured_ = false;
    have_previous_y_ = false;
    first_ = true;
    status_ = kObserverOk;
    restarts_ = 0;
  }

  T d_[K][K];  // D = exp(h Ac) - I
  T g_[K][W];  // G: the map of the held input and the sample y_k
  T h_[K][P];  // H: the map of the measurement's change y_k - y_k-1
  T c_[P][N];
  T kp_[R][P];   // proportional gain of the fault law (0 for (49))
  T z_[K];       // [x^; phi] at the next sample time
  T f_init_[R];  // f^ requested at the first update after reset
  T y_prev_[P];  // y_k-1
  T x_out_[N];
  T f_out_[R];
  T dt_;
  T sample_limit_ = static_cast<T>(kDefaultLimit);
  T state_limit_ = static_cast<T>(kDefaultLimit);
  T fault_limit_ = static_cast<T>(kDefaultLimit);
  std::uint32_t status_;
  std::uint32_t restarts_;
  bool configured_;
  bool have_previous_y_;
  bool first_;
};

template <class T, int N, int M, int P, int R>
constexpr double FaultObserver<T, N, M, P, R>::kDefaultLimit;

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_FAULT_OBSERVER_HPP
