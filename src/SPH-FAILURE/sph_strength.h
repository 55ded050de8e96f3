/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   Strength models: shear modulus and yield stress of a material point.
   Selected by name in the material file ("strength NAME"); the keys of
   each model are listed in its class comment.  Stresses are in the
   pressure unit of the file (Pa for si, dyn/cm^2 for cgs), temperatures
   in K, strain rates in 1/s.
------------------------------------------------------------------------- */

#ifndef SPH_FAILURE_STRENGTH_H
#define SPH_FAILURE_STRENGTH_H

#include "sph_params.h"

#include <limits>
#include <memory>
#include <string>

namespace SPHFailure {

// the local state a strength model may depend on
struct StrengthState {
  double rho = 0.0;           // mass density
  double eta = 1.0;           // rho / rho0
  double e = 0.0;             // specific internal energy
  double pressure = 0.0;      // EOS pressure
  // from the material's thermal model (Material::strength_state fills it);
  // a state built by hand without one reads as the 300 K reference
  double temperature = 300.0;
  double eps_p = 0.0;         // equivalent plastic strain
  double eps_p_rate = 0.0;    // equivalent plastic strain rate (1/s), >= 0
  // melt temperature at this compression, from the material's thermal
  // model; infinity (the default) means the material never melts
  double melt_temperature = std::numeric_limits<double>::infinity();
};

class Strength {
 public:
  // yield stress of a model without plasticity: finite, so that Y * (1 - D)
  // and comparisons stay well defined, but larger than any stress a run can
  // reach (callers must not square it: Y^2 overflows to inf, which still
  // compares correctly but is not a number to compute with)
  static constexpr double kNoYield = std::numeric_limits<double>::max();

  virtual ~Strength() = default;
  virtual const char *name() const = 0;
  // true for "none": the material carries no deviatoric stress at all
  virtual bool is_fluid() const { return false; }
  // true when yield_stress() depends on StrengthState::eps_p_rate
  virtual bool rate_dependent() const { return false; }
  // true when the model reads StrengthState::temperature, i.e. the
  // material needs a thermal model (cv or atomic_weight)
  virtual bool needs_temperature() const { return false; }
  // shear modulus at the reference state (rho0, 300 K, P = 0): for time
  // steps and Young's modulus in the damage model before any state exists
  virtual double reference_shear_modulus() const;
  virtual double shear_modulus(const StrengthState &s) const = 0;
  // von Mises yield stress; kNoYield means purely elastic
  virtual double yield_stress(const StrengthState &s) const = 0;
  // both at one state (the integrator's per-step call): models whose yield
  // stress scales with G override it to evaluate G once
  virtual void moduli(const StrengthState &s, double &G, double &Y) const
  {
    G = shear_modulus(s);
    Y = yield_stress(s);
  }

  static std::unique_ptr<Strength> create(const std::string &name, const ParamSet &params);
  static bool is_known(const std::string &name);
  static const char *known_names();
};

// no strength: a fluid
class StrengthNone : public Strength {
 public:
  explicit StrengthNone(const ParamSet &) {}
  const char *name() const override { return "none"; }
  bool is_fluid() const override { return true; }
  double reference_shear_modulus() const override { return 0.0; }
  double shear_modulus(const StrengthState &) const override { return 0.0; }
  double yield_stress(const StrengthState &) const override { return 0.0; }
};

// "elastic": constant shear modulus G (key G), never yields
class StrengthElastic : public Strength {
 public:
  explicit StrengthElastic(const ParamSet &params);
  const char *name() const override { return "elastic"; }
  double reference_shear_modulus() const override { return G_; }
  double shear_modulus(const StrengthState &) const override { return G_; }
  double yield_stress(const StrengthState &) const override { return kNoYield; }

 private:
  double G_;
};

// "elastic_plastic": constant G, perfectly plastic with constant yield
// stress (keys G, Y)
class StrengthElasticPlastic : public Strength {
 public:
  explicit StrengthElasticPlastic(const ParamSet &params);
  const char *name() const override { return "elastic_plastic"; }
  double reference_shear_modulus() const override { return G_; }
  double shear_modulus(const StrengthState &) const override { return G_; }
  double yield_stress(const StrengthState &) const override { return Y_; }

