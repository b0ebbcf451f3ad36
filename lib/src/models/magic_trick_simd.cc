// Compiled with -fopenmp-simd -fno-math-errno (see lib/CMakeLists.txt).
//
// GCC vectorises a loop that calls exp or log only when it knows a vector
// variant exists; glibc's libmvec provides them (_ZGVbN2v_exp for SSE2,
// _ZGVdN4v_exp for AVX2, ...), and math.h announces them only under
// -ffast-math. Rather than relax IEEE semantics, the declarations below
// announce the same variants with the "simd" attribute; the library links
// libmvec. Each loop is cloned for AVX2 and the baseline ISA and the loader
// picks the clone the CPU supports. exp and log are called on every lane
// (log(1) = 0 stands in where x = 0, and a mask zeroes t there): a call
// under a condition would not be vectorised. libmvec's exp and log are accurate to
// 4 ulp; tests hold these loops to the scalar formula.

#include "models/magic_trick_simd.h"

#include <cmath>
#include <cstddef>
#include <vector>

extern "C" {
__attribute__((simd("notinbranch"))) double exp(double) noexcept;
__attribute__((simd("notinbranch"))) double log(double) noexcept;
}

#define TIREFIT_SIMD_CLONES __attribute__((target_clones("avx2", "default")))

namespace tirefit {
namespace {

// One row's powers: ln|A·x|, t = |A·x|^P and 1/D, D = 1 + t.
struct Terms {
  double log_u, t, inverse_d;
};

inline Terms TermsOf(double abs_x, double abs_a, double p) {
  const double u = abs_a * abs_x;
  // ln|A·x| from the product itself: ln|A| + ln|x| would cancel where
  // |A·x| ≈ 1 and lose the digits of ∂r/∂P.
  const double log_u = log(u > 0.0 ? u : 1.0);  // 0 where u = 0
  const double t = (u > 0.0 ? 1.0 : 0.0) * exp(p * log_u);
  return {log_u, t, 1.0 / (1.0 + t)};
}

// One row: its residual and the derivatives of r with respect to (A, B, P),
// the formulas of magic_trick_kernel.h. Inlined into the SIMD loops.
struct Row {
  double r, ja, jb, jp;
};

inline Row RowOf(const Terms& terms, double w, double y, double p_over_a, double b) {
  const double g = w * terms.inverse_d;
  const double bgt_over_d = b * g * terms.t * terms.inverse_d;
  return {y - b * g, p_over_a * bgt_over_d, -g, bgt_over_d * terms.log_u};
}

inline Row EvaluateRow(double abs_x, double w, double y, double abs_a, double p_over_a, double b,
                       double p) {
  return RowOf(TermsOf(abs_x, abs_a, p), w, y, p_over_a, b);
}

}  // namespace

TIREFIT_SIMD_CLONES
void MagicTrickResiduals(const double* abs_x, const double* w, const double* y, int n, double a,
                         double b, double p, double* r, double* jacobian) {
  const double abs_a = std::fabs(a);
  const double p_over_a = a != 0.0 ? p / a : 0.0;
  if (jacobian == nullptr) {
#pragma omp simd
    for (int i = 0; i < n; ++i) r[i] = EvaluateRow(abs_x[i], w[i], y[i], abs_a, p_over_a, b, p).r;
    return;
  }
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const Row row = EvaluateRow(abs_x[i], w[i], y[i], abs_a, p_over_a, b, p);
    double* jacobian_row = jacobian + 3 * static_cast<std::ptrdiff_t>(i);
    r[i] = row.r;
    jacobian_row[0] = row.ja;
    jacobian_row[1] = row.jb;
    jacobian_row[2] = row.jp;
  }
}

