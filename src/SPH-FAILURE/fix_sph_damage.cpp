/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: fix sph/damage

   At the end of every step, for each atom of the group (Owen 2005, eqs. 2-3;
   conventions in sph_damage.h):
     eps = sigma_t / ((1 - D) E)     sigma_t = largest principal value of the
                                     effective stress (1 - D) S - P_eff I,
                                     E = 9 K G / (3 K + G), K = rho c^2
                                     (strain pseudoplastic: + eps_p)
     n_act = flaws with eps_f <= max(eps) so far
     d(D^(1/3))/dt = (n_act / n_tot) c_g / R_s,  c_g = f c_l,  R_s = eta_max h
                                     (the support radius of the run's kernel),
     D <= n_act / n_tot
   An atom whose damage reaches the threshold is converted to its damaged
   type (keyword convert): it keeps its mass, momentum and energy and
   becomes a damaged species with D = 1 (no tension, no strength).

   Mode breed (Owen 2005, eqs. 4-5): a node of original mass m0 whose damage
   D grows keeps its strength unscaled and its mass at m_U = (1 - D) m0; the
   mass D m0 goes to a damaged node of the damaged type, bred on the parent
   (ID = parent ID + k * offset, k = 1, 2, ... the parent's generation) at
   the next re-neighbouring and fed at the end of every step while it is
   within the parent's kernel support: the parcel dm brings its momentum
   dm v_U, energy dm e_U and volume dm / rho_U; the kinetic energy the
   merging of velocities loses becomes internal energy of the bred node, so
   mass, momentum and energy are conserved to round-off.  Beyond the
   support the link breaks and the parent breeds its next node.  A parent
   whose damage reaches the threshold converts in place with the mass it
   still has.
------------------------------------------------------------------------- */

#include "fix_sph_damage.h"

#include "fix_sph_flaws.h"
#include "sph_breeding.h"
#include "sph_constitutive.h"
#include "sph_restart_blob.h"
#include "sphfailure_links.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "pair.h"
#include "update.h"

#include "library.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <utility>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace SPHFailure;

static constexpr int kStateCols = 3;    // strain, largest strain, activated flaws
// mode breed: original mass, partner ID (parent: its bred node; bred node:
// its parent; 0: none), number of nodes the parent has bred
static constexpr int kBreedCols = 3;
static constexpr int kM0 = 3, kPartner = 4, kGeneration = 5;
// what a parent passes to its bred node in a step (sph_breeding.h)
static constexpr int kInflowCols = SPHFailure::kParcelSize;
// a parent passes mass once it owes more than this fraction of m0 (round-off
// of (1 - D) m0 is far below it)
static constexpr double kMinParcel = 1.0e-12;
static constexpr double BIG_GAP = 1.0e300;

/* ---------------------------------------------------------------------- */

FixSPHDamage::FixSPHDamage(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), flawfix(nullptr), core(nullptr), table(nullptr), threshold(1.0),
    pseudoplastic(false), convert_rebuilds(true),
    state(nullptr), ncols(kStateCols), nconverted(0), nmax_old(0), breed(false),
    inflow(nullptr), nmax_inflow(0), twin_offset(0), nbred(0), mass_bred(0.0),
    data_warned(false)
{
  restart_peratom = 1;
  restart_global = 1;
  wd_section = 1;    // the strain history in data files (write_data)
  create_attribute = 1;    // atoms created later start with no strain history
  peratom_flag = 1;
  size_peratom_cols = kStateCols;
  peratom_freq = 1;
  vector_flag = 1;
  size_vector = 5;
  global_freq = 1;
  extvector = 0;
  nevery = 1;
  force_reneighbor = 1;
  next_reneighbor = -1;

  const int ntypes = atom->ntypes;
  convert_to.assign(ntypes + 1, 0);
  damaged_type.assign(ntypes + 1, 0);
  std::vector<std::pair<int, int>> pairs;    // (type, damaged type) in the order given

  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "convert") {
      // convert T1 D1 [T2 D2 ...]: pairs of integers up to the next keyword
      iarg++;
      int npairs = 0;
      while (iarg + 1 < narg && utils::is_integer(arg[iarg]) && utils::is_integer(arg[iarg + 1])) {
        const int from = utils::inumeric(FLERR, arg[iarg], false, lmp);
        const int to = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
        if (from < 1 || from > ntypes || to < 1 || to > ntypes)
          error->all(FLERR, "Fix {} keyword convert: types {} {} must be in 1..{}", style, from,
                     to, ntypes);
        if (from == to)
          error->all(FLERR, "Fix {} keyword convert: type {} cannot convert to itself", style,
                     from);
        if (convert_to[from])
          error->all(FLERR, "Fix {} keyword convert: type {} is given twice (to types {} and {})",
                     style, from, convert_to[from], to);
        convert_to[from] = to;
        pairs.emplace_back(from, to);
        damaged_type[to] = 1;
        npairs++;
        iarg += 2;
      }
      if (npairs == 0)
        error->all(FLERR,
                   "Fix {} keyword convert: expected pairs of atom types 'convert TYPE DAMAGEDTYPE'",
                   style);
      continue;
    }
    if (iarg + 1 >= narg) error->all(FLERR, "Fix {} keyword {}: missing value", style, key);
    const std::string val = arg[iarg + 1];
    if (key == "flaws") {
      flaws_id = val;
    } else if (key == "crack_speed") {
      params.crack_speed_factor = utils::numeric(FLERR, val, false, lmp);
      if (params.crack_speed_factor <= 0.0 || params.crack_speed_factor > 1.0)
        error->all(FLERR, "Fix {} keyword crack_speed: expected a factor in (0, 1], got {}",
                   style, val);
    } else if (key == "threshold") {
      threshold = utils::numeric(FLERR, val, false, lmp);
      if (threshold <= 0.0 || threshold > 1.0)
        error->all(FLERR, "Fix {} keyword threshold: expected a damage in (0, 1], got {}", style,
                   val);
    } else if (key == "strain") {
      if (val == "stress")
        pseudoplastic = false;
      else if (val == "pseudoplastic")
        pseudoplastic = true;
      else
        error->all(FLERR, "Fix {} keyword strain: expected stress or pseudoplastic, got '{}'",
                   style, val);
    } else if (key == "effective") {
      params.effective_strain = utils::logical(FLERR, val, false, lmp) == 1;
    } else if (key == "growth") {
      if (val == "fraction")
        params.growth = SPHFailure::DamageGrowth::FRACTION;
      else if (val == "count")
        params.growth = SPHFailure::DamageGrowth::COUNT;
      else if (val == "unweighted")
        params.growth = SPHFailure::DamageGrowth::UNWEIGHTED;
      else
        error->all(FLERR,
                   "Fix {} keyword growth: expected fraction, count or unweighted, got '{}'",
                   style, val);
    } else if (key == "mode") {
      if (val == "convert")
        breed = false;
      else if (val == "breed")
        breed = true;
      else
        error->all(FLERR, "Fix {} keyword mode: expected convert or breed, got '{}'", style, val);
    } else if (key == "radius") {
      if (val == "support")
        params.radius = SPHFailure::CrackRadius::SUPPORT;
      else if (val == "spacing")
        params.radius = SPHFailure::CrackRadius::SPACING;
      else
        error->all(FLERR, "Fix {} keyword radius: expected support or spacing, got '{}'", style,
                   val);
    } else if (key == "activation") {
      if (val == "history")
        params.activation_history = true;
      else if (val == "current")
        params.activation_history = false;
      else
        error->all(FLERR, "Fix {} keyword activation: expected history or current, got '{}'",
                   style, val);
    } else {
      error->all(FLERR,
                 "Unknown fix {} keyword '{}' (expected flaws, convert, mode, crack_speed, "
                 "threshold, strain, effective, growth, radius or activation)",
                 style, key);
    }
    iarg += 2;
  }
  if (flaws_id.empty())
    error->all(FLERR, "Fix {}: keyword 'flaws FIX_ID' (the ID of a fix sph/flaws) is required",
               style);
  // a damaged type is fully damaged (D = 1) and grows no damage, so it
  // would never convert again; a chain or a cycle (1 -> 2 -> 1) would
  // instead make the source type itself a damaged species at D = 1
  for (const auto &p : pairs)
    if (convert_to[p.second])
      error->all(FLERR,
                 "Fix {} keyword convert: type {} is the damaged type of type {} and cannot itself "
                 "convert (to type {})",
                 style, p.second, p.first, convert_to[p.second]);

  bred_types.assign(ntypes + 1, 0);
  if (breed) {
    if (pairs.empty())
      error->all(FLERR,
                 "Fix {} mode breed: keyword 'convert TYPE DAMAGEDTYPE' is required (the type "
                 "whose nodes breed and the damaged type of the bred nodes)",
                 style);
    if (!atom->rmass_flag)
      error->all(FLERR,
                 "Fix {} mode breed: bred nodes take mass from their parents, which needs "
                 "per-atom masses (an atom style with rmass, or fix property/atom rmass)",
                 style);
    if (atom->map_style == Atom::MAP_NONE)
      error->all(FLERR,
                 "Fix {} mode breed: finds the bred node of a parent by its ID, which needs an "
                 "atom map (atom_modify map array or hash)",
                 style);
    if (domain->triclinic)
      error->all(FLERR, "Fix {} mode breed: a triclinic box is not supported", style);
    for (const auto &p : pairs) bred_types[p.first] = 1;
    ncols = kStateCols + kBreedCols;
    comm_reverse = kInflowCols;
    comm_forward = 1;    // the masses of the ghosts, after the transfers
  }
  size_peratom_cols = ncols;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixSPHDamage::~FixSPHDamage()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(state);
  memory->destroy(inflow);
}

