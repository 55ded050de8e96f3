/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: compute sph/fragment/atom

   Fragments are the connected components of the graph whose nodes are the
   active atoms (in the group, of a type not listed as failed, damage below
   the threshold) and whose edges join two active atoms closer than
   link * eta_max * (h_i + h_j) / 2.  Each fragment is named by its smallest
   atom ID, which makes the result independent of the number of ranks, the
   decomposition and the storage order of the atoms.

   Algorithm, per invocation:
   1. local: a union-find (union by size, path compression) over the local
      + ghost atoms joins the linked pairs of an occasional half neighbour
      list.  Without a cutoff of its own that list is a copy of the pair
      style's list (no extra build); it contains every pair closer than the
      pair cutoff, which covers the links whenever link <= 1 with pair
      sph/solid.  Otherwise it has its own cutoff, link distance + skin.
      O(N) per rank, one sweep, whatever the atom IDs.  Each local component
      gets the smallest atom ID among its members (ghosts included) as its
      label.  A half list holds each pair once in the whole system (newton
      on) or once per rank that has both atoms (newton off); either way the
      merge below joins what the pair joins.
   2. across ranks: a ghost atom and its owner belong to the same fragment,
      so their components must end with the same label.  Each round sends
      component labels owner -> ghost (forward comm) and ghost -> owner
      (reverse comm, min) and lowers a component's label to the smallest
      one seen.  A label crosses a whole local component at once, so the
      number of rounds grows with the number of subdomains a fragment
      threads through, not with its number of atoms (atom-level min-label
      propagation, as in compute cluster/atom, needs rounds proportional to
      the graph distance between atoms of neighbouring IDs).
------------------------------------------------------------------------- */

#include "compute_sph_fragment_atom.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "error.h"
#include "fix.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "pair.h"
#include "sph_crack.h"
#include "sph_fragment_defs.h"
#include "sph_neigh_request.h"
#include "sph_kernel.h"
#include "sphfailure_links.h"
#include "update.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

using namespace LAMMPS_NS;

namespace {

constexpr double kDefaultThreshold = SPHFailure::kFragmentDefaultThreshold;
constexpr const char *kKeywords =
    "threshold, link, damaged_types, singletons, numbering, h, eta_max, history or stats";
// kernel support / h where the pair style gives none: that of the default
// kernel of pair sph/solid, so that constant-h links match its cutoff
constexpr double kDefaultEtaMax = SPHFailure::CubicSplineShape::eta_max;
// the link distance may exceed a cutoff by this relative amount (rounding of
// the cutoff, of cut + skin - skin, and of h in input scripts)
constexpr double kCutoffSlack = 1.0e-10;
// hlink of a failed atom of the group: part of a crack
constexpr double kCrackNode = -2.0;

// union-find over atom indices: parent[p] < 0 marks a root of size -parent[p].
// The pair sweep looks up the roots of the same nodes many times: nodes one
// or two hops from their root return at once, longer paths are compressed.
inline int uf_find(int *parent, int p)
{
  const int q = parent[p];
  if (q < 0) return p;
  const int g = parent[q];
  if (g < 0) return q;
  int r = g;
  while (parent[r] >= 0) r = parent[r];
  while (parent[p] != r) {
    const int next = parent[p];
    parent[p] = r;
    p = next;
  }
  return r;
}

// joins two different roots (union by size), returns the new root
inline int uf_link(int *parent, int ra, int rb)
{
  if (parent[ra] > parent[rb]) std::swap(ra, rb);    // ra: the larger set
  parent[ra] += parent[rb];
  parent[rb] = ra;
  return ra;
}

}    // namespace

/* ---------------------------------------------------------------------- */

