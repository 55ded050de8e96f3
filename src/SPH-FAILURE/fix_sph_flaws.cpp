/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: fix sph/flaws

   For each material in the group, with total volume V and Weibull
   n(eps) = k eps^m, flaw j = 1, 2, ... gets the activation strain
   eps_j = (j / (k V))^(1/m) and goes to a node drawn uniformly at random,
   until every node has at least one flaw (Owen 2005, sec. 2; Benz &
   Asphaug 1995).  Every rank replays the same random stream over the
   sorted atom IDs of the material (sph_flaws.cpp), so the flaws of an atom
   depend only on the seed and the IDs, not on the decomposition.
------------------------------------------------------------------------- */

#include "fix_sph_flaws.h"

#include "sph_flaws.h"
#include "sph_restart_blob.h"
#include "sphfailure_links.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace SPHFailure;

/* ---------------------------------------------------------------------- */

FixSPHFlaws::FixSPHFlaws(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), seed(0), thickness(1.0), k_override(0.0), m_override(0.0), nbins(40),
    seeded(0), capacity(0), nflaws(nullptr), flaw_first(nullptr), pool_live_estimate(0), peratom(nullptr), nmax_old(0),
    data_strains(0), data_strains_read(0), data_warned(false)
{
  restart_peratom = 1;
  restart_global = 1;
  wd_section = 2;    // the flaws in data files: counts, then strains
  create_attribute = 1;    // atoms created later start without flaws
  peratom_flag = 1;
  size_peratom_cols = 2;
  peratom_freq = 1;
  array_flag = 1;
  size_array_cols = 3;
  extarray = 0;
  global_freq = 1;

  bool have_seed = false;
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (iarg + 1 >= narg) error->all(FLERR, "Fix {} keyword {}: missing value", style, key);
    if (key == "seed") {
      seed = utils::bnumeric(FLERR, arg[iarg + 1], false, lmp);
      if (seed <= 0) error->all(FLERR, "Fix {} keyword seed: expected an integer > 0", style);
      have_seed = true;
      iarg += 2;
    } else if (key == "thickness") {
      thickness = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      if (thickness <= 0.0)
        error->all(FLERR, "Fix {} keyword thickness: expected a length > 0, got {}", style,
                   thickness);
      iarg += 2;
    } else if (key == "weibull") {
      if (iarg + 2 >= narg)
        error->all(FLERR, "Fix {} keyword weibull: expected 'weibull K M'", style);
      k_override = utils::numeric(FLERR, arg[iarg + 1], false, lmp);
      m_override = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      if (k_override <= 0.0 || m_override <= 0.0)
        error->all(FLERR, "Fix {} keyword weibull: K and M must be > 0, got {} {}", style,
                   k_override, m_override);
      // the range of moduli the flaw model represents (sph_flaws.h)
      if (m_override < kWeibullMinM || m_override > kWeibullMaxM)
        error->all(FLERR, "Fix {} keyword weibull: M must be in [{}, {}] (the Weibull modulus), "
                   "got {}", style, kWeibullMinM, kWeibullMaxM, m_override);
      iarg += 3;
    } else if (key == "bins") {
      nbins = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (nbins < 2) error->all(FLERR, "Fix {} keyword bins: expected an integer >= 2", style);
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown fix {} keyword '{}' (expected seed, thickness, weibull or bins)",
                 style, key);
    }
  }
  if (!have_seed) error->all(FLERR, "Fix {}: keyword 'seed N' (integer > 0) is required", style);
  size_array_rows = nbins;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
}

FixSPHFlaws::~FixSPHFlaws()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(nflaws);
  memory->destroy(flaw_first);
  memory->destroy(peratom);
}

/* ---------------------------------------------------------------------- */

void FixSPHFlaws::init()
{
  from_data.clear();
  if (!seeded) seed_all();
}

/* ----------------------------------------------------------------------
   seed every material of the group with its own random stream
------------------------------------------------------------------------- */

