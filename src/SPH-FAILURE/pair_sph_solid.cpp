/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   pair sph/solid: SPH equations of motion for solids and fluids.

   With W_ij = W(|x_i - x_j|, h_ij), h_ij = (h_i + h_j)/2 (symmetric, so that
   momentum and energy are conserved pair by pair on a half list), the
   volume-weighted symmetric form (Monaghan 1992, ARAA 30, 543, eq. 3.8;
   Colagrossi & Landrini 2003, JCP 191, 448) that stays robust across
   density jumps such as material interfaces:
     dv_i/dt   = -sum_j m_j ((P_i + P_j)/(rho_i rho_j) + Pi_ij) grad_i W_ij
     de_i/dt   =  sum_j m_j (P_i/(rho_i rho_j) + Pi_ij/2) v_ij . grad_i W_ij
     drho_i/dt =  rho_i sum_j (m_j/rho_j) v_ij . grad_i W_ij   (= -rho div v)
   The energy equation is the work of the momentum equation's forces, so
   sum_i m_i (v_i^2/2 + e_i) is conserved exactly in continuous time.
   Monaghan & Gingold (1983) viscosity, Monaghan (1992) eq. 4.2:
     Pi_ij = (-alpha c_ij mu_ij + beta mu_ij^2) / rho_ij  for v_ij . x_ij < 0
     mu_ij = h_ij v_ij . x_ij / (r_ij^2 + 0.01 h_ij^2)
   Optional summation density rho_i = sum_j m_j W_ij (including j = i).
------------------------------------------------------------------------- */

#include "pair_sph_solid.h"

#include "sph_fragment_defs.h"
#include "sph_neigh_request.h"
#include "sph_rk.h"
#include "sph_solid_math.h"
#include "sph_solid_state.h"
#include "sphfailure_links.h"

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <dlfcn.h>
#include <type_traits>

#if defined(_OPENMP)
#include <omp.h>
#endif

using namespace LAMMPS_NS;
using namespace SPHFailure;

static constexpr double kViscosityEps = 0.01;    // Monaghan (1992): 0.01 h^2 in mu_ij
static constexpr double kViscosityMax = 100.0;    // largest alpha and beta accepted

// Monaghan-Gingold viscosity Pi_ij (Monaghan 1992, eq. 4.2), zero for receding pairs
static inline double monaghan_viscosity(double alpha, double beta, double hij, double vdotr,
                                        double rsq, double ci, double cj, double rhoi,
                                        double rhoj)
{
  if (vdotr >= 0.0) return 0.0;
  // mu = h v.x / den, Pi = (-alpha c mu + beta mu^2) / rho, with one division
  const double den = rsq + kViscosityEps * hij * hij;
  const double hv = hij * vdotr;
  return 2.0 * hv * (-alpha * 0.5 * (ci + cj) * den + beta * hv) / (den * den * (rhoi + rhoj));
}

#if SPHFAILURE_VECTOR_CRK
// Vectors of the CRKSPH force pass: a 3-vector (padded) in 4 doubles, one
// AVX register (two SSE2 registers in the baseline build), a 2-vector in 2
// doubles.  Every helper is inlined, so no vector crosses a call (GCC's
// -Wpsabi note about the ABI of such calls is off in CMakeLists.txt)
namespace {
#define SPHF_VINLINE inline __attribute__((always_inline))
typedef double v4d __attribute__((vector_size(32)));
typedef double v2d __attribute__((vector_size(16)));
template <int DIM> struct CrkVec {
  using V = std::conditional_t<DIM == 3, v4d, v2d>;
  static constexpr int kCol = DIM == 3 ? 4 : 2;    // a column in the node record
  static SPHF_VINLINE V load(const double *p)
  {
    V v;
    std::memcpy(&v, p, sizeof v);
    return v;
  }
  static SPHF_VINLINE void store(double *p, V v) { std::memcpy(p, &v, sizeof v); }
  static SPHF_VINLINE V splat(double s) { return V{} + s; }
  template <int K> static SPHF_VINLINE V lane(V v)
  {
    if constexpr (DIM == 3)
      return __builtin_shufflevector(v, v, K, K, K, K);
    else
      return __builtin_shufflevector(v, v, K, K);
  }
  // the 4th place of a 3-D vector cleared
  static SPHF_VINLINE V pad(V v)
  {
    if constexpr (DIM == 3)
      return __builtin_shufflevector(v, V{}, 0, 1, 2, 7);
    else
      return v;
  }
  static SPHF_VINLINE double sum(V v)
  {
    if constexpr (DIM == 3)
      return v[0] + v[1] + v[2];
    else
      return v[0] + v[1];
  }
  // sum_b col_b x_b of the DIM columns at p (kCol apart)
  static SPHF_VINLINE V columns_times(const double *p, V x)
  {
    V r = load(p) * lane<0>(x) + load(p + kCol) * lane<1>(x);
    if constexpr (DIM == 3) r += load(p + 2 * kCol) * lane<2>(x);
    return r;
  }
  // the in-plane (2-D) or whole (3-D) part of the row-major 3x3 L, which
  // the outer products a (x) b change: rows 0 and 1 at [0, 2) and [3, 5) in
  // 2-D; the elements [0, 4), [4, 8) and 8 in 3-D
  struct Outer {
    V lo{}, hi{};
    double last = 0.0;
    static SPHF_VINLINE void parts(V a, V b, V &lo, V &hi, double &last)
    {
      if constexpr (DIM == 3) {
        lo = __builtin_shufflevector(a, a, 0, 0, 0, 1) * __builtin_shufflevector(b, b, 0, 1, 2, 0);
        hi = __builtin_shufflevector(a, a, 1, 1, 2, 2) * __builtin_shufflevector(b, b, 1, 2, 0, 1);
        last = a[2] * b[2];
      } else {
        lo = lane<0>(a) * b;
        hi = lane<1>(a) * b;
        last = 0.0;
      }
    }
    SPHF_VINLINE void subtract(V a, V b)
    {
      V l, h;
      double e;
      parts(a, b, l, h, e);
      lo -= l;
      hi -= h;
      last -= e;
    }
    // L += a (x) b, or the accumulated sum when a and b are absent
    static SPHF_VINLINE void add_to(double *L, V lo, V hi, double last)
    {
      constexpr int second = DIM == 3 ? 4 : 3;
      store(L, load(L) + lo);
      store(L + second, load(L + second) + hi);
      if constexpr (DIM == 3) L[8] += last;
    }
    static SPHF_VINLINE void add_outer(double *L, V a, V b)
    {
      V l, h;
      double e;
      parts(a, b, l, h, e);
      add_to(L, l, h, e);
    }
  };
};
#undef SPHF_VINLINE
}    // namespace
#endif

// the viscous v_ij . x_ij of the CRKSPH viscosity with the velocities
// reconstructed to the midpoint (the limited viscosity of Frontiere, Raskin
// & Owen 2017; see eval_crk): g_i, g_j are the projections
// (x_ij / 2) . L . (x_ij / 2) of each node's last velocity gradient; the van Leer limiter of min(g_i/g_j, g_j/g_i) is 0 for
// opposite signs, else 4 r / (1 + r)^2 of r = g_i / g_j, which is
// 4 g_i g_j / (g_i + g_j)^2, the same for r and 1/r (one division)
template <int DIM>
static inline double limited_vdotr(double vdotr, double gradi, double gradj, double rsq, double Vi,
                                   double Vj)
{
  double phi = 0.0;
  const double gigj = gradi * gradj;
  if (gigj > 0.0) {
    const double gsum = gradi + gradj;
    phi = 4.0 * gigj / (gsum * gsum);
  }
  // points closer than their spacing get the full viscosity back,
  // smoothly (a rational form of exp(-s^2), s = (spc - r) / (0.2 spc))
  const double vmean = 0.5 * (Vi + Vj);
  if (phi > 0.0 && (DIM == 3 ? rsq * rsq * rsq < vmean * vmean : rsq < vmean)) {
    const double r = std::sqrt(rsq);
    const double spc = DIM == 3 ? std::cbrt(vmean) : std::sqrt(vmean);
    const double s = (spc - r) / (0.2 * spc), s2 = s * s;
    phi /= 1.0 + s2 * (1.0 + s2 * (0.5 + s2 / 6.0));
  }
  // (v_ij - phi (L_i + L_j) x_ij / 2) . x_ij
  return vdotr - 2.0 * phi * (gradi + gradj);
}

// the compressive contact of a CRKSPH pair of two fragments (or across a
// crack): the plain kernel gradient 2 gw x_ij, the pressures cut at zero,
// and a unilateral volumetric rate (see eval_solid); node j's shares go to
// dej and drhoj unless they are null (a ghost without newton)
template <int DIM>
static inline void crk_contact(double a_visc, double b_visc, double hij, double vdotr, double rsq,
                               double ci, double cj, double rhoi, double rhoj, double pres_i,
                               double pres_j, double Vi, double Vj, double inv_mi, double inv_mj,
                               double gw, const double *d, const double *dv, double *fij,
                               double &dei, double &divi, double *dej, double *drhoj)
{
  const double VV = Vi * Vj;
  const double visc = monaghan_viscosity(a_visc, b_visc, hij, vdotr, rsq, ci, cj, rhoi, rhoj);
  const double Q = rhoi * rhoj * visc;
  const double pi_c = MAX(pres_i, 0.0), pj_c = MAX(pres_j, 0.0);
  double vG = 0.0;
  for (int a = 0; a < DIM; a++) {
    const double G = 2.0 * gw * d[a];
    fij[a] = -0.5 * VV * (pi_c + pj_c + Q) * G;
    vG += dv[a] * G;
  }
  dei += 0.5 * VV * (pj_c + 0.5 * Q) * vG * inv_mi;
  const double rate = vdotr * gw;    // > 0 when approaching
  if (rate > 0.0 || pres_i > 0.0) divi += Vj * rate;
  if (dej) {
    *dej += 0.5 * VV * (pi_c + 0.5 * Q) * vG * inv_mj;
    if (rate > 0.0 || pres_j > 0.0) *drhoj += Vi * rhoj * rate;
  }
}

// what the scalar CRKSPH force pass reads of a node record (CRKNodeLayout):
// sigma as [xx yy zz xy xz yz], the corrected kernel gradient, and in 3-D
// the quadratic form x.L.x of the last velocity gradient
template <int DIM> static inline void node_sigma(const double *p, double *s)
{
  using Node = CRKNodeLayout<DIM>;
  const double *T = p + Node::kT;    // column b at DIM b (4 b in 3-D)
  if constexpr (DIM == 3) {
    s[0] = T[0], s[1] = T[5], s[2] = T[10], s[3] = T[1], s[4] = T[2], s[5] = T[6];
  } else {
    // the in-plane components, which are all that the 2-D sums read
    s[0] = T[0], s[1] = T[3], s[3] = T[1], s[2] = s[4] = s[5] = 0.0;
  }
}