ComputeSPHFragmentAtom::ComputeSPHFragmentAtom(LAMMPS *lmp, int narg, char **arg) :
    Compute(lmp, narg, arg), threshold(kDefaultThreshold), link(1.0), hconst(0.0), eta_user(0.0),
    singletons(false), compressed(false), stats(false), want_index(false), history(true),
    history_given(false), fix(nullptr),
    list(nullptr), list_full(nullptr), visibility(false), eta_max(kDefaultEtaMax), list_cutoff(0.0), eta_noted(false), nmax(0),
    fragment(nullptr), hlink(nullptr), prior(nullptr), ghostlab(nullptr), comp(nullptr),
    findex(nullptr), nfrag(0),
    ncalls(0), rounds(0), nlocalcomp(0), comm_mode(COMM_HLINK), changed(0)
{
  type_failed.assign(atom->ntypes + 1, 0);

  auto is_keyword = [](const std::string &s) {
    return s == "threshold" || s == "link" || s == "damaged_types" || s == "singletons" ||
        s == "numbering" || s == "h" || s == "eta_max" || s == "history" || s == "stats";
  };
  int iarg = 3;
  while (iarg < narg) {
    const std::string key = arg[iarg];
    if (!is_keyword(key))
      error->all(FLERR, "Unknown compute {} keyword '{}' (expected {})", style, key, kKeywords);
    if (iarg + 1 >= narg) error->all(FLERR, "Compute {} keyword {}: missing value", style, key);
    const std::string val = arg[iarg + 1];
    if (key == "threshold") {
      threshold = utils::numeric(FLERR, val, false, lmp);
      if (!(threshold > 0.0 && threshold <= 1.0))
        error->all(FLERR, "Compute {} keyword threshold: expected a damage in (0, 1], got {}",
                   style, val);
      iarg += 2;
    } else if (key == "link") {
      link = utils::numeric(FLERR, val, false, lmp);
      if (!(link > 0.0))
        error->all(FLERR, "Compute {} keyword link: expected a factor > 0, got {}", style, val);
      iarg += 2;
    } else if (key == "h") {
      hconst = utils::numeric(FLERR, val, false, lmp);
      if (!(hconst > 0.0))
        error->all(FLERR, "Compute {} keyword h: expected a smoothing length > 0, got {}", style,
                   val);
      iarg += 2;
    } else if (key == "eta_max") {
      eta_user = utils::numeric(FLERR, val, false, lmp);
      if (!(eta_user > 0.0))
        error->all(FLERR,
                   "Compute {} keyword eta_max: expected a kernel support / h > 0, got {}", style,
                   val);
      iarg += 2;
    } else if (key == "damaged_types") {
      // one or more type ranges (2, 2*4, *), up to the next keyword
      iarg++;
      int nranges = 0;
      while (iarg < narg && !is_keyword(arg[iarg])) {
        const std::string range = arg[iarg];
        if (range.find_first_not_of("0123456789*") != std::string::npos || range.empty())
          error->all(FLERR,
                     "Compute {} keyword damaged_types: '{}' is not an atom type or type range",
                     style, range);
        // explicit types must exist; '*' ends stand for the first / last type
        std::string num;
        for (const char ch : range + "*") {
          if (ch != '*') {
            num += ch;
            continue;
          }
          // (more than 9 digits is out of range for any type count)
          if (!num.empty() &&
              (num.size() > 9 || std::stol(num) < 1 || std::stol(num) > atom->ntypes))
            error->all(FLERR,
                       "Compute {} keyword damaged_types: type {} in '{}' is not in 1..{}", style,
                       num, range, atom->ntypes);
          num.clear();
        }
        int lo, hi;
        utils::bounds(FLERR, range, 1, atom->ntypes, lo, hi, error);
        for (int t = lo; t <= hi; t++) type_failed[t] = 1;
        nranges++;
        iarg++;
      }
      if (nranges == 0)
        error->all(FLERR, "Compute {} keyword damaged_types: missing value (expected types)",
                   style);
    } else {
      // yes/no and named choices
      if (key == "singletons") {
        singletons = utils::logical(FLERR, val, false, lmp) == 1;
      } else if (key == "stats") {
        stats = utils::logical(FLERR, val, false, lmp) == 1;
      } else if (key == "history") {
        history = utils::logical(FLERR, val, false, lmp) == 1;
        history_given = history;
      } else if (key == "numbering") {
        if (val == "minid")
          compressed = false;
        else if (val == "compressed")
          compressed = true;
        else
          error->all(FLERR,
                     "Compute {} keyword numbering: expected minid or compressed, got '{}'", style,
                     val);
      }
      iarg += 2;
    }
  }
  if (compressed) want_index = true;

  peratom_flag = 1;
  size_peratom_cols = 0;
  comm_forward = 2;
  comm_reverse = 1;
}

