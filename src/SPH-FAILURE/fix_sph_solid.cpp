/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   fix sph/solid: per-atom SPH state and its time integration.

   Time integration (second order): velocity Verlet for x and v, Heun's
   predictor-corrector (trapezoidal rule) for q = rho, e, h and the
   deviatoric stress S:
     initial:  v += dt/2 a^n ; x += dt v ; vest = v^n + dt a^n
               q_pred = q^n + dt q'^n
     force:    rates q'^{n+1}, a^{n+1} at (x^{n+1}, vest, q_pred)
     final:    v += dt/2 a^{n+1} ; q^{n+1} = q^n + dt/2 (q'^n + q'^{n+1})
   (q^n + dt/2 q'^n is formed in the initial step, the only copy kept)
   with a von Mises radial return after each update of S. The smoothing
   length follows the density, dh/dt = -h/(d rho) drho/dt (d = dimension),
   i.e. h rho^(1/d) is conserved, clamped to [hmin, hmax] per type.
   The per-node constitutive work (material response, rates from the
   velocity gradient, plastic return, time-step limit) is in the model layer
   (sph_constitutive.h); the division of work with pair sph/solid and the
   order of a step are in sph_solid_state.h.
------------------------------------------------------------------------- */

#include "fix_sph_solid.h"

#include "sph_constitutive.h"
#include "sph_restart_blob.h"
#include "sph_solid_math.h"
#include "sphfailure_links.h"

#include "atom.h"
#include "comm.h"
#include "compute.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "output.h"
#include "update.h"
#include "variable.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>
#include <utility>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace SPHFailure;

static constexpr double kUnset = -1.0;    // rho of an atom whose state is not initialised

/* ---------------------------------------------------------------------- */

FixSPHSolid::FixSPHSolid(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), configured(false), in_setup(false), list(nullptr), active(ALWAYS),
    evolved_h(nullptr), vgrad_next(nullptr),
    dhsml(nullptr), dstress(nullptr), eps_p_old(nullptr), damage_pred(nullptr),
    eps_p_pred(nullptr), eps_p_rate_pred(nullptr),
    yield_cache(nullptr), have_pred(0), swapped(false), dt_step(0.0)
{
  time_integrate = 1;
  wd_section = 1;    // the per-atom state in data files (write_data)
  create_attribute = 1;    // atoms created later get their initial state at the next run
  restart_peratom = 1;
  restart_global = 1;
  hmin_ratio = 0.0;
  hmax_ratio = 1.0;
  hmin_given = hmax_given = false;
  cfl = 0.0;
  dtmax = 0.0;
  comm_mode = COMM_STATE;
  init_stress_given = false;
  move_atoms = true;
  for (double &v : init_stress) v = 0.0;

  auto read_init = [&](int iarg, InitValue &slot, const char *key) {
    if (iarg + 1 >= narg)
      error->all(FLERR, "Fix {} keyword {}: missing value (expected a number or v_name)", style,
                 key);
    const std::string v = arg[iarg + 1];
    slot.given = true;
    if (utils::strmatch(v, "^v_")) {
      slot.variable = v.substr(2);
    } else {
      slot.value = utils::numeric(FLERR, v, false, lmp);
    }
  };
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "rho") {
      read_init(iarg, init_rho, "rho");
      if (!init_rho.given || (init_rho.variable.empty() && init_rho.value <= 0.0))
        error->all(FLERR, "Fix {} keyword rho: value must be > 0 (or v_name)", style);
      iarg += 2;
    } else if (key == "e") {
      read_init(iarg, init_e, "e");
      iarg += 2;
    } else if (key == "stress") {
      if (iarg + 6 >= narg)
        error->all(FLERR, "Fix {} keyword stress: expected 6 values 'stress Sxx Syy Szz Sxy Sxz Syz'",
                   style);
      for (int k = 0; k < 6; k++) init_stress[k] = utils::numeric(FLERR, arg[iarg + 1 + k], false, lmp);
      const double trace = init_stress[0] + init_stress[1] + init_stress[2];
      const double scale = std::fabs(init_stress[0]) + std::fabs(init_stress[1]) + std::fabs(init_stress[2]);
      if (std::fabs(trace) > 1.0e-12 * scale)
        error->all(FLERR, "Fix {} keyword stress: the deviatoric stress must be traceless, "
                   "Sxx + Syy + Szz = {}", style, trace);
      init_stress_given = true;
      iarg += 7;
    } else if (key == "motion") {
      if (iarg + 1 >= narg) error->all(FLERR, "Fix {} keyword motion: missing value", style);
      move_atoms = utils::logical(FLERR, arg[iarg + 1], false, lmp) == 1;
      iarg += 2;
    } else if (key == "damage") {
      read_init(iarg, init_damage, "damage");
      if (init_damage.variable.empty() && (init_damage.value < 0.0 || init_damage.value > 1.0))
        error->all(FLERR, "Fix {} keyword damage: initial damage must be in [0, 1], got {}", style,
                   arg[iarg + 1]);
      iarg += 2;
    } else if (key == "h") {
      read_init(iarg, init_h, "h");
      if (init_h.variable.empty() && init_h.value <= 0.0)
        error->all(FLERR, "Fix {} keyword h: smoothing length must be > 0 (or v_name), got {}",
                   style, arg[iarg + 1]);
      iarg += 2;
    } else if (key == "hmin" || key == "hmax" || key == "cfl" || key == "dtmax") {
      if (iarg + 1 >= narg) error->all(FLERR, "Fix {} keyword {}: missing value", style, key);
      const double v = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (key == "hmin") {
        if (v < 0.0 || v > 1.0)
          error->all(FLERR, "Fix {} keyword hmin: expected a ratio in [0, 1], got {}", style, v);
        hmin_ratio = v;
        hmin_given = true;
      } else if (key == "hmax") {
        if (v < 1.0) error->all(FLERR, "Fix {} keyword hmax: expected a ratio >= 1, got {}", style, v);
        hmax_ratio = v;
        hmax_given = true;
      } else if (key == "cfl") {
        if (v <= 0.0 || v > 1.0)
          error->all(FLERR, "Fix {} keyword cfl: expected a number in (0, 1], got {}", style, v);
        cfl = v;
      } else {
        if (v <= 0.0) error->all(FLERR, "Fix {} keyword dtmax: expected a time > 0, got {}", style, v);
        dtmax = v;
      }
      iarg += 2;
    } else {
      error->all(FLERR,
                 "Unknown fix {} keyword '{}' (expected rho, e, h, damage, stress, motion, hmin, hmax, "
                 "cfl or dtmax)",
                 style, key);
    }
  }
  if (cfl > 0.0) nevery = 1;
  // motion no: other fixes (e.g. fix move) own x and v, this fix only the SPH state
  time_integrate = move_atoms ? 1 : 0;

  // state
  add_field("sph:rho", &rho, EXCHANGE | RESTART | GHOST);
  add_field("sph:energy", &energy, EXCHANGE | RESTART);
  add_field("sph:h", &hsml, EXCHANGE | RESTART | GHOST);
  add_field("sph:stress", &stress, 6, EXCHANGE | RESTART);
  add_field("sph:eps_p", &eps_p, EXCHANGE | RESTART);
  add_field("sph:eps_p_rate", &eps_p_rate, EXCHANGE | RESTART);
  add_field("sph:damage", &damage, EXCHANGE | RESTART | GHOST);
  add_field("sph:vest", &vest, 3, EXCHANGE | RESTART | GHOST);
  add_field("sph:eps_p_old", &eps_p_old, EXCHANGE);
  add_field("sph:damage_pred", &damage_pred, EXCHANGE | RESTART);
  add_field("sph:eps_p_pred", &eps_p_pred, EXCHANGE | RESTART);
  add_field("sph:eps_p_rate_pred", &eps_p_rate_pred, EXCHANGE | RESTART);
  add_field("sph:yield", &yield_cache, EXCHANGE | RESTART);
  // derived
  add_field("sph:pressure", &pressure, GHOST);
  add_field("sph:soundspeed", &soundspeed, GHOST);
  add_field("sph:shear", &shear, 0);
  add_field("sph:sigma", &sigma, 6, GHOST, SOLID);
  // fragment IDs are state: fragments only split, so the IDs remember which
  // sets of atoms have separated (restart and data files keep them)
  add_field("sph:fragment", &fragment, EXCHANGE | RESTART | GHOST, SEPARATE);
  // rates: the pair's sums (reverse-communicated) and what is made of them
  add_field("sph:drho", &drho, RATE);
  add_field("sph:denergy", &denergy, RATE);
  add_field("sph:vgrad", &vgrad, 9, RATE, SOLID);
  add_field("sph:bmat", &bmat, 6, RATE, CORRECTION);
  // L of the previous force evaluation, which the pair reads, and L of the
  // last one, which becomes it at the next step (a setup evaluation replays
  // the last step's evaluation with the same input)
  add_field("sph:vgrad_last", &vgrad_last, 9, EXCHANGE | RESTART | GHOST, LAST_GRADIENT);
  add_field("sph:vgrad_next", &vgrad_next, 9, EXCHANGE | RESTART, LAST_GRADIENT);
  add_field("sph:dh", &dhsml, 0);
  add_field("sph:dstress", &dstress, 6, 0, SOLID);

  add_evolved("rho", &rho, &drho, ALWAYS);
  add_evolved("energy", &energy, &denergy, ALWAYS);
  evolved_h = &add_evolved("h", &hsml, &dhsml, ALWAYS);
  add_evolved("stress", &stress, &dstress, 6, SOLID);

  maxexchange = field_size(EXCHANGE, false);
  comm_forward = field_size(GHOST, false);
  comm_reverse = field_size(RATE, false);

  nmax_old = 0;
  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; i++) set_arrays(i);
}

