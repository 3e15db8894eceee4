// Prioritised control allocation: the squared rotor speeds W within [W_min, W_max] that come
// closest to a requested U, giving up the inputs in a fixed order. Clipping each rotor on its
// own does not do this: with one rotor pair saturated, it turns part of a torque request
// into thrust (a 1 m start error on Table 1's vehicle asked for U = [-31, 33, 10, 13] and
// got 170 m/s^2 of thrust). The order, as in PX4's sequential desaturation and Crazyflie's
// power distribution, is
//   1. roll and pitch (U1, U2): kept whenever some collective makes them feasible with no yaw
//      torque; otherwise the nearest feasible (U1, U2) in the Euclidean sense;
//   2. thrust (U4): the collective nearest the request that keeps step 1;
//   3. yaw (U3), given up first: the largest share lambda in [0, 1] of the request that fits.
//
// With W = B^-1 U = r c_r + p c_p + y c_y + mu e (the columns of B^-1, rotor_geometry.hpp),
// rotor i's limits lo <= W_i <= hi bound the collective mu when (r, p) are fixed and y = 0:
//   (lo - d_i)/e_i <= mu <= (hi - d_i)/e_i,   d_i = r c_r,i + p c_p,i,  e_i > 0.
// Some mu exists iff every lower bound is below every upper bound: eliminating mu
// (Fourier-Motzkin) leaves, for each ordered pair i != j,
//   (c_r,j/e_j - c_r,i/e_i) r + (c_p,j/e_j - c_p,i/e_i) p <= hi/e_j - lo/e_i,
// twelve half-planes whose intersection is the convex polygon of feasible (r, p). It depends
// on the layout and the limits only, so its vertices are found once, in configure(); at run
// time a request outside it is projected onto its boundary.
//
// Properties (tests/runtime/allocation_test.cpp): the applied W is always within limits; a
// feasible request is returned unchanged; the roll/pitch error is never larger than that of
// per-rotor clipping (for the plus and X frames a yaw torque does not widen the polygon, so
// clipping's result lies in it and the projection is the polygon's nearest point); the
// thrust is exact whenever roll, pitch and thrust fit together.
#ifndef ROTORFORGE_RUNTIME_ALLOCATION_HPP
#define ROTORFORGE_RUNTIME_ALLOCATION_HPP

#include <cmath>
#include <cstdint>
#include <limits>

#include "runtime/rotor_geometry.hpp"

namespace rotorforge {

// What the allocation gave up (bits of Command::status, see types.hpp).
struct AllocationResult {
  bool outside;            // the request's W left [lo, hi]
  bool yaw_reduced;        // U3 scaled towards 0
  bool thrust_adjusted;    // U4 moved to keep roll and pitch
  bool roll_pitch_reduced; // (U1, U2) moved to the nearest feasible pair
};

template <class T>
class PrioritisedAllocation {
 public:
  static constexpr int kMaxVertices = 12;

  PrioritisedAllocation() noexcept = default;

  // lo, hi: limits on W = Omega^2 [rad^2/s^2]; hi may be infinite (no upper limit).
  void configure(const RotorEffectiveness<T>& eff, T lo, T hi) noexcept {
    eff_ = eff;
    lo_ = lo;
    hi_ = hi;
    bounded_ = std::isfinite(hi);
    // With hi = +infinity on a valid layout (every e_i > 0), (hi - d_i) / e_i in step 2 and
    // (hi - w_i) / wy_i in step 3 are +infinity or NaN and never bind: only the lower bounds
    // are computed, the same result at half the divisions. The paper's ideal rotors have no
    // upper limit, and its sign-switched yaw takes a request below 0 about every other sample.
    open_above_ = hi == std::numeric_limits<T>::infinity() && eff.valid;
    vertex_count_ = 0;
    if (!eff.valid || !bounded_) return;
    // The twelve half-planes n . (r, p) <= b of the header comment.
    int k = 0;
    for (int i = 0; i < 4; ++i) {
      for (int j = 0; j < 4; ++j) {
        if (i == j) continue;
        const T ei = eff.b_inv[i][3], ej = eff.b_inv[j][3];
        n_[k][0] = eff.b_inv[j][0] / ej - eff.b_inv[i][0] / ei;
        n_[k][1] = eff.b_inv[j][1] / ej - eff.b_inv[i][1] / ei;
        b_[k] = hi / ej - lo / ei;
        ++k;
      }
    }
    find_vertices();
  }