ComputeSPHFragmentAtom::~ComputeSPHFragmentAtom()
{
  memory->destroy(fragment);
  memory->destroy(hlink);
  memory->destroy(prior);
  memory->destroy(ghostlab);
  memory->destroy(comp);
  memory->destroy(findex);
}

/* ---------------------------------------------------------------------- */

void ComputeSPHFragmentAtom::init()
{
  if (atom->tag_enable == 0) error->all(FLERR, "Compute {} requires atom IDs", style);
  const auto fixes = modify->get_fix_by_style("^sph/solid");
  fix = fixes.empty() ? nullptr : fixes.front();
  if (!fix && hconst <= 0.0)
    error->all(FLERR,
               "Compute {} requires fix sph/solid (for h and damage) or the keyword 'h VALUE'",
               style);
  if (!fix && history_given)
    error->all(FLERR,
               "Compute {} keyword history yes needs fix sph/solid, which holds the fragment IDs "
               "that pair sph/solid keeps apart (use history no with the keyword h alone)",
               style);
  const SPHFailure::SolidState *sph = nullptr;
  if (fix) {
    int dim = -1;
    if (!fix->extract("damage", dim) || dim != 1)
      error->all(FLERR, "Compute {}: fix {} provides no per-atom damage", style, fix->id);
    if (hconst <= 0.0) {
      sph = static_cast<const SPHFailure::SolidState *>(
          fix->extract(SPHFailureLinks::kSolidState, dim));
      if (!sph || !fix->extract("h", dim) || dim != 1)
        error->all(FLERR, "Compute {}: fix {} provides no per-atom smoothing length", style,
                   fix->id);
    }
  }

  // kernel support eta_max: from the pair style, else keyword eta_max, else
  // that of the package's kernels (logged once)
  const double *pair_eta = nullptr;
  if (force->pair) {
    int dim = -1;
    pair_eta = static_cast<const double *>(force->pair->extract("eta_max", dim));
    if (dim != 0) pair_eta = nullptr;
  }
  if (pair_eta) {
    if (eta_user > 0.0 && eta_user != *pair_eta)
      error->all(FLERR,
                 "Compute {} keyword eta_max: {} differs from the kernel support {} of pair "
                 "style {}; use the keyword link to scale the link distance",
                 style, eta_user, *pair_eta, force->pair_style);
    eta_max = *pair_eta;
  } else if (eta_user > 0.0) {
    eta_max = eta_user;
  } else {
    eta_max = kDefaultEtaMax;
    if (comm->me == 0 && !eta_noted)
      utils::logmesg(lmp,
                     "compute {} {}: pair style {} gives no kernel support; links use eta_max = "
                     "{} (the SPH-FAILURE kernels; keyword eta_max to set it)\n",
                     style, id, force->pair ? force->pair_style : "none", eta_max);
    eta_noted = true;
  }

  // Largest link distance per pair of types, from the h bound of each type:
  // the constant h, or fix sph/solid's cap (h never exceeds it).  The pair
  // list holds all pairs within the pair cutoff (plus skin, against motion
  // since the last build); where a link may reach farther, the list gets a
  // cutoff of its own, which the ghost atoms must cover.
  const int ntypes = atom->ntypes;
  double reach = 0.0, hbig = 0.0;
  bool covered = true;
  for (int it = 1; it <= ntypes; it++) {
    if (type_failed[it]) continue;
    const double hi = sph ? sph->h_cap(it) : hconst;
    hbig = std::max(hbig, hi);
    for (int jt = it; jt <= ntypes; jt++) {
      if (type_failed[jt]) continue;
      const double hj = sph ? sph->h_cap(jt) : hconst;
      const double need = 0.5 * link * eta_max * (hi + hj);
      reach = std::max(reach, need);
      const double cut =
          (force->pair && force->pair->cutsq) ? std::sqrt(force->pair->cutsq[it][jt]) : 0.0;
      if (need > cut * (1.0 + kCutoffSlack)) covered = false;
    }
  }
  list_cutoff = 0.0;
  if (!covered) {
    const double skin = neighbor->skin;
    const double ghost = std::max(force->pair ? force->pair->cutforce + skin : 0.0,
                                  comm->cutghostuser);
    if (reach + skin > ghost * (1.0 + kCutoffSlack))
      error->all(FLERR,
                 "Compute {}: link distance {:.6g} (link {} x eta_max {} x largest h {:.6g}) "
                 "plus skin {:.6g} exceeds the ghost cutoff {:.6g}; use 'comm_modify cutoff' to "
                 "enlarge it to at least {:.6g}",
                 style, reach, link, eta_max, hbig, skin, ghost, reach + skin);
    list_cutoff = reach + skin;
  }

  // a half list: every linked pair once (see the algorithm above)
  auto *req = neighbor->add_request(this, NeighConst::REQ_OCCASIONAL);
  if (list_cutoff > 0.0) req->set_cutoff(list_cutoff);

  // where pair sph/solid cuts pairs across cracks by their line of sight,
  // a link is not made across a crack either: the failed nodes near each
  // node come from a full list (a copy of the pair's own where it has one)
  visibility = false;
  if (fix && force->pair) {
    int dim = -1;
    const auto *flag = static_cast<const int *>(force->pair->extract("cracks_visibility", dim));
    visibility = flag && dim == 0 && *flag == 1;
  }
  // (list_full is not reset: LAMMPS keeps the lists, without calling
  // init_list again, when the requests have not changed since the last init)
  if (visibility) {
    auto *freq = neighbor->add_request(this, NeighConst::REQ_OCCASIONAL | NeighConst::REQ_FULL);
    freq->set_id(1);
    if (list_cutoff > 0.0) freq->set_cutoff(list_cutoff);
  }
}