void FixSPHFlaws::seed_all()
{
  // the state (rho) of every atom exists: pair sph/solid prepared it before
  // the fixes are initialised (initialisation order in sph_solid_state.h)
  const MaterialTable &table = SPHFailureLinks::material_table(lmp, fmt::format("Fix {}", style));
  const SolidState &core = SPHFailureLinks::solid_state(lmp, fmt::format("Fix {}", style));

  const int nlocal = atom->nlocal;
  const int *type = atom->type;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int ntypes = atom->ntypes;
  const double depth = (domain->dimension == 2) ? thickness : 1.0;

  // materials present in the group, in the order of pair_coeff
  std::vector<const Material *> mats;
  for (int t = 1; t <= ntypes; t++) {
    const Material *m = table.of_type(t);
    if (m && std::find(mats.begin(), mats.end(), m) == mats.end()) mats.push_back(m);
  }

  std::vector<int> local_count(nlocal, 0);
  std::vector<std::vector<double>> local_strains(nlocal);
  std::vector<double> kv_all, m_all;
  int nmat_seeded = 0;

  for (size_t im = 0; im < mats.size(); im++) {
    const Material *mat = mats[im];
    std::vector<int64_t> mine;
    std::vector<int> mine_index;
    std::vector<double> mine_vol;
    for (int i = 0; i < nlocal; i++) {
      if (!(mask[i] & groupbit) || table.of_type(type[i]) != mat) continue;
      mine.push_back(static_cast<int64_t>(tag[i]));
      mine_index.push_back(i);
      mine_vol.push_back((rmass ? rmass[i] : mass[type[i]]) / core.rho[i]);
    }
    bigint nmine = mine.size(), ntotal = 0;
    MPI_Allreduce(&nmine, &ntotal, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (ntotal == 0) continue;

    // every rank needs the sorted IDs of the whole material; the volume is
    // summed in ID order so that it is bitwise the same for any decomposition
    int n = static_cast<int>(nmine);
    std::vector<int> counts(comm->nprocs), displs(comm->nprocs, 0);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
    for (int p = 1; p < comm->nprocs; p++) displs[p] = displs[p - 1] + counts[p - 1];
    std::vector<int64_t> all_ids(ntotal);
    std::vector<double> all_vol(ntotal);
    MPI_Allgatherv(mine.data(), n, MPI_INT64_T, all_ids.data(), counts.data(), displs.data(),
                   MPI_INT64_T, world);
    MPI_Allgatherv(mine_vol.data(), n, MPI_DOUBLE, all_vol.data(), counts.data(), displs.data(),
                   MPI_DOUBLE, world);
    std::vector<bigint> order(ntotal);
    for (bigint r = 0; r < ntotal; r++) order[r] = r;
    std::sort(order.begin(), order.end(),
              [&](bigint a, bigint b) { return all_ids[a] < all_ids[b]; });
    double vol_all = 0.0;
    for (bigint r : order) vol_all += all_vol[r];
    vol_all *= depth;
    std::sort(all_ids.begin(), all_ids.end());

    const double k = (k_override > 0.0) ? k_override : mat->weibull_k;
    const double m = (m_override > 0.0) ? m_override : mat->weibull_m;
    if (!(k > 0.0) || !(m > 0.0))
      error->all(FLERR,
                 "Fix {}: material '{}' has no Weibull parameters (give weibull_k and weibull_m "
                 "in the material file, or the keyword 'weibull K M')",
                 style, mat->name);

    FlawTable table;
    try {
      table = seed_flaws(all_ids, k, m, vol_all, derive_seed(static_cast<uint64_t>(seed), im),
                         mine);
    } catch (SPHInputError &e) {
      error->all(FLERR, "Fix {}: material '{}': {}", style, mat->name, e.what());
    }
    for (size_t r = 0; r < table.size(); r++) {
      const int i = mine_index[r];
      local_strains[i].assign(table.begin(r), table.end(r));
      local_count[i] = static_cast<int>(table.count(r));
    }
    kv_all.push_back(k * vol_all);
    m_all.push_back(m);
    nmat_seeded++;
    if (comm->me == 0)
      utils::logmesg(lmp,
                     "fix {}: material '{}': {} nodes, volume {:.6g}, k {:.6g}, m {:.6g}: {} flaws, "
                     "strains {:.6g} to {:.6g}\n",
                     style, mat->name, ntotal, vol_all, k, m, table.flaws_total, table.strain_min,
                     table.strain_max);
  }
  if (nmat_seeded == 0) error->all(FLERR, "Fix {}: the group has no atoms with a material", style);

  int maxc = 0, maxc_all = 0;
  for (int c : local_count) maxc = std::max(maxc, c);
  MPI_Allreduce(&maxc, &maxc_all, 1, MPI_INT, MPI_MAX, world);
  resize_capacity(maxc_all);
  pool.clear();
  bigint total = 0;
  for (int i = 0; i < nlocal; i++) total += local_count[i];
  pool.reserve(total);
  for (int i = 0; i < nlocal; i++) {
    double *dst = append_flaws(i, local_count[i]);
    for (int c = 0; c < local_count[i]; c++) dst[c] = local_strains[i][c];
    update_peratom(i);
  }
  pool_live_estimate = static_cast<bigint>(pool.size());
  build_distribution(kv_all, m_all);
  seeded = 1;
}

/* ----------------------------------------------------------------------
   cumulative flaw distribution on a log grid between the weakest flaw and
   the cutoff: [eps, seeded N(<= eps), Weibull sum_M k_M V_M eps^m_M]
------------------------------------------------------------------------- */

void FixSPHFlaws::build_distribution(const std::vector<double> &kv, const std::vector<double> &m)
{
  const int nlocal = atom->nlocal;
  double lo = 1.0e300, hi = 0.0;
  for (int i = 0; i < nlocal; i++)
    for (int c = 0; c < count(i); c++) {
      lo = std::min(lo, strains(i)[c]);
      hi = std::max(hi, strains(i)[c]);
    }
  double lo_all, hi_all;
  MPI_Allreduce(&lo, &lo_all, 1, MPI_DOUBLE, MPI_MIN, world);
  MPI_Allreduce(&hi, &hi_all, 1, MPI_DOUBLE, MPI_MAX, world);
  dist_eps.assign(nbins, 0.0);
  std::vector<double> local(nbins, 0.0);
  dist_seeded.assign(nbins, 0.0);
  dist_weibull.assign(nbins, 0.0);
  for (int b = 0; b < nbins; b++)
    dist_eps[b] = lo_all * std::pow(hi_all / lo_all, static_cast<double>(b) / (nbins - 1));
  for (int i = 0; i < nlocal; i++)
    for (int c = 0; c < count(i); c++) {
      // flaws up to and including grid point b
      const auto it =
          std::lower_bound(dist_eps.begin(), dist_eps.end(), strains(i)[c] * (1 - 1e-12));
      if (it != dist_eps.end()) local[it - dist_eps.begin()] += 1.0;
    }
  MPI_Allreduce(local.data(), dist_seeded.data(), nbins, MPI_DOUBLE, MPI_SUM, world);
  for (int b = 1; b < nbins; b++) dist_seeded[b] += dist_seeded[b - 1];
  for (int b = 0; b < nbins; b++)
    for (size_t k = 0; k < kv.size(); k++) dist_weibull[b] += kv[k] * std::pow(dist_eps[b], m[k]);
}

double FixSPHFlaws::compute_array(int row, int col)
{
  if (row < 0 || row >= static_cast<int>(dist_eps.size())) return 0.0;
  if (col == 0) return dist_eps[row];
  if (col == 1) return dist_seeded[row];
  return dist_weibull[row];
}

/* ---------------------------------------------------------------------- */

void FixSPHFlaws::resize_capacity(int cap)
{
  capacity = std::max({cap, capacity, 1});
  maxexchange = capacity + 1;
}

double *FixSPHFlaws::append_flaws(int i, int n)
{
  nflaws[i] = n;
  flaw_first[i] = static_cast<bigint>(pool.size());
  // grow by a quarter, not by the doubling of std::vector
  if (pool.size() + n > pool.capacity()) pool.reserve(pool.size() + n + pool.size() / 4);
  pool.resize(pool.size() + n, 0.0);
  return pool.data() + flaw_first[i];
}

void FixSPHFlaws::maybe_compact(int nvalid)
{
  if (static_cast<bigint>(pool.size()) < pool_live_estimate + pool_live_estimate / 4 + 1024) return;
  bigint live = 0;
  for (int i = 0; i < nvalid; i++) live += count(i);
  if (static_cast<bigint>(pool.size()) >= live + live / 4 + 1024) {
    std::vector<double> packed;
    packed.reserve(live + live / 4);
    for (int i = 0; i < nvalid; i++) {
      const double *src = strains(i);
      const bigint first = static_cast<bigint>(packed.size());
      packed.insert(packed.end(), src, src + count(i));
      flaw_first[i] = first;
    }
    pool.swap(packed);
  }
  pool_live_estimate = live;
}

void FixSPHFlaws::update_peratom(int i)
{
  peratom[i][0] = nflaws[i];
  peratom[i][1] = (nflaws[i] > 0) ? strains(i)[0] : 0.0;
}

void FixSPHFlaws::grow_arrays(int nmax)
{
  memory->grow(nflaws, nmax, "sph/flaws:nflaws");
  memory->grow(flaw_first, nmax, "sph/flaws:flaw_first");
  memory->grow(peratom, nmax, 2, "sph/flaws:peratom");
  for (int i = nmax_old; i < nmax; i++) {
    nflaws[i] = 0.0;
    flaw_first[i] = 0;
    peratom[i][0] = peratom[i][1] = 0.0;
  }
  array_atom = peratom;
  nmax_old = nmax;
}

// the slot j takes atom i (whose slot is then reused): its range goes with it
void FixSPHFlaws::copy_arrays(int i, int j, int)
{
  nflaws[j] = nflaws[i];
  flaw_first[j] = flaw_first[i];
  update_peratom(j);
}

void FixSPHFlaws::set_arrays(int i)
{
  if (keep_data_state(i)) return;
  nflaws[i] = 0.0;
  flaw_first[i] = 0;
  update_peratom(i);
}

bool FixSPHFlaws::keep_data_state(int i)
{
  if (i >= static_cast<int>(from_data.size()) || !from_data[i]) return false;
  from_data[i] = 0;
  return true;
}

int FixSPHFlaws::pack_exchange(int i, double *buf)
{
  buf[0] = nflaws[i];
  const double *src = strains(i);
  for (int c = 0; c < count(i); c++) buf[1 + c] = src[c];
  return count(i) + 1;
}

int FixSPHFlaws::unpack_exchange(int nlocal, double *buf)
{
  const int n = static_cast<int>(buf[0]);
  if (n > capacity) resize_capacity(n);
  double *dst = append_flaws(nlocal, n);
  for (int c = 0; c < n; c++) dst[c] = buf[1 + c];
  update_peratom(nlocal);
  // atoms [0, nlocal] are live now (nlocal is incremented after this call)
  maybe_compact(nlocal + 1);
  return n + 1;
}

int FixSPHFlaws::pack_restart(int i, double *buf)
{
  buf[0] = count(i) + 2;
  buf[1] = nflaws[i];
  const double *src = strains(i);
  for (int c = 0; c < count(i); c++) buf[2 + c] = src[c];
  return count(i) + 2;
}

void FixSPHFlaws::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; i++) m += static_cast<int>(extra[nlocal][m]);
  const int size = static_cast<int>(extra[nlocal][m]);
  const int n = static_cast<int>(extra[nlocal][m + 1]);
  if (n < 0 || size != n + 2)
    error->one(FLERR,
               "Fix {} {}: restart file has {} values for an atom with {} flaws, this version "
               "expects {}",
               style, id, size - 1, n, n + 1);
  if (n > capacity) resize_capacity(n);
  double *dst = append_flaws(nlocal, n);
  for (int c = 0; c < n; c++) dst[c] = extra[nlocal][m + 2 + c];
  update_peratom(nlocal);
}

