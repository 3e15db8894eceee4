// CSDP solves
//     (P)  max tr(C X)  s.t.  tr(A_i X) = a_i,  X >= 0
//     (D)  min a^T y    s.t.  sum_i y_i A_i - C = Z >= 0.
// The LMIs G_b0 + sum_i z_i G_bi >= 0 are exactly (D) with y = z, A_i = blockdiag_b(G_bi),
// C = -blockdiag_b(G_b0), a = cost. CSDP's return code 2 ("dual infeasible") therefore means
// the LMIs are infeasible.
//
// Memory: CSDP's arrays are 1-based (a, y, and the entries of sparse constraint blocks have
// an unused slot 0; dense blocks are column-major via ijtok) and CSDP frees the problem it
// was given with free_prob(), which calls free() on each piece. So the problem is built with
// malloc in exactly CSDP's layout and released by free_prob() in one destructor; the
// workspace that easy_sdp() would allocate is allocated here instead, because easy_sdp()
// reads its print level from a param.csdp file in the working directory, while sdp() takes
// printlevel and the parameters directly (printlevel 0: silent).
#include "design/lmi/csdp_backend.hpp"

#include <csdp/declarations.h>  // extern "C" inside

#include <algorithm>
#include <cstdlib>
#include <new>
#include <stdexcept>
#include <vector>

namespace rotorforge::lmi {

namespace {

template <class T>
T* c_alloc(std::size_t count) {
  void* p = std::calloc(count, sizeof(T));
  if (p == nullptr) throw std::bad_alloc();
  return static_cast<T*>(p);
}

// The problem in CSDP's layout, freed by free_prob(). Built by build() on a constructed,
// all-null object, so that the destructor also frees a problem whose building threw.
class CsdpProblem {
 public:
  CsdpProblem() = default;
  ~CsdpProblem() { free_prob(n_, k_, C_, a_, constraints_, X_, y_, Z_); }
  void build(const StandardForm& sf);
  CsdpProblem(const CsdpProblem&) = delete;
  CsdpProblem& operator=(const CsdpProblem&) = delete;