int FixSPHDamage::setmask()
{
  int mask = END_OF_STEP | PRE_FORCE;
  if (breed) mask |= PRE_EXCHANGE;
  return mask;
}

/* ---------------------------------------------------------------------- */

void FixSPHDamage::init()
{
  nthreads = 1;
#if defined(_OPENMP)
  if (modify->get_fix_by_id("package_omp")) nthreads = MAX(1, comm->nthreads);
#endif
  from_data.clear();
  // each fix grows the damage of its atoms: two on one atom double the rate
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  for (const auto *other : modify->get_fix_by_style("^sph/damage$")) {
    if (other == this) continue;
    bigint shared = 0, shared_all = 0;
    for (int i = 0; i < nlocal; i++)
      if ((mask[i] & groupbit) && (mask[i] & other->groupbit)) shared++;
    MPI_Allreduce(&shared, &shared_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (shared_all > 0)
      error->all(FLERR,
                 "Fix {} '{}' and fix {} '{}' both act on {} atoms: each fix grows the damage of its "
                 "atoms, so on these it would grow twice as fast (use one fix sph/damage per atom)",
                 style, id, other->style, other->id, shared_all);
  }
  flawfix = dynamic_cast<FixSPHFlaws *>(modify->get_fix_by_id(flaws_id));
  if (!flawfix || strcmp(flawfix->style, "sph/flaws") != 0)
    error->all(FLERR, "Fix {} keyword flaws: '{}' is not the ID of a fix sph/flaws", style,
               flaws_id);
  core = &SPHFailureLinks::solid_state(lmp, fmt::format("Fix {}", style));
  if (breed && twin_offset == 0) {
    // after read_data: the offset is the smallest ID distance of a bred
    // atom from its parent (every parent's first bred atom is at 1 x offset)
    double gap = BIG_GAP, gap_all = BIG_GAP;
    for (int i = 0; i < atom->nlocal; i++) {
      const double partner = state[i][kPartner];
      const double tag = static_cast<double>(atom->tag[i]);
      if (damaged_type[atom->type[i]] && partner > 0.0 && tag > partner)
        gap = MIN(gap, tag - partner);
    }
    MPI_Allreduce(&gap, &gap_all, 1, MPI_DOUBLE, MPI_MIN, world);
    if (gap_all < BIG_GAP) twin_offset = static_cast<tagint>(gap_all);
  }
  if (breed && twin_offset > 0) {
    // atoms added after breeding began could take the IDs of future bred nodes
    bigint foreign = 0, foreign_all = 0;
    for (int i = 0; i < atom->nlocal; i++)
      if (atom->tag[i] > twin_offset && !damaged_type[atom->type[i]]) foreign++;
    MPI_Allreduce(&foreign, &foreign_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (foreign_all > 0)
      error->all(FLERR,
                 "Fix {} mode breed: {} atoms have IDs above {} and are not of a damaged type: "
                 "atoms added after breeding began would share the IDs of bred nodes",
                 style, foreign_all, twin_offset);
  }
  table = &SPHFailureLinks::material_table(lmp, fmt::format("Fix {}", style));
  const int ntypes = atom->ntypes;
  for (int t = 1; t <= ntypes; t++) {
    if (!convert_to[t]) continue;
    const int d = convert_to[t];
    if (!table->of_type(d))
      error->all(FLERR,
                 "Fix {} keyword convert: damaged type {} has no material (pair_coeff maps it to "
                 "NULL)",
                 style, d);
    if (!atom->rmass && atom->mass[t] != atom->mass[d])
      error->all(FLERR,
                 "Fix {} keyword convert: types {} and {} have different masses ({} and {}); the "
                 "conversion must conserve mass",
                 style, t, d, atom->mass[t], atom->mass[d]);
  }
  // the lists hold the pairs within the cutoff of each type pair: they stay
  // valid when the damaged type has the cutoffs of the type it replaces (the
  // pair style's cutoffs are set before the fixes are initialised)
  convert_rebuilds = neighbor->exclude != 0 || !force->pair || !force->pair->cutsq;
  for (int t = 1; t <= ntypes && !convert_rebuilds; t++) {
    if (!convert_to[t]) continue;
    for (int k = 1; k <= ntypes; k++)
      if (force->pair->cutsq[t][k] != force->pair->cutsq[convert_to[t]][k])
        convert_rebuilds = true;
  }
}

// atoms of a damaged species are fully damaged, before the first forces
void FixSPHDamage::setup_pre_force(int)
{
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  for (int i = 0; i < nlocal; i++)
    if (damaged_type[type[i]]) core->damage[i] = 1.0;
}

/* ---------------------------------------------------------------------- */

void FixSPHDamage::end_of_step()
{
  const GradyKippDamage law(params);
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  int *type = atom->type;
  const double dt = core->step_dt();    // the step just taken (cfl may have changed update->dt)
  const Kernel &kernel = table->kernel();
  int nconv = 0;
  bigint ntransfer = 0, npending = 0;
  double passed = 0.0;
  if (breed) {
    const int nall = nlocal + atom->nghost;
    if (nall > nmax_inflow) {
      nmax_inflow = atom->nmax;
      memory->destroy(inflow);
      memory->create(inflow, nmax_inflow, kInflowCols, "sph/damage:inflow");
    }
    if (nall > 0) std::fill(&inflow[0][0], &inflow[0][0] + (size_t) nall * kInflowCols, 0.0);
  }

  // on the threads of package omp, unless nodes breed (a parcel goes to
  // another atom)
#if defined(_OPENMP)
#pragma omp parallel for num_threads(nthreads) if (nthreads > 1 && !breed) schedule(static) \
    reduction(+ : nconv, ntransfer, npending, passed)
#endif
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (damaged_type[type[i]]) {
      core->damage[i] = 1.0;
      continue;
    }
    const Material *mat = table->of_type(type[i]);
    if (!mat || mat->strength->is_fluid()) continue;
    const bool breeds = bred_types[type[i]] != 0;
    // a breeding parent is undamaged material: its stress is not scaled
    const double D = breeds ? 0.0 : core->damage[i];
    // the EOS response of the corrected state (P_eff, c)
    const NodeResponse r = material_response(*mat, {core->rho[i], core->energy[i], D}, false);
    const double p_eff = r.p_eff, c = r.cs;
    // G of the last force evaluation (fix sph/solid evaluates the strength
    // model once per step; the corrected state differs by O(dt^2))
    const double G = core->shear[i];
    double s_eff[6];
    for (int k = 0; k < 6; k++) s_eff[k] = (1.0 - D) * core->stress[i][k];
    // eq. 2: largest principal value of the effective total stress over E
    const double K = core->rho[i] * c * c;
    const double E = youngs_modulus(K, G);
    if (!(E > 0.0)) continue;
    const double sigma_t = max_principal_stress(s_eff, p_eff);
    double strain = damage_strain(sigma_t, E, D, params.effective_strain);
    // pseudo-plastic: plus the equivalent plastic strain, so that ductile
    // flow (where the stress saturates at the yield stress) activates flaws
    // (in tension only: compressive flow, e.g. behind a shock, opens no cracks)
    if (pseudoplastic && sigma_t > 0.0) strain += core->eps_p[i];
    // R_s of eq. 3; a breeding parent keeps the spacing of its original mass
    double mass_i = atom->rmass ? atom->rmass[i] : atom->mass[type[i]];
    if (breeds && state[i][kM0] > 0.0) mass_i = state[i][kM0];
    const double radius = crack_radius(params.radius, kernel.support(core->hsml[i]),
                                       mass_i / core->rho[i], domain->dimension);
    const DamageStepInfo info = law.step_strain(
        strain, longitudinal_sound_speed(K, G, core->rho[i]), radius,
        flawfix->strains(i), static_cast<std::size_t>(flawfix->count(i)), dt, core->damage[i],
        state[i][1]);
    state[i][0] = info.strain;
    state[i][2] = static_cast<double>(info.n_active);

    if (convert_to[type[i]] && core->damage[i] >= threshold) {
      // conversion; a breeding parent converts with the mass it still has
      type[i] = convert_to[type[i]];
      core->damage[i] = 1.0;
      for (int k = 0; k < 6; k++) core->stress[i][k] = 0.0;
      nconv++;
      continue;
    }
    if (!breeds || !(core->damage[i] > 0.0)) continue;

    // eq. 4: the parent keeps (1 - D) m0; what it owes goes to its bred node
    double *rmass = atom->rmass;
    if (state[i][kM0] == 0.0) state[i][kM0] = rmass[i];
    const double m0 = state[i][kM0];
    const double target = (1.0 - core->damage[i]) * m0;
    const double dm = rmass[i] - target;
    if (!(dm > kMinParcel * m0)) continue;
    int j = -1;
    const auto partner = static_cast<tagint>(state[i][kPartner]);
    if (partner > 0) {
      j = atom->map(partner);
      if (j >= 0) {
        j = domain->closest_image(i, j);
        double **x = atom->x;
        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
        const double reach = kernel.support(core->hsml[i]);
        // within the kernel support the node is always local or a ghost,
        // whatever the decomposition; beyond it the link breaks
        if (dx * dx + dy * dy + dz * dz >= reach * reach) j = -1;
      }
      if (j < 0) state[i][kPartner] = 0.0;
    }
    if (j < 0) {
      npending++;    // bred at the next re-neighbouring (pre_exchange)
      continue;
    }
    // the parcel: mass, momentum, energy, volume and its shares of the last
    // force and rates (sph_breeding.h)
    NodeBalance parent = balance_of(i);
    Parcel parcel = parcel_from_array(inflow[j]);
    emit_parcel(parent, dm, parcel);
    parcel_to_array(parcel, inflow[j]);
    for (int k = 0; k < 3; k++) atom->f[i][k] = parent.force[k];
    rmass[i] = target;
    passed += dm;
    ntransfer++;
  }
  double counts[4] = {static_cast<double>(nconv), static_cast<double>(ntransfer),
                      static_cast<double>(npending), passed};
  double counts_all[4];
  MPI_Allreduce(counts, counts_all, 4, MPI_DOUBLE, MPI_SUM, world);
  if (counts_all[1] > 0.0) {
    comm->reverse_comm(this);
    receive_inflow();
    // LAMMPS sends per-atom masses to ghosts only when it re-neighbours
    comm->forward_comm(this);
    mass_bred += counts_all[3];
  }
  if (counts_all[0] > 0.0) {
    nconverted += static_cast<bigint>(counts_all[0]);
    if (convert_rebuilds) next_reneighbor = update->ntimestep + 1;
  }
  // parents without a bred node breed one at the next step's re-neighbouring
  if (counts_all[2] > 0.0) next_reneighbor = update->ntimestep + 1;
}

/* ----------------------------------------------------------------------
   mode breed: a bred node takes in what its parent passed this step (after
   the reverse communication, on its owner).  Momentum and energy are
   conserved: the merged velocity is the centre-of-mass velocity, and the
   kinetic energy that merging loses becomes internal energy.  The volumes
   add (the density is the mass over the summed volume m / rho), and so do
   the forces of the last evaluation (the next half kick applies them).
------------------------------------------------------------------------- */

void FixSPHDamage::receive_inflow()
{
  const int nlocal = atom->nlocal;
  for (int j = 0; j < nlocal; j++) {
    if (!(inflow[j][0] > 0.0)) continue;
    NodeBalance node = balance_of(j);
    absorb_parcel(node, parcel_from_array(inflow[j]));
    atom->rmass[j] = node.mass;
    for (int k = 0; k < 3; k++) {
      atom->v[j][k] = node.v[k];
      atom->f[j][k] = node.force[k];
    }
    core->energy[j] = node.energy;
    core->denergy[j] = node.energy_rate;
    core->rho[j] = node.rho;
    core->drho[j] = node.rho_rate;
  }
}

NodeBalance FixSPHDamage::balance_of(int i) const
{
  NodeBalance b;
  b.mass = atom->rmass[i];
  for (int k = 0; k < 3; k++) {
    b.v[k] = atom->v[i][k];
    b.force[k] = atom->f[i][k];
  }
  b.energy = core->energy[i];
  b.rho = core->rho[i];
  b.energy_rate = core->denergy[i];
  b.rho_rate = core->drho[i];
  return b;
}

int FixSPHDamage::pack_forward_comm(int n, int *list, double *buf, int, int *)
{
  const double *rmass = atom->rmass;
  for (int i = 0; i < n; i++) buf[i] = rmass[list[i]];
  return n;
}

void FixSPHDamage::unpack_forward_comm(int n, int first, double *buf)
{
  double *rmass = atom->rmass;
  for (int i = 0; i < n; i++) rmass[first + i] = buf[i];
}

int FixSPHDamage::pack_reverse_comm(int n, int first, double *buf)
{
  int m = 0;
  for (int i = first; i < first + n; i++)
    for (int k = 0; k < kInflowCols; k++) buf[m++] = inflow[i][k];
  return m;
}

void FixSPHDamage::unpack_reverse_comm(int n, int *list, double *buf)
{
  int m = 0;
  for (int i = 0; i < n; i++)
    for (int k = 0; k < kInflowCols; k++) inflow[list[i]][k] += buf[m++];
}

/* ----------------------------------------------------------------------
   mode breed: parents that owe mass and have no bred node within reach get
   one, at the re-neighbouring that end_of_step requested.  It is created on
   the parent's rank (lammps_create_atoms at a position inside this rank's
   sub-domain), then put exactly on the parent, which it copies (the whole
   state of fix sph/solid, velocity, groups, image) except its type (the
   damaged type), its mass (what the parent owes) and its damage (D = 1).
   Its ID depends only on the parent's ID and generation, so it is the same
   on any number of ranks.
------------------------------------------------------------------------- */

void FixSPHDamage::pre_exchange()
{
  if (next_reneighbor != update->ntimestep) return;
  breed_twins();
}

void FixSPHDamage::breed_twins()
{
  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  const double *rmass = atom->rmass;
  double **x = atom->x;
  std::vector<int> parents;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit) || !bred_types[type[i]] || state[i][kPartner] != 0.0) continue;
    const double m0 = state[i][kM0];
    if (!(m0 > 0.0) || !(core->damage[i] > 0.0)) continue;
    if (rmass[i] - (1.0 - core->damage[i]) * m0 > kMinParcel * m0) parents.push_back(i);
  }
  bigint nnew = parents.size(), nnew_all = 0;
  MPI_Allreduce(&nnew, &nnew_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nnew_all == 0) return;

  if (twin_offset == 0) {
    tagint maxtag = 0, maxtag_all = 0;
    for (int i = 0; i < nlocal; i++) maxtag = MAX(maxtag, tag[i]);
    MPI_Allreduce(&maxtag, &maxtag_all, 1, MPI_LMP_TAGINT, MPI_MAX, world);
    twin_offset = maxtag_all;
  }
  const int n = static_cast<int>(parents.size());
  // every rank calls lammps_create_atoms (it is collective), with non-null
  // arrays also where it creates nothing (null ones mean 'no IDs given')
  std::vector<tagint> ids(n + 1);
  std::vector<int> types(n + 1);
  std::vector<double> xs(3 * (n + 1)), vs(3 * (n + 1));
  std::vector<imageint> images(n + 1);
  int overflow = 0;
  for (int k = 0; k < n; k++) {
    const int i = parents[k];
    const double generation = state[i][kGeneration] + 1.0;
    const double id = static_cast<double>(tag[i]) + generation * static_cast<double>(twin_offset);
    if (id >= static_cast<double>(MAXTAGINT)) overflow = 1;
    ids[k] = overflow ? 0 : static_cast<tagint>(id);
    types[k] = convert_to[type[i]];
    for (int d = 0; d < 3; d++) {
      // inside this rank's sub-domain, so that this rank creates it
      const double lo = domain->sublo[d], hi = domain->subhi[d];
      xs[3 * k + d] = std::min(std::max(x[i][d], lo), std::nextafter(hi, lo));
      vs[3 * k + d] = atom->v[i][d];
    }
    images[k] = atom->image[i];
  }
  int overflow_all = 0;
  MPI_Allreduce(&overflow, &overflow_all, 1, MPI_INT, MPI_MAX, world);
  if (overflow_all)
    error->all(FLERR,
               "Fix {} mode breed: the ID of a bred node (parent ID + generation x {}) exceeds "
               "the largest atom ID {} of this LAMMPS build",
               style, twin_offset, MAXTAGINT);

  // the ghosts are rebuilt after pre_exchange; the new atoms take their slots
  atom->nghost = 0;
  const bigint natoms_before = atom->natoms;
  lammps_create_atoms(lmp, n, ids.data(), types.data(), xs.data(), vs.data(), images.data(), 0);
  if (atom->natoms != natoms_before + nnew_all)
    error->all(FLERR, "Fix {} mode breed: {} nodes were to be bred, {} were created", style,
               nnew_all, atom->natoms - natoms_before);

  // lammps_create_atoms appended them in order and may have grown the arrays
  double *rm = atom->rmass;
  const int first = atom->nlocal - n;
  for (int k = 0; k < n; k++) {
    const int i = parents[k], j = first + k;
    if (atom->tag[j] != ids[k])
      error->one(FLERR, "Fix {} mode breed: bred node {} is not where it was created", style,
                 ids[k]);
    const double owed = rm[i] - (1.0 - core->damage[i]) * state[i][kM0];
    core->clone_state(i, j);
    for (int d = 0; d < 3; d++) atom->x[j][d] = atom->x[i][d];
    atom->image[j] = atom->image[i];
    atom->mask[j] = atom->mask[i];
    rm[j] = owed;
    rm[i] -= owed;
    // a damaged species: D = 1, no tension, no shear (its deviatoric stress
    // and plastic strain are the parent's history, as for a converted atom)
    core->damage[j] = 1.0;
    for (int c = 0; c < ncols; c++) state[j][c] = 0.0;
    state[j][kPartner] = static_cast<double>(atom->tag[i]);
    state[i][kPartner] = static_cast<double>(ids[k]);
    state[i][kGeneration] += 1.0;
  }
  double local_bred = 0.0;
  for (int k = 0; k < n; k++) local_bred += rm[first + k];
  double all_bred = 0.0;
  MPI_Allreduce(&local_bred, &all_bred, 1, MPI_DOUBLE, MPI_SUM, world);
  mass_bred += all_bred;
  nbred += nnew_all;
}

