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
------------------------------------------------------------------------- */

#include "fix_sph_damage.h"

#include "fix_sph_flaws.h"
#include "sph_constitutive.h"
#include "sph_restart_blob.h"
#include "sphfailure_links.h"

#include "atom.h"
#include "comm.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <utility>

using namespace LAMMPS_NS;
using namespace FixConst;
using namespace SPHFailure;

static constexpr int kStateCols = 3;    // strain, largest strain, activated flaws

/* ---------------------------------------------------------------------- */

FixSPHDamage::FixSPHDamage(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), flawfix(nullptr), core(nullptr), table(nullptr), threshold(1.0),
    pseudoplastic(false),
    state(nullptr), nconverted(0), nmax_old(0), data_warned(false)
{
  restart_peratom = 1;
  restart_global = 1;
  wd_section = 1;    // the strain history in data files (write_data)
  create_attribute = 1;    // atoms created later start with no strain history
  peratom_flag = 1;
  size_peratom_cols = kStateCols;
  peratom_freq = 1;
  vector_flag = 1;
  size_vector = 3;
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
                 "Unknown fix {} keyword '{}' (expected flaws, convert, crack_speed, threshold, "
                 "strain, effective, growth or activation)",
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

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixSPHDamage::~FixSPHDamage()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(state);
}

int FixSPHDamage::setmask()
{
  return END_OF_STEP | PRE_FORCE;
}

/* ---------------------------------------------------------------------- */

void FixSPHDamage::init()
{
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

  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    if (damaged_type[type[i]]) {
      core->damage[i] = 1.0;
      continue;
    }
    const Material *mat = table->of_type(type[i]);
    if (!mat || mat->strength->is_fluid()) continue;
    const double D = core->damage[i];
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
    const DamageStepInfo info = law.step_strain(
        strain, longitudinal_sound_speed(K, G, core->rho[i]), kernel.support(core->hsml[i]),
        flawfix->strains(i), static_cast<std::size_t>(flawfix->count(i)), dt, core->damage[i],
        state[i][1]);
    state[i][0] = info.strain;
    state[i][2] = static_cast<double>(info.n_active);

    if (convert_to[type[i]] && core->damage[i] >= threshold) {
      type[i] = convert_to[type[i]];
      core->damage[i] = 1.0;
      for (int k = 0; k < 6; k++) core->stress[i][k] = 0.0;
      nconv++;
    }
  }
  bigint nc = nconv, nc_all = 0;
  MPI_Allreduce(&nc, &nc_all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (nc_all > 0) {
    nconverted += nc_all;
    // the damaged type may have another neighbour cutoff: rebuild the lists
    next_reneighbor = update->ntimestep + 1;
  }
}

/* ----------------------------------------------------------------------
   global vector: atoms with D > 0, atoms with D >= threshold, converted so far
------------------------------------------------------------------------- */

double FixSPHDamage::compute_vector(int n)
{
  if (n == 2) return static_cast<double>(nconverted);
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
  memory->grow(state, nmax, kStateCols, "sph/damage:state");
  for (int i = nmax_old; i < nmax; i++)
    for (int k = 0; k < kStateCols; k++) state[i][k] = 0.0;
  array_atom = state;
  nmax_old = nmax;
}

void FixSPHDamage::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < kStateCols; k++) state[j][k] = state[i][k];
}

void FixSPHDamage::set_arrays(int i)
{
  if (keep_data_state(i)) return;
  for (int k = 0; k < kStateCols; k++) state[i][k] = 0.0;
}

bool FixSPHDamage::keep_data_state(int i)
{
  if (i >= static_cast<int>(from_data.size()) || !from_data[i]) return false;
  from_data[i] = 0;
  return true;
}

int FixSPHDamage::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < kStateCols; k++) buf[k] = state[i][k];
  return kStateCols;
}

int FixSPHDamage::unpack_exchange(int nlocal, double *buf)
{
  for (int k = 0; k < kStateCols; k++) state[nlocal][k] = buf[k];
  return kStateCols;
}