/* ---------------------------------------------------------------------- */

FixSPHSolid::~FixSPHSolid()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  for (auto &f : fields) release(f);
}

/* ---------------------------------------------------------------------- */

void FixSPHSolid::add_field(const char *name, double **vec, unsigned flags, unsigned need)
{
  fields.push_back({name, vec, nullptr, 1, flags, need});
}

void FixSPHSolid::add_field(const char *name, double ***arr, int ncomp, unsigned flags,
                            unsigned need)
{
  fields.push_back({name, nullptr, arr, ncomp, flags, need});
}

FixSPHSolid::Evolved &FixSPHSolid::add_evolved(const char *name, double **value, double **rate,
                                               unsigned need)
{
  evolved.push_back({name, value, nullptr, rate, nullptr, 1, need, nullptr, nullptr});
  add_evolved_fields(evolved.back());
  return evolved.back();
}

FixSPHSolid::Evolved &FixSPHSolid::add_evolved(const char *name, double ***value, double ***rate,
                                               int ncomp, unsigned need)
{
  evolved.push_back({name, nullptr, value, nullptr, rate, ncomp, need, nullptr, nullptr});
  add_evolved_fields(evolved.back());
  return evolved.back();
}

// the corrector's base and the predicted value of an evolved quantity
void FixSPHSolid::add_evolved_fields(Evolved &q)
{
  add_field("sph:corrector_base", &q.corrector_base, q.ncomp, EXCHANGE, q.need);
  add_field("sph:pred", &q.pred, q.ncomp, EXCHANGE | RESTART, q.need);
}

void FixSPHSolid::allocate(Field &f)
{
  if (allocated(f)) return;
  const int nmax = atom->nmax;
  if (f.vec)
    memory->create(*f.vec, nmax, f.name);
  else
    memory->create(*f.arr, nmax, f.ncomp, f.name);
  double *b = base(f.vec, f.arr);
  std::fill(b, b + (size_t) nmax * f.ncomp, 0.0);
}

void FixSPHSolid::release(Field &f)
{
  if (!allocated(f)) return;
  if (f.vec)
    memory->destroy(*f.vec);
  else
    memory->destroy(*f.arr);
}

FixSPHSolid::Footprint FixSPHSolid::footprint() const
{
  Footprint fp;
  for (const auto &f : fields) {
    if (!allocated(f)) continue;
    bool integrator = false;
    for (const auto &q : evolved)
      if (f.arr == &q.corrector_base || f.arr == &q.pred) integrator = true;
    if (f.vec == &eps_p_old || f.vec == &damage_pred || f.vec == &eps_p_pred ||
        f.vec == &eps_p_rate_pred || f.arr == &vgrad_next)
      integrator = true;
    if (integrator)
      fp.integrator += f.ncomp;
    else if (f.flags & RATE || f.vec == &dhsml || f.arr == &dstress)
      fp.rates += f.ncomp;
    else if (f.flags & (EXCHANGE | RESTART))
      fp.state += f.ncomp;
    else
      fp.derived += f.ncomp;
  }
  return fp;
}

bool FixSPHSolid::integrates(const Evolved &q) const
{
  if ((q.need & active) != q.need) return false;
  if (q.value_vec == &rho && physics.summation) return false;
  return true;
}

const FixSPHSolid::Field *FixSPHSolid::find_field(const char *name) const
{
  for (const auto &f : fields)
    if (strcmp(f.name, name) == 0) return &f;
  return nullptr;
}

// number of values per atom of the fields with a flag (all of them, or only
// those communicated in this run)
int FixSPHSolid::field_size(unsigned flag, bool comm) const
{
  int n = 0;
  for (const auto &f : fields)
    if ((f.flags & flag) && (!comm || communicated(f))) n += f.ncomp;
  return n;
}

int FixSPHSolid::pack_fields(int i, double *buf, unsigned flag, bool comm) const
{
  int m = 0;
  for (const auto &f : fields) {
    if (!(f.flags & flag) || (comm && !communicated(f))) continue;
    if (!allocated(f)) {
      // not needed in this run: the layout of buffers and files stays the same
      for (int k = 0; k < f.ncomp; k++) buf[m++] = 0.0;
      continue;
    }
    const double *src = base(f.vec, f.arr) + (size_t) i * f.ncomp;
    for (int k = 0; k < f.ncomp; k++) buf[m++] = src[k];
  }
  return m;
}

int FixSPHSolid::unpack_fields(int i, const double *buf, unsigned flag, bool comm)
{
  int m = 0;
  for (auto &f : fields) {
    if (!(f.flags & flag) || (comm && !communicated(f))) continue;
    if (!allocated(f)) {
      // values of a field this run does not need are kept only when there
      // are some (a restart of a run that needed it, before configure)
      bool any = false;
      for (int k = 0; k < f.ncomp; k++) any = any || buf[m + k] != 0.0;
      if (!any) {
        m += f.ncomp;
        continue;
      }
      allocate(f);
    }
    double *dst = base(f.vec, f.arr) + (size_t) i * f.ncomp;
    for (int k = 0; k < f.ncomp; k++) dst[k] = buf[m++];
  }
  return m;
}

/* ---------------------------------------------------------------------- */

