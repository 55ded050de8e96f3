/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: compute sph/fragments

   Per-fragment sums are reduced over the ranks as dense arrays indexed by
   the fragment index of compute sph/fragment/atom (fragments ordered by
   their smallest atom ID, the same order on every rank): O(N/P) work per
   rank for the atoms and O(Nfrag) memory and reduction size.  Two passes:
   mass, momentum, volume and first moments; then the second moments about
   the centre of mass, which the first pass has made known everywhere
   (central moments avoid the cancellation of <x^2> - <x>^2 for small
   fragments far from the origin).
------------------------------------------------------------------------- */

#include "compute_sph_fragments.h"

#include "compute_sph_fragment_atom.h"
#include "sph_tensor.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <numeric>

using namespace LAMMPS_NS;

namespace {

// first-pass sums per fragment
enum { S_MASS, S_COUNT, S_MX, S_MY, S_MZ, S_PX, S_PY, S_PZ, S_VOL, S_SIZE };
// second-pass central moments per fragment
enum { M_XX, M_YY, M_ZZ, M_XY, M_XZ, M_YZ, M_SIZE };

constexpr int kDefaultPoints = SPHFailure::kFragmentCdfPoints;
constexpr double kDefaultMin = SPHFailure::kFragmentCdfMin;
constexpr double kDefaultMax = SPHFailure::kFragmentCdfMax;

}    // namespace

/* ----------------------------------------------------------------------
   compute ID group sph/fragments FRAGATOM-ID [cdf N fmin fmax] [rows N]
------------------------------------------------------------------------- */

ComputeSPHFragments::ComputeSPHFragments(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), fragatom(nullptr), fix(nullptr), minrows(0), ncdf(kDefaultPoints),
    cdf_min(kDefaultMin), cdf_max(kDefaultMax), evaluated_step(-1), evaluated_call(-1), nrows(0), maxrows(0)
{
  if (narg < 4)
    error->all(FLERR, "Compute {}: expected the ID of a compute sph/fragment/atom", style);
  atom_compute_id = arg[3];
  if (utils::strmatch(atom_compute_id, "^c_")) atom_compute_id = atom_compute_id.substr(2);

  int iarg = 4;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (key == "cdf") {
      if (iarg + 3 >= narg)
        error->all(FLERR, "Compute {} keyword cdf: expected 3 values (N fmin fmax)", style);
      ncdf = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      cdf_min = utils::numeric(FLERR, arg[iarg + 2], false, lmp);
      cdf_max = utils::numeric(FLERR, arg[iarg + 3], false, lmp);
      if (ncdf < 2)
        error->all(FLERR, "Compute {} keyword cdf: expected N >= 2 sample points, got {}", style,
                   ncdf);
      if (!(cdf_min > 0.0) || !(cdf_max > cdf_min))
        error->all(FLERR, "Compute {} keyword cdf: expected 0 < fmin < fmax, got {} {}", style,
                   arg[iarg + 2], arg[iarg + 3]);
      iarg += 4;
    } else if (key == "rows") {
      // thermo and variables stop with an error on a row beyond the table:
      // padding lets them ask for the k-th largest fragment from the start
      if (iarg + 1 >= narg) error->all(FLERR, "Compute {} keyword rows: missing value", style);
      minrows = utils::inumeric(FLERR, arg[iarg + 1], false, lmp);
      if (minrows < 0)
        error->all(FLERR, "Compute {} keyword rows: expected a row count >= 0, got {}", style,
                   minrows);
      iarg += 2;
    } else {
      error->all(FLERR, "Unknown compute {} keyword '{}' (expected cdf or rows)", style, key);
    }
  }

  fragatom = lookup_atom_compute();
  fragatom->request_fragment_index();

  // log-spaced mass fractions; the ends exactly as given
  grid.resize(ncdf);
  const double ratio = std::log(cdf_max / cdf_min);
  for (int k = 0; k < ncdf; k++) grid[k] = cdf_min * std::exp(ratio * k / (ncdf - 1));
  grid.front() = cdf_min;
  grid.back() = cdf_max;

  scalar_flag = 1;
  extscalar = 0;
  vector_flag = 1;
  size_vector = ncdf;
  extvector = 0;
  array_flag = 1;
  size_array_cols = NCOLUMNS;
  size_array_rows = 0;
  size_array_rows_variable = 1;
  extarray = 0;

  vector = new double[ncdf];
  std::fill(vector, vector + ncdf, 0.0);
  array = nullptr;
}

ComputeSPHFragments::~ComputeSPHFragments()
{
  delete[] vector;
  memory->destroy(array);
}

/* ---------------------------------------------------------------------- */