int FixSPHDamage::pack_restart(int i, double *buf)
{
  buf[0] = kStateCols + 1;
  for (int k = 0; k < kStateCols; k++) buf[1 + k] = state[i][k];
  return kStateCols + 1;
}

void FixSPHDamage::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int size = static_cast<int>(extra[nlocal][m]);
  if (size != kStateCols + 1)
    error->one(FLERR, "Fix {} {}: restart file has {} values per atom, this version expects {}",
               style, id, size - 1, kStateCols);
  m++;
  for (int k = 0; k < kStateCols; k++) state[nlocal][k] = extra[nlocal][m++];
}

int FixSPHDamage::size_restart(int)
{
  return kStateCols + 1;
}

int FixSPHDamage::maxsize_restart()
{
  return kStateCols + 1;
}

// version 2: the first layout with a signature
static const char *kDamageSignature = "sph/damage 2 strain:1 strain_max:1 n_active:1";

void FixSPHDamage::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  RestartRecord rec;
  rec.signature = kDamageSignature;
  rec.values = {static_cast<double>(nconverted)};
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
  if (rec.signature != kDamageSignature)
    error->all(FLERR,
               "Fix {} {}: the restart file's per-atom layout '{}' differs from this version's "
               "'{}'; the file cannot be read by this version",
               style, id, rec.signature, kDamageSignature);
  nconverted = static_cast<bigint>(rec.values.at(0));
}

/* ----------------------------------------------------------------------
   data files: section ID, one line per atom "atom-ID strain strain_max
   n_active"; the count of converted atoms (global) is not stored
------------------------------------------------------------------------- */

void FixSPHDamage::write_data_section_size(int, int &nx, int &ny)
{
  nx = atom->nlocal;
  ny = kStateCols + 1;
}

void FixSPHDamage::write_data_section_pack(int, double **buf)
{
  for (int i = 0; i < atom->nlocal; i++) {
    buf[i][0] = ubuf(atom->tag[i]).d;
    for (int k = 0; k < kStateCols; k++) buf[i][1 + k] = state[i][k];
  }
}

void FixSPHDamage::write_data_section_keyword(int, FILE *fp)
{
  error->warning(FLERR,
                 "Fix {} {}: data files keep the strain history of every atom but not the "
                 "count of converted atoms (f_{}[3]), which starts from 0 after read_data",
                 style, id, id);
  fmt::print(fp, "\n{}\n\n", id);
}

void FixSPHDamage::write_data_section(int, FILE *fp, int n, double **buf, int)
{
  for (int i = 0; i < n; i++)
    fmt::print(fp, "{} {:.17g} {:.17g} {:.17g}\n", static_cast<tagint>(ubuf(buf[i][0]).i),
               buf[i][1], buf[i][2], buf[i][3]);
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
    if (words.size() != kStateCols + 1)
      error->all(FLERR,
                 "Fix {} data section {}: expected 'atom-ID strain strain_max n_active', got "
                 "'{}'",
                 style, keyword, line);
    const int i = atom->map(utils::tnumeric(FLERR, words[0], false, lmp) + id_offset);
    if (i < 0 || i >= atom->nlocal) continue;
    if (static_cast<int>(from_data.size()) < atom->nlocal) from_data.resize(atom->nlocal, 0);
    from_data[i] = 1;
    for (int k = 0; k < kStateCols; k++)
      state[i][k] = utils::numeric(FLERR, words[1 + k], false, lmp);
  }
  if (mapflag) {
    atom->map_delete();
    atom->map_style = Atom::MAP_NONE;
  }
  if (!data_warned && comm->me == 0)
    error->warning(FLERR,
                   "Fix {} {}: the count of converted atoms (f_{}[3]) is not in data files and "
                   "starts from 0",
                   style, id, id);
  data_warned = true;
}

double FixSPHDamage::memory_usage()
{
  return (double) atom->nmax * kStateCols * sizeof(double);
}