int FixSPHSolid::setmask()
{
  int mask = 0;
  mask |= INITIAL_INTEGRATE;
  mask |= PRE_FORCE;
  mask |= POST_FORCE;
  mask |= FINAL_INTEGRATE;
  mask |= END_OF_STEP;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixSPHSolid::init()
{
  if (modify->get_fix_by_style("^sph/solid").size() > 1)
    error->all(FLERR, "Only one fix {} may be defined", style);
  // the per-atom loops on the threads of package omp (OPENMP package)
  int threads = 1;
#if defined(_OPENMP)
  if (modify->get_fix_by_id("package_omp")) threads = MAX(1, comm->nthreads);
#endif
  if (threads != nthreads && threads > 1 && comm->me == 0)
    utils::logmesg(lmp, "fix {} {}: per-atom loops on {} OpenMP threads\n", style, id, threads);
  nthreads = threads;
  // the predictor-corrector and the rates of the pair are one Verlet step;
  // rRESPA would call neither at its inner levels
  if (utils::strmatch(update->integrate_style, "^respa"))
    error->all(FLERR, "Fix {} cannot be used with run_style {} (use run_style verlet)", style,
               update->integrate_style);
  // types whose failed fraction separate damaged nodes carry (fix
  // sph/damage mode breed): their own stress is not scaled by 1 - D
  unscaled_damage.assign(atom->ntypes + 1, 0);
  for (auto *dmg : modify->get_fix_by_style("^sph/damage$")) {
    int dim = 0;
    const auto *bred = static_cast<const int *>(dmg->extract("bred_types", dim));
    if (!bred || dim != 1) continue;
    for (int t = 1; t <= atom->ntypes; t++)
      if (bred[t]) unscaled_damage[t] = 1;
  }
  // step 2 of the initialisation order (sph_solid_state.h) must have run
  if (!configured)
    error->all(FLERR, "Fix {} requires pair_style sph/solid (it configures what this fix "
               "integrates and communicates)", style);
  configured = false;    // the next initialisation configures again
  from_data.clear();
  if (physics.summation) neighbor->add_request(this);
  reset_dt();
}

void FixSPHSolid::init_list(int, NeighList *ptr)
{
  list = ptr;
}

void FixSPHSolid::reset_dt()
{
  dtv = update->dt;
  dtf = 0.5 * update->dt * force->ftm2v;
}

void FixSPHSolid::configure(const PairPhysics &p)
{
  physics = p;
  active = ALWAYS;
  if (p.solid) active |= SOLID;
  if (p.correction) active |= CORRECTION | SOLID;
  if (p.separate) active |= SEPARATE | SOLID;
  if (p.last_gradient) active |= LAST_GRADIENT | SOLID;
  for (auto &f : fields) {
    if (wanted(f))
      allocate(f);
    else
      release(f);
  }
}

/* ----------------------------------------------------------------------
   evaluate a per-atom initial value (number or atom-style variable)
------------------------------------------------------------------------- */

void FixSPHSolid::evaluate_init(const InitValue &v, double *out, const char *key)
{
  const int nlocal = atom->nlocal;
  if (v.variable.empty()) {
    for (int i = 0; i < nlocal; i++) out[i] = v.value;
    return;
  }
  const int ivar = input->variable->find(v.variable.c_str());
  if (ivar < 0)
    error->all(FLERR, "Fix {} keyword {}: variable '{}' does not exist", style, key, v.variable);
  if (!input->variable->atomstyle(ivar))
    error->all(FLERR, "Fix {} keyword {}: variable '{}' is not an atom-style variable", style, key,
               v.variable);
  input->variable->compute_atom(ivar, 0, out, 1, 0);
}

/* ----------------------------------------------------------------------
   atoms without state (new, or not read from a restart) get their initial
   rho (keyword or the material's reference density), e and h
------------------------------------------------------------------------- */

void FixSPHSolid::prepare()
{
  if (!physics.materials) error->all(FLERR, "Fix {}: prepare() before configure()", style);
  const MaterialTable &table = *physics.materials;
  const int nlocal = atom->nlocal;
  const int *type = atom->type;

  int nunset = 0;
  for (int i = 0; i < nlocal; i++)
    if (rho[i] == kUnset) nunset++;
  int nunset_all = 0;
  MPI_Allreduce(&nunset, &nunset_all, 1, MPI_INT, MPI_SUM, world);

  if (nunset_all > 0) {
    if (!init_h.given)
      error->all(FLERR,
                 "Fix {}: {} atoms have no smoothing length: use keyword 'h VALUE' or 'h v_name'",
                 style, nunset_all);
    std::vector<double> vrho(nlocal), ve(nlocal), vh(nlocal), vd(nlocal);
    if (init_rho.given) evaluate_init(init_rho, vrho.data(), "rho");
    if (init_e.given) evaluate_init(init_e, ve.data(), "e");
    if (init_damage.given) evaluate_init(init_damage, vd.data(), "damage");
    evaluate_init(init_h, vh.data(), "h");
    int nbad = 0;
    std::vector<char> fresh(nlocal, 0);    // atoms given their state now
    for (int i = 0; i < nlocal; i++) {
      if (rho[i] != kUnset) continue;
      fresh[i] = 1;
      const auto *mat = table.of_type(type[i]);
      const double r0 = mat ? mat->rho0 : 1.0;
      rho[i] = init_rho.given ? vrho[i] : r0;
      energy[i] = init_e.given ? ve[i] : 0.0;
      hsml[i] = vh[i];
      damage[i] = init_damage.given ? vd[i] : 0.0;
      for (int k = 0; k < 6; k++) stress[i][k] = init_stress_given ? init_stress[k] : 0.0;
      if (!(rho[i] > 0.0) || !(hsml[i] > 0.0) || !std::isfinite(energy[i])) nbad++;
      if (!(damage[i] >= 0.0 && damage[i] <= 1.0)) nbad++;
    }
    int nbad_all = 0;
    MPI_Allreduce(&nbad, &nbad_all, 1, MPI_INT, MPI_SUM, world);
    if (nbad_all)
      error->all(FLERR, "Fix {}: {} atoms got a non-positive initial rho or h, a non-finite e or a damage outside [0, 1]",
                 style, nbad_all);
    check_volumes(fresh);
  }

  const int ntypes = atom->ntypes;
  warn_unused_restart_fixes();
  check_restart_materials();
  if (static_cast<int>(data_hcap.size()) == ntypes + 1) {
    // limits read from a data file (the owners of each type's atoms know them)
    std::vector<double> cap(ntypes + 1, 0.0), floor(ntypes + 1, 0.0);
    MPI_Allreduce(data_hcap.data(), cap.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
    MPI_Allreduce(data_hfloor.data(), floor.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
    data_hcap.clear();
    data_hfloor.clear();
    double cap_all = 0.0, floor_all = 0.0;
    for (int t = 1; t <= ntypes; t++) {
      cap_all = MAX(cap_all, cap[t]);
      floor_all = MAX(floor_all, floor[t]);
    }
    // types without atoms take the largest limits, as at a first run
    if (cap_all > 0.0) {
      hcap.assign(ntypes + 1, 0.0);
      hfloor.assign(ntypes + 1, 0.0);
      for (int t = 1; t <= ntypes; t++) {
        hcap[t] = cap[t] > 0.0 ? cap[t] : cap_all;
        hfloor[t] = cap[t] > 0.0 ? floor[t] : floor_all;
      }
    }
  }
  if (static_cast<int>(hcap.size()) != ntypes + 1) {
    // the cap (and so the neighbour cutoff) is set at the first run and then
    // kept, so that it does not ratchet up from run to run
    std::vector<double> hloc(ntypes + 1, 0.0), hall(ntypes + 1, 0.0);
    for (int i = 0; i < nlocal; i++) hloc[type[i]] = MAX(hloc[type[i]], hsml[i]);
    MPI_Allreduce(hloc.data(), hall.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
    double hmax_all = 0.0;
    for (int t = 1; t <= ntypes; t++) hmax_all = MAX(hmax_all, hall[t]);
    if (hmax_all <= 0.0) error->all(FLERR, "Fix {}: no atom has a smoothing length", style);
    hcap.assign(ntypes + 1, 0.0);
    hfloor.assign(ntypes + 1, 0.0);
    for (int t = 1; t <= ntypes; t++) {
      const double href = hall[t] > 0.0 ? hall[t] : hmax_all;
      hcap[t] = hmax_ratio * href;
      hfloor[t] = hmin_ratio * href;
      if (comm->me == 0)
        utils::logmesg(lmp, "fix {}: type {} smoothing length limited to [{:.6g}, {:.6g}]\n", style,
                       t, hfloor[t], hcap[t]);
    }
  }
  for (int i = 0; i < nlocal; i++) clamp_h(i);
  configured = true;
}

/* ----------------------------------------------------------------------
   the per-atom volume m / rho of the atoms that were just given a state
   against the spacing that their smoothing length implies, (h / 1.3)^d:
   h = 1.3 dx is the usual choice (that of the examples; 1.2 to 1.5 in the
   literature), and a factor 4 admits h from 0.65 to 2.6 dx in 2-d and from
   0.82 to 2.1 dx in 3-d.  Beyond it the masses do not belong to the
   lattice (e.g. atom_style sphere's default masses, or a wrong mass
   command): the densities are then wrong by that factor, or the particles
   barely interact.  The mean of each type is compared; legal, so a WARNING.
------------------------------------------------------------------------- */

void FixSPHSolid::check_volumes(const std::vector<char> &fresh)
{
  static constexpr double kSpacingPerH = 1.3, kVolumeFactor = 4.0;
  const int nlocal = atom->nlocal;
  const int ntypes = atom->ntypes;
  const int *type = atom->type;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int dim = domain->dimension;
  // per type: atoms, sum of m / rho, sum of (h / 1.3)^d
  std::vector<double> loc(3 * (ntypes + 1), 0.0), all(3 * (ntypes + 1), 0.0);
  for (int i = 0; i < nlocal; i++) {
    if (!fresh[i] || !physics.materials->of_type(type[i])) continue;
    const int t = type[i];
    loc[3 * t] += 1.0;
    loc[3 * t + 1] += (rmass ? rmass[i] : mass[t]) / rho[i];
    loc[3 * t + 2] += std::pow(hsml[i] / kSpacingPerH, dim);
  }
  MPI_Allreduce(loc.data(), all.data(), 3 * (ntypes + 1), MPI_DOUBLE, MPI_SUM, world);
  if (comm->me != 0) return;
  for (int t = 1; t <= ntypes; t++) {
    if (all[3 * t] == 0.0) continue;
    const double vol = all[3 * t + 1] / all[3 * t], vh = all[3 * t + 2] / all[3 * t];
    const double ratio = vol > vh ? vol / vh : vh / vol;
    if (ratio > kVolumeFactor)
      error->warning(FLERR,
                     "Fix {}: type {}: per-atom volume m/rho = {:.3g} but the smoothing length "
                     "implies (h/1.3)^{} = {:.3g}, a factor {:.3g} apart (more than {}): check "
                     "the mass against rho0 and the lattice spacing",
                     style, t, vol, dim, vh, ratio, kVolumeFactor);
  }
}

void FixSPHSolid::clamp_h(int i)
{
  const int t = atom->type[i];
  hsml[i] = MIN(MAX(hsml[i], hfloor[t]), hcap[t]);
}

/* ----------------------------------------------------------------------
   material response of the owned atoms (force-evaluation state): P_eff and
   c always; with the solid path G and Y (one strength evaluation per atom
   and step: G for the Jaumann rate, Y for the radial returns of the
   corrector and the next predictor) and the effective stress
------------------------------------------------------------------------- */

void FixSPHSolid::refresh_derived()
{
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  const bool solid = active & SOLID;
  const MaterialTable &table = *physics.materials;

#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1) schedule(static)
#endif
  for (int i = 0; i < nlocal; i++) {
    const Material *mat = table.of_type(type[i]);
    if (!mat) {
      pressure[i] = soundspeed[i] = shear[i] = yield_cache[i] = 0.0;
      continue;
    }
    const double D = stress_damage(i);
    const NodeResponse r =
        material_response(*mat, {rho[i], energy[i], D, eps_p[i], eps_p_rate[i]}, solid);
    pressure[i] = r.p_eff;
    soundspeed[i] = r.cs;
    if (!solid) continue;
    shear[i] = r.G;
    yield_cache[i] = r.Y;
    effective_stress(stress[i], D, r.p_eff, sigma[i]);
  }
}

// the pair's sums start from zero on owned and ghost atoms
void FixSPHSolid::zero_rates()
{
  const size_t nall = atom->nlocal + atom->nghost;
  for (const auto &f : fields) {
    if (!(f.flags & RATE) || !communicated(f)) continue;
    double *b = base(f.vec, f.arr);
    std::fill(b, b + nall * f.ncomp, 0.0);
  }
}

void FixSPHSolid::comm_state()
{
  comm_mode = COMM_STATE;
  comm->forward_comm(this, field_size(GHOST, true));
}

void FixSPHSolid::comm_rates()
{
  comm_mode = COMM_RATES;
  comm->reverse_comm(this, field_size(RATE, true));
}

/* ----------------------------------------------------------------------
   summation density rho_i = sum_j m_j W(r_ij, h_ij), j = i included, on the
   fix's own half list (the density is state: integrated or summed, it is
   this fix's), then the ghosts' shares to their owners
------------------------------------------------------------------------- */

void FixSPHSolid::sum_density()
{
  // the pairs' h_ij need the ghosts' h of this step
  comm_mode = COMM_H;
  comm->forward_comm(this, 1);
  const int newton = force->newton_pair;
  physics.materials->kernel().visit([&](const auto &shape) {
    using Shape = std::decay_t<decltype(shape)>;
    if (newton)
      sum_density<Shape, 1>(shape);
    else
      sum_density<Shape, 0>(shape);
  });
  if (newton) {
    comm_mode = COMM_DENSITY;
    comm->reverse_comm(this, 1);
  }
}

template <class Shape, int NEWTON> void FixSPHSolid::sum_density(const Shape &shape)
{
  double **x = atom->x;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  const int *t2m = physics.materials->type_map();
  const int dim = domain->dimension;
  const double sigma_d = Shape::sigma(dim);
  const double eta2 = Shape::eta_max * Shape::eta_max;
  auto hpow = [dim](double invh) { return dim == 3 ? invh * invh * invh : invh * invh; };

  for (int i = 0; i < nall; i++) rho[i] = 0.0;
  for (int i = 0; i < nlocal; i++)
    if (t2m[type[i]] >= 0)
      rho[i] = (rmass ? rmass[i] : mass[type[i]]) * sigma_d * hpow(1.0 / hsml[i]) * shape.f(0.0);

  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const int itype = type[i];
    if (t2m[itype] < 0) continue;
    const double mi = rmass ? rmass[i] : mass[itype];
    const double xi = x[i][0], yi = x[i][1], zi = x[i][2];
    const int *jlist = firstneigh[i];
    double rhoi = 0.0;
    for (int jj = 0; jj < numneigh[i]; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      const int jtype = type[j];
      if (t2m[jtype] < 0) continue;
      const double dx = xi - x[j][0], dy = yi - x[j][1], dz = zi - x[j][2];
      const double rsq = dx * dx + dy * dy + dz * dz;
      const double hij = 0.5 * (hsml[i] + hsml[j]);
      if (rsq >= eta2 * hij * hij) continue;
      const double invh = 1.0 / hij;
      const double w = sigma_d * hpow(invh) * shape.f(std::sqrt(rsq) * invh);
      rhoi += (rmass ? rmass[j] : mass[jtype]) * w;
      if (NEWTON || j < nlocal) rho[j] += mi * w;
    }
    rho[i] += rhoi;
  }
}

/* ----------------------------------------------------------------------
   rates of the evolved state from the pair's sums (local atoms):
   with strength the pair sums the velocity gradient L (and the dissipative
   heating into de); then drho/dt = -rho tr L, de/dt += sigma : L / rho and
   dS/dt is the Jaumann rate
------------------------------------------------------------------------- */

void FixSPHSolid::finalize_rates()
{
  const int nlocal = atom->nlocal;
  const int dim = domain->dimension;
  const bool solid = active & SOLID;
  const bool correction = active & CORRECTION;
  const bool last_gradient = active & LAST_GRADIENT;
  const bool add_work = !physics.pair_work;
  const MaterialTable &table = *physics.materials;
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1) schedule(static)
#endif
  for (int i = 0; i < nlocal; i++) {
    if (solid && table.of_type(atom->type[i])) {
      double *L = vgrad[i];
      if (correction) correct_gradient(L, bmat[i], dim);
      // the pair summed only the contact pairs' volumetric rate into drho
      solid_rates(L, rho[i], sigma[i], stress[i], shear[i], add_work, drho[i], denergy[i],
                  dstress[i]);
      if (last_gradient)
        for (int k = 0; k < 9; k++) vgrad_next[i][k] = L[k];
    }
    dhsml[i] = smoothing_length_rate(hsml[i], rho[i], drho[i], dim);
  }
}

/* ----------------------------------------------------------------------
   radial return of the (updated) deviatoric stress with the yield stress
   of the current state; the plastic strain increment is relative to the
   start of the step
------------------------------------------------------------------------- */

void FixSPHSolid::plastic_update(int i, double dt)
{
  const auto *mat = physics.materials->of_type(atom->type[i]);
  if (!mat) return;
  // both returns use the yield stress of the last force evaluation
  // (refresh_derived): the predictor that of the step before, the
  // corrector that of this step's predicted state, which differs from the
  // corrected state by O(dt^2). G only scales the plastic strain increment.
  const PlasticStep step = plastic_return(*mat, stress[i], shear[i], yield_cache[i], eps_p_old[i], dt);
  eps_p[i] = step.eps_p;
  if (!mat->strength->is_fluid()) eps_p_rate[i] = step.eps_p_rate;
}

/* ---------------------------------------------------------------------- */

void FixSPHSolid::setup_pre_force(int vflag)
{
  // the pair reads the masses of ghost atoms: a per-atom mass that is not
  // communicated to them (fix property/atom rmass without 'ghost yes')
  // leaves them unset
  if (atom->rmass) {
    int bad = 0, bad_all = 0;
    for (int i = atom->nlocal; i < atom->nlocal + atom->nghost; i++)
      if (!(atom->rmass[i] > 0.0)) bad = 1;
    MPI_Allreduce(&bad, &bad_all, 1, MPI_INT, MPI_MAX, world);
    if (bad_all)
      error->all(FLERR,
                 "Fix {}: ghost atoms have no per-atom mass (use fix property/atom rmass ghost "
                 "yes)",
                 style);
  }
  if (have_pred) {
    swap_predicted_state();
  } else {
    // first run: the rates of the initial state use the initial velocities
    double **v = atom->v;
    for (int i = 0; i < atom->nlocal; i++)
      for (int k = 0; k < 3; k++) vest[i][k] = v[i][k];
  }
  in_setup = true;
  pre_force(vflag);
  in_setup = false;
}

// after the setup force evaluation: its rates, then back to the corrected state
void FixSPHSolid::setup(int vflag)
{
  post_force(vflag);
  if (swapped) swap_predicted_state();
  check_setup_step();
  report_memory();
}

/* ----------------------------------------------------------------------
   per-atom memory of this fix by part and of every SPH-FAILURE style, in
   doubles per atom slot of rank 0 (their memory_usage() over atom->nmax;
   per-pair buffers of the pair style are included, counted per atom)
------------------------------------------------------------------------- */

void FixSPHSolid::report_memory()
{
  if (comm->me != 0) return;
  const double slots = MAX(atom->nmax, 1);
  auto per_atom = [&](double bytes) { return bytes / (slots * sizeof(double)); };
  const Footprint fp = footprint();
  std::string parts;
  double total = fp.total();
  for (auto *ifix : modify->get_fix_list()) {
    if (ifix == this || !utils::strmatch(ifix->style, "^sph/")) continue;
    const double d = per_atom(ifix->memory_usage());
    total += d;
    parts += fmt::format(", fix {} {:.2f}", ifix->style, d);
  }
  for (auto *icompute : modify->get_compute_list()) {
    if (!utils::strmatch(icompute->style, "^sph/")) continue;
    const double d = per_atom(icompute->memory_usage());
    total += d;
    parts += fmt::format(", compute {} {:.2f}", icompute->style, d);
  }
  if (force->pair && utils::strmatch(force->pair_style, "^sph/solid")) {
    const double d = per_atom(force->pair->memory_usage());
    total += d;
    parts += fmt::format(", pair {} {:.2f}", force->pair_style, d);
  }
  utils::logmesg(lmp,
                 "SPH-FAILURE memory per atom slot (doubles): fix {} {} (state {}, derived {}, "
                 "rates {}, integrator {}){}; all {:.2f} ({:.0f} bytes)\n",
                 style, fp.total(), fp.state, fp.derived, fp.rates, fp.integrator, parts, total,
                 total * sizeof(double));
}

/* ----------------------------------------------------------------------
   the first step of a run: with cfl, the first step of a run that has not
   taken a step yet is at most the Courant step of its initial state (a
   timestep command above it is cut to it); continued runs and restarts
   keep the step of the last end_of_step, so that they continue as one
   run.  A step above the Courant limit (factor 1) is unstable: warn.
------------------------------------------------------------------------- */

void FixSPHSolid::check_setup_step()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const int *type = atom->type;
  bigint n = 0, nall = 0;
  for (int i = 0; i < nlocal; i++)
    if ((mask[i] & groupbit) && physics.materials->of_type(type[i])) n++;
  MPI_Allreduce(&n, &nall, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nall == 0) {
    if (cfl > 0.0)
      error->all(FLERR,
                 "Fix {} keyword cfl: the fix group '{}' has no atoms with a material, so no atom "
                 "limits the adaptive time step",
                 style, group->names[igroup]);
    if (comm->me == 0)
      error->warning(FLERR, "Fix {}: the fix group '{}' has no atoms with a material: the fix "
                     "integrates nothing", style, group->names[igroup]);
    return;
  }
  const double limit = courant_limit();
  if (!std::isfinite(limit)) return;    // nothing limits the step (at rest, no sound speed)
  if (cfl > 0.0 && !have_pred) {
    double dtnew = cfl * limit;
    if (dtmax > 0.0) dtnew = MIN(dtnew, dtmax);
    if (!(dtnew > 0.0))
      error->all(FLERR, "Fix {}: adaptive time step became {} (check the state for NaN)", style,
                 dtnew);
    // a smaller step of the timestep command is kept: a cold start (e.g. a
    // gas at e ~ 0 that heats in its first step) may need it, and the step
    // adapts from the end of the first step on
    if (dtnew < update->dt) change_dt(dtnew, true);
  }
  if (update->dt > limit && comm->me == 0)
    error->warning(FLERR,
                   "Fix {}: the time step {} exceeds the Courant limit {:.6g} of the state at the "
                   "start of the run (h / (c (1 + 1.2 alpha) + 1.2 beta h |div v|) or sqrt(h / |a|), "
                   "the smallest over the atoms); a stable run needs about 0.3 of it: use a smaller "
                   "timestep or keyword cfl",
                   style, update->dt, limit);
}

void FixSPHSolid::swap_predicted_state()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  // h always evolves: an atom with no predicted h has not taken a step yet
  const double *h_pred = evolved_h->pred[0];
  for (auto &q : evolved) {
    if (!integrates(q)) continue;
    double *value = base(q.value_vec, q.value_arr);
    double *pred = q.pred[0];
    const int nc = q.ncomp;
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit) || !(h_pred[i] > 0.0)) continue;
      for (int k = i * nc; k < (i + 1) * nc; k++) std::swap(value[k], pred[k]);
    }
  }
  for (int i = 0; i < nlocal; i++)
    if ((mask[i] & groupbit) && h_pred[i] > 0.0) {
      std::swap(damage[i], damage_pred[i]);
      // G and Y of the evaluation depend on the plastic strain and its rate
      std::swap(eps_p[i], eps_p_pred[i]);
      std::swap(eps_p_rate[i], eps_p_rate_pred[i]);
    }
  swapped = !swapped;
}