template <int DIM>
static inline void node_gradient(const double *corr, const double *x, double W, double gw,
                                 double *grad)
{
  if constexpr (DIM == 3)
    RKPairColumns3::gradient(corr, x, W, gw, grad);
  else
    RKPairColumns2::gradient(corr, x, W, gw, grad);
}

template <int DIM> static inline double node_quadratic(const double *p, const double *x)
{
  constexpr int col = DIM == 3 ? 4 : 2;
  const double *Q = p + CRKNodeLayout<DIM>::kQ;    // column b at col b
  double q = 0.0;
  for (int b = 0; b < DIM; b++) {
    double Qx = 0.0;
    for (int a = 0; a < DIM; a++) Qx += Q[col * b + a] * x[a];
    q += Qx * x[b];
  }
  return q;
}

// an address inside this shared object, to find the folder it was installed in
static void plugin_location_anchor() {}

/* ---------------------------------------------------------------------- */

PairSPHSolid::PairSPHSolid(LAMMPS *lmp) :
    Pair(lmp), eta_max(0.0), state(nullptr), nmax_art(0), artstress(nullptr), spacing(nullptr),
    nmax_rk(0), rk_moments(nullptr), rk_node(nullptr), rk_msize(0), rk_csize(0), rk_nstride(0),
    rk_pair_kernel(nullptr), rk_pair_j(nullptr),
    rk_pair_count(nullptr), rk_pair_first(nullptr), nmax_rk_pairs(0), nmax_rk_list(0),
    pair_comm(COMM_FRAGMENT), nthreads(1)
{
  single_enable = 0;
  restartinfo = 0;
  one_coeff = 1;
  manybody_flag = 1;
  kernel_name = "cubic";
  alpha = 1.0;
  beta = 2.0;
  summation = false;
  tensile_eps = 0.0;
  tensile_n = 4.0;
  corrected = false;
  separate_every = 0;
  separate_compute = nullptr;
  cracks_setting = CRACKS_AUTO;
  cracks = CRACKS_NONE;
  list_full = nullptr;
  crack_active = false;
  solid_path = false;
  // the default from the study of doc/pair_sph_solid.rst ("Choosing a formulation")
  formulation = CRK;
  limiter = true;
  crk_consistent = true;
  crk_momentum_given = false;
  limiter_given = false;
  // refreshed fragment IDs, or the CRKSPH corrections, to the ghosts; the
  // ghosts' CRKSPH moments to their owners
  comm_forward = RKCorrection<3>::kSize;
  comm_reverse = RKMoments<3>::kSize;
}

PairSPHSolid::~PairSPHSolid()
{
  if (allocated) {
    memory->destroy(setflag);
    memory->destroy(cutsq);
  }
  memory->destroy(artstress);
  memory->destroy(spacing);
  memory->destroy(rk_moments);
  memory->destroy(rk_node);
  memory->destroy(rk_pair_kernel);
  memory->destroy(rk_pair_j);
  memory->destroy(rk_pair_count);
  memory->destroy(rk_pair_first);
  for (auto &t : thread_accum) {
    memory->destroy(t.f);
    memory->destroy(t.de);
    memory->destroy(t.drho);
    memory->destroy(t.L);
    memory->destroy(t.B);
    memory->destroy(t.moments);
  }
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::allocate()
{
  allocated = 1;
  const int n = atom->ntypes + 1;
  memory->create(setflag, n, n, "pair:setflag");
  memory->create(cutsq, n, n, "pair:cutsq");
  for (int i = 0; i < n; i++)
    for (int j = 0; j < n; j++) setflag[i][j] = 0;
}

/* ----------------------------------------------------------------------
   pair_style sph/solid [kernel NAME] [alpha A] [beta B] [density continuity|summation]
------------------------------------------------------------------------- */

void PairSPHSolid::settings(int narg, char **arg)
{
  int iarg = 0;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg)
      error->all(FLERR, "Pair style sph/solid keyword {}: missing value", key);
    const std::string val = arg[iarg + 1];
    if (key == "kernel") {
      const auto known = Kernel::names();
      if (std::find(known.begin(), known.end(), val) == known.end())
        error->all(FLERR,
                   "Pair style sph/solid keyword kernel: unknown kernel '{}' (expected {})", val,
                   Kernel::known_names());
      kernel_name = val;
    } else if (key == "alpha" || key == "beta") {
      const double v = utils::numeric(FLERR, val, false, lmp);
      // the time step h / (c (1 + 1.2 alpha) + 1.2 beta h |div v|) falls as
      // 1/alpha: at alpha = 100 a run takes 55 times the steps of the usual
      // alpha = 1, beta = 2 (Monaghan 1992), and the viscosity nu ~ alpha c h / 8
      // diffuses momentum across a body 50 h wide within a few sound
      // crossings; at 1e300 the time step stalls near 1e-308
      if (v < 0.0 || v > kViscosityMax)
        error->all(FLERR, "Pair style sph/solid keyword {}: expected a value >= 0 and <= {}, got {}",
                   key, kViscosityMax, v);
      (key == "alpha" ? alpha : beta) = v;
    } else if (key == "tensile") {
      if (iarg + 2 >= narg)
        error->all(FLERR, "Pair style sph/solid keyword tensile: expected 'tensile EPS N'");
      tensile_eps = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      tensile_n = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (tensile_eps < 0.0 || tensile_eps > 1.0)
        error->all(FLERR, "Pair style sph/solid keyword tensile: EPS must be in [0, 1], got {}",
                   tensile_eps);
      if (tensile_n <= 0.0)
        error->all(FLERR, "Pair style sph/solid keyword tensile: N must be > 0, got {}", tensile_n);
      iarg += 3;
      continue;
    } else if (key == "separate") {
      if (iarg + 2 >= narg)
        error->all(FLERR, "Pair style sph/solid keyword separate: expected 'separate COMPUTE_ID N'");
      separate_id = arg[iarg + 1];
      if (utils::strmatch(separate_id, "^c_")) separate_id = separate_id.substr(2);
      separate_every = utils::inumeric(FLERR, arg[iarg + 2], false, lmp);
      if (separate_every <= 0)
        error->all(FLERR, "Pair style sph/solid keyword separate: N must be a step count > 0, got {}",
                   separate_every);
      iarg += 3;
      continue;
    } else if (key == "cracks") {
      if (val == "none")
        cracks_setting = CRACKS_NONE;
      else if (val == "pair")
        cracks_setting = CRACKS_PAIR;
      else if (val == "visibility")
        cracks_setting = CRACKS_VISIBILITY;
      else if (val == "auto")
        cracks_setting = CRACKS_AUTO;
      else
        error->all(FLERR,
                   "Pair style sph/solid keyword cracks: expected auto, none, pair or visibility, "
                   "got '{}'",
                   val);
    } else if (key == "gradient") {
      if (val == "plain")
        corrected = false;
      else if (val == "corrected")
        corrected = true;
      else
        error->all(FLERR,
                   "Pair style sph/solid keyword gradient: expected plain or corrected, got '{}'",
                   val);
    } else if (key == "formulation") {
      if (val == "standard")
        formulation = STANDARD;
      else if (val == "crk")
        formulation = CRK;
      else
        error->all(FLERR,
                   "Pair style sph/solid keyword formulation: expected standard or crk, got '{}'",
                   val);
    } else if (key == "crk_momentum") {
      if (val == "symmetric")
        crk_consistent = false;
      else if (val == "consistent")
        crk_consistent = true;
      else
        error->all(FLERR,
                   "Pair style sph/solid keyword crk_momentum: expected symmetric or consistent, "
                   "got '{}'",
                   val);
      crk_momentum_given = true;
    } else if (key == "limiter") {
      limiter = utils::logical(FLERR, val, false, lmp) == 1;
      limiter_given = true;
    } else if (key == "density") {
      if (val == "continuity")
        summation = false;
      else if (val == "summation")
        summation = true;
      else
        error->all(FLERR,
                   "Pair style sph/solid keyword density: expected continuity or summation, got '{}'",
                   val);
    } else {
      error->all(FLERR,
                 "Unknown pair style sph/solid keyword '{}' (expected kernel, alpha, beta, density, "
                 "tensile, gradient, separate, cracks, formulation, crk_momentum or limiter)",
                 key);
    }
    iarg += 2;
  }
}

/* ----------------------------------------------------------------------
   pair_coeff * * FILE mat_1 ... mat_ntypes   (NULL for types without SPH)
------------------------------------------------------------------------- */

void PairSPHSolid::coeff(int narg, char **arg)
{
  const int ntypes = atom->ntypes;
  if (narg != 3 + ntypes)
    error->all(FLERR,
               "Pair coeff sph/solid: expected 'pair_coeff * * FILE' followed by one material "
               "name (or NULL) for each of the {} atom types, got {} arguments",
               ntypes, narg);
  if (strcmp(arg[0], "*") != 0 || strcmp(arg[1], "*") != 0)
    error->all(FLERR, "Pair coeff sph/solid: the first two arguments must be '* *', got '{} {}'",
               arg[0], arg[1]);
  if (!allocated) allocate();

  std::vector<std::string> wanted;
  std::vector<int> type2mat(ntypes + 1, -1);
  for (int t = 1; t <= ntypes; t++) {
    const std::string name = arg[2 + t];
    if (name == "NULL") continue;
    int idx = -1;
    for (size_t k = 0; k < wanted.size(); k++)
      if (wanted[k] == name) idx = static_cast<int>(k);
    if (idx < 0) {
      wanted.push_back(name);
      idx = static_cast<int>(wanted.size()) - 1;
    }
    type2mat[t] = idx;
  }
  if (wanted.empty()) error->all(FLERR, "Pair coeff sph/solid: every atom type is NULL");

  const std::string material_file = resolve_file(arg[2]);
  try {
    table.assign(material_file, MaterialFile::read(material_file, update->unit_style, wanted),
                 type2mat);
  } catch (SPHInputError &e) {
    error->all(FLERR, "Pair coeff sph/solid: {}", e.what());
  }
  for (int i = 1; i <= ntypes; i++)
    for (int j = i; j <= ntypes; j++) setflag[i][j] = 1;

  if (comm->me == 0) {
    for (int t = 1; t <= ntypes; t++)
      if (const Material *mat = table.of_type(t)) {
        const auto &m = *mat;
        utils::logmesg(lmp, "pair sph/solid: type {} = material '{}' (eos {}, strength {}) from {}\n",
                       t, m.name, m.eos_name, m.strength_name, material_file);
      }
  }
}

/* ----------------------------------------------------------------------
   material files: as given, in LAMMPS_POTENTIALS, or installed beside the plugin
------------------------------------------------------------------------- */

