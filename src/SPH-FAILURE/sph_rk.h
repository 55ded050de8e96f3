/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   Linear reproducing-kernel corrections of CRKSPH (Frontiere, Raskin &
   Owen 2017, J. Comput. Phys. 332, 160, sec. 2; Liu, Jun & Zhang 1995).

   The corrected kernel of node i,
     W^R_ij = A_i (1 + B_i . x_ij) W_ij,          x_ij = x_i - x_j,
   reproduces constant and linear fields exactly:
     sum_j V_j W^R_ij = 1,   sum_j V_j x_ij W^R_ij = 0,
   which fixes A_i and B_i from the moments of the plain kernel (eqs. 12-13)
     m0 = sum_j V_j W_ij, m1 = sum_j V_j x_ij W_ij, m2 = sum_j V_j x_ij x_ij W_ij,
     B = -m2^-1 m1,       A = 1 / (m0 + B . m1),
   and their gradients from those of the moments (eqs. 14-15):
     d_g B = -m2^-1 (d_g m1 + (d_g m2) B),
     d_g A = -A^2 (d_g m0 + (d_g B) . m1 + B . d_g m1).
   The gradient of W^R_ij with respect to x_i is
     d_g W^R_ij = [d_g A (1 + B.x) + A (d_g B . x) + A B_g] W + A (1 + B.x) d_g W.
   The sums run over every neighbour j including i itself.  W_ij and its
   gradient are those of the pair loop (h_ij symmetric).  Gradients are
   those of the interpolant with respect to the evaluation point x at
   x = x_i, with every node fixed (also node i: its term x - x_i has the
   gradient delta_ag), at fixed h.

   Storage: the moment sums of a node are RKMoments<D>::kSize doubles, its
   corrections RKCorrection<D>::kSize doubles (A, B, grad A, grad B), so that
   they live in per-atom arrays and travel in LAMMPS communication buffers.
   No LAMMPS dependency.
------------------------------------------------------------------------- */

#ifndef SPH_FAILURE_RK_H
#define SPH_FAILURE_RK_H