void FixSPHSolid::pre_force(int)
{
  // atoms this fix does not integrate (moved by other fixes) use their own velocity
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double **v = atom->v;
  for (int i = 0; i < nlocal; i++)
    if (!(mask[i] & groupbit) || !move_atoms) {
      vest[i][0] = v[i][0];
      vest[i][1] = v[i][1];
      vest[i][2] = v[i][2];
    }
  if (!swapped)
    for (int i = 0; i < nlocal; i++) damage_pred[i] = damage[i];
  if ((active & LAST_GRADIENT) && !in_setup)
    for (int i = 0; i < nlocal; i++)
      for (int k = 0; k < 9; k++) vgrad_last[i][k] = vgrad_next[i][k];
  if (physics.summation) sum_density();
  refresh_derived();
  comm_state();
  zero_rates();
}

// after the pair: the ghosts' sums to their owners, then the rates
void FixSPHSolid::post_force(int)
{
  if (force->newton_pair) comm_rates();
  finalize_rates();
}

/* ---------------------------------------------------------------------- */

void FixSPHSolid::initial_integrate(int)
{
  double **x = atom->x;
  double **v = atom->v;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const int nlocal = (igroup == atom->firstgroup) ? atom->nfirst : atom->nlocal;
  dt_step = dtv;

#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1) schedule(static)
#endif
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || !move_atoms) continue;
    const double dtfm = dtf / (rmass ? rmass[i] : mass[type[i]]);
    for (int k = 0; k < 3; k++) {
      vest[i][k] = v[i][k] + 2.0 * dtfm * f[i][k];
      v[i][k] += dtfm * f[i][k];
      x[i][k] += dtv * v[i][k];
    }
  }
  for (auto &q : evolved) {
    if (!integrates(q)) continue;
    double *value = base(q.value_vec, q.value_arr);
    const double *rate = base(q.rate_vec, q.rate_arr);
    double *cbase = q.corrector_base[0];
    const double half = 0.5 * dtv;
    const int nc = q.ncomp;
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1) schedule(static)
#endif
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      for (int k = i * nc; k < (i + 1) * nc; k++) {
        cbase[k] = value[k] + half * rate[k];
        value[k] += dtv * rate[k];
      }
    }
  }
  const bool strength = active & SOLID;
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1) schedule(static)
#endif
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    clamp_h(i);
    if (strength) {
      eps_p_old[i] = eps_p[i];
      plastic_update(i, dtv);
    }
  }
}