std::string PairSPHSolid::resolve_file(const std::string &file) const
{
  std::string path = utils::get_potential_file_path(file);
  if (!path.empty()) return path;
  Dl_info info;
  if (dladdr(reinterpret_cast<void *>(&plugin_location_anchor), &info) &&
      info.dli_fname) {
    std::string dir = info.dli_fname;
    dir = dir.substr(0, dir.find_last_of('/'));
    const std::string candidate = dir + "/potentials/" + file;
    if (FILE *fp = fopen(candidate.c_str(), "r")) {
      fclose(fp);
      return candidate;
    }
  }
  error->all(FLERR,
             "Pair coeff sph/solid: cannot open material file '{}' (looked in the current "
             "directory, LAMMPS_POTENTIALS and the package's potentials folder)",
             file);
  return {};
}

/* ---------------------------------------------------------------------- */

/* ----------------------------------------------------------------------
   step 2 of the initialisation order (sph_solid_state.h): the kernel into
   the table, then configure and prepare the state before init_one needs
   the smoothing-length caps
------------------------------------------------------------------------- */

void PairSPHSolid::init_style()
{
  if (!table.assigned()) error->all(FLERR, "Pair style sph/solid: pair_coeff has not been set");
  if (strcmp(update->unit_style, "si") != 0 && strcmp(update->unit_style, "cgs") != 0)
    error->all(FLERR, "Pair style sph/solid requires units si or cgs, not {}", update->unit_style);
  try {
    table.set_kernel(kernel_name, domain->dimension);
  } catch (SPHInputError &e) {
    error->all(FLERR, "Pair style sph/solid: {}", e.what());
  }
  eta_max = table.kernel().eta_max();
  state = &SPHFailureLinks::solid_state(lmp, "Pair style sph/solid (fix sph/solid owns rho, e and h)");

  separate_compute = nullptr;
  if (separate_every > 0) {
    separate_compute = modify->get_compute_by_id(separate_id);
    if (!separate_compute)
      error->all(FLERR, "Pair style sph/solid keyword separate: no compute with ID '{}'",
                 separate_id);
    if (!separate_compute->peratom_flag || separate_compute->size_peratom_cols != 0)
      error->all(FLERR,
                 "Pair style sph/solid keyword separate: compute '{}' does not give a per-atom "
                 "vector of fragment IDs",
                 separate_id);
  }
  if (formulation == CRK && corrected)
    error->all(FLERR, "Pair style sph/solid: formulation crk (the default) cannot be combined "
               "with gradient corrected: the reproducing kernel is already linearly consistent "
               "(use formulation standard for the corrected standard gradient)");
  if (formulation != CRK && crk_momentum_given)
    error->all(FLERR, "Pair style sph/solid: keyword crk_momentum needs formulation crk");
  if (formulation != CRK && limiter_given)
    error->all(FLERR, "Pair style sph/solid: keyword limiter needs formulation crk (the standard "
               "formulation has no velocity reconstruction)");
  if (formulation == CRK && domain->dimension == 1)
    error->all(FLERR, "Pair style sph/solid: formulation crk needs dimension 2 or 3");
  // a fix sph/damage in mode breed carries the failed material by bred
  // damaged nodes that sit on their parents: as crack nodes they would cut
  // every pair of their parent, so breeding and the crack criteria exclude
  // each other
  const auto damage_fixes = modify->get_fix_by_style("^sph/damage$");
  std::string breeding_fix;
  for (auto *dmg : damage_fixes) {
    int dim = 0;
    if (dmg->extract("bred_types", dim) && dim == 1) breeding_fix = dmg->id;
  }
  cracks = cracks_setting;
  if (cracks == CRACKS_AUTO)
    cracks = (damage_fixes.empty() || !breeding_fix.empty()) ? CRACKS_NONE : CRACKS_VISIBILITY;
  if (cracks != CRACKS_NONE && !breeding_fix.empty())
    error->all(FLERR,
               "Pair style sph/solid keyword cracks {}: cannot be combined with fix sph/damage "
               "'{}' in mode breed (its damaged nodes sit on their parents and would cut their "
               "pairs; use cracks none or auto, or mode convert)",
               cracks == CRACKS_PAIR ? "pair" : "visibility", breeding_fix);
  // the CRKSPH loop is the full-stress loop for fluids and solids alike
  solid_path = formulation == CRK || table.any_strength() || tensile_eps > 0.0 || corrected ||
      separate_every > 0 || cracks != CRACKS_NONE;
  rk_msize = domain->dimension == 3 ? RKMoments<3>::kSize : RKMoments<2>::kSize;
  rk_csize = domain->dimension == 3 ? NodeLayout<3>::kCorrSize : NodeLayout<2>::kCorrSize;
  rk_nstride = domain->dimension == 3 ? node_stride<3>() : node_stride<2>();

  PairPhysics physics;
  physics.materials = &table;
  physics.solid = solid_path;
  physics.correction = corrected;
  physics.separate = separate_every > 0;
  physics.summation = summation;
  physics.pair_work = formulation == CRK && !crk_consistent;
  physics.last_gradient = formulation == CRK && limiter;
  physics.alpha = alpha;
  physics.beta = beta;
  state->configure(physics);
  state->prepare();
  neighbor->add_request(this);
  // the failed neighbours of a node must all be known on its rank, which a
  // half list does not give (with newton on, a pair with a ghost is listed on
  // one of the two ranks only)
  // (no reset of list_full: LAMMPS keeps the lists, without calling
  // init_list again, when the requests have not changed since the last init)
  if (cracks == CRACKS_VISIBILITY) neighbor->add_request(this, NeighConst::REQ_FULL)->set_id(1);
}

void PairSPHSolid::init_list(int id, NeighList *ptr)
{
  if (id == 1)
    list_full = ptr;
  else
    list = ptr;
}

/* ----------------------------------------------------------------------
   cracks: the failed nodes among local and ghost atoms (damage is
   forward-communicated with the state), and for the visibility criterion
   the failed neighbours of every local atom
------------------------------------------------------------------------- */

void PairSPHSolid::find_cracks()
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const double *damage = state->damage;
  const int *type = atom->type;
  const int *t2m = table.type_map();
  failed.resize(nall);
  bigint nfailed = 0;
  for (int i = 0; i < nall; i++) {
    failed[i] = (t2m[type[i]] >= 0 && damage[i] >= SPHFailure::kFragmentDefaultThreshold) ? 1 : 0;
    nfailed += failed[i];
  }
  crack_active = nfailed > 0;
  if (!crack_active || cracks != CRACKS_VISIBILITY) {
    crack_nfailed = -1;
    return;
  }

  // Per local atom, the failed nodes that may lie between it and a partner.
  // Between re-neighbourings an index names the same atom and a failed node
  // stays failed, so the lists change only when the neighbour lists are
  // rebuilt or more nodes have failed; positions and spacings are read anew
  // every step.
  double **x = atom->x;
  const bool rebuilt = update->setupflag || neighbor->lastcall == update->ntimestep ||
      nall != crack_nall;
  if (rebuilt || nfailed != crack_nfailed) {
    crack_nfailed = nfailed;
    crack_nall = nall;
    // a node between i and j is closer to i than j, which is within the pair
    // cutoff of i's type (the support of the capped h), plus the motion
    // until the next re-neighbouring
    const int ntypes = atom->ntypes;
    std::vector<double> reach2(ntypes + 1, 0.0);
    for (int it = 1; it <= ntypes; it++) {
      for (int jt = 1; jt <= ntypes; jt++) reach2[it] = std::max(reach2[it], cutsq[it][jt]);
      reach2[it] = std::pow(std::sqrt(reach2[it]) + neighbor->skin, 2);
    }
    crack_begin.assign(nlocal, 0);
    crack_end.assign(nlocal, 0);
    crack_index.clear();
    const int inum = list_full->inum;
    const int *ilist = list_full->ilist;
    const int *numneigh = list_full->numneigh;
    int **firstneigh = list_full->firstneigh;
    for (int ii = 0; ii < inum; ii++) {
      const int i = ilist[ii];
      crack_begin[i] = static_cast<int>(crack_index.size());
      if (!failed[i]) {
        const int *jlist = firstneigh[i];
        for (int jj = 0; jj < numneigh[i]; jj++) {
          const int f = jlist[jj] & NEIGHMASK;
          if (!failed[f]) continue;
          const double dx = x[f][0] - x[i][0], dy = x[f][1] - x[i][1], dz = x[f][2] - x[i][2];
          if (dx * dx + dy * dy + dz * dz < reach2[type[i]]) crack_index.push_back(f);
        }
      }
      crack_end[i] = static_cast<int>(crack_index.size());
    }
  }

  // the points of this step, contiguous: x, y, z and the squared blocking radius
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const double *rho = state->rho;
  const int dim = domain->dimension;
  crack_points.resize(4 * crack_index.size());
  double *p = crack_points.data();
  for (const int f : crack_index) {
    p[0] = x[f][0];
    p[1] = x[f][1];
    p[2] = x[f][2];
    p[3] = SPHFailure::crack_block_radius_sq((rmass ? rmass[f] : mass[type[f]]) / rho[f], dim);
    p += 4;
  }
}

// the support of W(r, h_ij) with h_ij <= (hcap_i + hcap_j)/2
double PairSPHSolid::init_one(int i, int j)
{
  return table.kernel().support(0.5 * (state->h_cap(i) + state->h_cap(j)));
}

/* ---------------------------------------------------------------------- */

void PairSPHSolid::compute(int eflag, int vflag)
{
  ev_init(eflag, vflag);
  if (separate_every > 0) refresh_fragments();
  crack_active = false;
  if (cracks != CRACKS_NONE) find_cracks();
  if (tensile_eps > 0.0) artificial_stress_all();

  if (force->newton_pair)
    dispatch<1>();
  else
    dispatch<0>();

  // the pair's energy is the internal energy sum m e, so that thermo etotal
  // (kinetic + internal) is the conserved total energy
  if (eflag_either) {
    const int nlocal = atom->nlocal;
    const int *type = atom->type;
    const double *rmass = atom->rmass;
    const double *mass = atom->mass;
    const int *t2m = table.type_map();
    for (int i = 0; i < nlocal; i++) {
      if (t2m[type[i]] < 0) continue;
      const double u = (rmass ? rmass[i] : mass[type[i]]) * state->energy[i];
      if (eflag_global) eng_vdwl += u;
      if (eflag_atom) eatom[i] += u;
    }
  }
  if (vflag_fdotr) virial_fdotr_compute();
}

/* ----------------------------------------------------------------------
   every N steps (and at setup): fragment IDs of local atoms from the
   separate compute (e.g. sph/fragment/atom) into the state, which migrates
   them and sends them to ghosts; the new values go to the ghosts now
------------------------------------------------------------------------- */