/* ----------------------------------------------------------------------
   global vector: atoms with D > 0, atoms with D >= threshold, converted so
   far, nodes bred so far, mass passed to bred nodes so far
------------------------------------------------------------------------- */

double FixSPHDamage::compute_vector(int n)
{
  if (n == 2) return static_cast<double>(nconverted);
  if (n == 3) return static_cast<double>(nbred);
  if (n == 4) return mass_bred;
  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  double count = 0.0, all = 0.0;
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (n == 0 ? core->damage[i] > 0.0 : core->damage[i] >= threshold) count += 1.0;
  }
  MPI_Allreduce(&count, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

void FixSPHDamage::grow_arrays(int nmax)
{
  memory->grow(state, nmax, ncols, "sph/damage:state");
  for (int i = nmax_old; i < nmax; i++)
    for (int k = 0; k < ncols; k++) state[i][k] = 0.0;
  array_atom = state;
  nmax_old = nmax;
}

void FixSPHDamage::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < ncols; k++) state[j][k] = state[i][k];
}

void FixSPHDamage::set_arrays(int i)
{
  if (keep_data_state(i)) return;
  for (int k = 0; k < ncols; k++) state[i][k] = 0.0;
}

bool FixSPHDamage::keep_data_state(int i)
{
  if (i >= static_cast<int>(from_data.size()) || !from_data[i]) return false;
  from_data[i] = 0;
  return true;
}