void ComputeSPHFragmentAtom::init_list(int id, NeighList *ptr)
{
  if (id == 1)
    list_full = ptr;
  else
    list = ptr;
}

/* ----------------------------------------------------------------------
   hlink = h of active local atoms (-1 for others), forwarded to ghosts
------------------------------------------------------------------------- */

void ComputeSPHFragmentAtom::set_active_h()
{
  const int nlocal = atom->nlocal;
  const int ntypes = atom->ntypes;
  const int *mask = atom->mask;
  const int *type = atom->type;
  const double *h = nullptr;
  const double *damage = nullptr;
  const double *separated = nullptr;
  if (fix) {
    // pointers fetched per call: the fix reallocates its arrays as atoms grow
    int dim;
    damage = static_cast<const double *>(fix->extract("damage", dim));
    if (hconst <= 0.0) h = static_cast<const double *>(fix->extract("h", dim));
    // the fragment IDs that pair sph/solid keeps apart (nullptr without separate)
    if (history) separated = static_cast<const double *>(fix->extract("fragment", dim));
  }
  std::vector<double> hmax(ntypes + 1, 0.0);
  for (int i = 0; i < nlocal; i++) {
    const bool node = (mask[i] & groupbit) != 0;
    bool active = node && !type_failed[type[i]];
    if (active && damage && !(damage[i] < threshold)) active = false;
    const double hi = h ? h[i] : hconst;
    // -2: a failed atom of the group (a crack node), -1: no node
    hlink[i] = (active && hi > 0.0) ? hi : (node && !active ? kCrackNode : -1.0);
    if (hlink[i] > hmax[type[i]]) hmax[type[i]] = hlink[i];    // (rarely taken)
    prior[i] = separated ? separated[i] : 0.0;
  }

  // a link may only span distances that the neighbour list covers (guards
  // against h beyond the bound that init() planned the list for)
  htype.resize(ntypes + 1);
  MPI_Allreduce(hmax.data(), htype.data(), ntypes + 1, MPI_DOUBLE, MPI_MAX, world);
  const double skin = neighbor->skin;
  for (int it = 1; it <= ntypes; it++) {
    if (!(htype[it] > 0.0)) continue;
    for (int jt = it; jt <= ntypes; jt++) {
      if (!(htype[jt] > 0.0)) continue;
      const double need = 0.5 * link * eta_max * (htype[it] + htype[jt]);
      const double cut = list_cutoff > 0.0 ? list_cutoff : std::sqrt(neighbor->cutneighsq[it][jt]);
      const double cover = cut - skin;
      if (need > cover * (1.0 + kCutoffSlack))
        error->all(FLERR,
                   "Compute {}: link distance {:.6g} of atom types {} and {} (link {} x eta_max {} "
                   "x mean h {:.6g}) exceeds the neighbor list cutoff minus skin {:.6g}",
                   style, need, it, jt, link, eta_max, 0.5 * (htype[it] + htype[jt]), cover);
    }
  }

  comm_mode = COMM_HLINK;
  comm->forward_comm(this, 2);
}

