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
// Discretisation: over each sample period h the input u is held (it is held by whoever applies
// it) and the measurement y is extrapolated linearly from its last two samples,
// y(t_k + s) = y_k + s (y_k - y_k-1) / h (a predictive first-order hold). Holding y instead
// would make the observer see the measurement h/2 late on average, which biases the fast
// law's direct term Gamma F e_y by about Gamma F (dy/dt) h / 2 whenever y moves (0.7 % of the
// fault during the take-off climb at 1 kHz). The ODE is integrated with one classical
// Runge-Kutta (RK4) step. For a linear system with polynomial inputs that step is a fixed
// linear map, the 4th-order Taylor polynomial of the exact map, precomputed by configure():
//     z+ = z + D z + G w + H dy,   dy = y_k - y_k-1,
//     D = sum_{i=1..4} (h Ac)^i / i!,   G = sum_{i=0..3} (h Ac)^i / (i+1)! h Bc,
//     H = sum_{i=0..2} (h Ac)^i / (i+2)! h Bc_y   (Bc_y: the y columns of Bc),
// so each update costs one (N+R) x (N+R+M+2P) product. It is stable when every h lambda(Ac)
// lies in RK4's stability region (down to -2.78 on the real axis): the take-off designs have
// |lambda| < 20 rad/s, so |h lambda| < 0.02 at h = 1 ms. D (rather than I + D) is stored so
// that in float the small per-step increment is not rounded against the state.
//
// Time convention: update(y_k, u_k) takes the measurement at t_k; afterwards
// state_estimate() and fault_estimate() are x^(t_k) and f^(t_k), and the internal state has
// advanced to t_{k+1}. A non-finite y or u is ignored (the estimates hold).
#ifndef ROTORFORGE_RUNTIME_FAULT_OBSERVER_HPP
#define ROTORFORGE_RUNTIME_FAULT_OBSERVER_HPP

#include <cmath>
#include <cstdint>

namespace rotorforge {

enum class FaultLaw : std::uint8_t { kAdaptive = 0, kFast = 1 };

template <class T, int N, int M, int P, int R>
class FaultObserver {
  static_assert(N > 0 && M > 0 && P > 0 && R > 0,
                "FaultObserver: every dimension must be positive");

 public:
  static constexpr int kStates = N;
  static constexpr int kInputs = M;
  static constexpr int kOutputs = P;
  static constexpr int kFaults = R;

  FaultObserver() noexcept { clear_all(); }