int FixSPHDamage::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < ncols; k++) buf[k] = state[i][k];
  return ncols;
}

int FixSPHDamage::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < ncols; k++) state[nlocal][k] = buf[k];
  return ncols;
}

int FixSPHDamage::pack_restart(int i, double *buf)
{
  buf[0] = ncols + 1;
  for (int k = 0; k < ncols; k++) buf[1 + k] = state[i][k];
  return ncols + 1;
}

void FixSPHDamage::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int size = static_cast<int>(extra[nlocal][m]);
  if (size != ncols + 1)
    error->one(FLERR, "Fix {} {}: restart file has {} values per atom, this version expects {}",
               style, id, size - 1, ncols);
  m++;
  for (int k = 0; k < ncols; k++) state[nlocal][k] = extra[nlocal][m++];
}

int FixSPHDamage::size_restart(int)
{
  return ncols + 1;
}

int FixSPHDamage::maxsize_restart()
{
  return ncols + 1;
}

// version 2: the first layout with a signature; mode breed adds three columns
static const char *kDamageSignature = "sph/damage 2 strain:1 strain_max:1 n_active:1";
static const char *kBreedSignature =
    "sph/damage 2 strain:1 strain_max:1 n_active:1 breed m0:1 partner:1 generation:1";

void FixSPHDamage::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  RestartRecord rec;
  rec.signature = breed ? kBreedSignature : kDamageSignature;
  rec.values = {static_cast<double>(nconverted), static_cast<double>(nbred), mass_bred,
                static_cast<double>(twin_offset)};
  const std::string bytes = pack_record(rec);
  int size = static_cast<int>(bytes.size());
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(bytes.data(), 1, bytes.size(), fp);
}