void PairSPHSolid::refresh_fragments()
{
  const bigint step = update->ntimestep;
  if (step % separate_every != 0 && !update->setupflag) return;
  modify->clearstep_compute();
  if (!(separate_compute->invoked_flag & Compute::INVOKED_PERATOM)) {
    separate_compute->compute_peratom();
    separate_compute->invoked_flag |= Compute::INVOKED_PERATOM;
  }
  const double *ids = separate_compute->vector_atom;
  double *fragment = state->fragment;
  for (int i = 0; i < atom->nlocal; i++) fragment[i] = ids ? ids[i] : 0.0;
  modify->addstep_compute((step / separate_every + 1) * separate_every);
  comm->forward_comm(this);
}

int PairSPHSolid::rk_corr_offset() const
{
  return domain->dimension == 3 ? NodeLayout<3>::kCorr : NodeLayout<2>::kCorr;
}

int PairSPHSolid::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  if (pair_comm == COMM_RK_CORRECTION) {
    int m = 0;
    for (int k = 0; k < n; k++) {
      const double *corr = rk_node + (bigint) list[k] * rk_nstride + rk_corr_offset();
      for (int c = 0; c < rk_csize; c++) buf[m++] = corr[c];
    }
    return m;
  }
  const double *fragment = state->fragment;
  for (int k = 0; k < n; k++) buf[k] = fragment[list[k]];
  return n;
}

void PairSPHSolid::unpack_forward_comm(int n, int first, double *buf)
{
  if (pair_comm == COMM_RK_CORRECTION) {
    int m = 0;
    for (int i = first; i < first + n; i++) {
      double *corr = rk_node + (bigint) i * rk_nstride + rk_corr_offset();
      for (int c = 0; c < rk_csize; c++) corr[c] = buf[m++];
    }
    return;
  }
  double *fragment = state->fragment;
  for (int k = 0; k < n; k++) fragment[first + k] = buf[k];
}

int PairSPHSolid::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int c = 0; c < rk_msize; c++) buf[m++] = rk_moments[i][c];
  return m;
}

void PairSPHSolid::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int k = 0; k < n; k++)
    for (int c = 0; c < rk_msize; c++) rk_moments[list[k]][c] += buf[m++];
}

/* ----------------------------------------------------------------------
   Monaghan (2000) artificial stress R and the particle spacing (m/rho)^(1/d)
   of every local and ghost atom, from the effective stress and density the
   state sent to the ghosts
------------------------------------------------------------------------- */

void PairSPHSolid::artificial_stress_all()
{
  if (atom->nmax > nmax_art) {
    nmax_art = atom->nmax;
    memory->destroy(artstress);
    memory->destroy(spacing);
    memory->create(artstress, nmax_art, 6, "pair:artstress");
    memory->create(spacing, nmax_art, "pair:spacing");
  }
  const int nall = atom->nlocal + atom->nghost;
  const int *type = atom->type;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *t2m = table.type_map();
  const int dim = domain->dimension;
  const double *rho = state->rho;
  double **sig = state->sigma;
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1) schedule(static)
#endif
  for (int i = 0; i < nall; i++) {
    if (t2m[type[i]] < 0) continue;
    artificial_stress(sig[i], tensile_eps, artstress[i]);
    const double m = rmass ? rmass[i] : mass[type[i]];
    // (V^(1/d) without pow: sqrt in 2-D, cbrt in 3-D)
    const double vol = (rho[i] > 0.0) ? m / rho[i] : 0.0;
    spacing[i] = (dim == 2) ? std::sqrt(vol) : (dim == 3 ? std::cbrt(vol) : vol);
  }
}

/* ----------------------------------------------------------------------
   the loops on one thread, or on nthreads (pair style sph/solid/omp): the
   list entries in contiguous chunks, the first thread adding to the real
   arrays and every other to its own, summed into them after the loop.  A
   pair virial (per-atom virial, or no f.r virial) runs on one thread: it is
   tallied per pair into shared sums.
------------------------------------------------------------------------- */

PairSPHSolid::Accum PairSPHSolid::shared_accum() const
{
  Accum a;
  a.f = atom->f;
  a.de = state->denergy;
  a.drho = state->drho;
  a.L = state->vgrad;
  a.B = state->bmat;
  a.moments = rk_moments;
  a.tally = evflag != 0;
  return a;
}

void PairSPHSolid::grow_thread_accum(unsigned parts)
{
  if (static_cast<int>(thread_accum.size()) < nthreads) thread_accum.resize(nthreads);
  const int nmax = atom->nmax;
  for (int t = 1; t < nthreads; t++) {
    ThreadAccum &a = thread_accum[t];
    if (a.nmax < nmax) {
      memory->destroy(a.f);
      memory->destroy(a.de);
      memory->destroy(a.drho);
      memory->destroy(a.L);
      memory->destroy(a.B);
      memory->destroy(a.moments);
      a.nmax = nmax;
      a.msize = 0;
    }
    if ((parts & ACC_F) && !a.f) memory->create(a.f, a.nmax, 3, "pair:thread_f");
    if ((parts & ACC_DE) && !a.de) memory->create(a.de, a.nmax, "pair:thread_de");
    if ((parts & ACC_DRHO) && !a.drho) memory->create(a.drho, a.nmax, "pair:thread_drho");
    if ((parts & ACC_L) && !a.L) memory->create(a.L, a.nmax, 9, "pair:thread_L");
    if ((parts & ACC_B) && !a.B) memory->create(a.B, a.nmax, 6, "pair:thread_B");
    if ((parts & ACC_MOMENTS) && a.msize != rk_msize) {
      memory->destroy(a.moments);
      memory->create(a.moments, a.nmax, rk_msize, "pair:thread_moments");
      a.msize = rk_msize;
    }
  }
}

template <class Body> void PairSPHSolid::run_loops(unsigned parts, Body body)
{
  const Accum shared = shared_accum();
  const int inum = list->inum;
  if (nthreads <= 1 || (evflag && vflag_either)) {
    body(shared, 0, inum);
    return;
  }
  grow_thread_accum(parts);
  const int nall = atom->nlocal + atom->nghost;
  const int nt = nthreads;
#if defined(_OPENMP)
#pragma omp parallel num_threads(nt)
#endif
  {
#if defined(_OPENMP)
    const int tid = omp_get_thread_num();
#else
    const int tid = 0;
#endif
    Accum acc = shared;
    acc.tally = false;    // only eflag: the pairs tally no energy (the fix's internal energy)
    if (tid > 0) {
      ThreadAccum &t = thread_accum[tid];
      auto zero = [nall](double *p, int n) {
        if (p) std::fill(p, p + static_cast<size_t>(nall) * n, 0.0);
      };
      if (parts & ACC_F) zero(t.f[0], 3);
      if (parts & ACC_DE) zero(t.de, 1);
      if (parts & ACC_DRHO) zero(t.drho, 1);
      if (parts & ACC_L) zero(t.L[0], 9);
      if (parts & ACC_B) zero(t.B[0], 6);
      if (parts & ACC_MOMENTS) zero(t.moments[0], rk_msize);
      acc.f = t.f;
      acc.de = t.de;
      acc.drho = t.drho;
      acc.L = t.L;
      acc.B = t.B;
      acc.moments = t.moments;
    }
    const int lo = static_cast<int>(static_cast<bigint>(inum) * tid / nt);
    const int hi = static_cast<int>(static_cast<bigint>(inum) * (tid + 1) / nt);
    body(acc, lo, hi);
#if defined(_OPENMP)
#pragma omp barrier
#pragma omp for schedule(static)
#endif
    for (int i = 0; i < nall; i++) {
      for (int t = 1; t < nt; t++) {
        const ThreadAccum &a = thread_accum[t];
        if (parts & ACC_F)
          for (int k = 0; k < 3; k++) shared.f[i][k] += a.f[i][k];
        if (parts & ACC_DE) shared.de[i] += a.de[i];
        if (parts & ACC_DRHO) shared.drho[i] += a.drho[i];
        if (parts & ACC_L)
          for (int k = 0; k < 9; k++) shared.L[i][k] += a.L[i][k];
        if (parts & ACC_B)
          for (int k = 0; k < 6; k++) shared.B[i][k] += a.B[i][k];
        if (parts & ACC_MOMENTS)
          for (int k = 0; k < rk_msize; k++) shared.moments[i][k] += a.moments[i][k];
      }
    }
  }
}

template <int NEWTON> void PairSPHSolid::dispatch()
{
  // the loops are instantiated for every kernel of the package (PackageKernels)
  table.kernel().visit([&](const auto &shape) {
    using Shape = std::decay_t<decltype(shape)>;
    if (formulation == CRK)
      eval_crk_dispatch<Shape, NEWTON>(shape);
    else if (solid_path)
      eval_solid_dispatch<Shape, NEWTON>(shape);
    else
      run_loops(ACC_F | ACC_DE | ACC_DRHO, [&](const Accum &a, int lo, int hi) {
        eval_forces<Shape, NEWTON>(shape, a, lo, hi);
      });
  });
}

/* ----------------------------------------------------------------------
   momentum, energy and continuity equations (see the file header)
------------------------------------------------------------------------- */

template <class Shape, int NEWTON>
void PairSPHSolid::eval_forces(const Shape &shape, const Accum &acc, int iifrom, int iito)
{
  double **x = atom->x;
  double **f = acc.f;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const double *rho = state->rho;
  const double *p = state->pressure;
  const double *cs = state->soundspeed;
  const double *h = state->hsml;
  double **vest = state->vest;
  double *drho = acc.drho;
  double *de = acc.de;
  const int dim = domain->dimension;
  const double sigma = Shape::sigma(dim);
  const double eta2 = Shape::eta_max * Shape::eta_max;
  const double a_visc = alpha, b_visc = beta;
  const int *t2m = table.type_map();

  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    if (t2m[itype] < 0) continue;
    const double mi = rmass ? rmass[i] : mass[itype];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const double vxi = vest[i][0], vyi = vest[i][1], vzi = vest[i][2];
    const double hi = h[i], rhoi = rho[i], ci = cs[i], pi = p[i];
    // accumulated for i: force, sum_j V_j v_ij.gradW (= -div v), energy rate
    double fxi = 0.0, fyi = 0.0, fzi = 0.0, divi = 0.0, dei = 0.0;

    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int jtype = type[j];
      if (t2m[jtype] < 0) continue;
      const double dx = xi - x[j][0], dy = yi - x[j][1], dz = zi - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double hij = 0.5 * (hi + h[j]);
      const double hij2 = hij * hij;
      if (rsq >= eta2 * hij2 || rsq == 0.0) continue;
      const double r = std::sqrt(rsq);
      const double invh = 1.0 / hij;
      const double invh_d1 = dim == 3 ? invh * invh * invh * invh : invh * invh * invh;
      // grad_i W_ij = gw * (x_i - x_j)
      const double gw = sigma * invh_d1 * shape.df(r * invh) / r;

      const double dvx = vxi - vest[j][0], dvy = vyi - vest[j][1], dvz = vzi - vest[j][2];
      const double vdotr = dvx * dx + dvy * dy + dvz * dz;
      const double rhoj = rho[j];
      const double visc = monaghan_viscosity(a_visc, b_visc, hij, vdotr, rsq, ci, cs[j], rhoi, rhoj);
      const double mj = rmass ? rmass[j] : mass[jtype];
      const double inv_rhoij = 1.0 / (rhoi * rhoj);
      const double fpair = -mi * mj * ((pi + p[j]) * inv_rhoij + visc) * gw;
      const double rate = vdotr * gw;    // v_ij . grad_i W_ij

      fxi += fpair * dx;
      fyi += fpair * dy;
      fzi += fpair * dz;
      divi += mj / rhoj * rate;
      dei += mj * (pi * inv_rhoij + 0.5 * visc) * rate;
      if (NEWTON || j < nlocal) {
        f[j][0] -= fpair * dx;
        f[j][1] -= fpair * dy;
        f[j][2] -= fpair * dz;
        drho[j] += mi * rhoj / rhoi * rate;
        de[j] += mi * (p[j] * inv_rhoij + 0.5 * visc) * rate;
      }
      if (acc.tally) ev_tally(i, j, nlocal, NEWTON, 0.0, 0.0, fpair, dx, dy, dz);
    }
    f[i][0] += fxi;
    f[i][1] += fyi;
    f[i][2] += fzi;
    drho[i] += rhoi * divi;
    de[i] += dei;
  }
}