 private:
  double G_, Y_;
};

// "steinberg_guinan" (Steinberg, Cochran & Guinan 1980, J. Appl. Phys. 51,
// 1498; constants in Steinberg 1996, UCRL-MA-106439; physics-facts s. 2):
//   G = G0 [1 + A P / eta^(1/3) - B (T - 300 K)],  clamped at G >= 0
//   Y = min(Y0 [1 + beta (eps_p + eps_i)]^n, Ymax) G / G0
//   G = Y = 0 at or above the melt temperature (StrengthState)
// keys: G0, A (1/pressure unit, = G'_P/G0), B (1/K, = -G'_T/G0), Y0, Ymax,
//       beta, n, eps_i (optional, default 0)
class StrengthSteinbergGuinan : public Strength {
 public:
  explicit StrengthSteinbergGuinan(const ParamSet &params);
  const char *name() const override { return "steinberg_guinan"; }
  // the temperature enters only through B (melt comes from the thermal
  // model itself), so a material with B = 0, like Lexan, needs no thermal data
  bool needs_temperature() const override { return B_ != 0.0; }
  double reference_shear_modulus() const override { return G0_; }
  double shear_modulus(const StrengthState &s) const override;
  double yield_stress(const StrengthState &s) const override;
  void moduli(const StrengthState &s, double &G, double &Y) const override;

  // the reference temperature of the B term, fixed by the model's definition
  static constexpr double kTref = 300.0;

 private:
  double G0_, A_, B_, Y0_, Ymax_, beta_, n_, eps_i_;
};

// "steinberg_guinan_lund" (Steinberg & Lund 1989, J. Appl. Phys. 65, 1528;
// physics-facts s. 3): rate dependent form of Steinberg-Guinan,
//   Y = [min(Y_T, YTmax) + min(YA [1 + beta (eps_p + eps_i)]^n, Ymax)] G / G0
// with G as in steinberg_guinan and the thermal part Y_T in [0, YP] the
// root of
//   eps_dot_p = [ (1/C1) exp((2 U_k / (k_B T)) (1 - Y_T/YP)^2) + C2 / Y_T ]^-1
// The activation energy is given as a temperature, Uk_K = U_k / k_B in
// kelvin (0.31 eV = 3597 K), so that the file needs no Boltzmann constant
// and means the same in si and cgs.
// keys: G0, A, B (as steinberg_guinan), C1 (1/s), C2 (pressure unit * s),
//       Uk_K (K), YP, YA, Ymax (cap of the athermal part), beta, n,
//       eps_i (optional, 0), YTmax (optional cap of Y_T, default YP)
class StrengthSteinbergGuinanLund : public Strength {
 public:
  explicit StrengthSteinbergGuinanLund(const ParamSet &params);
  const char *name() const override { return "steinberg_guinan_lund"; }
  bool rate_dependent() const override { return true; }
  bool needs_temperature() const override { return true; }
  double reference_shear_modulus() const override { return G0_; }
  double shear_modulus(const StrengthState &s) const override;
  double yield_stress(const StrengthState &s) const override;
  void moduli(const StrengthState &s, double &G, double &Y) const override;

  // the root Y_T of the rate equation (before the YTmax cap): 0 for a zero
  // rate, YP for rates at or above the largest rate the equation allows,
  // 1/(1/C1 + C2/YP), and for T <= 0 (no thermal activation)
  double thermal_stress(double eps_p_rate, double temperature) const;
  // the right-hand side of the rate equation at a given Y_T (for tests)
  double plastic_rate(double Y_T, double temperature) const;

 private:
  double G0_, A_, B_;
  double C1_, C2_, Uk_, YP_, YA_, Ymax_, beta_, n_, eps_i_, YTmax_;
};

// "johnson_cook" (Johnson & Cook 1983, 7th Int. Symp. Ballistics):
//   Y = (A + B eps_p^n) (1 + C ln(max(eps_dot/eps0_dot, 1))) (1 - T*^m)
//   T* = (T - T_room) / (T_melt - T_room) clamped to [0, 1]
// with a constant shear modulus G.
// keys: G, A, B (stress), n, C, m, eps0_dot (1/s), T_room, T_melt (K)
class StrengthJohnsonCook : public Strength {
 public:
  explicit StrengthJohnsonCook(const ParamSet &params);
  const char *name() const override { return "johnson_cook"; }
  bool rate_dependent() const override { return C_ != 0.0; }
  bool needs_temperature() const override { return true; }
  double reference_shear_modulus() const override { return G_; }
  double shear_modulus(const StrengthState &) const override { return G_; }
  double yield_stress(const StrengthState &s) const override;

 private:
  double G_, A_, B_, n_, C_, m_, eps0_dot_, T_room_, T_melt_;
};

}    // namespace SPHFailure

#endif
