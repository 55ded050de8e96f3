/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: compute sph/property/atom
------------------------------------------------------------------------- */

#include "compute_sph_property_atom.h"

#include "sph_constitutive.h"
#include "sph_solid_math.h"
#include "sphfailure_links.h"

#include "atom.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <string>
#include <utility>
#include <vector>

using namespace LAMMPS_NS;
using namespace SPHFailure;

namespace {
enum Quantity {
  RHO, ENERGY, PRESSURE, SOUNDSPEED, HSML, MASS, VOLUME,
  SXX, SYY, SZZ, SXY, SXZ, SYZ, SEQ,
  SIGXX, SIGYY, SIGZZ, SIGXY, SIGXZ, SIGYZ,
  EPSP, EPSP_RATE, DAMAGE, TEMPERATURE, SHEAR, YIELD, CLONG, FRAGMENT
};
const std::vector<std::pair<std::string, int>> &quantity_names()
{
  static const std::vector<std::pair<std::string, int>> names = {
      {"rho", RHO},     {"e", ENERGY},       {"p", PRESSURE},       {"cs", SOUNDSPEED},
      {"h", HSML},      {"mass", MASS},      {"vol", VOLUME},       {"sxx", SXX},
      {"syy", SYY},     {"szz", SZZ},        {"sxy", SXY},          {"sxz", SXZ},
      {"syz", SYZ},     {"seq", SEQ},        {"sigxx", SIGXX},      {"sigyy", SIGYY},
      {"sigzz", SIGZZ}, {"sigxy", SIGXY},    {"sigxz", SIGXZ},      {"sigyz", SIGYZ},
      {"epsp", EPSP},   {"epsp_rate", EPSP_RATE}, {"damage", DAMAGE}, {"T", TEMPERATURE},
      {"G", SHEAR},     {"Y", YIELD},        {"cl", CLONG},         {"fragment", FRAGMENT}};
  return names;
}
std::string expected_names()
{
  std::string s;
  for (const auto &n : quantity_names()) s += (s.empty() ? "" : ", ") + n.first;
  return s;
}
}    // namespace

/* ---------------------------------------------------------------------- */

ComputeSPHPropertyAtom::ComputeSPHPropertyAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), nmax(0), vector(nullptr), array(nullptr), state(nullptr), table(nullptr)
{
  if (narg < 4)
    error->all(FLERR, "Compute {}: expected at least one quantity name ({})", style,
               expected_names());
  for (int iarg = 3; iarg < narg; iarg++) {
    int q = -1;
    for (const auto &n : quantity_names())
      if (n.first == arg[iarg]) q = n.second;
    if (q < 0)
      error->all(FLERR, "Compute {}: unknown quantity '{}' (expected one of {})", style, arg[iarg],
                 expected_names());
    quantities.push_back(q);
  }
  peratom_flag = 1;
  size_peratom_cols = (quantities.size() == 1) ? 0 : static_cast<int>(quantities.size());
}

ComputeSPHPropertyAtom::~ComputeSPHPropertyAtom()
{
  memory->destroy(vector);
  memory->destroy(array);
}

void ComputeSPHPropertyAtom::init()
{
  state = &SPHFailureLinks::solid_state(lmp, fmt::format("Compute {}", style));
  table = &SPHFailureLinks::material_table(lmp, fmt::format("Compute {}", style));
}

/* ---------------------------------------------------------------------- */

// derived quantities are recomputed from the current state, never stored twice
double ComputeSPHPropertyAtom::value(int quantity, int i) const
{
  const int itype = atom->type[i];
  const auto *mat = table->of_type(itype);
  const double m = atom->rmass ? atom->rmass[i] : atom->mass[itype];
  const double rho = state->rho[i];
  const double *S = state->stress[i];
  // the damage that scales the stress (0 for a breeding parent)
  const double D = state->stress_damage(i);
  // the material response of the current state, as the integrator evaluates it
  NodeResponse r;
  if (mat && quantity != RHO && quantity != ENERGY && quantity != HSML && quantity != MASS &&
      quantity != VOLUME && quantity != DAMAGE && quantity != EPSP && quantity != EPSP_RATE &&
      quantity != FRAGMENT)
    r = material_response(*mat, {rho, state->energy[i], D, state->eps_p[i], state->eps_p_rate[i]},
                          true);
  switch (quantity) {
    case RHO:
      return rho;
    case ENERGY:
      return state->energy[i];
    case PRESSURE:
      return r.p_eff;
    case SOUNDSPEED:
      return r.cs;
    case HSML:
      return state->hsml[i];
    case MASS:
      return m;
    case VOLUME:
      return rho > 0.0 ? m / rho : 0.0;
    case SXX:
    case SYY:
    case SZZ:
    case SXY:
    case SXZ:
    case SYZ:
      return S[quantity - SXX];
    case SEQ:
      return SPHFailure::von_mises(S);
    case SIGXX:
    case SIGYY:
    case SIGZZ:
    case SIGXY:
    case SIGXZ:
    case SIGYZ: {
      double sigma[6];
      effective_stress(S, D, r.p_eff, sigma);
      return sigma[quantity - SIGXX];
    }
    case EPSP:
      return state->eps_p[i];
    case EPSP_RATE:
      return state->eps_p_rate[i];
    case DAMAGE:
      return state->damage[i];
    case FRAGMENT:
      return state->fragment ? state->fragment[i] : 0.0;    // allocated only with separate
    case TEMPERATURE:
      return mat ? mat->temperature(state->energy[i]) : 0.0;
    case SHEAR:
      return r.G;
    case YIELD:
      return (mat && r.Y >= SPHFailure::Strength::kNoYield) ? -1.0 : r.Y;
    case CLONG:
      return (mat && rho > 0.0) ? longitudinal_speed(r.cs, r.G, rho) : 0.0;
    default:
      return 0.0;
  }
}

void ComputeSPHPropertyAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    if (size_peratom_cols == 0) {
      memory->destroy(vector);
      memory->create(vector, nmax, "sph/property/atom:vector");
      vector_atom = vector;
    } else {
      memory->destroy(array);
      memory->create(array, nmax, size_peratom_cols, "sph/property/atom:array");
      array_atom = array;
    }
  }
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  for (int i = 0; i < nlocal; i++) {
    const bool in = mask[i] & groupbit;
    if (size_peratom_cols == 0) {
      vector[i] = in ? value(quantities[0], i) : 0.0;
    } else {
      for (size_t k = 0; k < quantities.size(); k++) array[i][k] = in ? value(quantities[k], i) : 0.0;
    }
  }
}

double ComputeSPHPropertyAtom::memory_usage()
{
  return (double) nmax * quantities.size() * sizeof(double);
}