int FixSPHFlaws::size_restart(int i)
{
  return count(i) + 2;
}

int FixSPHFlaws::maxsize_restart()
{
  return capacity + 2;
}

// version 2: the first layout with a signature
static const char *kFlawsSignature = "sph/flaws 2 count:1 strains:count";

// global: seeded flag, capacity, the distribution grid and curves
void FixSPHFlaws::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  RestartRecord rec;
  rec.signature = kFlawsSignature;
  rec.values = {static_cast<double>(seeded), static_cast<double>(capacity),
                static_cast<double>(dist_eps.size())};
  for (size_t b = 0; b < dist_eps.size(); b++) {
    rec.values.push_back(dist_eps[b]);
    rec.values.push_back(dist_seeded[b]);
    rec.values.push_back(dist_weibull[b]);
  }
  const std::string bytes = pack_record(rec);
  int size = static_cast<int>(bytes.size());
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(bytes.data(), 1, bytes.size(), fp);
}

void FixSPHFlaws::restart(char *buf)
{
  RestartRecord rec;
  if (!unpack_record(buf, rec))
    error->all(FLERR,
               "Fix {} {}: the restart file has no layout signature (written by an earlier "
               "version of the fix); its flaws cannot be read safely by this version",
               style, id);
  if (rec.signature != kFlawsSignature)
    error->all(FLERR,
               "Fix {} {}: the restart file's per-atom layout '{}' differs from this version's "
               "'{}'; the file cannot be read by this version",
               style, id, rec.signature, kFlawsSignature);
  const double *list = rec.values.data();
  seeded = static_cast<int>(list[0]);
  resize_capacity(static_cast<int>(list[1]));
  const int nb = static_cast<int>(list[2]);
  dist_eps.resize(nb);
  dist_seeded.resize(nb);
  dist_weibull.resize(nb);
  for (int b = 0; b < nb; b++) {
    dist_eps[b] = list[3 + 3 * b];
    dist_seeded[b] = list[4 + 3 * b];
    dist_weibull[b] = list[5 + 3 * b];
  }
  if (nb != nbins) {
    nbins = nb;
    size_array_rows = nb;
  }
}