  int n_ = 0;  // order of the block-diagonal matrices
  int k_ = 0;  // number of unknowns (CSDP's constraints)
  blockmatrix C_{0, nullptr};
  blockmatrix X_{0, nullptr};
  blockmatrix Z_{0, nullptr};
  double* a_ = nullptr;
  double* y_ = nullptr;
  constraintmatrix* constraints_ = nullptr;
};

void CsdpProblem::build(const StandardForm& sf) {
  const int nb = static_cast<int>(sf.blocks.size());
  for (const auto& b : sf.blocks) n_ += b.size;

  C_.blocks = c_alloc<blockrec>(static_cast<std::size_t>(nb) + 1);
  C_.nblocks = nb;
  for (int b = 1; b <= nb; ++b) {
    const LmiBlock& blk = sf.blocks[static_cast<std::size_t>(b - 1)];
    const int s = blk.size;
    C_.blocks[b].blockcategory = MATRIX;
    C_.blocks[b].blocksize = s;
    C_.blocks[b].data.mat = c_alloc<double>(static_cast<std::size_t>(s) * s);
    // CSDP insists on an exactly symmetric C; average the two triangles.
    for (int i = 1; i <= s; ++i)
      for (int j = 1; j <= s; ++j)
        C_.blocks[b].data.mat[ijtok(i, j, s)] =
            -0.5 * (blk.constant((j - 1) * s + (i - 1)) + blk.constant((i - 1) * s + (j - 1)));
  }

  k_ = sf.unknowns();
  a_ = c_alloc<double>(static_cast<std::size_t>(k_) + 1);
  for (int i = 1; i <= k_; ++i) a_[i] = sf.cost(i - 1);

  constraints_ = c_alloc<constraintmatrix>(static_cast<std::size_t>(k_) + 1);
  std::vector<int> ii, jj;  // one block's upper-triangle entries, reused for every block
  std::vector<double> vv;
  for (int i = 1; i <= k_; ++i) {
    constraints_[i].blocks = nullptr;
    // Prepend from the last block so that each list runs in increasing block order.
    for (int b = nb; b >= 1; --b) {
      const LmiBlock& blk = sf.blocks[static_cast<std::size_t>(b - 1)];
      const int s = blk.size;
      const auto col = blk.coefficients.col(i - 1);
      ii.clear();
      jj.clear();
      vv.clear();
      for (int c = 1; c <= s; ++c) {
        for (int r = 1; r <= c; ++r) {  // CSDP takes the upper triangle only
          const double v = 0.5 * (col((c - 1) * s + (r - 1)) + col((r - 1) * s + (c - 1)));
          if (v == 0.0) continue;
          ii.push_back(r);
          jj.push_back(c);
          vv.push_back(v);
        }
      }
      if (vv.empty()) continue;
      auto* p = c_alloc<sparseblock>(1);
      const std::size_t cnt = vv.size();
      p->entries = c_alloc<double>(cnt + 1);
      p->iindices = c_alloc<int>(cnt + 1);
      p->jindices = c_alloc<int>(cnt + 1);
      for (std::size_t e = 0; e < cnt; ++e) {
        p->entries[e + 1] = vv[e];
        p->iindices[e + 1] = ii[e];
        p->jindices[e + 1] = jj[e];
      }
      p->numentries = static_cast<int>(cnt);
      p->blocknum = b;
      p->blocksize = s;
      p->constraintnum = i;
      p->issparse = 1;
      p->nextbyblock = nullptr;
      p->next = constraints_[i].blocks;
      constraints_[i].blocks = p;
    }
    // CSDP exit()s on an empty constraint; to_standard_form drops such unknowns.
    if (constraints_[i].blocks == nullptr)
      throw std::logic_error("csdp backend: unknown " + std::to_string(i) + " is in no block");
  }
  initsoln(n_, k_, C_, a_, constraints_, &X_, &y_, &Z_);
}

// What easy_sdp() allocates around sdp(): block workspaces, vectors, the fill structure.
// Two-phase like CsdpProblem, for the same reason.
class Workspace {
 public:
  Workspace() = default;
  void allocate(const CsdpProblem& p) {
    alloc_mat(p.C_, &work1);
    alloc_mat(p.C_, &work2);
    alloc_mat(p.C_, &work3);
    alloc_mat(p.C_, &Zi);
    alloc_mat(p.C_, &dZ);
    alloc_mat(p.C_, &dX);
    alloc_mat_packed(p.C_, &bestx);
    alloc_mat_packed(p.C_, &bestz);
    alloc_mat_packed(p.C_, &cholxinv);
    alloc_mat_packed(p.C_, &cholzinv);
    const std::size_t nk = static_cast<std::size_t>(std::max(p.n_, p.k_)) + 1;
    for (auto& w : workvec) w.assign(nk, 0.0);
    diagO.assign(nk, 0.0);
    const std::size_t k1 = static_cast<std::size_t>(p.k_) + 1;
    besty.assign(k1, 0.0);
    rhs.assign(k1, 0.0);
    dy.assign(k1, 0.0);
    dy1.assign(k1, 0.0);
    Fp.assign(k1, 0.0);
    ldam = (p.k_ % 2 == 0) ? p.k_ + 1 : p.k_;  // as easy_sdp: an odd leading dimension
    O.assign(static_cast<std::size_t>(ldam) * static_cast<std::size_t>(ldam), 0.0);
    byblocks.assign(static_cast<std::size_t>(p.C_.nblocks) + 1, nullptr);
  }
  ~Workspace() {
    free_mat(work1);
    free_mat(work2);
    free_mat(work3);
    free_mat(Zi);
    free_mat(dZ);
    free_mat(dX);
    free_mat_packed(bestx);
    free_mat_packed(bestz);
    free_mat_packed(cholxinv);
    free_mat_packed(cholzinv);
    sparseblock* ptr = fill.blocks;
    while (ptr != nullptr) {
      std::free(ptr->entries);
      std::free(ptr->iindices);
      std::free(ptr->jindices);
      sparseblock* old = ptr;
      ptr = ptr->next;
      std::free(old);
    }
  }
  Workspace(const Workspace&) = delete;
  Workspace& operator=(const Workspace&) = delete;