/* ----------------------------------------------------------------------
   union-find over the linked pairs of the neighbour list; comp[] and label[]
------------------------------------------------------------------------- */

void ComputeSPHFragmentAtom::local_components()
{
  const int nall = atom->nlocal + atom->nghost;
  double **x = atom->x;
  const tagint *tag = atom->tag;

  // a copy of the pair's list costs nothing; a list of its own is rebuilt
  // only after atoms have been re-neighboured
  neighbor->build_one(list);
  const int inum = list->inum;
  const int *ilist = list->ilist;
  const int *numneigh = list->numneigh;
  int **firstneigh = list->firstneigh;

  // In a solid most listed pairs are in one set already: a node that joined
  // the set of i points at its root (set below), so that one load of
  // parent[j] settles the pair without a distance check.
  if (visibility) crack_points_near();

  ufparent.assign(nall, -1);
  int *parent = ufparent.data();
  const double *const xx = x[0];
  const double fac = 0.5 * link * eta_max;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    const double hi = hlink[i];
    if (!(hi > 0.0)) continue;
    const double prior_i = prior[i];
    const double *xi = xx + 3 * i;
    const int *jlist = firstneigh[i];
    const int jnum = numneigh[i];
    int ri = uf_find(parent, i);
    for (int jj = 0; jj < jnum; jj++) {
      const int j = jlist[jj] & NEIGHMASK;
      if (j == ri || parent[j] == ri) continue;
      const double hj = hlink[j];
      // fragments only split: no link between nodes of two different fragments
      if (!(hj > 0.0) || prior[j] != prior_i) continue;
      const double *xj = xx + 3 * j;
      const double dx = xi[0] - xj[0];
      const double dy = xi[1] - xj[1];
      const double dz = xi[2] - xj[2];
      const double cut = fac * (hi + hj);
      if (dx * dx + dy * dy + dz * dz < cut * cut &&
          !(visibility && crack_end[i] > crack_begin[i] &&
            SPHFailure::line_of_sight_blocked(xi, xj, crack_points.data() + 4 * crack_begin[i],
                                              crack_end[i] - crack_begin[i]))) {
        const int rj = uf_find(parent, j);
        if (rj != ri) ri = uf_link(parent, ri, rj);
        if (j != ri) parent[j] = ri;
      }
    }
    if (i != ri) parent[i] = ri;
  }

  // components and their smallest member IDs (ghost members included: a
  // ghost's ID belongs to the same fragment).  Local atoms come first, so
  // components 0..nlocalcomp-1 have local members; the others are single
  // ghosts in no listed pair (their links, if any, are in another rank's
  // list), which only relay labels between ranks in the merge.
  // The component of a root is kept in comp[root] from the first member on
  // (the root's own entry ends with that value anyway).
  label.clear();
  std::fill(comp, comp + nall, -1);
  auto assign = [&](int i) {
    if (!(hlink[i] > 0.0)) return;
    const int r = uf_find(parent, i);
    int c = comp[r];
    if (c < 0) {
      c = comp[r] = static_cast<int>(label.size());
      label.push_back(tag[i]);
    } else if (tag[i] < label[c]) {
      label[c] = tag[i];
    }
    comp[i] = c;
  };
  const int nlocal = atom->nlocal;
  for (int i = 0; i < nlocal; i++) assign(i);
  nlocalcomp = static_cast<int>(label.size());
  for (int i = nlocal; i < nall; i++) assign(i);
}

/* ----------------------------------------------------------------------
   visibility: the crack nodes (failed atoms of the group, local or ghost)
   near each active local atom, as points x, y, z and the squared blocking radius
------------------------------------------------------------------------- */