template <class Shape, int NEWTON>
void PairSPHSolid::eval_solid_dispatch(const Shape &shape)
{
  const bool tensile = tensile_eps > 0.0;
  const int code = (tensile ? 1 : 0) + (corrected ? 2 : 0) + (domain->dimension == 3 ? 4 : 0);
  const unsigned parts = ACC_F | ACC_DE | ACC_DRHO | ACC_L | (corrected ? ACC_B : 0u);
  // clang-format off
  switch (code) {
    case 0: run_loops(parts, [&](const Accum &a, int lo, int hi) { eval_solid<Shape, NEWTON, 0, 0, 2>(shape, a, lo, hi); }); break;
    case 1: run_loops(parts, [&](const Accum &a, int lo, int hi) { eval_solid<Shape, NEWTON, 1, 0, 2>(shape, a, lo, hi); }); break;
    case 2: run_loops(parts, [&](const Accum &a, int lo, int hi) { eval_solid<Shape, NEWTON, 0, 1, 2>(shape, a, lo, hi); }); break;
    case 3: run_loops(parts, [&](const Accum &a, int lo, int hi) { eval_solid<Shape, NEWTON, 1, 1, 2>(shape, a, lo, hi); }); break;
    case 4: run_loops(parts, [&](const Accum &a, int lo, int hi) { eval_solid<Shape, NEWTON, 0, 0, 3>(shape, a, lo, hi); }); break;
    case 5: run_loops(parts, [&](const Accum &a, int lo, int hi) { eval_solid<Shape, NEWTON, 1, 0, 3>(shape, a, lo, hi); }); break;
    case 6: run_loops(parts, [&](const Accum &a, int lo, int hi) { eval_solid<Shape, NEWTON, 0, 1, 3>(shape, a, lo, hi); }); break;
    default: run_loops(parts, [&](const Accum &a, int lo, int hi) { eval_solid<Shape, NEWTON, 1, 1, 3>(shape, a, lo, hi); });
  }
  // clang-format on
}

/* ----------------------------------------------------------------------
   solid mechanics: the same volume-weighted symmetric form with the full
   effective stress sigma = (1 - D) S - P I (Libersky & Petschek 1991;
   Gray, Monaghan & Swift 2001, eqs. 5-6 in the (sigma_i + sigma_j) /
   (rho_i rho_j) form):
     dv_i/dt = sum_j m_j [(sigma_i + sigma_j)/(rho_i rho_j) - Pi_ij I
                          + f_ij^n (R_i + R_j)/(rho_i rho_j)] . grad_i W_ij
     L_i     = -sum_j (m_j/rho_j) v_ij (x) grad_i W_ij      (velocity gradient)
   and de_i/dt = sigma_i : L_i / rho_i (added in fix sph/solid) plus half of
   the work of the viscous and artificial-stress terms, so that the total
   energy is conserved. f_ij = W(r_ij)/W(dp_ij), dp = particle spacing
   (Monaghan 2000, eq. 4.9). With the gradient correction, L_i is multiplied
   by B_i^-1, B_i = -sum_j (m_j/rho_j) x_ij (x) grad_i W_ij (Randles &
   Libersky 1996).
------------------------------------------------------------------------- */

template <class Shape, int NEWTON, int TENSILE, int CORRECTION, int DIM>
void PairSPHSolid::eval_solid(const Shape &shape, const Accum &acc, int iifrom, int iito)
{
  // symmetric tensors [xx yy zz xy xz yz]: index of component (a, b)
  static constexpr int kSym[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
  double **x = atom->x;
  double **f = acc.f;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const double *rho = state->rho;
  const double *cs = state->soundspeed;
  const double *h = state->hsml;
  double **vest = state->vest;
  double **sig = state->sigma;
  double **art = artstress;
  const double *dp = spacing;
  double *de = acc.de;
  double **L = acc.L;
  double **B = acc.B;
  const double *frag = (separate_every > 0) ? state->fragment : nullptr;
  const double *pres = state->pressure;
  double *drho_acc = acc.drho;    // only the contact pairs' volumetric rate
  const double sigma_d = Shape::sigma(DIM);
  const double eta2 = Shape::eta_max * Shape::eta_max;
  const double a_visc = alpha, b_visc = beta, n_art = tensile_n;
  const int n_int = (n_art == std::floor(n_art) && n_art <= 16.0) ? static_cast<int>(n_art) : 0;
  const int *t2m = table.type_map();

  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    if (t2m[itype] < 0) continue;
    const double mi = rmass ? rmass[i] : mass[itype];
    const double *xi = x[i];
    const double *vi = vest[i];
    const double hi = h[i], rhoi = rho[i], ci = cs[i];
    const double voli = mi / rhoi;
    const double *si = sig[i];
    double fi[3] = {0.0, 0.0, 0.0};
    double dei = 0.0, divi_contact = 0.0;
    double Li[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    double Bi[6] = {0, 0, 0, 0, 0, 0};

    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int jtype = type[j];
      if (t2m[jtype] < 0) continue;
      double d[3] = {0.0, 0.0, 0.0}, dv[3] = {0.0, 0.0, 0.0};
      double rsq = 0.0, vdotr = 0.0;
      for (int a = 0; a < DIM; a++) {
        d[a] = xi[a] - x[j][a];
        rsq += d[a] * d[a];
      }
      const double hij = 0.5 * (hi + h[j]);
      const double hij2 = hij * hij;
      if (rsq >= eta2 * hij2 || rsq == 0.0) continue;
      for (int a = 0; a < DIM; a++) {
        dv[a] = vi[a] - vest[j][a];
        vdotr += dv[a] * d[a];
      }
      const double r = std::sqrt(rsq);
      const double invh = 1.0 / hij;
      const double invh_d1 = DIM == 3 ? invh * invh * invh * invh : invh * invh * invh;
      const double q = r * invh;
      const double gw = sigma_d * invh_d1 * shape.df(q) / r;    // grad_i W_ij = gw x_ij

      const double rhoj = rho[j];
      const double visc = monaghan_viscosity(a_visc, b_visc, hij, vdotr, rsq, ci, cs[j], rhoi, rhoj);
      const double mj = rmass ? rmass[j] : mass[jtype];
      const double volj = mj / rhoj;
      const double inv_rhoij = 1.0 / (rhoi * rhoj);
      double fij[3] = {0.0, 0.0, 0.0};

      // atoms of two different fragments: compressive contact only (no
      // strength, no tension, no shear coupling): the pressure force of the
      // fluid form with max(P, 0), its volumetric strain rate, and the matching
      // p dV work, so that the contact is elastic and energy is conserved
      if ((frag && frag[i] != frag[j] && frag[i] > 0.0 && frag[j] > 0.0) ||
          (crack_active && crack_cut(i, j, x[i], x[j]))) {
        const double pi_c = MAX(pres[i], 0.0) * inv_rhoij, pj_c = MAX(pres[j], 0.0) * inv_rhoij;
        const double mm = -mi * mj * gw * (pi_c + pj_c + visc);
        for (int a = 0; a < DIM; a++) fij[a] = mm * d[a];
        const double rate = vdotr * gw;    // v_ij . grad_i W_ij, > 0 when approaching
        // a unilateral contact: its volumetric rate compresses a node, and
        // lets a compressed node relax, but an opening contact does not
        // stretch a node that is not in compression (that tension, at the
        // face of a crack, would pull the face apart)
        if (rate > 0.0 || pres[i] > 0.0) divi_contact += volj * rate;
        dei += mj * (pi_c + 0.5 * visc) * rate;
        if (NEWTON || j < nlocal) {
          if (rate > 0.0 || pres[j] > 0.0) drho_acc[j] += voli * rhoj * rate;
          de[j] += mi * (pj_c + 0.5 * visc) * rate;
        }
      } else {
        // T = (sigma_i + sigma_j)/(rho_i rho_j) (+ artificial stress)
        double T[6];
        const double *sj = sig[j];
        for (int k = 0; k < 6; k++) T[k] = (si[k] + sj[k]) * inv_rhoij;
        double heat = visc * vdotr;    // Pi v_ij.x_ij, times gw/2 below
        if (TENSILE) {
          const double w0 = shape.f(0.5 * (dp[i] + dp[j]) * invh);
          const double ratio = (w0 > 0.0) ? shape.f(q) / w0 : 0.0;
          double fn;
          if (n_int > 0) {    // integer exponent (the usual n = 4): no pow per pair
            fn = ratio;
            for (int k = 1; k < n_int; k++) fn *= ratio;
          } else {
            fn = std::pow(ratio, n_art);
          }
          const double *ai = art[i], *aj = art[j];
          const double sA = inv_rhoij * fn;
          // A = (R_i + R_j) f^n / (rho_i rho_j); its work A : (v_ij (x) x_ij) as
          // the diagonal and off-diagonal sums, apart (independent additions
          // instead of one chain of DIM^2)
          double hdiag = 0.0, hoff = 0.0;
          for (int a = 0; a < DIM; a++) {
            const double A = (ai[a] + aj[a]) * sA;
            T[a] += A;
            hdiag += A * dv[a] * d[a];
          }
          for (int a = 0; a < DIM; a++)
            for (int b = a + 1; b < DIM; b++) {
              const int k = kSym[a][b];
              const double A = (ai[k] + aj[k]) * sA;
              T[k] += A;
              hoff += A * (dv[a] * d[b] + dv[b] * d[a]);
            }
          heat -= hdiag + hoff;
        }
        const double mm = mi * mj * gw;
        for (int a = 0; a < DIM; a++) {
          double s = -visc * d[a];
          for (int b = 0; b < DIM; b++) s += T[kSym[a][b]] * d[b];
          fij[a] = mm * s;
        }
        const double hgw = 0.5 * gw * heat;
        dei += mj * hgw;
        // L += -V v_ij (x) grad W = -V gw v_ij (x) x_ij: the same outer product for i and j
        const double ci_l = -volj * gw, cj_l = -voli * gw;
        const bool own_j = NEWTON || j < nlocal;
        double *Lj = L[j];
        for (int a = 0; a < DIM; a++)
          for (int b = 0; b < DIM; b++) {
            const double o = dv[a] * d[b];
            Li[3 * a + b] += ci_l * o;
            if (own_j) Lj[3 * a + b] += cj_l * o;
          }
        if (CORRECTION) {
          double *Bj = B[j];
          for (int a = 0; a < DIM; a++)
            for (int b = a; b < DIM; b++) {
              const double o = d[a] * d[b];
              Bi[kSym[a][b]] += ci_l * o;
              if (own_j) Bj[kSym[a][b]] += cj_l * o;
            }
        }
        if (own_j) de[j] += mi * hgw;
      }
      for (int a = 0; a < DIM; a++) fi[a] += fij[a];
      if (NEWTON || j < nlocal)
        for (int a = 0; a < DIM; a++) f[j][a] -= fij[a];
      if (acc.tally)
        ev_tally_xyz(i, j, nlocal, NEWTON, 0.0, 0.0, fij[0], fij[1], fij[2], d[0], d[1], d[2]);
    }
    for (int a = 0; a < DIM; a++) f[i][a] += fi[a];
    de[i] += dei;
    drho_acc[i] += rhoi * divi_contact;
    for (int k = 0; k < 9; k++) L[i][k] += Li[k];
    if (CORRECTION)
      for (int k = 0; k < 6; k++) B[i][k] += Bi[k];
  }
}

