/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   compute sph/fragment/atom: per-atom fragment ID (connected components
   of the undamaged nodes, Owen 2005 sec. 2.1), computed with a union-find
   over an occasional LAMMPS neighbour list and a merge across ranks whose
   rounds scale with processor hops, not with fragment size.
------------------------------------------------------------------------- */

#ifdef COMPUTE_CLASS
// clang-format off
ComputeStyle(sph/fragment/atom,ComputeSPHFragmentAtom);
// clang-format on
#else

#ifndef LMP_COMPUTE_SPH_FRAGMENT_ATOM_H
#define LMP_COMPUTE_SPH_FRAGMENT_ATOM_H

#include "compute.h"

#include <vector>

namespace LAMMPS_NS {

class ComputeSPHFragmentAtom : public Compute {
 public:
  ComputeSPHFragmentAtom(class LAMMPS *, int, char **);
  ~ComputeSPHFragmentAtom() override;
  void init() override;
  void init_list(int, class NeighList *) override;
  void compute_peratom() override;
  int pack_forward_comm(int, int *, double *, int, int *) override;
  void unpack_forward_comm(int, int, double *) override;
  int pack_reverse_comm(int, int, double *) override;
  void unpack_reverse_comm(int, int *, double *) override;
  double memory_usage() override;

  // Interface for compute sph/fragments, valid after compute_peratom().
  // Ask for the dense fragment index before the first invocation.
  void request_fragment_index() { want_index = true; }
  // 0..nfragments()-1 for a local atom in a fragment (ordered by fragment
  // ID), -1 for atoms of no fragment
  const int *fragment_index() const { return findex; }
  // smallest atom ID of every fragment, ascending (same on all ranks)
  const std::vector<tagint> &fragment_ids() const { return frag_ids; }
  bigint nfragments() const { return nfrag; }
  int merge_rounds() const { return rounds; }
  // counts compute_peratom() calls: tells a consumer whether its results are current
  bigint invocations() const { return ncalls; }

 private:
  // settings
  double threshold;                 // damage >= threshold: node has failed
  double link;                      // link distance factor
  double hconst;                    // > 0: constant h instead of fix sph/solid's
  double eta_user;                  // > 0: kernel support / h given by keyword eta_max
  std::vector<char> type_failed;    // per type: treated as failed
  bool singletons;                  // failed nodes of the group are one-node fragments
  bool compressed;                  // output 1..Nfrag instead of the smallest atom ID
  bool stats;                       // log fragment count and merge rounds
  bool want_index;                  // build findex/frag_ids (compressed or sph/fragments)
  bool history;                     // no links across the fragments pair sph/solid separates
  bool history_given;               // history yes given explicitly

  class Fix *fix;            // fix sph/solid, or nullptr in constant-h mode
  class NeighList *list;     // occasional half list
  class NeighList *list_full;    // occasional full list (visibility)
  bool visibility;           // no link across a crack (pair sph/solid cracks visibility)
  std::vector<int> crack_begin, crack_end;    // crack points near each local atom
  std::vector<double> crack_points;           // x, y, z, blocking radius^2
  double eta_max;            // kernel support / h used for the links
  double list_cutoff;        // > 0: the list's own cutoff (skin included), else the pair's
  bool eta_noted;            // the default eta_max has been logged

  // per-atom storage (nmax = atom->nmax)
  int nmax;
  double *fragment;    // output vector_atom
  double *hlink;       // h of an active node, -1 otherwise (forwarded to ghosts)
  double *prior;       // fragment ID the pair separates by (0: none), forwarded
  tagint *ghostlab;    // component label received by a ghost in a merge round
  int *comp;           // local component of an active node (local or ghost), else -1
  int *findex;         // dense fragment index of local atoms

  // per-invocation work arrays, kept to avoid reallocation
  std::vector<int> ufparent;              // union-find over local + ghost atoms
  std::vector<double> htype;              // largest h of the active nodes per type
  std::vector<tagint> label;              // per component: smallest atom ID known so far
  std::vector<tagint> frag_ids;           // smallest atom ID of each fragment, sorted
  bigint nfrag;
  bigint ncalls;
  int rounds;
  int nlocalcomp;    // components with a local member: 0..nlocalcomp-1

  enum CommMode { COMM_HLINK, COMM_LABEL };
  int comm_mode;
  int changed;

  void set_active_h();
  void local_components();
  void crack_points_near();
  void merge_across_ranks();
  void build_fragment_index();
};

}    // namespace LAMMPS_NS

#endif
#endif