void ComputeSPHFragmentAtom::crack_points_near()
{
  const int nlocal = atom->nlocal;
  double **x = atom->x;
  const double *rmass = atom->rmass;
  const double *mass = atom->mass;
  const int *type = atom->type;
  int dim;
  const auto *rho = static_cast<const double *>(fix->extract("rho", dim));
  neighbor->build_one(list_full);
  crack_begin.assign(nlocal, 0);
  crack_end.assign(nlocal, 0);
  crack_points.clear();
  const int inum = list_full->inum;
  const int *ilist = list_full->ilist;
  const int *numneigh = list_full->numneigh;
  int **firstneigh = list_full->firstneigh;
  for (int ii = 0; ii < inum; ii++) {
    const int i = ilist[ii];
    crack_begin[i] = static_cast<int>(crack_points.size() / 4);
    if (hlink[i] > 0.0) {
      const int *jlist = firstneigh[i];
      for (int jj = 0; jj < numneigh[i]; jj++) {
        const int f = jlist[jj] & NEIGHMASK;
        if (hlink[f] != kCrackNode) continue;
        const double vol = (rmass ? rmass[f] : mass[type[f]]) / rho[f];
        crack_points.insert(crack_points.end(),
                            {x[f][0], x[f][1], x[f][2],
                             SPHFailure::crack_block_radius_sq(vol, domain->dimension)});
      }
    }
    crack_end[i] = static_cast<int>(crack_points.size() / 4);
  }
}

/* ----------------------------------------------------------------------
   agree on the labels of components joined through ghost atoms
------------------------------------------------------------------------- */

void ComputeSPHFragmentAtom::merge_across_ranks()
{
  const int nlocal = atom->nlocal;
  const int nall = nlocal + atom->nghost;
  for (int i = nlocal; i < nall; i++) ghostlab[i] = -1;

  comm_mode = COMM_LABEL;
  rounds = 0;
  while (true) {
    rounds++;
    changed = 0;
    comm->forward_comm(this, 1);
    for (int i = nlocal; i < nall; i++) {
      const int c = comp[i];
      if (c >= 0 && ghostlab[i] >= 0 && ghostlab[i] < label[c]) {
        label[c] = ghostlab[i];
        if (c < nlocalcomp) changed = 1;
      }
    }
    comm->reverse_comm(this, 1);    // unpack lowers owner labels, sets changed
    int any = 0;
    MPI_Allreduce(&changed, &any, 1, MPI_INT, MPI_MAX, world);
    if (!any) break;
  }
}

/* ----------------------------------------------------------------------
   fragment IDs of all fragments, sorted, on every rank; dense index
------------------------------------------------------------------------- */