ComputeSPHFragmentAtom *ComputeSPHFragments::lookup_atom_compute() const
{
  Compute *c = modify->get_compute_by_id(atom_compute_id);
  if (!c)
    error->all(FLERR, "Compute {}: compute ID '{}' does not exist (expected a compute "
               "sph/fragment/atom)", style, atom_compute_id);
  auto *fa = dynamic_cast<ComputeSPHFragmentAtom *>(c);
  if (!fa)
    error->all(FLERR, "Compute {}: compute '{}' is a compute {}, not sph/fragment/atom", style,
               atom_compute_id, c->style);
  return fa;
}

void ComputeSPHFragments::init()
{
  fragatom = lookup_atom_compute();
  fragatom->request_fragment_index();
  const auto fixes = modify->get_fix_by_style("^sph/solid");
  fix = fixes.empty() ? nullptr : fixes.front();
  evaluated_step = -1;
}

/* ---------------------------------------------------------------------- */

void ComputeSPHFragments::lock_enable()
{
  // row i is a different fragment from one step to the next
  error->all(FLERR,
             "Compute {} {}: the fragment table changes from step to step and cannot be "
             "averaged; use fix ave/time with Nrepeat = 1 and ave one",
             style, id);
}

int ComputeSPHFragments::lock_length()
{
  evaluate();
  return size_array_rows;
}

double ComputeSPHFragments::compute_scalar()
{
  invoked_scalar = update->ntimestep;
  evaluate();
  scalar = nrows;
  return scalar;
}

void ComputeSPHFragments::compute_vector()
{
  invoked_vector = update->ntimestep;
  evaluate();
}

void ComputeSPHFragments::compute_array()
{
  invoked_array = update->ntimestep;
  evaluate();
}

/* ----------------------------------------------------------------------
   scalar, vector and array together, once per step (thermo, fix ave/time
   and variables ask for them separately)
------------------------------------------------------------------------- */

