/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   Interpolation kernels with compact support eta_max * h.

   Each kernel shape is a small stateless struct (its name, f(q), df/dq(q),
   sigma_d and the support eta_max) so that the pair loops can be
   instantiated on it without a virtual call per pair; the Kernel class is
   the runtime view used by styles, the Python package and tests.  Every
   kernel of the package is listed once, in PackageKernels below: the
   runtime Kernel (names, creation, error messages) and the pair's dispatch
   (Kernel::visit) both iterate that list.

   W(r, h) = sigma_d / h^d * f(q),  q = r / h
   dW/dr   = sigma_d / h^(d+1) * f'(q)

   Cubic B-spline: Monaghan & Lattanzio (1985).
   Wendland C2 / C4: Wendland (1995), normalised for support 2h as in
   Dehnen & Aly (2012), MNRAS 425, 1068, Table 1.
------------------------------------------------------------------------- */

#ifndef SPH_FAILURE_KERNEL_H
#define SPH_FAILURE_KERNEL_H

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace SPHFailure {

static constexpr double kPi = 3.14159265358979323846;

struct CubicSplineShape {
  static constexpr const char *name = "cubic";
  static constexpr double eta_max = 2.0;
  explicit CubicSplineShape(int /*dim*/ = 3) {}
  // f = (2-q)_+^3 / 4 - (1-q)_+^3, the same polynomials as the usual
  // piecewise form, without branches: q is spread over [0, 2) in a pair
  // loop, so a branch on q < 1 would be mispredicted about half the time
  double f(double q) const
  {
    const double t1 = std::max(0.0, 2.0 - q), t2 = std::max(0.0, 1.0 - q);
    return 0.25 * t1 * t1 * t1 - t2 * t2 * t2;
  }
  double df(double q) const
  {
    const double t1 = std::max(0.0, 2.0 - q), t2 = std::max(0.0, 1.0 - q);
    return -0.75 * t1 * t1 + 3.0 * t2 * t2;
  }
  static double sigma(int dim)
  {
    if (dim == 1) return 2.0 / 3.0;
    if (dim == 2) return 10.0 / (7.0 * kPi);
    return 1.0 / kPi;
  }
};

struct WendlandC2Shape {
  static constexpr const char *name = "wendland2";
  static constexpr double eta_max = 2.0;
  // 1-D uses the C2 function of the 1-D family, 2-D and 3-D the 3-D one
  explicit WendlandC2Shape(int d = 3) : dim(d) {}
  int dim;
  double f(double q) const
  {
    const double t = std::max(0.0, 1.0 - 0.5 * q);    // 0 outside the support
    if (dim == 1) return t * t * t * (1.5 * q + 1.0);
    const double t2 = t * t;
    return t2 * t2 * (2.0 * q + 1.0);
  }
  double df(double q) const
  {
    const double t = std::max(0.0, 1.0 - 0.5 * q);
    if (dim == 1) return -3.0 * q * t * t;
    return -5.0 * q * t * t * t;
  }
  static double sigma(int dim)
  {
    if (dim == 1) return 5.0 / 8.0;
    if (dim == 2) return 7.0 / (4.0 * kPi);
    return 21.0 / (16.0 * kPi);
  }
};

struct WendlandC4Shape {
  static constexpr const char *name = "wendland4";
  static constexpr double eta_max = 2.0;
  explicit WendlandC4Shape(int d = 3) : dim(d) {}
  int dim;
  double f(double q) const
  {
    const double t = std::max(0.0, 1.0 - 0.5 * q);
    const double t2 = t * t;
    if (dim == 1) return t2 * t2 * t * (2.0 * q * q + 2.5 * q + 1.0);
    return t2 * t2 * t2 * (35.0 / 12.0 * q * q + 3.0 * q + 1.0);
  }
  double df(double q) const
  {
    const double t = std::max(0.0, 1.0 - 0.5 * q);
    const double t2 = t * t;
    if (dim == 1) return -3.5 * q * (2.0 * q + 1.0) * t2 * t2;
    return -14.0 / 3.0 * q * (2.5 * q + 1.0) * t2 * t2 * t;
  }
  static double sigma(int dim)
  {
    if (dim == 1) return 3.0 / 4.0;
    if (dim == 2) return 9.0 / (4.0 * kPi);
    return 495.0 / (256.0 * kPi);
  }
};

template <class... Shapes> struct KernelList {};
// every kernel of the package: adding one is its shape struct above and its
// name here (and a paragraph in doc/sph_kernels.rst, which a test checks)
using PackageKernels = KernelList<CubicSplineShape, WendlandC2Shape, WendlandC4Shape>;

namespace detail {
template <class F, class First, class... Rest>
void visit_kernel(int index, int dim, F &&fn, KernelList<First, Rest...>)
{
  if (index == 0) {
    fn(First(dim));
    return;
  }
  if constexpr (sizeof...(Rest) > 0) visit_kernel(index - 1, dim, std::forward<F>(fn), KernelList<Rest...>{});
}
template <class F, class... Shapes> void for_each_kernel(F &&fn, KernelList<Shapes...>)
{
  (fn(Shapes(3)), ...);
}
}    // namespace detail

// runtime kernel for one dimension, created by name
class Kernel {
 public:
  static Kernel create(const std::string &name, int dim);    // throws SPHInputError
  static std::vector<std::string> names();                   // in PackageKernels order
  static std::string known_names();                          // "cubic, wendland2, ..."

  const char *name() const { return name_; }
  int dimension() const { return dim_; }
  // support radius / h
  double eta_max() const { return eta_max_; }
  // support radius of a node (or pair) with smoothing length h
  double support(double h) const { return eta_max_ * h; }
  double sigma() const { return sigma_; }

  double shape(double q) const;     // f(q)
  double dshape(double q) const;    // f'(q)
  double value(double r, double h) const;
  double gradient(double r, double h) const;    // dW/dr, <= 0 inside the support

  // fn(shape) with this kernel's shape object: code templated on the shape
  // (the pair loops) is instantiated for every kernel of PackageKernels
  template <class F> void visit(F &&fn) const
  {
    detail::visit_kernel(index_, dim_, std::forward<F>(fn), PackageKernels{});
  }

 private:
  Kernel(int index, int dim);
  int index_, dim_;
  const char *name_;
  double eta_max_, sigma_;
};

}    // namespace SPHFailure

#endif