/* ---------------------------------------------------------------------- */

void FixSPHSolid::final_integrate()
{
  double **v = atom->v;
  double **f = atom->f;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const int nlocal = (igroup == atom->firstgroup) ? atom->nfirst : atom->nlocal;
  const double half = 0.5 * dtv;

#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1) schedule(static)
#endif
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || !move_atoms) continue;
    const double dtfm = dtf / (rmass ? rmass[i] : mass[type[i]]);
    for (int k = 0; k < 3; k++) v[i][k] += dtfm * f[i][k];
  }
  for (auto &q : evolved) {
    if (!integrates(q)) continue;
    double *value = base(q.value_vec, q.value_arr);
    const double *rate = base(q.rate_vec, q.rate_arr);
    const double *cbase = q.corrector_base[0];
    double *pred = q.pred[0];
    const int nc = q.ncomp;
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1) schedule(static)
#endif
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit)) continue;
      for (int k = i * nc; k < (i + 1) * nc; k++) {
        pred[k] = value[k];
        value[k] = cbase[k] + half * rate[k];
      }
    }
  }
  const bool strength = active & SOLID;
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1) schedule(static)
#endif
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    clamp_h(i);
    eps_p_pred[i] = eps_p[i];
    eps_p_rate_pred[i] = eps_p_rate[i];
    if (strength) plastic_update(i, dtv);
  }
  have_pred = 1;
}