/* ----------------------------------------------------------------------
   CRKSPH (Frontiere, Raskin & Owen 2017): the conservative reproducing-
   kernel form with the full stress sigma = (1 - D) S - P I.

   With the linearly corrected kernel W^R_ij = A_i (1 + B_i . x_ij) W_ij
   (sph_rk.h), V = m / rho and the antisymmetrised gradient
     G_ij = grad_i W^R_ij - grad_j W^R_ji           (G_ji = -G_ij)
   the pair terms of crk_momentum symmetric are (the momentum equation, eq. 64 of the paper, with
   P replaced by -sigma, as in Spheral's solid CRKSPH; the energy summed in
   the same pairs, so that it is conserved pair by pair):
     m_i dv_i/dt = sum_j 1/2 V_i V_j [sigma_i + sigma_j - Q_ij I] . G_ij
     m_i de_i/dt = sum_j 1/2 V_i V_j [-sigma_j . v_ij + Q_ij/2 v_ij] . G_ij
     L_i = -sum_j V_j v_ij (x) grad_i W^R_ij        (exact for linear v)
   so that momentum and energy are conserved pair by pair.  Q_ij = rho_i
   rho_j Pi_ij is the Monaghan-Gingold viscous pressure, with the velocities
   reconstructed to the midpoint with the last velocity gradients and a van
   Leer limiter (limiter yes), the limited viscosity of the paper's momentum
   equation (closer than a particle spacing the limiter fades out).
   crk_momentum consistent (the default) pairs the stresses instead as
     m_i dv_i/dt = sum_j V_i V_j [sigma_i grad_i W^R_ij - sigma_j grad_j W^R_ji]
                   - 1/2 V_i V_j Q_ij G_ij,
   whose power is -sum_i V_i sigma_i : L_i with L_i of eq. 74 of the paper, so
   that the owner's stress power closes the energy (Bonet & Lok 1999).  The
   corrections of each fragment are its own (pairs of different fragments do not enter the
   moments) and such pairs meet in compressive contact with the plain
   kernel gradient.  The artificial stress, when on, adds f^n (R_i + R_j)
   to the stress sum and its work to the energy like sigma.
------------------------------------------------------------------------- */

template <class Shape, int NEWTON>
void PairSPHSolid::eval_crk_dispatch(const Shape &shape)
{
  const bool tensile = tensile_eps > 0.0;
  const unsigned parts = ACC_F | ACC_DE | ACC_DRHO | ACC_L;
  // clang-format off
  if (domain->dimension == 3) {
    rk_corrections<Shape, NEWTON, 3>(shape);
    if (tensile)
      run_loops(parts, [&](const Accum &a, int lo, int hi) { eval_crk<Shape, NEWTON, 1, 3>(shape, a, lo, hi); });
#if SPHFAILURE_VECTOR_CRK
    else if (crk_consistent)
      run_loops(parts, [&](const Accum &a, int lo, int hi) { eval_crk_vector<Shape, NEWTON, 3>(shape, a, lo, hi); });
#endif
    else
      run_loops(parts, [&](const Accum &a, int lo, int hi) { eval_crk<Shape, NEWTON, 0, 3>(shape, a, lo, hi); });
  } else {
    rk_corrections<Shape, NEWTON, 2>(shape);
    if (tensile)
      run_loops(parts, [&](const Accum &a, int lo, int hi) { eval_crk<Shape, NEWTON, 1, 2>(shape, a, lo, hi); });
#if SPHFAILURE_VECTOR_CRK
    else if (crk_consistent)
      run_loops(parts, [&](const Accum &a, int lo, int hi) { eval_crk_vector<Shape, NEWTON, 2>(shape, a, lo, hi); });
#endif
    else
      run_loops(parts, [&](const Accum &a, int lo, int hi) { eval_crk<Shape, NEWTON, 0, 2>(shape, a, lo, hi); });
  }
  // clang-format on
}

// the moments of every local atom (own and, with newton, the ghosts'
// shares), its corrections, and the corrections of the ghosts
template <class Shape, int NEWTON, int DIM>
void PairSPHSolid::rk_corrections(const Shape &shape)
{
  using Moments = RKMoments<DIM>;
  if (atom->nmax > nmax_rk) {
    nmax_rk = atom->nmax;
    memory->destroy(rk_moments);
    memory->destroy(rk_node);
    memory->create(rk_moments, nmax_rk, rk_msize, "pair:rk_moments");
    memory->create(rk_node, (bigint) nmax_rk * rk_nstride, "pair:rk_node");
  }
  {
    bigint npairs = 0;
    for (int ii = 0; ii < list->inum; ii++) npairs += list->numneigh[list->ilist[ii]];
    if (npairs > nmax_rk_pairs) {
      nmax_rk_pairs = npairs + npairs / 8;
      memory->destroy(rk_pair_kernel);
      memory->destroy(rk_pair_j);
      memory->create(rk_pair_kernel, 2 * nmax_rk_pairs, "pair:rk_pair_kernel");
      memory->create(rk_pair_j, nmax_rk_pairs, "pair:rk_pair_j");
    }
    if (list->inum + 1 > nmax_rk_list) {
      nmax_rk_list = list->inum + 1 + list->inum / 8;
      memory->destroy(rk_pair_first);
      memory->destroy(rk_pair_count);
      memory->create(rk_pair_first, nmax_rk_list, "pair:rk_pair_first");
      memory->create(rk_pair_count, nmax_rk_list, "pair:rk_pair_count");
    }
  }
  double **x = atom->x;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const double *rho = state->rho;
  const double *h = state->hsml;
  const int *t2m = table.type_map();
  const double sigma_d = Shape::sigma(DIM);
  const double origin[3] = {0.0, 0.0, 0.0};
  auto hpow = [](double invh) { return DIM == 3 ? invh * invh * invh : invh * invh; };

  double **vest = state->vest;
  double **sig = state->sigma;
  const double *cs = state->soundspeed;
  double **Llast = limiter ? state->vgrad_last : nullptr;
  using Node = NodeLayout<DIM>;
  constexpr int stride = node_stride<DIM>();
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1) schedule(static)
#endif
  for (int i = 0; i < nall; i++) {
    for (int c = 0; c < rk_msize; c++) rk_moments[i][c] = 0.0;
    const double mi = rmass ? rmass[i] : mass[type[i]];
    double *p = rk_node + (bigint) i * stride;
    for (int a = 0; a < 3; a++) {
      p[Node::kX + a] = x[i][a];
      p[Node::kV + a] = vest[i][a];
    }
    p[Node::kH] = h[i];
    p[Node::kRho] = rho[i];
    p[Node::kCs] = cs[i];
    p[Node::kVol] = mi / rho[i];
    p[Node::kInvMass] = 1.0 / mi;
    if constexpr (DIM == 3) {
      static constexpr int kSym[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
      p[Node::kInvMass + 1] = 0.0;
      for (int b = 0; b < 3; b++) {
        for (int a = 0; a < 3; a++) p[Node::kT + 4 * b + a] = sig[i][kSym[a][b]];
        p[Node::kT + 4 * b + 3] = 0.0;
      }
      if (Llast) {
        for (int b = 0; b < 3; b++) {
          for (int a = 0; a < 3; a++)
            p[Node::kQ + 4 * b + a] = 0.5 * (Llast[i][3 * a + b] + Llast[i][3 * b + a]);
          p[Node::kQ + 4 * b + 3] = 0.0;
        }
      }
    } else {
      p[Node::kT] = sig[i][0];
      p[Node::kT + 1] = p[Node::kT + 2] = sig[i][3];
      p[Node::kT + 3] = sig[i][1];
      if (Llast) {
        p[Node::kQ] = Llast[i][0];
        p[Node::kQ + 1] = p[Node::kQ + 2] = 0.5 * (Llast[i][1] + Llast[i][3]);
        p[Node::kQ + 3] = Llast[i][4];
      }
    }
    if (i < nlocal && t2m[type[i]] >= 0)
      Moments::add(rk_moments[i], p[Node::kVol], origin, sigma_d * hpow(1.0 / h[i]) * shape.f(0.0),
                   0.0);
  }

  // every list entry has the slots of all its neighbours, from which the
  // moments pass keeps the interacting ones (so the entries are independent)
  const int inum = list->inum;
  {
    bigint first = 0;
    for (int ii = 0; ii < inum; ii++) {
      rk_pair_first[ii] = first;
      first += list->numneigh[list->ilist[ii]];
    }
  }
  run_loops(ACC_MOMENTS, [&](const Accum &a, int lo, int hi) {
    rk_moments_loop<Shape, NEWTON, DIM>(shape, a, lo, hi);
  });
  if (NEWTON) {
    pair_comm = COMM_RK_MOMENTS;
    comm->reverse_comm(this, rk_msize);
  }
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1) schedule(static)
#endif
  for (int i = 0; i < nlocal; i++) {
    if (t2m[type[i]] < 0) continue;
    double c[RKCorrection<DIM>::kSize];
    RKCorrection<DIM>::from_moments(rk_moments[i], c);
    double *pc = rk_node + (bigint) i * stride + Node::kCorr;
    double pf[RKPairForm<DIM>::kSize];
    RKPairForm<DIM>::from_correction(c, pf);
    if constexpr (DIM == 3)
      RKPairColumns3::from_pair_form(pf, pc);
    else
      RKPairColumns2::from_pair_form(pf, pc);
  }
  pair_comm = COMM_RK_CORRECTION;
  comm->forward_comm(this, rk_csize);
  pair_comm = COMM_FRAGMENT;
}