  // Row-major arrays: a[N*N], b[N*M], c[P*N], e[N*R], l[N*P], gamma_f[R*P] (= Gamma F).
  // sigma: the fast law's integral weight (unused by the adaptive law); dt: sample period [s].
  // Returns false, and leaves the observer unconfigured, for dt <= 0, a non-finite entry, or
  // the fast law with sigma <= 0.
  bool configure(const T* a, const T* b, const T* c, const T* e, const T* l, const T* gamma_f,
                 T sigma, T dt, FaultLaw law) noexcept {
    clear_all();
    if (!(dt > T(0)) || !std::isfinite(dt) || !std::isfinite(sigma)) return false;
    if (law == FaultLaw::kFast && !(sigma > T(0))) return false;
    if (!all_finite(a, N * N) || !all_finite(b, N * M) || !all_finite(c, P * N) ||
        !all_finite(e, N * R) || !all_finite(l, N * P) || !all_finite(gamma_f, R * P))
      return false;

    const T ki_scale = law == FaultLaw::kFast ? sigma : T(1);
    for (int i = 0; i < R; ++i)
      for (int j = 0; j < P; ++j) kp_[i][j] = law == FaultLaw::kFast ? gamma_f[i * P + j] : T(0);
    for (int i = 0; i < P; ++i)
      for (int j = 0; j < N; ++j) c_[i][j] = c[i * N + j];

    // L' = L + E Kp.
    T lp[N][P];
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < P; ++j) {
        T s = l[i * P + j];
        for (int k = 0; k < R; ++k) s += e[i * R + k] * kp_[k][j];
        lp[i][j] = s;
      }
    // Ac and Bc as in the header comment, each scaled by h.
    T ha[K][K] = {};
    T hb[K][W] = {};
    for (int i = 0; i < N; ++i) {
      for (int j = 0; j < N; ++j) {
        T s = a[i * N + j];
        for (int k = 0; k < P; ++k) s -= lp[i][k] * c_[k][j];
        ha[i][j] = dt * s;
      }
      for (int j = 0; j < R; ++j) ha[i][N + j] = dt * e[i * R + j];
      for (int j = 0; j < M; ++j) hb[i][j] = dt * b[i * M + j];
      for (int j = 0; j < P; ++j) hb[i][M + j] = dt * lp[i][j];
    }
    for (int i = 0; i < R; ++i) {
      for (int j = 0; j < N; ++j) {
        T s = T(0);
        for (int k = 0; k < P; ++k) s += ki_scale * gamma_f[i * P + k] * c_[k][j];
        ha[N + i][j] = -dt * s;
      }
      for (int j = 0; j < P; ++j) hb[N + i][M + j] = dt * ki_scale * gamma_f[i * P + j];
    }
    // Horner form: S1 = 1/2 (I + hA/3 (I + hA/4)) = sum_{i=0..2} (hA)^i / (i+2)!,
    // S = I + hA S1 = sum_{i=0..3} (hA)^i / (i+1)!, D = hA S, G = S hB, H = S1 hB_y.
    T s1[K][K];
    identity_plus_scaled(s1, ha, T(4), nullptr);
    identity_plus_scaled(s1, ha, T(3), s1);
    for (int i = 0; i < K; ++i)
      for (int j = 0; j < K; ++j) s1[i][j] *= T(0.5);
    T s_mat[K][K];
    multiply(ha, s1, s_mat);
    for (int i = 0; i < K; ++i) s_mat[i][i] += T(1);
    multiply(ha, s_mat, d_);
    for (int i = 0; i < K; ++i) {
      for (int j = 0; j < W; ++j) {
        T s = T(0);
        for (int k = 0; k < K; ++k) s += s_mat[i][k] * hb[k][j];
        g_[i][j] = s;
      }
      for (int j = 0; j < P; ++j) {
        T s = T(0);
        for (int k = 0; k < K; ++k) s += s1[i][k] * hb[k][M + j];
        h_[i][j] = s;
      }
    }
    dt_ = dt;
    configured_ = true;
    reset();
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
    if (!configured_ || !all_finite(y, P) || !all_finite(u, M)) return;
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
    for (int i = 0; i < N; ++i) x_out_[i] = z_[i];
    for (int i = 0; i < R; ++i) {
      T s = z_[N + i];
      for (int j = 0; j < P; ++j) s -= kp_[i][j] * ey[j];
      f_out_[i] = s;
    }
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
  }

  const T* fault_estimate() const noexcept { return f_out_; }
  const T* state_estimate() const noexcept { return x_out_; }
  bool configured() const noexcept { return configured_; }
  T sample_period() const noexcept { return dt_; }

 private:
  static constexpr int K = N + R;  // z = [x^; phi]
  static constexpr int W = M + P;  // w = [u; y]

  static bool all_finite(const T* v, int n) noexcept {
    for (int i = 0; i < n; ++i)
      if (!std::isfinite(v[i])) return false;
    return true;
  }

  // out = I + (ha / div) * inner  (inner = nullptr stands for I). out may alias inner.
  static void identity_plus_scaled(T (&out)[K][K], const T (&ha)[K][K], T div,
                                   const T (*inner)[K]) noexcept {
    T tmp[K][K];
    for (int i = 0; i < K; ++i)
      for (int j = 0; j < K; ++j) {
        T s = T(0);
        if (inner == nullptr) {
          s = ha[i][j];
        } else {
          for (int k = 0; k < K; ++k) s += ha[i][k] * inner[k][j];
        }
        tmp[i][j] = s / div + (i == j ? T(1) : T(0));
      }
    for (int i = 0; i < K; ++i)
      for (int j = 0; j < K; ++j) out[i][j] = tmp[i][j];
  }

  static void multiply(const T (&x)[K][K], const T (&y)[K][K], T (&out)[K][K]) noexcept {
    for (int i = 0; i < K; ++i)
      for (int j = 0; j < K; ++j) {
        T s = T(0);
        for (int k = 0; k < K; ++k) s += x[i][k] * y[k][j];
        out[i][j] = s;
      }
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
  }

  T d_[K][K];  // D: the RK4 step's increment map
  T g_[K][W];  // G: its map of the held input and the sample y_k
  T h_[K][P];  // H: its map of the measurement's change y_k - y_k-1
  T c_[P][N];
  T kp_[R][P];   // proportional gain of the fault law (0 for (49))
  T z_[K];       // [x^; phi] at the next sample time
  T f_init_[R];  // f^ requested at the first update after reset
  T y_prev_[P];  // y_k-1
  T x_out_[N];
  T f_out_[R];
  T dt_;
  bool configured_;
  bool have_previous_y_;
  bool first_;
};

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_FAULT_OBSERVER_HPP