void FixSPHDamage::restart(char *buf)
{
  RestartRecord rec;
  if (!unpack_record(buf, rec))
    error->all(FLERR,
               "Fix {} {}: the restart file has no layout signature (written by an earlier "
               "version of the fix); its per-atom state cannot be read safely by this version",
               style, id);
  const char *expected = breed ? kBreedSignature : kDamageSignature;
  if (rec.signature != expected)
    error->all(FLERR,
               "Fix {} {}: the restart file's per-atom layout '{}' differs from this fix's "
               "'{}' (mode convert and mode breed store different state); the file cannot be "
               "read by this fix",
               style, id, rec.signature, expected);
  nconverted = static_cast<bigint>(rec.values.at(0));
  if (rec.values.size() >= 4) {
    nbred = static_cast<bigint>(rec.values[1]);
    mass_bred = rec.values[2];
    twin_offset = static_cast<tagint>(rec.values[3]);
  }
}

/* ----------------------------------------------------------------------
   data files: section ID, one line per atom "atom-ID strain strain_max
   n_active"; the count of converted atoms (global) is not stored
------------------------------------------------------------------------- */

void FixSPHDamage::write_data_section_size(int, int &nx, int &ny)
{
  nx = atom->nlocal;
  ny = ncols + 1;
}

void FixSPHDamage::write_data_section_pack(int, double **buf)
{
  for (int i = 0; i < atom->nlocal; i++) {
    buf[i][0] = ubuf(atom->tag[i]).d;
    for (int k = 0; k < ncols; k++) buf[i][1 + k] = state[i][k];
  }
}