// the kernel of the listed pairs of entries [iifrom, iito), the
// interacting ones kept, and their moments (into acc.moments)
template <class Shape, int NEWTON, int DIM>
void PairSPHSolid::rk_moments_loop(const Shape &shape, const Accum &acc, int iifrom, int iito)
{
  using Moments = RKMoments<DIM>;
  double **x = atom->x;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const double *frag = (separate_every > 0) ? state->fragment : nullptr;
  const int *t2m = table.type_map();
  const double sigma_d = Shape::sigma(DIM);
  const double eta2 = Shape::eta_max * Shape::eta_max;
  auto hpow = [](double invh) { return DIM == 3 ? invh * invh * invh : invh * invh; };
  using Node = NodeLayout<DIM>;
  constexpr int stride = node_stride<DIM>();
  const double *node = rk_node;
  double **moments = acc.moments;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  double *pair_kernel = rk_pair_kernel;
  int *pair_j = rk_pair_j;
  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    const bigint first = rk_pair_first[ii];
    rk_pair_count[ii] = 0;
    if (t2m[type[i]] < 0) continue;
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    const double *pi = node + (bigint) i * stride;
    const double *xi = pi + Node::kX;
    const double hi = pi[Node::kH];
    // the pairs inside the kernel's support first (a loop without branches
    // that writes every neighbour at the next free slot, which only the
    // interacting ones keep), then their kernel in a second loop whose
    // iterations are independent: the square root, division and kernel
    // polynomials of several pairs are then in flight at once, and no
    // kernel is evaluated for the pairs of the skin
    bigint npair = first;
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const double *pj = node + (bigint) j * stride;
      double rsq = 0.0;
      for (int a = 0; a < DIM; a++) {
        const double da = xi[a] - pj[Node::kX + a];
        rsq += da * da;
      }
      const double hij = 0.5 * (hi + pj[Node::kH]);
      const bool inside = rsq < eta2 * hij * hij && t2m[type[j]] >= 0;
      pair_j[npair] = j;
      pair_kernel[2 * npair] = rsq;
      npair += inside ? 1 : 0;
    }
    for (bigint k = first; k < npair; k++) {
      const int j = pair_j[k];
      const double rsq = pair_kernel[2 * k];
      const double hij = 0.5 * (hi + node[(bigint) j * stride + Node::kH]);
      // one division for 1/h and 1/r: 1/(h r), with r = h for coincident nodes
      const double r = std::sqrt(rsq);
      const double rr = r > 0.0 ? r : hij;
      const double inv_hr = 1.0 / (hij * rr);
      const double invh = rr * inv_hr;
      const double inv_r = r > 0.0 ? hij * inv_hr : 0.0;
      const double norm = sigma_d * hpow(invh);
      pair_kernel[2 * k] = norm * shape.f(r * invh);
      pair_kernel[2 * k + 1] = norm * invh * shape.df(r * invh) * inv_r;
    }
    rk_pair_count[ii] = static_cast<int>(npair - first);
    const double Vi = pi[Node::kVol];
    double *mi = moments[i];
    for (bigint k = first; k < npair; k++) {
      const int j = pair_j[k];
      // atoms of different fragments meet only in contact, outside the moments
      if (frag && frag[i] != frag[j] && frag[i] > 0.0 && frag[j] > 0.0) continue;
      if (crack_active && crack_cut(i, j, x[i], x[j])) continue;
      const double *pj = node + (bigint) j * stride;
      double d[3];
      for (int a = 0; a < DIM; a++) d[a] = xi[a] - pj[Node::kX + a];
      Moments::add_pair(mi, (NEWTON || j < nlocal) ? moments[j] : nullptr, pj[Node::kVol], Vi, d,
                        pair_kernel[2 * k], pair_kernel[2 * k + 1]);
    }
  }
}

template <class Shape, int NEWTON, int TENSILE, int DIM>
void PairSPHSolid::eval_crk(const Shape &shape, const Accum &acc, int iifrom, int iito)
{
  static constexpr int kSym[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};
  double **x = atom->x;
  double **f = acc.f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const double *pres = state->pressure;
  double **Llast = limiter ? state->vgrad_last : nullptr;
  double **art = artstress;
  const double *dp = spacing;
  double *de = acc.de;
  double *drho_acc = acc.drho;    // only the contact pairs' volumetric rate
  double **L = acc.L;
  const double *frag = (separate_every > 0) ? state->fragment : nullptr;
  const int *t2m = table.type_map();
  const double sigma_d = Shape::sigma(DIM);
  const double a_visc = alpha, b_visc = beta, n_art = tensile_n;
  const int n_int = (n_art == std::floor(n_art) && n_art <= 16.0) ? static_cast<int>(n_art) : 0;
  auto hpow = [](double invh) { return DIM == 3 ? invh * invh * invh : invh * invh; };
  const bool consistent = crk_consistent;

  const int *ilist = list->ilist;

  using Node = NodeLayout<DIM>;
  constexpr int stride = node_stride<DIM>();
  const double *pair_kernel = rk_pair_kernel;
  const int *pair_j = rk_pair_j;
  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    if (t2m[type[i]] < 0) continue;
    const double *pi = rk_node + (bigint) i * stride;
    const double rhoi = pi[Node::kRho], Vi = pi[Node::kVol], inv_mi = pi[Node::kInvMass],
                 ci = pi[Node::kCs], hi = pi[Node::kH];
    const double *xi = pi + Node::kX;
    const double *vi = pi + Node::kV;
    double si[6];
    node_sigma<DIM>(pi, si);
    const double *corri = pi + Node::kCorr;
    double fi[3] = {0.0, 0.0, 0.0};
    double Li[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    double dei = 0.0, divi_contact = 0.0;

    for (bigint k = rk_pair_first[ii]; k < rk_pair_first[ii] + rk_pair_count[ii]; k++) {
      // the interacting pairs of the moments pass
      const double W = pair_kernel[2 * k], gw = pair_kernel[2 * k + 1];
      const int j = pair_j[k];
      const double *pj = rk_node + (bigint) j * stride;
      double d[3] = {0.0, 0.0, 0.0}, dv[3] = {0.0, 0.0, 0.0};
      double rsq = 0.0;
      for (int a = 0; a < DIM; a++) {
        d[a] = xi[a] - pj[Node::kX + a];
        rsq += d[a] * d[a];
      }
      if (rsq == 0.0) continue;
      const double hij = 0.5 * (hi + pj[Node::kH]);
      double vdotr = 0.0;
      for (int a = 0; a < DIM; a++) {
        dv[a] = vi[a] - pj[Node::kV + a];
        vdotr += dv[a] * d[a];
      }
      const double rhoj = pj[Node::kRho], Vj = pj[Node::kVol], inv_mj = pj[Node::kInvMass],
                   cj = pj[Node::kCs];
      const double VV = Vi * Vj;
      const bool own_j = NEWTON || j < nlocal;
      double G[3] = {0.0, 0.0, 0.0}, fij[3] = {0.0, 0.0, 0.0};

      if ((frag && frag[i] != frag[j] && frag[i] > 0.0 && frag[j] > 0.0) ||
          (crack_active && crack_cut(i, j, x[i], x[j]))) {
        // compressive contact of two fragments (or across a crack)
        crk_contact<DIM>(a_visc, b_visc, hij, vdotr, rsq, ci, cj, rhoi, rhoj, pres[i], pres[j], Vi,
                         Vj, inv_mi, inv_mj, gw, d, dv, fij, dei, divi_contact,
                         own_j ? de + j : nullptr, own_j ? drho_acc + j : nullptr);
      } else {
        double gi[3], gj[3], dn[3];
        for (int a = 0; a < DIM; a++) dn[a] = -d[a];
        node_gradient<DIM>(corri, d, W, gw, gi);             // grad_i W^R_ij
        node_gradient<DIM>(pj + Node::kCorr, dn, W, gw, gj);    // grad_j W^R_ji
        for (int a = 0; a < DIM; a++) G[a] = gi[a] - gj[a];

        // viscous pressure, with the velocities reconstructed to the midpoint
        double vdotr_q = vdotr;
        if (Llast && vdotr < 0.0) {
          // the velocity differences of each node to the midpoint along x_ij,
          // g = (x_ij / 2) . L . (x_ij / 2)
          // (from the symmetric part of L in the node record)
          const double gradi = 0.25 * node_quadratic<DIM>(pi, d);
          const double gradj = 0.25 * node_quadratic<DIM>(pj, d);
          vdotr_q = limited_vdotr<DIM>(vdotr, gradi, gradj, rsq, Vi, Vj);
        }
        const double visc =
            monaghan_viscosity(a_visc, b_visc, hij, vdotr_q, rsq, ci, cj, rhoi, rhoj);
        const double Q = rhoi * rhoj * visc;

        // stresses (plus the artificial stress) acting through G
        double Ti[6], Tj[6];
        double sj[6];
        node_sigma<DIM>(pj, sj);
        for (int k = 0; k < 6; k++) {
          Ti[k] = si[k];
          Tj[k] = sj[k];
        }
        if (TENSILE) {
          // f_ij = (W(r)/W(dp))^n, W(r) from the moments pass
          const double invh = 1.0 / hij;
          const double w0 = sigma_d * hpow(invh) * shape.f(0.5 * (dp[i] + dp[j]) * invh);
          const double ratio = (w0 > 0.0) ? W / w0 : 0.0;
          double fn;
          if (n_int > 0) {
            fn = ratio;
            for (int k = 1; k < n_int; k++) fn *= ratio;
          } else {
            fn = std::pow(ratio, n_art);
          }
          for (int k = 0; k < 6; k++) {
            Ti[k] += fn * art[i][k];
            Tj[k] += fn * art[j][k];
          }
        }
        double vG = 0.0, wi = 0.0, wj = 0.0;    // v.G, (T_j v).G, (T_i v).G
        if (consistent) {
          // m_i a_i = V_i V_j (T_i grad_i W^R_ij - T_j grad_j W^R_ji): the power of
          // these forces is -sum_i V_i sigma_i : L_i, so the owner's stress power
          // closes the energy; the artificial stress's work is summed here
          for (int a = 0; a < DIM; a++) {
            double sG = -0.5 * Q * G[a], tvi = 0.0, tvj = 0.0;
            for (int b = 0; b < DIM; b++) {
              const int k = kSym[a][b];
              sG += Ti[k] * gi[b] - Tj[k] * gj[b];
              if (TENSILE) {
                tvi += (Ti[k] - si[k]) * dv[b];
                tvj += (Tj[k] - sj[k]) * dv[b];
              }
            }
            fij[a] = VV * sG;
            vG += dv[a] * G[a];
            // wi, wj: twice the artificial-stress work, in the 1/2 of the energy line below
            wi += 2.0 * tvi * gi[a];
            wj -= 2.0 * tvj * gj[a];
          }
        } else {
          for (int a = 0; a < DIM; a++) {
          double sG = -Q * G[a], tvj = 0.0, tvi = 0.0;
          for (int b = 0; b < DIM; b++) {
            const int k = kSym[a][b];
            sG += (Ti[k] + Tj[k]) * G[b];
            tvj += Tj[k] * dv[b];
            tvi += Ti[k] * dv[b];
          }
          fij[a] = 0.5 * VV * sG;
          vG += dv[a] * G[a];
          wi += tvj * G[a];
          wj += tvi * G[a];
          }
        }
        dei += 0.5 * VV * (0.5 * Q * vG - wi) * inv_mi;
        // L_i = -sum_j V_j v_ij (x) grad_i W^R_ij, L_j = -sum V_i v_ji (x) grad_j W^R_ji
        for (int a = 0; a < DIM; a++)
          for (int b = 0; b < DIM; b++) Li[3 * a + b] -= Vj * dv[a] * gi[b];
        if (own_j) {
          de[j] += 0.5 * VV * (0.5 * Q * vG - wj) * inv_mj;
          double *Lj = L[j];
          for (int a = 0; a < DIM; a++)
            for (int b = 0; b < DIM; b++) Lj[3 * a + b] += Vi * dv[a] * gj[b];
        }
      }
      for (int a = 0; a < DIM; a++) fi[a] += fij[a];
      if (own_j)
        for (int a = 0; a < DIM; a++) f[j][a] -= fij[a];
      if (acc.tally)
        ev_tally_xyz(i, j, nlocal, NEWTON, 0.0, 0.0, fij[0], fij[1], fij[2], d[0], d[1], d[2]);
    }
    for (int a = 0; a < DIM; a++) f[i][a] += fi[a];
    de[i] += dei;
    drho_acc[i] += rhoi * divi_contact;
    for (int k = 0; k < 9; k++) L[i][k] += Li[k];
  }
}