namespace {

// The rows' Terms, a column each, for SumRows: held per thread and grown
// as needed, so that no call allocates once the largest has run.
struct TermColumns {
  std::vector<double> log_u, t, inverse_d;
};

TermColumns* ThreadTermColumns(int n) {
  thread_local TermColumns columns;
  if (columns.t.size() < static_cast<size_t>(n)) {
    columns.log_u.resize(static_cast<size_t>(n));
    columns.t.resize(static_cast<size_t>(n));
    columns.inverse_d.resize(static_cast<size_t>(n));
  }
  return &columns;
}

// The normal equations of the rows, and with kSecondOrder S too. Inlined
// into each SIMD clone of its two callers. The rows' exp and log come
// first, in a loop of their own: a vector call clobbers every vector
// register, and around each the loop of the sums would spill and reload
// its fifteen sums (they were most of a Newton pass beside the exp and
// log themselves). The sums then run over the stored terms in the same
// order as before, so the results are the same bits.
template <bool kSecondOrder>
__attribute__((always_inline)) inline NormalEquations SumRows(const double* abs_x, const double* w,
                                                              const double* y, int n, double a,
                                                              double b, double p) {
  const double abs_a = std::fabs(a);
  const double p_over_a = a != 0.0 ? p / a : 0.0;
  const double inverse_a = a != 0.0 ? 1.0 / a : 0.0;
  TermColumns* columns = ThreadTermColumns(n);
  double* const log_u = columns->log_u.data();
  double* const t = columns->t.data();
  double* const inverse_d = columns->inverse_d.data();
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const Terms terms = TermsOf(abs_x[i], abs_a, p);
    log_u[i] = terms.log_u;
    t[i] = terms.t;
    inverse_d[i] = terms.inverse_d;
  }
  double aa = 0, ab = 0, ap = 0, bb = 0, bp = 0, pp = 0, ar = 0, br = 0, pr = 0, rr = 0;
  double raa = 0, rab = 0, rap = 0, rbp = 0, rpp = 0;
#pragma omp simd reduction(+ : aa, ab, ap, bb, bp, pp, ar, br, pr, rr, raa, rab, rap, rbp, rpp)
  for (int i = 0; i < n; ++i) {
    const Terms terms{log_u[i], t[i], inverse_d[i]};
    const Row row = RowOf(terms, w[i], y[i], p_over_a, b);
    aa += row.ja * row.ja;
    ab += row.ja * row.jb;
    ap += row.ja * row.jp;
    bb += row.jb * row.jb;
    bp += row.jb * row.jp;
    pp += row.jp * row.jp;
    ar += row.ja * row.r;
    br += row.jb * row.r;
    pr += row.jp * row.r;
    rr += row.r * row.r;
    if constexpr (kSecondOrder) {
      // r·∂²r = −r·∂²F, with h = t/D² and k = t·(1 − t)/D³ (= t·dh/dt):
      //   ∂²F/∂A² = −B·w·(P/A²)·(k·P − h)   ∂²F/∂A∂B = −w·h·P/A
      //   ∂²F/∂A∂P = −(B·w/A)·(k·P·L + h)   ∂²F/∂B∂P = −w·h·L
      //   ∂²F/∂P² = −B·w·k·L²               ∂²F/∂B² = 0,    L = ln|A·x|.
      const double h = terms.t * terms.inverse_d * terms.inverse_d;
      const double k = h * (1.0 - terms.t) * terms.inverse_d;
      const double rw = row.r * w[i];
      raa += rw * b * p_over_a * inverse_a * (k * p - h);
      rab += rw * h * p_over_a;
      rap += rw * b * inverse_a * (k * p * terms.log_u + h);
      rbp += rw * h * terms.log_u;
      rpp += rw * b * k * terms.log_u * terms.log_u;
    }
  }
  NormalEquations out;
  out.jtj[0] = aa;
  out.jtj[1] = ab;
  out.jtj[2] = ap;
  out.jtj[3] = bb;
  out.jtj[4] = bp;
  out.jtj[5] = pp;
  out.jtr[0] = ar;
  out.jtr[1] = br;
  out.jtr[2] = pr;
  out.rtr = rr;
  out.second_order[0] = raa;
  out.second_order[1] = rab;
  out.second_order[2] = rap;
  out.second_order[4] = rbp;
  out.second_order[5] = rpp;
  return out;
}

}  // namespace

TIREFIT_SIMD_CLONES
NormalEquations MagicTrickNormalEquations(const double* abs_x, const double* w, const double* y,
                                          int n, double a, double b, double p) {
  return SumRows<false>(abs_x, w, y, n, a, b, p);
}

TIREFIT_SIMD_CLONES
NormalEquations MagicTrickNewtonEquations(const double* abs_x, const double* w, const double* y,
                                          int n, double a, double b, double p) {
  return SumRows<true>(abs_x, w, y, n, a, b, p);
}

TIREFIT_SIMD_CLONES
void LogAbsColumn(const double* abs_x, int n, double* log_abs, double* nonzero) {
#pragma omp simd
  for (int i = 0; i < n; ++i) {
    const bool is_zero = abs_x[i] == 0.0;
    log_abs[i] = log(is_zero ? 1.0 : abs_x[i]);
    nonzero[i] = is_zero ? 0.0 : 1.0;
  }
}

TIREFIT_SIMD_CLONES
void AbsPowColumn(const double* log_abs_x, const double* nonzero, int n, double p, double* out) {
#pragma omp simd
  for (int i = 0; i < n; ++i) out[i] = nonzero[i] * exp(p * log_abs_x[i]);
}

TIREFIT_SIMD_CLONES
void ProjectionSums(const double* abs_x_pow, const double* w, const double* y, int n,
                    double a_pow, double* syg, double* sgg) {
  double yg = 0.0, gg = 0.0;
#pragma omp simd reduction(+ : yg, gg)
  for (int i = 0; i < n; ++i) {
    const double g = w[i] / (1.0 + a_pow * abs_x_pow[i]);
    yg += y[i] * g;
    gg += g * g;
  }
  *syg = yg;
  *sgg = gg;
}

TIREFIT_SIMD_CLONES
double ProjectedResidualSum(const double* abs_x_pow, const double* w, const double* y, int n,
                            double a_pow, double b) {
  double sum = 0.0;
#pragma omp simd reduction(+ : sum)
  for (int i = 0; i < n; ++i) {
    const double r = y[i] - b * w[i] / (1.0 + a_pow * abs_x_pow[i]);
    sum += r * r;
  }
  return sum;
}

}  // namespace tirefit