void FixSPHDamage::write_data_section_keyword(int, FILE *fp)
{
  error->warning(FLERR,
                 "Fix {} {}: data files keep the strain history of every atom but not the "
                 "counts of converted and bred atoms (f_{}[3], f_{}[4], f_{}[5]), which start "
                 "from 0 after read_data{}",
                 style, id, id, id, id,
                 "");
  fmt::print(fp, "\n{}\n\n", id);
}

void FixSPHDamage::write_data_section(int, FILE *fp, int n, double **buf, int)
{
  for (int i = 0; i < n; i++) {
    fmt::print(fp, "{}", static_cast<tagint>(ubuf(buf[i][0]).i));
    for (int k = 1; k <= ncols; k++) fmt::print(fp, " {:.17g}", buf[i][k]);
    fmt::print(fp, "\n");
  }
}

bigint FixSPHDamage::read_data_skip_lines(char *)
{
  return -1;    // one line per atom of the data file
}

void FixSPHDamage::read_data_section(char *keyword, int n, char *buf, tagint id_offset)
{
  const bool mapflag = atom->map_style == Atom::MAP_NONE;
  if (mapflag) {
    atom->map_init();
    atom->map_set();
  }
  char *next = buf;
  for (int l = 0; l < n; l++) {
    char *eol = strchr(next, '\n');
    if (eol) *eol = '\0';
    const std::string line = utils::trim(utils::trim_comment(next));
    next = eol ? eol + 1 : next + strlen(next);
    const auto words = utils::split_words(line);
    if (words.size() != static_cast<std::size_t>(ncols) + 1)
      error->all(FLERR,
                 "Fix {} data section {}: expected 'atom-ID strain strain_max n_active{}', got "
                 "'{}'",
                 style, keyword, breed ? " m0 partner generation" : "", line);
    const int i = atom->map(utils::tnumeric(FLERR, words[0], false, lmp) + id_offset);
    if (i < 0 || i >= atom->nlocal) continue;
    if (static_cast<int>(from_data.size()) < atom->nlocal) from_data.resize(atom->nlocal, 0);
    from_data[i] = 1;
    for (int k = 0; k < ncols; k++)
      state[i][k] = utils::numeric(FLERR, words[1 + k], false, lmp);
  }
  if (mapflag) {
    atom->map_delete();
    atom->map_style = Atom::MAP_NONE;
  }
  if (!data_warned && comm->me == 0)
    error->warning(FLERR,
                   "Fix {} {}: the counts of converted and bred atoms (f_{}[3], f_{}[4], "
                   "f_{}[5]) are not in data files and start from 0",
                   style, id, id, id, id);
  data_warned = true;
}

double FixSPHDamage::memory_usage()
{
  return (double) atom->nmax * ncols * sizeof(double) +
      (double) nmax_inflow * kInflowCols * sizeof(double);
}

// "bred_types": per type (1..ntypes), 1 if its nodes breed (mode breed), for
// fix sph/solid (their stress is not scaled by 1 - D) and pair sph/solid
void *FixSPHDamage::extract(const char *name, int &dim)
{
  dim = 0;
  if (strcmp(name, "bred_types") == 0 && breed) {
    dim = 1;
    return bred_types.data();
  }
  return nullptr;
}