#if SPHFAILURE_VECTOR_CRK

// The conservative CRKSPH force pass of eval_crk (TENSILE 0) with the
// DIM-vectors of a pair in vectors (CrkVec: 4 doubles in 3-D, 2 in 2-D):
// the corrected gradients from the correction columns (RKPairColumns2/3),
// the stress products from the stress columns, the limiter's projections
// from the columns of L's symmetric part, the outer products of L a part at
// a time (CrkVec::Outer).  The same sums as eval_crk, to round-off.
template <class Shape, int NEWTON, int DIM>
void PairSPHSolid::eval_crk_vector(const Shape &, const Accum &acc, int iifrom, int iito)
{
  using Node = NodeLayout<DIM>;
  using Vec = CrkVec<DIM>;
  using V = typename Vec::V;
  using Outer = typename Vec::Outer;
  constexpr int stride = node_stride<DIM>();
  double **x = atom->x;
  double **f = acc.f;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const double *pres = state->pressure;
  const bool limited = limiter;
  double *de = acc.de;
  double *drho_acc = acc.drho;    // only the contact pairs' volumetric rate
  double **L = acc.L;
  const double *frag = (separate_every > 0) ? state->fragment : nullptr;
  const int *t2m = table.type_map();
  const double a_visc = alpha, b_visc = beta;
  const int *ilist = list->ilist;
  const double *pair_kernel = rk_pair_kernel;
  const int *pair_j = rk_pair_j;
  for (int ii = iifrom; ii < iito; ii++) {
    const int i = ilist[ii];
    if (t2m[type[i]] < 0) continue;
    const double *pi = rk_node + (bigint) i * stride;
    const double rhoi = pi[Node::kRho], Vi = pi[Node::kVol], inv_mi = pi[Node::kInvMass],
                 ci = pi[Node::kCs], hi = pi[Node::kH];
    const V xi = Vec::load(pi + Node::kX), vi = Vec::load(pi + Node::kV);
    const double *corri = pi + Node::kCorr;
    V fi{};
    Outer Li;
    double dei = 0.0, divi_contact = 0.0;

    for (bigint k = rk_pair_first[ii]; k < rk_pair_first[ii] + rk_pair_count[ii]; k++) {
      const double W = pair_kernel[2 * k], gw = pair_kernel[2 * k + 1];
      const int j = pair_j[k];
      const double *pj = rk_node + (bigint) j * stride;
      const V d = Vec::pad(xi - Vec::load(pj + Node::kX));
      const double rsq = Vec::sum(d * d);
      if (rsq == 0.0) continue;
      const double hij = 0.5 * (hi + pj[Node::kH]);
      const V dv = Vec::pad(vi - Vec::load(pj + Node::kV));
      const double vdotr = Vec::sum(dv * d);
      const double rhoj = pj[Node::kRho], Vj = pj[Node::kVol], inv_mj = pj[Node::kInvMass],
                   cj = pj[Node::kCs];
      const bool own_j = NEWTON || j < nlocal;
      V fij;

      if ((frag && frag[i] != frag[j] && frag[i] > 0.0 && frag[j] > 0.0) ||
          (crack_active && crack_cut(i, j, x[i], x[j]))) {
        double ds[3] = {0.0, 0.0, 0.0}, dvs[3] = {0.0, 0.0, 0.0}, fc[3] = {0.0, 0.0, 0.0};
        for (int a = 0; a < DIM; a++) ds[a] = d[a], dvs[a] = dv[a];
        crk_contact<DIM>(a_visc, b_visc, hij, vdotr, rsq, ci, cj, rhoi, rhoj, pres[i], pres[j],
                         Vi, Vj, inv_mi, inv_mj, gw, ds, dvs, fc, dei, divi_contact,
                         own_j ? de + j : nullptr, own_j ? drho_acc + j : nullptr);
        fij = V{};
        for (int a = 0; a < DIM; a++) fij[a] = fc[a];
      } else {
        // t = c0 + M x and s = A + (A B) . x of node i (x_ij) and of node j
        // (x_ji = -x_ij); in 3-D s is the 4th place of t
        const double *corrj = pj + Node::kCorr;
        constexpr int kc = Vec::kCol;
        const V ti = Vec::load(corri) + Vec::columns_times(corri + kc, d);
        const V tj = Vec::load(corrj) - Vec::columns_times(corrj + kc, d);
        double si, sj;
        if constexpr (DIM == 3) {
          si = ti[3];
          sj = tj[3];
        } else {
          si = corri[6] + corri[7] * d[0] + corri[8] * d[1];
          sj = corrj[6] - corrj[7] * d[0] - corrj[8] * d[1];
        }
        const V Wv = Vec::splat(W);
        const V gi = Vec::pad(Wv * ti + Vec::splat(gw * si) * d);    // grad_i W^R_ij
        const V gj = Vec::pad(Wv * tj - Vec::splat(gw * sj) * d);    // grad_j W^R_ji
        const V G = gi - gj;

        double vdotr_q = vdotr;
        if (limited && vdotr < 0.0) {
          const double gradi = 0.25 * Vec::sum(Vec::columns_times(pi + Node::kQ, d) * d);
          const double gradj = 0.25 * Vec::sum(Vec::columns_times(pj + Node::kQ, d) * d);
          vdotr_q = limited_vdotr<DIM>(vdotr, gradi, gradj, rsq, Vi, Vj);
        }
        const double visc =
            monaghan_viscosity(a_visc, b_visc, hij, vdotr_q, rsq, ci, cj, rhoi, rhoj);
        const double Q = rhoi * rhoj * visc;
        const double VV = Vi * Vj;

        // m_i a_i = V_i V_j (T_i grad_i W^R_ij - T_j grad_j W^R_ji) - viscosity
        const V Tgi = Vec::columns_times(pi + Node::kT, gi);
        const V Tgj = Vec::columns_times(pj + Node::kT, gj);
        fij = Vec::splat(VV) * (Tgi - Tgj - Vec::splat(0.5 * Q) * G);
        const double e_pair = 0.25 * VV * Q * Vec::sum(dv * G);
        dei += e_pair * inv_mi;
        // L_i = -sum_j V_j v_ij (x) grad_i W^R_ij, L_j = -sum V_i v_ji (x) grad_j W^R_ji
        Li.subtract(dv, Vec::splat(Vj) * gi);
        if (own_j) {
          de[j] += e_pair * inv_mj;
          Outer::add_outer(L[j], dv, Vec::splat(Vi) * gj);
        }
      }
      fi += fij;
      if (own_j) {
        double *fj = f[j];
        for (int a = 0; a < DIM; a++) fj[a] -= fij[a];
      }
      if (acc.tally) {
        double f3[3] = {0.0, 0.0, 0.0}, d3[3] = {0.0, 0.0, 0.0};
        for (int a = 0; a < DIM; a++) f3[a] = fij[a], d3[a] = d[a];
        ev_tally_xyz(i, j, nlocal, NEWTON, 0.0, 0.0, f3[0], f3[1], f3[2], d3[0], d3[1], d3[2]);
      }
    }
    for (int a = 0; a < DIM; a++) f[i][a] += fi[a];
    de[i] += dei;
    drho_acc[i] += rhoi * divi_contact;
    Outer::add_to(L[i], Li.lo, Li.hi, Li.last);
  }
}
#endif

/* ---------------------------------------------------------------------- */

double PairSPHSolid::memory_usage()
{
  double threads = 0.0;
  for (const auto &t : thread_accum)
    threads += (double) t.nmax * ((t.f ? 3 : 0) + (t.de ? 1 : 0) + (t.drho ? 1 : 0) +
                                  (t.L ? 9 : 0) + (t.B ? 6 : 0) + (t.moments ? t.msize : 0)) *
        sizeof(double);
  return Pair::memory_usage() + (double) nmax_art * 7 * sizeof(double) +
      (double) nmax_rk * (rk_msize + rk_nstride) * sizeof(double) +
      (double) nmax_rk_pairs * (2 * sizeof(double) + sizeof(int)) +
      (double) nmax_rk_list * (sizeof(bigint) + sizeof(int)) + threads;
}

void *PairSPHSolid::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, SPHFailureLinks::kMaterialTable) == 0) return &table;
  // support radius / h of the kernel (valid after init)
  if (strcmp(name, "eta_max") == 0) return eta_max > 0.0 ? &eta_max : nullptr;
  if (strcmp(name, "alpha") == 0) return &alpha;
  if (strcmp(name, "beta") == 0) return &beta;
  // 1 when this run cuts pairs across cracks by the visibility criterion (valid after init)
  if (strcmp(name, "cracks_visibility") == 0) {
    crack_visibility_flag = cracks == CRACKS_VISIBILITY ? 1 : 0;
    return &crack_visibility_flag;
  }
  return nullptr;
}