  blockmatrix work1{}, work2{}, work3{}, Zi{}, dZ{}, dX{};
  blockmatrix bestx{}, bestz{}, cholxinv{}, cholzinv{};
  std::vector<double> workvec[8];
  std::vector<double> diagO, besty, rhs, dy, dy1, Fp, O;
  int ldam = 0;
  std::vector<sparseblock*> byblocks;
  constraintmatrix fill{nullptr};
};

// easy_sdp()'s preparation of the constraint lists: which blocks CSDP treats as sparse (its
// hand-tuned rule), the cross links between blocks of the same number, and the first block
// of each number.
void link_constraints(CsdpProblem& p, Workspace& w) {
  const int k = p.k_;
  for (int i = 1; i <= k; ++i) {
    for (sparseblock* q = p.constraints_[i].blocks; q != nullptr; q = q->next) {
      const double ne = q->numentries, bs = q->blocksize;
      q->issparse = (1.0 * k * k * ne * ne > 0.125 * (1.0 * k * bs * bs * bs) && ne > 5) ? 0 : 1;
      if (p.C_.blocks[q->blocknum].blockcategory == DIAG) q->issparse = 1;
      q->nextbyblock = nullptr;
    }
  }
  for (int i = 1; i <= k; ++i) {
    for (sparseblock* q = p.constraints_[i].blocks; q != nullptr; q = q->next) {
      if (q->nextbyblock != nullptr) continue;
      sparseblock* prev = q;
      for (int j = i + 1; j <= k; ++j) {
        for (sparseblock* r = p.constraints_[j].blocks; r != nullptr; r = r->next) {
          if (r->blocknum != q->blocknum) continue;
          prev->nextbyblock = r;
          r->nextbyblock = nullptr;
          prev = r;
          break;
        }
      }
    }
  }
  for (int i = 1; i <= k; ++i)
    for (sparseblock* q = p.constraints_[i].blocks; q != nullptr; q = q->next)
      if (w.byblocks[static_cast<std::size_t>(q->blocknum)] == nullptr)
        w.byblocks[static_cast<std::size_t>(q->blocknum)] = q;
}

paramstruc make_params(const CsdpSettings& s) {
  paramstruc params{};
  params.axtol = s.axtol;
  params.atytol = s.atytol;
  params.objtol = s.objtol;
  params.pinftol = 1.0e8;
  params.dinftol = 1.0e8;
  params.maxiter = s.max_iterations;
  params.minstepfrac = s.min_step_fraction;
  params.maxstepfrac = s.max_step_fraction;
  params.minstepp = 1.0e-8;
  params.minstepd = 1.0e-8;
  params.usexzgap = 1;
  params.tweakgap = 0;
  params.affine = 0;
  params.perturbobj = 1;
  params.fastmode = 0;
  return params;
}

}  // namespace

CsdpSettings csdp_defaults() {
  CsdpSettings s;
  s.min_step_fraction = 0.90;
  s.max_step_fraction = 0.97;
  return s;
}

CsdpResult solve_with_csdp(const StandardForm& sf, const CsdpSettings& settings) {
  if (sf.blocks.empty() || sf.unknowns() == 0)
    throw std::logic_error("csdp backend: needs at least one block and one unknown");
  CsdpProblem p;
  p.build(sf);
  Workspace w;
  w.allocate(p);
  link_constraints(p, w);
  const int printlevel = 0;
  makefill(p.k_, p.C_, p.constraints_, &w.fill, w.work1, printlevel);
  sort_entries(p.k_, p.C_, p.constraints_);

  CsdpResult result;
  result.code = sdp(
      p.n_, p.k_, p.C_, p.a_, 0.0, p.constraints_, w.byblocks.data(), w.fill, p.X_, p.y_, p.Z_,
      w.cholxinv, w.cholzinv, &result.primal_objective, &result.dual_objective, w.work1, w.work2,
      w.work3, w.workvec[0].data(), w.workvec[1].data(), w.workvec[2].data(), w.workvec[3].data(),
      w.workvec[4].data(), w.workvec[5].data(), w.workvec[6].data(), w.workvec[7].data(),
      w.diagO.data(), w.bestx, w.besty.data(), w.bestz, w.Zi, w.O.data(), w.rhs.data(), w.dZ, w.dX,
      w.dy.data(), w.dy1.data(), w.Fp.data(), printlevel, make_params(settings));
  result.z.resize(p.k_);
  for (int i = 1; i <= p.k_; ++i) result.z(i - 1) = p.y_[i];
  return result;
}

}  // namespace rotorforge::lmi