/* ----------------------------------------------------------------------
   data files: section ID with one line per atom "atom-ID count", then
   section ID_strains with one line per flaw "atom-ID k strain" (k = 0 for
   the weakest; the lines of an atom with many flaws would not fit the 256
   characters read_data reads). The global distribution is not stored.
------------------------------------------------------------------------- */

void FixSPHFlaws::write_data_section_size(int mth, int &nx, int &ny)
{
  const int nlocal = atom->nlocal;
  if (mth == 0) {
    nx = nlocal;
    ny = 2;
    return;
  }
  nx = 0;
  for (int i = 0; i < nlocal; i++) nx += count(i);
  ny = 3;
}

void FixSPHFlaws::write_data_section_pack(int mth, double **buf)
{
  const int nlocal = atom->nlocal;
  int r = 0;
  for (int i = 0; i < nlocal; i++) {
    const double tag = ubuf(atom->tag[i]).d;
    if (mth == 0) {
      buf[i][0] = tag;
      buf[i][1] = nflaws[i];
      continue;
    }
    for (int c = 0; c < count(i); c++, r++) {
      buf[r][0] = tag;
      buf[r][1] = c;
      buf[r][2] = strains(i)[c];
    }
  }
}

void FixSPHFlaws::write_data_section_keyword(int mth, FILE *fp)
{
  if (mth == 0)
    error->warning(FLERR,
                   "Fix {} {}: data files keep the flaws of every atom but not the global flaw "
                   "distribution (f_{}), which reads 0 after read_data",
                   style, id, id);
  fmt::print(fp, "\n{}{}\n\n", id, mth == 0 ? "" : "_strains");
}