namespace SPHFailure {

template <int D> struct RKLayout {
  static constexpr int kSym = D * (D + 1) / 2;    // independent components of m2
  // index of the symmetric component (a, b) of m2
  static constexpr int sym(int a, int b)
  {
    if (a > b) {
      const int t = a;
      a = b;
      b = t;
    }
    // row-major upper triangle: 2-D: 00 01 11; 3-D: 00 01 02 11 12 22
    return a * D - a * (a - 1) / 2 + (b - a);
  }
};

// moments of one node and what their gradients with respect to x_i are made
// of.  The kernel gradient is radial, d W_ij / d x_i = gw x_ij, so
//   d_g m0       = G0_g,
//   d_g m1_a     = delta_ag m0 + G1_ag,
//   d_g m2_ab    = delta_ag m1_b + delta_bg m1_a + G2_abg,
// with G0 = sum V gw x, G1 = sum V gw x x (symmetric) and G2 = sum V gw x x x
// (fully symmetric): 15 sums in 2-D and 29 in 3-D instead of the 18 and 40
// of the gradients themselves.  Even blocks (m0, m2, G1) come first, odd
// ones (m1, G0, G2) after them, so that the other node of a pair adds or
// subtracts each half in one loop.
template <int D> struct RKMoments {
  static constexpr int kSym = RKLayout<D>::kSym;
  static constexpr int kSym3 = D * (D + 1) * (D + 2) / 6;    // components of G2
  static constexpr int kM0 = 0, kM2 = 1, kG1 = kM2 + kSym, kM1 = kG1 + kSym, kG0 = kM1 + D,
                       kG2 = kG0 + D;
  static constexpr int kEven = kM1;    // the even blocks are [0, kEven)
  static constexpr int kSize = kG2 + kSym3;

  // index of the fully symmetric component (a, b, c) of G2, a <= b <= c
  static constexpr int sym3(int a, int b, int c)
  {
    // 2-D: 000 001 011 111; 3-D: 000 001 002 011 012 022 111 112 122 222
    return D == 2 ? a + b + c
                  : (a == 0 ? (b == 0 ? c : (b == 1 ? 2 + c : 5)) : (a == 1 ? 5 + b + c - 1 : 9));
  }

  // the contribution of neighbour j (or i itself, with x = 0, gw = 0):
  // weight V = V_j, x = x_i - x_j, W = W_ij, d W_ij / d x_i = gw x
  static void add(double *m, double V, const double *x, double W, double gw)
  {
    add_pair(m, nullptr, V, 0.0, x, W, gw);
  }

  // both sides of a pair at once: node i gets V_j with x, node j V_i with -x
  // (mj may be nullptr)
  static inline void add_pair(double *mi, double *mj, double Vj, double Vi, const double *x,
                              double W, double gw)
  {
    static_assert(D == 2 || D == 3, "2-D or 3-D");
    // straight-line products (the index functions above stay out of the loop)
    double t[kSize];
    double p2[kSym], p3[kSym3];
    if constexpr (D == 3) {
      p2[0] = x[0] * x[0], p2[1] = x[0] * x[1], p2[2] = x[0] * x[2];
      p2[3] = x[1] * x[1], p2[4] = x[1] * x[2], p2[5] = x[2] * x[2];
      p3[0] = p2[0] * x[0], p3[1] = p2[0] * x[1], p3[2] = p2[0] * x[2], p3[3] = p2[1] * x[1];
      p3[4] = p2[1] * x[2], p3[5] = p2[2] * x[2], p3[6] = p2[3] * x[1], p3[7] = p2[3] * x[2];
      p3[8] = p2[4] * x[2], p3[9] = p2[5] * x[2];
    } else {
      p2[0] = x[0] * x[0], p2[1] = x[0] * x[1], p2[2] = x[1] * x[1];
      p3[0] = p2[0] * x[0], p3[1] = p2[0] * x[1], p3[2] = p2[1] * x[1], p3[3] = p2[2] * x[1];
    }
    t[kM0] = W;
    for (int k = 0; k < kSym; k++) {
      t[kM2 + k] = W * p2[k];
      t[kG1 + k] = gw * p2[k];
    }
    for (int a = 0; a < D; a++) {
      t[kM1 + a] = W * x[a];
      t[kG0 + a] = gw * x[a];
    }
    for (int k = 0; k < kSym3; k++) t[kG2 + k] = gw * p3[k];
    for (int k = 0; k < kSize; k++) mi[k] += Vj * t[k];
    if (!mj) return;
    for (int k = 0; k < kEven; k++) mj[k] += Vi * t[k];
    for (int k = kEven; k < kSize; k++) mj[k] -= Vi * t[k];
  }

  // index of the component (a, b, c) of G2 in any order
  static constexpr int g2_index(int a, int b, int c)
  {
    // sort (a, b, c)
    if (c < b) {
      const int t = b;
      b = c;
      c = t;
    }
    if (b < a) {
      const int t = a;
      a = b;
      b = t;
    }
    if (c < b) {
      const int t = b;
      b = c;
      c = t;
    }
    return sym3(a, b, c);
  }
  // the index tables of the gradients, evaluated at compile time
  struct Tables {
    int s2[3][3];       // RKLayout::sym(a, b)
    int s3[3][3][3];    // g2_index(a, b, c)
  };
  static constexpr Tables tables()
  {
    Tables t{};
    for (int a = 0; a < D; a++)
      for (int b = 0; b < D; b++) {
        t.s2[a][b] = RKLayout<D>::sym(a, b);
        for (int c = 0; c < D; c++) t.s3[a][b][c] = g2_index(a, b, c);
      }
    return t;
  }

  // d_g m1_a and d_g m2_ab (dm2 indexed by RKLayout::sym) from the sums
  static void gradients(const double *m, int g, double *dm1, double *dm2)
  {
    constexpr Tables t = tables();
    for (int a = 0; a < D; a++) dm1[a] = (a == g ? m[kM0] : 0.0) + m[kG1 + t.s2[a][g]];
    for (int a = 0; a < D; a++)
      for (int b = a; b < D; b++)
        dm2[t.s2[a][b]] = (a == g ? m[kM1 + b] : 0.0) + (b == g ? m[kM1 + a] : 0.0) +
            m[kG2 + t.s3[a][b][g]];
  }
};

// corrections of one node: A, B[D], gradA[D], gradB[D][D] (B_a along g)
template <int D> struct RKCorrection {
  static constexpr int kA = 0, kB = 1, kGA = 1 + D, kGB = 1 + 2 * D;
  static constexpr int kSize = 1 + 2 * D + D * D;

  // A, B and their gradients from the moments. True for the full linear
  // correction; false where the neighbourhood is too anisotropic for it
  // (lambda_min/lambda_max of m2 below 0.1: blended into, and below 0.01
  // replaced by, the zeroth-order correction A = 1/m0, B = 0)
  static bool from_moments(const double *m, double *c);

  // W^R_ij and d W^R_ij / d x_i with the corrections c of node i
  static double kernel(const double *c, const double *x, double W, const double *gradW,
                       double *gradWR)
  {
    double Bx = 0.0;
    for (int a = 0; a < D; a++) Bx += c[kB + a] * x[a];
    const double A = c[kA], f = 1.0 + Bx;
    for (int g = 0; g < D; g++) {
      double dBx = 0.0;
      for (int a = 0; a < D; a++) dBx += c[kGB + a * D + g] * x[a];
      gradWR[g] = (c[kGA + g] * f + A * (dBx + c[kB + g])) * W + A * f * gradW[g];
    }
    return A * f * W;
  }
};

// the corrections of node i rearranged for the pair loop, where only the
// gradient of W^R_ij is needed and the kernel gradient is radial (gw x):
//   d_g W^R_ij = W (c0_g + sum_a M_ga x_a) + gw (A + (A B) . x) x_g,
//   c0_g = d_g A + A B_g,   M_ga = d_g A B_a + A d_g B_a,
// the same expression as RKCorrection::kernel multiplied out, with fewer
// operations per pair: A, A B[D], c0[D], M[D][D] (as many values)
template <int D> struct RKPairForm {
  static constexpr int kA = 0, kAB = 1, kC0 = 1 + D, kM = 1 + 2 * D;
  static constexpr int kSize = 1 + 2 * D + D * D;
  static_assert(kSize == RKCorrection<D>::kSize, "same storage as the corrections");

  static void from_correction(const double *c, double *p)
  {
    using C = RKCorrection<D>;
    const double A = c[C::kA];
    p[kA] = A;
    for (int a = 0; a < D; a++) p[kAB + a] = A * c[C::kB + a];
    for (int g = 0; g < D; g++) {
      p[kC0 + g] = c[C::kGA + g] + A * c[C::kB + g];
      for (int a = 0; a < D; a++)
        p[kM + g * D + a] = c[C::kGA + g] * c[C::kB + a] + A * c[C::kGB + a * D + g];
    }
  }

  // d W^R_ij / d x_i for x = x_i - x_j, W = W_ij, d W_ij / d x_i = gw x
  static inline void gradient(const double *p, const double *x, double W, double gw, double *grad)
  {
    double s = p[kA];
    for (int a = 0; a < D; a++) s += p[kAB + a] * x[a];
    s *= gw;
    for (int g = 0; g < D; g++) {
      double t = p[kC0 + g];
      for (int a = 0; a < D; a++) t += p[kM + g * D + a] * x[a];
      grad[g] = W * t + s * x[g];
    }
  }
};

// the 2-D pair form as columns, for a force pass that holds the 2-vectors of
// a pair in 2-wide vectors: with x = x_i - x_j,
//   t = c0 + M_.0 x_0 + M_.1 x_1,   s = A + (A B) . x,
// stored as [c0], [M_.0], [M_.1], [A, (A B)_0, (A B)_1], so that
// d_g W^R_ij = W t_g + gw s x_g (RKPairForm::gradient)
struct RKPairColumns2 {
  static constexpr int kSize = 9;
  static void from_pair_form(const double *p, double *c)
  {
    using P = RKPairForm<2>;
    for (int g = 0; g < 2; g++) {
      c[g] = p[P::kC0 + g];
      c[2 + g] = p[P::kM + 2 * g];        // M_g0
      c[4 + g] = p[P::kM + 2 * g + 1];    // M_g1
    }
    c[6] = p[P::kA];
    c[7] = p[P::kAB];
    c[8] = p[P::kAB + 1];
  }
  static inline void gradient(const double *c, const double *x, double W, double gw,
                              double *grad)
  {
    const double s = gw * (c[6] + c[7] * x[0] + c[8] * x[1]);
    for (int g = 0; g < 2; g++) grad[g] = W * (c[g] + c[2 + g] * x[0] + c[4 + g] * x[1]) + s * x[g];
  }
};

// the 3-D pair form as 4 columns of 4 doubles, for a force pass that holds
// the 3-vectors of a pair in 4-wide vectors: with x = x_i - x_j,
//   t = col0 + sum_a col(a+1) x_a,   col0 = [c0, A],  col(a+1) = [M_.a, (A B)_a],
// gives t_g = c0_g + sum_a M_ga x_a and, in the 4th place, s = A + (A B) . x,
// so that d_g W^R_ij = W t_g + gw s x_g (RKPairForm::gradient)
struct RKPairColumns3 {
  static constexpr int kSize = 16;
  static void from_pair_form(const double *p, double *c)
  {
    using P = RKPairForm<3>;
    for (int g = 0; g < 3; g++) c[g] = p[P::kC0 + g];
    c[3] = p[P::kA];
    for (int a = 0; a < 3; a++) {
      for (int g = 0; g < 3; g++) c[4 + 4 * a + g] = p[P::kM + 3 * g + a];
      c[4 + 4 * a + 3] = p[P::kAB + a];
    }
  }
  static inline void gradient(const double *c, const double *x, double W, double gw,
                              double *grad)
  {
    double t[4];
    for (int g = 0; g < 4; g++)
      t[g] = c[g] + c[4 + g] * x[0] + c[8 + g] * x[1] + c[12 + g] * x[2];
    const double s = gw * t[3];
    for (int g = 0; g < 3; g++) grad[g] = W * t[g] + s * x[g];
  }
};

}    // namespace SPHFailure

#endif