/* ----------------------------------------------------------------------
   adaptive time step (Monaghan 1992, sec. 10): dt = cfl min_i min(dt_c, dt_f)
   dt_c = h / (c (1 + 1.2 alpha) + 1.2 beta h |div v|),  dt_f = sqrt(h / |a|)
   with c the longitudinal sound speed sqrt(c_EOS^2 + 4 G / (3 rho))
------------------------------------------------------------------------- */

void FixSPHSolid::end_of_step()
{
  if (cfl <= 0.0) return;
  double dtnew = cfl * courant_limit();
  if (dtmax > 0.0) dtnew = MIN(dtnew, dtmax);
  if (std::isinf(dtnew)) return;
  if (!(dtnew > 0.0) || !std::isfinite(dtnew))
    error->all(FLERR, "Fix {}: adaptive time step became {} (check the state for NaN)", style,
               dtnew);
  if (dtnew == update->dt) return;
  change_dt(dtnew, false);
}

// min over the group's atoms with a material of the step limit above at cfl = 1
double FixSPHSolid::courant_limit()
{
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  double **f = atom->f;
  const bool solid = active & SOLID;
  const MaterialTable &table = *physics.materials;

  double dtmin = std::numeric_limits<double>::infinity();
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1) schedule(static) reduction(min : dtmin)
#endif
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || !table.of_type(type[i])) continue;
    const double c = longitudinal_speed(soundspeed[i], solid ? shear[i] : 0.0, rho[i]);
    const double m = rmass ? rmass[i] : mass[type[i]];
    const double amag = std::sqrt(f[i][0] * f[i][0] + f[i][1] * f[i][1] + f[i][2] * f[i][2]) / m;
    dtmin = MIN(dtmin, time_step_limit(hsml[i], c, drho[i] / rho[i], amag, physics.alpha, physics.beta));
  }
  double dtall;
  MPI_Allreduce(&dtmin, &dtall, 1, MPI_DOUBLE, MPI_MIN, world);
  return dtall;
}

// as fix dt/reset; at the set-up, output is set up afterwards with the new step
void FixSPHSolid::change_dt(double dtnew, bool at_setup)
{
  update->update_time();
  update->dt = dtnew;
  update->dt_default = 0;
  if (force->pair) force->pair->reset_dt();
  for (auto &ifix : modify->get_fix_list()) ifix->reset_dt();
  if (!at_setup) output->reset_dt();
}

/* ---------------------------------------------------------------------- */

void FixSPHSolid::grow_arrays(int nmax)
{
  for (auto &f : fields) {
    if (!allocated(f) && !wanted(f)) continue;
    if (!allocated(f)) {
      allocate(f);
      continue;
    }
    if (f.vec)
      memory->grow(*f.vec, nmax, f.name);
    else
      memory->grow(*f.arr, nmax, f.ncomp, f.name);
  }
  // new slots (also ghosts) start from zero: no garbage in rates or derived values
  for (auto &f : fields) {
    if (!allocated(f)) continue;
    double *b = base(f.vec, f.arr);
    for (size_t k = (size_t) nmax_old * f.ncomp; k < (size_t) nmax * f.ncomp; k++) b[k] = 0.0;
  }
  nmax_old = nmax;
}

void FixSPHSolid::copy_arrays(int i, int j, int)
{
  for (auto &f : fields) {
    if (!allocated(f)) continue;
    double *b = base(f.vec, f.arr);
    for (int k = 0; k < f.ncomp; k++) b[(size_t) j * f.ncomp + k] = b[(size_t) i * f.ncomp + k];
  }
}

void FixSPHSolid::set_arrays(int i)
{
  if (keep_data_state(i)) return;
  for (auto &f : fields) {
    if (!allocated(f)) continue;
    double *b = base(f.vec, f.arr);
    for (int k = 0; k < f.ncomp; k++) b[(size_t) i * f.ncomp + k] = 0.0;
  }
  rho[i] = kUnset;
}

bool FixSPHSolid::keep_data_state(int i)
{
  if (i >= static_cast<int>(from_data.size()) || !from_data[i]) return false;
  from_data[i] = 0;
  return true;
}

int FixSPHSolid::pack_exchange(int i, double *buf)
{
  return pack_fields(i, buf, EXCHANGE, false);
}

int FixSPHSolid::unpack_exchange(int nlocal, double *buf)
{
  // fields that do not migrate (sums, derived) restart from zero
  set_arrays(nlocal);
  return unpack_fields(nlocal, buf, EXCHANGE, false);
}

/* ---------------------------------------------------------------------- */

int FixSPHSolid::pack_restart(int i, double *buf)
{
  const int n = pack_fields(i, buf + 1, RESTART, false);
  buf[0] = n + 1;
  return n + 1;
}

void FixSPHSolid::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int size = static_cast<int>(extra[nlocal][m]);
  m++;
  if (size != field_size(RESTART, false) + 1)
    error->one(FLERR, "Fix {}: restart file has {} values per atom, this version expects {}",
               style, size - 1, field_size(RESTART, false));
  set_arrays(nlocal);
  unpack_fields(nlocal, &extra[nlocal][m], RESTART, false);
}

int FixSPHSolid::size_restart(int)
{
  return field_size(RESTART, false) + 1;
}

int FixSPHSolid::maxsize_restart()
{
  return field_size(RESTART, false) + 1;
}

/* ----------------------------------------------------------------------
   layout of restart and data files: the RESTART fields in table order,
   named as in data files (the predicted values of an evolved quantity
   are pred_NAME)
------------------------------------------------------------------------- */

std::vector<std::pair<std::string, const FixSPHSolid::Field *>> FixSPHSolid::file_fields() const
{
  std::vector<std::pair<std::string, const Field *>> out;
  for (const auto &f : fields) {
    if (!(f.flags & RESTART)) continue;
    std::string name = f.name;
    if (utils::strmatch(name, "^sph:")) name = name.substr(4);
    for (const auto &q : evolved)
      if (f.arr == &q.pred) name = std::string("pred_") + q.name;
    out.emplace_back(name, &f);
  }
  return out;
}

// version 2: the first layout with a signature; 3: with the fragment IDs
std::string FixSPHSolid::restart_signature() const
{
  std::string sig = "sph/solid 3";
  for (const auto &nf : file_fields()) sig += fmt::format(" {}:{}", nf.first, nf.second->ncomp);
  return sig;
}