void ComputeSPHFragments::evaluate()
{
  if (!(fragatom->invoked_flag & Compute::INVOKED_PERATOM)) {
    fragatom->compute_peratom();
    fragatom->invoked_flag |= Compute::INVOKED_PERATOM;
  }
  if (evaluated_step == update->ntimestep && evaluated_call == fragatom->invocations()) return;
  evaluated_step = update->ntimestep;
  evaluated_call = fragatom->invocations();
  const int *findex = fragatom->fragment_index();
  const auto &ids = fragatom->fragment_ids();
  const int nf = static_cast<int>(ids.size());

  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  double **x = atom->x;
  double **v = atom->v;
  const imageint *image = atom->image;
  const double *rho = nullptr;
  if (fix) {
    int dim;
    rho = static_cast<const double *>(fix->extract("rho", dim));
  }

  // pass 1: mass, node count, first moments, momentum, volume; the mass of
  // failed nodes (fragment ID 0) in the last slot
  sums.assign(static_cast<size_t>(S_SIZE) * nf + 1, 0.0);
  double xu[3];
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass ? rmass[i] : mass[type[i]];
    const int k = findex[i];
    if (k < 0) {
      sums.back() += m;
      continue;
    }
    double *s = &sums[static_cast<size_t>(S_SIZE) * k];
    domain->unmap(x[i], image[i], xu);
    s[S_MASS] += m;
    s[S_COUNT] += 1.0;
    s[S_MX] += m * xu[0];
    s[S_MY] += m * xu[1];
    s[S_MZ] += m * xu[2];
    s[S_PX] += m * v[i][0];
    s[S_PY] += m * v[i][1];
    s[S_PZ] += m * v[i][2];
    if (rho && rho[i] > 0.0) s[S_VOL] += m / rho[i];
  }
  MPI_Allreduce(MPI_IN_PLACE, sums.data(), static_cast<int>(sums.size()), MPI_DOUBLE, MPI_SUM,
                world);

  // group mass: fragments plus failed nodes (each failed node is a fragment
  // of its own in the distribution, so that it sums to one)
  double mgroup = sums.back();
  for (int k = 0; k < nf; k++) mgroup += sums[static_cast<size_t>(S_SIZE) * k + S_MASS];

  // pass 2: central second moments; failed-node masses binned on the grid
  moments.assign(static_cast<size_t>(M_SIZE) * nf + ncdf, 0.0);
  double *failed_hist = &moments[static_cast<size_t>(M_SIZE) * nf];
  for (int i = 0; i < nlocal; i++) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass ? rmass[i] : mass[type[i]];
    const int k = findex[i];
    if (k < 0) {
      if (mgroup > 0.0) {
        const auto b = std::lower_bound(grid.begin(), grid.end(), m / mgroup) - grid.begin();
        if (b < ncdf) failed_hist[b] += m;
      }
      continue;
    }
    const double *s = &sums[static_cast<size_t>(S_SIZE) * k];
    double *mo = &moments[static_cast<size_t>(M_SIZE) * k];
    domain->unmap(x[i], image[i], xu);
    const double dx = xu[0] - s[S_MX] / s[S_MASS];
    const double dy = xu[1] - s[S_MY] / s[S_MASS];
    const double dz = xu[2] - s[S_MZ] / s[S_MASS];
    mo[M_XX] += m * dx * dx;
    mo[M_YY] += m * dy * dy;
    mo[M_ZZ] += m * dz * dz;
    mo[M_XY] += m * dx * dy;
    mo[M_XZ] += m * dx * dz;
    mo[M_YZ] += m * dy * dz;
  }
  MPI_Allreduce(MPI_IN_PLACE, moments.data(), static_cast<int>(moments.size()), MPI_DOUBLE,
                MPI_SUM, world);

  // fragments with atoms in this group, heaviest first (ties: smaller ID)
  std::vector<int> rows;
  rows.reserve(nf);
  for (int k = 0; k < nf; k++)
    if (sums[static_cast<size_t>(S_SIZE) * k + S_COUNT] > 0.0) rows.push_back(k);
  std::sort(rows.begin(), rows.end(), [&](int a, int b) {
    const double ma = sums[static_cast<size_t>(S_SIZE) * a + S_MASS];
    const double mb = sums[static_cast<size_t>(S_SIZE) * b + S_MASS];
    if (ma != mb) return ma > mb;
    return ids[a] < ids[b];
  });
  nrows = static_cast<int>(rows.size());
  size_array_rows = std::max(nrows, minrows);
  if (size_array_rows > maxrows || !array) {
    maxrows = std::max(size_array_rows, 1);
    memory->destroy(array);
    memory->create(array, maxrows, NCOLUMNS, "sph/fragments:array");
  }
  for (int r = nrows; r < size_array_rows; r++)
    for (int c = 0; c < NCOLUMNS; c++) array[r][c] = 0.0;
  for (int r = 0; r < nrows; r++) {
    const int k = rows[r];
    const double *s = &sums[static_cast<size_t>(S_SIZE) * k];
    const double *mo = &moments[static_cast<size_t>(M_SIZE) * k];
    const double m = s[S_MASS];
    double *row = array[r];
    row[MASS] = m;
    row[NODES] = s[S_COUNT];
    row[XCM] = s[S_MX] / m;
    row[YCM] = s[S_MY] / m;
    row[ZCM] = s[S_MZ] / m;
    row[VXCM] = s[S_PX] / m;
    row[VYCM] = s[S_PY] / m;
    row[VZCM] = s[S_PZ] / m;
    row[VOLUME] = s[S_VOL];
    // principal extents: square roots of the eigenvalues of the
    // mass-weighted shape tensor sum m (x - xcm)(x - xcm)^T / M, descending
    // (the accurate solver: a needle's two small, equal extents lose no
    // digits to the large one; once per fragment, not per atom)
    double shape[6], ev[3];
    for (int c = 0; c < M_SIZE; c++) shape[c] = mo[c] / m;
    SPHFailure::tensor::eigenvalues_accurate(shape, ev);
    for (double &e : ev) e = std::sqrt(std::max(e, 0.0));
    row[EXTENT1] = ev[0];
    row[EXTENT2] = ev[1];
    row[EXTENT3] = ev[2];
    row[FRAGMENT_ID] = static_cast<double>(ids[k]);
  }

  // cumulative mass distribution F(f) = (mass in fragments of mass
  // <= f * Mgroup) / Mgroup at the grid fractions f
  std::vector<double> frac(nrows);
  for (int r = 0; r < nrows; r++) frac[r] = mgroup > 0.0 ? array[r][MASS] / mgroup : 0.0;
  std::sort(frac.begin(), frac.end());
  double cum_frag = 0.0, cum_failed = 0.0;
  int next = 0;
  for (int g = 0; g < ncdf; g++) {
    while (next < nrows && frac[next] <= grid[g]) cum_frag += frac[next++];
    cum_failed += failed_hist[g];
    vector[g] = mgroup > 0.0 ? cum_frag + cum_failed / mgroup : 0.0;
  }
}

/* ---------------------------------------------------------------------- */

double ComputeSPHFragments::memory_usage()
{
  return static_cast<double>(maxrows) * NCOLUMNS * sizeof(double) +
      static_cast<double>(sums.capacity() + moments.capacity() + grid.capacity() + ncdf) *
      sizeof(double);
}