void FixSPHFlaws::write_data_section(int mth, FILE *fp, int n, double **buf, int)
{
  for (int i = 0; i < n; i++) {
    const auto tag = static_cast<tagint>(ubuf(buf[i][0]).i);
    if (mth == 0)
      fmt::print(fp, "{} {}\n", tag, static_cast<int>(buf[i][1]));
    else
      fmt::print(fp, "{} {} {:.17g}\n", tag, static_cast<int>(buf[i][1]), buf[i][2]);
  }
}

bigint FixSPHFlaws::read_data_skip_lines(char *keyword)
{
  if (std::string(keyword) == std::string(id) + "_strains") return data_strains;
  return -1;    // counts: one line per atom of the data file
}

void FixSPHFlaws::read_data_section(char *keyword, int n, char *buf, tagint id_offset)
{
  const bool strains = std::string(keyword) == std::string(id) + "_strains";
  const bool mapflag = atom->map_style == Atom::MAP_NONE;
  if (mapflag) {
    atom->map_init();
    atom->map_set();
  }
  // every rank reads every line: the counts give the same capacity everywhere
  std::vector<std::vector<std::string>> rows;
  char *next = buf;
  int maxcount = 0;
  for (int l = 0; l < n; l++) {
    char *eol = strchr(next, '\n');
    if (eol) *eol = '\0';
    const std::string line = utils::trim(utils::trim_comment(next));
    next = eol ? eol + 1 : next + strlen(next);
    auto words = utils::split_words(line);
    if (words.size() != (strains ? 3u : 2u))
      error->all(FLERR, "Fix {} data section {}: expected '{}', got '{}'", style, keyword,
                 strains ? "atom-ID k strain" : "atom-ID count", line);
    if (!strains) {
      const int c = utils::inumeric(FLERR, words[1], false, lmp);
      if (c < 0) error->all(FLERR, "Fix {} data section {}: negative count in '{}'", style, keyword, line);
      maxcount = std::max(maxcount, c);
      data_strains += c;
    }
    rows.push_back(std::move(words));
  }
  if (!strains && maxcount > capacity) resize_capacity(maxcount);
  for (const auto &w : rows) {
    const int i = atom->map(utils::tnumeric(FLERR, w[0], false, lmp) + id_offset);
    if (i < 0 || i >= atom->nlocal) continue;
    if (static_cast<int>(from_data.size()) < atom->nlocal) from_data.resize(atom->nlocal, 0);
    from_data[i] = 1;
    if (!strains) {
      append_flaws(i, utils::inumeric(FLERR, w[1], false, lmp));
    } else {
      const int c = utils::inumeric(FLERR, w[1], false, lmp);
      if (c < 0 || c >= count(i))
        error->one(FLERR, "Fix {} data section {}: flaw {} of atom {} beyond its count {}", style,
                   keyword, c, w[0], count(i));
      // the atom's own range (appended by the count section)
      pool[flaw_first[i] + c] = utils::numeric(FLERR, w[2], false, lmp);
    }
    update_peratom(i);
  }
  // flaws read from a data file are not seeded again
  seeded = 1;
  if (strains) {
    data_strains_read += n;
    if (data_strains_read >= data_strains) data_strains = data_strains_read = 0;
  }
  if (mapflag) {
    atom->map_delete();
    atom->map_style = Atom::MAP_NONE;
  }
  if (!data_warned && comm->me == 0)
    error->warning(FLERR,
                   "Fix {} {}: the global flaw distribution (f_{}) is not in data files and "
                   "reads 0",
                   style, id, id);
  data_warned = true;
}

double FixSPHFlaws::memory_usage()
{
  return (double) atom->nmax * (sizeof(double) * 3 + sizeof(bigint)) +
      (double) pool.capacity() * sizeof(double);
}