void ComputeSPHFragmentAtom::build_fragment_index()
{
  const int nlocal = atom->nlocal;
  const tagint *tag = atom->tag;

  // each fragment is announced by the rank owning its smallest-ID atom
  std::vector<tagint> mine;
  for (int i = 0; i < nlocal; i++)
    if (fragment[i] > 0.0 && static_cast<tagint>(fragment[i]) == tag[i]) mine.push_back(tag[i]);
  const int nprocs = comm->nprocs;
  std::vector<int> counts(nprocs), displs(nprocs, 0);
  int nmine = static_cast<int>(mine.size());
  MPI_Allgather(&nmine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
  bigint total = 0;
  for (int r = 0; r < nprocs; r++) {
    displs[r] = static_cast<int>(total);
    total += counts[r];
  }
  if (total > std::numeric_limits<int>::max())
    error->all(FLERR, "Compute {}: too many fragments ({}) for a dense index", style, total);
  frag_ids.resize(total);
  MPI_Allgatherv(mine.data(), nmine, MPI_LMP_TAGINT, frag_ids.data(), counts.data(),
                 displs.data(), MPI_LMP_TAGINT, world);
  std::sort(frag_ids.begin(), frag_ids.end());
  nfrag = total;

  auto index_of = [&](tagint fid) {
    return static_cast<int>(std::lower_bound(frag_ids.begin(), frag_ids.end(), fid) -
                            frag_ids.begin());
  };
  // one search per local component, not per atom
  std::vector<int> cindex(label.size(), -1);
  for (int i = 0; i < nlocal; i++) {
    if (!(fragment[i] > 0.0)) {
      findex[i] = -1;
    } else if (comp[i] >= 0) {
      int &ci = cindex[comp[i]];
      if (ci < 0) ci = index_of(label[comp[i]]);
      findex[i] = ci;
    } else {
      findex[i] = index_of(tag[i]);
    }
  }
}

/* ---------------------------------------------------------------------- */

void ComputeSPHFragmentAtom::compute_peratom()
{
  invoked_peratom = update->ntimestep;
  ncalls++;

  if (atom->nmax > nmax) {
    nmax = atom->nmax;
    memory->destroy(fragment);
    memory->destroy(hlink);
    memory->destroy(prior);
    memory->destroy(ghostlab);
    memory->destroy(comp);
    memory->destroy(findex);
    memory->create(fragment, nmax, "sph/fragment/atom:fragment");
    memory->create(hlink, nmax, "sph/fragment/atom:hlink");
    memory->create(prior, nmax, "sph/fragment/atom:prior");
    memory->create(ghostlab, nmax, "sph/fragment/atom:ghostlab");
    memory->create(comp, nmax, "sph/fragment/atom:comp");
    memory->create(findex, nmax, "sph/fragment/atom:findex");
    vector_atom = fragment;
  }

  set_active_h();
  local_components();
  merge_across_ranks();

  const int nlocal = atom->nlocal;
  const int *mask = atom->mask;
  const tagint *tag = atom->tag;
  bigint nroots = 0;
  for (int i = 0; i < nlocal; i++) {
    tagint fid = 0;
    if (!(mask[i] & groupbit))
      fid = 0;
    else if (comp[i] >= 0)
      fid = label[comp[i]];
    else if (singletons)
      fid = tag[i];
    fragment[i] = static_cast<double>(fid);
    if (fid > 0 && fid == tag[i]) nroots++;
  }

  if (want_index) {
    build_fragment_index();
    if (compressed)
      for (int i = 0; i < nlocal; i++) fragment[i] = static_cast<double>(findex[i] + 1);
  } else {
    MPI_Allreduce(&nroots, &nfrag, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  }

  if (stats && comm->me == 0)
    utils::logmesg(lmp, "compute {} {}: step {} fragments {} merge rounds {}\n", style, id,
                   update->ntimestep, nfrag, rounds);
}

/* ---------------------------------------------------------------------- */

int ComputeSPHFragmentAtom::pack_forward_comm(int n, int *sendlist, double *buf, int, int *)
{
  if (comm_mode == COMM_HLINK) {
    for (int k = 0; k < n; k++) {
      buf[2 * k] = hlink[sendlist[k]];
      buf[2 * k + 1] = prior[sendlist[k]];
    }
    return 2 * n;
  }
  const int nlocal = atom->nlocal;
  for (int k = 0; k < n; k++) {
    const int j = sendlist[k];
    tagint v = comp[j] >= 0 ? label[comp[j]] : -1;
    // a ghost forwarded again (corner of the brick) also passes on what its
    // owner sent earlier in this exchange
    if (j >= nlocal && ghostlab[j] >= 0 && v >= 0 && ghostlab[j] < v) v = ghostlab[j];
    buf[k] = static_cast<double>(v);
  }
  return n;
}

void ComputeSPHFragmentAtom::unpack_forward_comm(int n, int first, double *buf)
{
  if (comm_mode == COMM_HLINK) {
    for (int k = 0; k < n; k++) {
      hlink[first + k] = buf[2 * k];
      prior[first + k] = buf[2 * k + 1];
    }
  } else {
    for (int k = 0; k < n; k++) ghostlab[first + k] = static_cast<tagint>(buf[k]);
  }
}

int ComputeSPHFragmentAtom::pack_reverse_comm(int n, int first, double *buf)
{
  for (int k = 0; k < n; k++) {
    const int c = comp[first + k];
    buf[k] = c >= 0 ? static_cast<double>(label[c]) : -1.0;
  }
  return n;
}

void ComputeSPHFragmentAtom::unpack_reverse_comm(int n, int *sendlist, double *buf)
{
  for (int k = 0; k < n; k++) {
    const int c = comp[sendlist[k]];
    if (c < 0) continue;
    const auto v = static_cast<tagint>(buf[k]);
    if (v >= 0 && v < label[c]) {
      label[c] = v;
      if (c < nlocalcomp) changed = 1;
    }
  }
}

/* ---------------------------------------------------------------------- */

double ComputeSPHFragmentAtom::memory_usage()
{
  double bytes = static_cast<double>(nmax) * (3 * sizeof(double) + sizeof(tagint) + 2 * sizeof(int));
  bytes += static_cast<double>(ufparent.capacity()) * sizeof(int);
  bytes += static_cast<double>(htype.capacity()) * sizeof(double);
  bytes += static_cast<double>(label.capacity() + frag_ids.capacity()) * sizeof(tagint);
  return bytes;
}