  // requested = B^-1 u, the W of rotors without limits.
  void request(const T (&u)[4], T (&requested)[4]) const noexcept {
    for (int i = 0; i < 4; ++i) requested[i] = request_row(i, u);
  }

  // requested = B^-1 u (unbounded); applied = the prioritised W within the limits.
  AllocationResult allocate(const T (&u)[4], T (&requested)[4], T (&applied)[4]) const noexcept {
    AllocationResult res{false, false, false, false};
    for (int i = 0; i < 4; ++i) {
      requested[i] = request_row(i, u);
      if (!(requested[i] >= lo_ && requested[i] <= hi_)) res.outside = true;
    }
    if (!res.outside) {
      for (int i = 0; i < 4; ++i) applied[i] = requested[i];
      return res;
    }
    // 1. Roll and pitch.
    T r = u[0], p = u[1];
    if (bounded_ && !inside(r, p)) {
      project(r, p);
      res.roll_pitch_reduced = true;
    }
    // 2. The collective nearest U4 with (r, p) and no yaw.
    T d[4];
    T mu_lo = -std::numeric_limits<T>::infinity(), mu_hi = std::numeric_limits<T>::infinity();
    for (int i = 0; i < 4; ++i) {
      d[i] = eff_.b_inv[i][0] * r + eff_.b_inv[i][1] * p;
      const T e = eff_.b_inv[i][3];
      const T low = (lo_ - d[i]) / e;
      if (low > mu_lo) mu_lo = low;
      if (open_above_) continue;
      const T high = (hi_ - d[i]) / e;
      if (high < mu_hi) mu_hi = high;
    }
    // On the polygon's boundary the interval is one point, which rounding may invert.
    if (mu_lo > mu_hi) mu_lo = mu_hi = T(0.5) * (mu_lo + mu_hi);
    T mu = u[3];
    if (mu < mu_lo) mu = mu_lo;
    if (mu > mu_hi) mu = mu_hi;
    res.thrust_adjusted = mu != u[3];
    // 3. As much of the yaw request as fits.
    T lambda = T(1);
    T w[4], wy[4];
    for (int i = 0; i < 4; ++i) {
      w[i] = d[i] + mu * eff_.b_inv[i][3];
      wy[i] = eff_.b_inv[i][2] * u[2];
      if (wy[i] > T(0)) {
        if (open_above_) continue;
        const T room = (hi_ - w[i]) / wy[i];
        if (room < lambda) lambda = room;
      } else if (wy[i] < T(0)) {
        const T room = (lo_ - w[i]) / wy[i];
        if (room < lambda) lambda = room;
      }
    }
    if (!(lambda > T(0))) lambda = T(0);
    res.yaw_reduced = lambda < T(1);
    for (int i = 0; i < 4; ++i) {
      T v = w[i] + lambda * wy[i];
      // Only rounding can leave the box here; the limits are hard.
      if (!(v >= lo_)) v = lo_;
      if (v > hi_) v = hi_;
      applied[i] = v;
    }
    return res;
  }

  // The feasible (U1, U2) polygon, counter-clockwise (tests and reports).
  int vertex_count() const noexcept { return vertex_count_; }
  const T* vertex(int i) const noexcept { return vertex_[i]; }

 private:
  // W_i = (B^-1 u)_i.
  T request_row(int i, const T (&u)[4]) const noexcept {
    return eff_.b_inv[i][0] * u[0] + eff_.b_inv[i][1] * u[1] + eff_.b_inv[i][2] * u[2] + eff_.b_inv[i][3] * u[3];
  }

  bool inside(T r, T p) const noexcept {
    for (int k = 0; k < 12; ++k)
      if (n_[k][0] * r + n_[k][1] * p > b_[k]) return false;
    return true;
  }