// a fingerprint of a material block: every key and value, the models and units
static std::string material_fingerprint(const Material &m)
{
  auto items = m.params.items();
  std::sort(items.begin(), items.end());
  std::string text = m.name + "|" + m.eos_name + "|" + m.strength_name + "|" + m.units;
  for (const auto &kv : items) text += fmt::format("|{}={:.17g}", kv.first, kv.second);
  return fmt::format("{:016x}", fnv1a(text));
}

void FixSPHSolid::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  // values: have_pred, hmin_ratio, hmax_ratio, ntypes, hcap[1..ntypes], hfloor[1..ntypes]
  // strings: per type "material fingerprint" (or "NULL") of the last run
  RestartRecord rec;
  rec.signature = restart_signature();
  const int ntypes = static_cast<int>(hcap.size()) - 1;
  rec.values = {static_cast<double>(have_pred), hmin_ratio, hmax_ratio,
                static_cast<double>(ntypes > 0 ? ntypes : 0)};
  for (int t = 1; t <= ntypes; t++) rec.values.push_back(hcap[t]);
  for (int t = 1; t <= ntypes; t++) rec.values.push_back(hfloor[t]);
  if (physics.materials && physics.materials->assigned()) {
    for (int t = 1; t <= physics.materials->ntypes(); t++) {
      const Material *m = physics.materials->of_type(t);
      rec.strings.push_back(m ? m->name + " " + material_fingerprint(*m) : std::string("NULL"));
    }
  }
  const std::string bytes = pack_record(rec);
  int size = static_cast<int>(bytes.size());
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(bytes.data(), 1, bytes.size(), fp);
}

void FixSPHSolid::restart(char *buf)
{
  RestartRecord rec;
  if (!unpack_record(buf, rec))
    error->all(FLERR,
               "Fix {} {}: the restart file has no layout signature (written by an earlier "
               "version of the fix); its per-atom state cannot be read safely by this version",
               style, id);
  const std::string expected = restart_signature();
  if (rec.signature != expected)
    error->all(FLERR,
               "Fix {} {}: the restart file's per-atom layout '{}' differs from this version's "
               "'{}'; the file cannot be read by this version",
               style, id, rec.signature, expected);
  have_pred = static_cast<int>(rec.values[0]);
  const double old_hmin = rec.values[1], old_hmax = rec.values[2];
  const int ntypes = static_cast<int>(rec.values[3]);
  if (ntypes > 0) {
    hcap.assign(ntypes + 1, 0.0);
    hfloor.assign(ntypes + 1, 0.0);
    for (int t = 1; t <= ntypes; t++) {
      hcap[t] = rec.values[3 + t];
      hfloor[t] = rec.values[3 + ntypes + t];
    }
    if (comm->me == 0) {
      if (hmax_given && hmax_ratio != old_hmax)
        error->warning(FLERR,
                       "Fix {} {}: keyword hmax {} differs from the restart file's {}: the "
                       "smoothing-length caps of the restart file (fixed at its first run) are "
                       "kept, hmax has no effect",
                       style, id, hmax_ratio, old_hmax);
      if (hmin_given && hmin_ratio != old_hmin)
        error->warning(FLERR,
                       "Fix {} {}: keyword hmin {} differs from the restart file's {}: the "
                       "smoothing-length floors of the restart file (fixed at its first run) are "
                       "kept, hmin has no effect",
                       style, id, hmin_ratio, old_hmin);
    }
  }
  restart_materials = rec.strings;
}

// after read_restart: the materials of the run against those of the restart file
void FixSPHSolid::check_restart_materials()
{
  if (restart_materials.empty()) return;
  const MaterialTable &table = *physics.materials;
  if (comm->me == 0) {
    const int n = std::min(table.ntypes(), static_cast<int>(restart_materials.size()));
    for (int t = 1; t <= n; t++) {
      const Material *m = table.of_type(t);
      const std::string now = m ? m->name + " " + material_fingerprint(*m) : std::string("NULL");
      const std::string &then = restart_materials[t - 1];
      if (now == then) continue;
      const std::string then_name = utils::split_words(then)[0];
      const std::string now_name = m ? m->name : std::string("NULL");
      if (then_name != now_name)
        error->warning(FLERR,
                       "Fix {} {}: atom type {} was material {} in the restart file and is {} "
                       "now: the restored state belongs to the other material",
                       style, id, t, then_name, now_name);
      else
        error->warning(FLERR,
                       "Fix {} {}: the material block of {} (type {}) differs from the one of "
                       "the run that wrote the restart file (parameters changed in {}): the "
                       "continued run uses the new parameters",
                       style, id, now_name, t, table.file());
    }
  }
  restart_materials.clear();
}

/* ----------------------------------------------------------------------
   fixes of this package in the restart file that were not re-declared
   (another ID or style): LAMMPS only lists them as unused, name the state
   that is dropped. Called from prepare(), i.e. in the pair's init_style,
   before modify->init() discards the restart information.
------------------------------------------------------------------------- */

namespace {
// the stored fix information of read_restart is protected in Modify: read
// it through pointers to members taken in a derived class
struct RestartFixInfo : public Modify {
  static char **Modify::*ids(bool global)
  {
    return global ? &RestartFixInfo::id_restart_global : &RestartFixInfo::id_restart_peratom;
  }
  static char **Modify::*styles(bool global)
  {
    return global ? &RestartFixInfo::style_restart_global : &RestartFixInfo::style_restart_peratom;
  }
  static int *Modify::*used(bool global)
  {
    return global ? &RestartFixInfo::used_restart_global : &RestartFixInfo::used_restart_peratom;
  }
};
}    // namespace

void FixSPHSolid::warn_unused_restart_fixes()
{
  if (comm->me != 0) return;
  std::vector<std::string> seen;
  for (bool global : {false, true}) {
    const int n = global ? modify->nfix_restart_global : modify->nfix_restart_peratom;
    char **ids = modify->*RestartFixInfo::ids(global);
    char **styles = modify->*RestartFixInfo::styles(global);
    int *used = modify->*RestartFixInfo::used(global);
    for (int i = 0; i < n; i++) {
      if (used[i]) continue;
      const std::string fstyle = styles[i], fid = ids[i];
      std::string what;
      if (utils::strmatch(fstyle, "^sph/solid"))
        what = "the SPH state of every atom (density, energy, smoothing length, deviatoric "
               "stress, plastic strain, damage, predicted state) and the smoothing-length limits";
      else if (fstyle == "sph/flaws")
        what = "the flaws of every atom (count and activation strains) and the flaw "
               "distribution (a new fix sph/flaws seeds new flaws)";
      else if (fstyle == "sph/damage")
        what = "the damage strain history of every atom (strain, largest strain, activated "
               "flaws) and the count of converted atoms";
      else
        continue;
      if (std::find(seen.begin(), seen.end(), fid) != seen.end()) continue;
      seen.push_back(fid);
      error->warning(FLERR,
                     "Fix {} with ID '{}' of the restart file is not re-declared (no fix with "
                     "this ID and style), its state is dropped: {}. Re-declare it as 'fix {} "
                     "GROUP {} ...' to keep it",
                     fstyle, fid, what, fid, fstyle);
    }
  }
}

/* ----------------------------------------------------------------------
   data files (write_data; read_data ... fix ID NULL ID): section ID, one
   line per atom and field, "atom-ID field values...", the fields of the
   restart files and "hlimits hmax hmin" (the smoothing-length limits of
   the atom's type). Lines stay below the 256 characters read_data reads.
------------------------------------------------------------------------- */

void FixSPHSolid::write_data_section_size(int, int &nx, int &ny)
{
  nx = atom->nlocal;
  ny = 1 + field_size(RESTART, false) + 2;
}

void FixSPHSolid::write_data_section_pack(int, double **buf)
{
  const int nlocal = atom->nlocal;
  const bool limits = static_cast<int>(hcap.size()) == atom->ntypes + 1;
  for (int i = 0; i < nlocal; i++) {
    buf[i][0] = ubuf(atom->tag[i]).d;
    const int m = 1 + pack_fields(i, &buf[i][1], RESTART, false);
    const int t = atom->type[i];
    buf[i][m] = limits ? hcap[t] : 0.0;
    buf[i][m + 1] = limits ? hfloor[t] : 0.0;
  }
}