  // The nearest point of the polygon's boundary.
  void project(T& r, T& p) const noexcept {
    if (vertex_count_ == 0) { r = T(0); p = T(0); return; }
    T best_r = vertex_[0][0], best_p = vertex_[0][1];
    T best = std::numeric_limits<T>::infinity();
    for (int k = 0; k < vertex_count_; ++k) {
      const T* a = vertex_[k];
      const T* b = vertex_[(k + 1) % vertex_count_];
      const T er = b[0] - a[0], ep = b[1] - a[1];
      const T len2 = er * er + ep * ep;
      T t = len2 > T(0) ? ((r - a[0]) * er + (p - a[1]) * ep) / len2 : T(0);
      if (t < T(0)) t = T(0);
      if (t > T(1)) t = T(1);
      const T qr = a[0] + t * er, qp = a[1] + t * ep;
      const T dist = (qr - r) * (qr - r) + (qp - p) * (qp - p);
      if (dist < best) { best = dist; best_r = qr; best_p = qp; }
    }
    r = best_r;
    p = best_p;
  }

  // Vertices: the pairwise intersections of the half-planes' lines that satisfy all twelve,
  // without duplicates, sorted by angle around their centroid.
  void find_vertices() noexcept {
    T scale = T(0);
    for (int k = 0; k < 12; ++k) scale = std::fabs(b_[k]) > scale ? std::fabs(b_[k]) : scale;
    const T tol = scale * T(1e-9) + std::numeric_limits<T>::min();
    for (int a = 0; a < 12; ++a) {
      for (int c = a + 1; c < 12; ++c) {
        const T det = n_[a][0] * n_[c][1] - n_[a][1] * n_[c][0];
        const T size = std::fabs(n_[a][0] * n_[c][1]) + std::fabs(n_[a][1] * n_[c][0]);
        if (!(std::fabs(det) > T(1e-9) * size)) continue;  // parallel lines
        const T r = (b_[a] * n_[c][1] - b_[c] * n_[a][1]) / det;
        const T p = (n_[a][0] * b_[c] - n_[c][0] * b_[a]) / det;
        bool ok = true;
        for (int k = 0; k < 12 && ok; ++k) ok = n_[k][0] * r + n_[k][1] * p <= b_[k] + tol;
        if (!ok) continue;
        bool dup = false;
        for (int v = 0; v < vertex_count_ && !dup; ++v)
          dup = std::fabs(vertex_[v][0] - r) + std::fabs(vertex_[v][1] - p) <= T(1e-7) * (std::fabs(r) + std::fabs(p) + T(1));
        if (!dup && vertex_count_ < kMaxVertices) {
          vertex_[vertex_count_][0] = r;
          vertex_[vertex_count_][1] = p;
          ++vertex_count_;
        }
      }
    }
    T cr = T(0), cp = T(0);
    for (int v = 0; v < vertex_count_; ++v) { cr += vertex_[v][0]; cp += vertex_[v][1]; }
    if (vertex_count_ > 0) { cr /= T(vertex_count_); cp /= T(vertex_count_); }
    // Insertion sort by angle: at most twelve points, once.
    T angle[kMaxVertices];
    for (int v = 0; v < vertex_count_; ++v) angle[v] = std::atan2(vertex_[v][1] - cp, vertex_[v][0] - cr);
    for (int v = 1; v < vertex_count_; ++v) {
      const T a = angle[v], vr = vertex_[v][0], vp = vertex_[v][1];
      int w = v - 1;
      while (w >= 0 && angle[w] > a) {
        angle[w + 1] = angle[w];
        vertex_[w + 1][0] = vertex_[w][0];
        vertex_[w + 1][1] = vertex_[w][1];
        --w;
      }
      angle[w + 1] = a;
      vertex_[w + 1][0] = vr;
      vertex_[w + 1][1] = vp;
    }
  }

  RotorEffectiveness<T> eff_{};
  T lo_ = T(0), hi_ = std::numeric_limits<T>::infinity();
  bool bounded_ = false;
  bool open_above_ = false;  // hi = +infinity on a valid layout (configure)
  T n_[12][2] = {};
  T b_[12] = {};
  T vertex_[kMaxVertices][2] = {};
  int vertex_count_ = 0;
};

template <class T>
constexpr int PrioritisedAllocation<T>::kMaxVertices;

}  // namespace rotorforge

#endif  // ROTORFORGE_RUNTIME_ALLOCATION_HPP