void FixSPHSolid::write_data_section_keyword(int, FILE *fp)
{
  // LAMMPS data files hold no time step: name the adaptive one
  if (cfl > 0.0)
    error->warning(FLERR,
                   "Fix {} {}: data files do not hold the adaptive time step (dt = {:.17g}); "
                   "give it with 'timestep' after read_data to continue this run exactly",
                   style, id, update->dt);
  fmt::print(fp, "\n{}\n\n", id);
}

void FixSPHSolid::write_data_section(int, FILE *fp, int n, double **buf, int)
{
  const auto layout = file_fields();
  for (int i = 0; i < n; i++) {
    const auto tag = static_cast<tagint>(ubuf(buf[i][0]).i);
    int m = 1;
    for (const auto &nf : layout) {
      std::string line = fmt::format("{} {}", tag, nf.first);
      for (int k = 0; k < nf.second->ncomp; k++) line += fmt::format(" {:.17g}", buf[i][m++]);
      fmt::print(fp, "{}\n", line);
    }
    fmt::print(fp, "{} hlimits {:.17g} {:.17g}\n", tag, buf[i][m], buf[i][m + 1]);
  }
}

bigint FixSPHSolid::read_data_skip_lines(char *)
{
  return atom->natoms * static_cast<bigint>(file_fields().size() + 1);
}

void FixSPHSolid::read_data_section(char *keyword, int n, char *buf, tagint id_offset)
{
  const auto layout = file_fields();
  const int ntypes = atom->ntypes;
  if (static_cast<int>(data_hcap.size()) != ntypes + 1) {
    data_hcap.assign(ntypes + 1, 0.0);
    data_hfloor.assign(ntypes + 1, 0.0);
  }
  const bool mapflag = atom->map_style == Atom::MAP_NONE;
  if (mapflag) {
    atom->map_init();
    atom->map_set();
  }
  // offset of each field in the packed restart values
  std::vector<int> offset;
  int total = 0;
  for (const auto &nf : layout) {
    offset.push_back(total);
    total += nf.second->ncomp;
  }
  std::vector<double> values(total);
  char *next = buf;
  for (int l = 0; l < n; l++) {
    char *eol = strchr(next, '\n');
    if (eol) *eol = '\0';
    const std::string line = utils::trim(utils::trim_comment(next));
    next = eol ? eol + 1 : next + strlen(next);
    auto words = utils::split_words(line);
    if (words.size() < 2)
      error->all(FLERR, "Fix {} data section {}: expected 'atom-ID field values...', got '{}'",
                 style, keyword, line);
    const tagint itag = utils::tnumeric(FLERR, words[0], false, lmp) + id_offset;
    const std::string &name = words[1];
    int ncomp = 2, which = -1;
    if (name != "hlimits") {
      for (size_t f = 0; f < layout.size(); f++)
        if (layout[f].first == name) which = static_cast<int>(f);
      if (which < 0)
        error->all(FLERR,
                   "Fix {} data section {}: unknown field '{}' in line '{}' (a data file of "
                   "another version of the fix?)",
                   style, keyword, name, line);
      ncomp = layout[which].second->ncomp;
    }
    if (static_cast<int>(words.size()) != ncomp + 2)
      error->all(FLERR, "Fix {} data section {}: field {} needs {} values, line '{}' has {}",
                 style, keyword, name, ncomp, line, words.size() - 2);
    // a data file written before the first run has no predicted state yet
    if (name == "pred_h" && utils::numeric(FLERR, words[2], false, lmp) > 0.0) have_pred = 1;
    const int i = atom->map(itag);
    if (i < 0 || i >= atom->nlocal) continue;
    if (static_cast<int>(from_data.size()) < atom->nlocal) from_data.resize(atom->nlocal, 0);
    from_data[i] = 1;
    if (which < 0) {
      const int t = atom->type[i];
      data_hcap[t] = MAX(data_hcap[t], utils::numeric(FLERR, words[2], false, lmp));
      data_hfloor[t] = MAX(data_hfloor[t], utils::numeric(FLERR, words[3], false, lmp));
      continue;
    }
    Field &f = const_cast<Field &>(*layout[which].second);
    double v[9];
    bool any = false;
    for (int k = 0; k < f.ncomp; k++) {
      v[k] = utils::numeric(FLERR, words[2 + k], false, lmp);
      any = any || v[k] != 0.0;
    }
    if (!allocated(f) && !any) continue;    // a field this run may not need (see unpack_fields)
    allocate(f);
    double *dst = base(f.vec, f.arr) + (size_t) i * f.ncomp;
    for (int k = 0; k < f.ncomp; k++) dst[k] = v[k];
  }
  if (mapflag) {
    atom->map_delete();
    atom->map_style = Atom::MAP_NONE;
  }
}

/* ---------------------------------------------------------------------- */

int FixSPHSolid::pack_forward_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  int m = 0;
  if (comm_mode == COMM_H) {
    for (int k = 0; k < n; k++) buf[m++] = hsml[list[k]];
    return m;
  }
  // with fix deform remap v, ghost images across a periodic boundary move
  // with the box: shift their velocity estimate as LAMMPS shifts v
  double dv[3] = {0.0, 0.0, 0.0};
  int vest_offset = -1;
  if (pbc_flag && domain->deform_vremap) {
    const double *hr = domain->h_rate;
    dv[0] = pbc[0] * hr[0] + pbc[5] * hr[5] + pbc[4] * hr[4];
    dv[1] = pbc[1] * hr[1] + pbc[3] * hr[3];
    dv[2] = pbc[2] * hr[2];
    int off = 0;
    for (const auto &f : fields) {
      if (!(f.flags & GHOST) || !communicated(f)) continue;
      if (f.arr == &vest) vest_offset = off;
      off += f.ncomp;
    }
  }
  for (int k = 0; k < n; k++) {
    const int start = m;
    m += pack_fields(list[k], buf + m, GHOST, true);
    if (vest_offset >= 0)
      for (int c = 0; c < 3; c++) buf[start + vest_offset + c] += dv[c];
  }
  return m;
}

void FixSPHSolid::unpack_forward_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_mode == COMM_H) {
    for (int i = first; i < first + n; i++) hsml[i] = buf[m++];
    return;
  }
  for (int i = first; i < first + n; i++) m += unpack_fields(i, buf + m, GHOST, true);
}

int FixSPHSolid::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  if (comm_mode == COMM_DENSITY) {
    for (int i = first; i < first + n; i++) buf[m++] = rho[i];
    return m;
  }
  for (int i = first; i < first + n; i++) m += pack_fields(i, buf + m, RATE, true);
  return m;
}

void FixSPHSolid::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  if (comm_mode == COMM_DENSITY) {
    for (int k = 0; k < n; k++) rho[list[k]] += buf[m++];
    return;
  }
  for (int k = 0; k < n; k++) {
    const int i = list[k];
    for (const auto &f : fields) {
      if (!(f.flags & RATE) || !communicated(f)) continue;
      double *dst = base(f.vec, f.arr) + (size_t) i * f.ncomp;
      for (int c = 0; c < f.ncomp; c++) dst[c] += buf[m++];
    }
  }
}

/* ---------------------------------------------------------------------- */

double FixSPHSolid::memory_usage()
{
  return (double) atom->nmax * footprint().total() * sizeof(double);
}

void *FixSPHSolid::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, SPHFailureLinks::kSolidState) == 0) return static_cast<SolidState *>(this);
  dim = 1;
  if (strcmp(name, "rho") == 0) return rho;
  if (strcmp(name, "e") == 0) return energy;
  if (strcmp(name, "h") == 0) return hsml;
  if (strcmp(name, "pressure") == 0) return pressure;
  if (strcmp(name, "soundspeed") == 0) return soundspeed;
  if (strcmp(name, "damage") == 0) return damage;
  if (strcmp(name, "eps_p") == 0) return eps_p;
  // the fragment IDs the pair keeps apart, only while it does (keyword separate)
  if (strcmp(name, "fragment") == 0) return (active & SEPARATE) ? fragment : nullptr;
  dim = 2;
  if (strcmp(name, "stress") == 0) return stress;
  dim = 0;
  return nullptr;
}
