/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   fix sph/flaws: Weibull flaw activation strains per atom, seeded once
   with the Benz & Asphaug (1995) prescription as used by Owen (2005, sec. 2).
------------------------------------------------------------------------- */

#ifdef FIX_CLASS
// clang-format off
FixStyle(sph/flaws,FixSPHFlaws);
// clang-format on
#else

#ifndef LMP_FIX_SPH_FLAWS_H
#define LMP_FIX_SPH_FLAWS_H

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {

class FixSPHFlaws : public Fix {
 public:
  FixSPHFlaws(class LAMMPS *, int, char **);
  ~FixSPHFlaws() override;
  int setmask() override { return 0; }
  void init() override;

  void grow_arrays(int) override;
  void copy_arrays(int, int, int) override;
  void set_arrays(int) override;
  int pack_exchange(int, double *) override;
  int unpack_exchange(int, double *) override;
  int pack_restart(int, double *) override;
  void unpack_restart(int, int) override;
  int size_restart(int) override;
  int maxsize_restart() override;
  void write_restart(FILE *) override;
  void restart(char *) override;
  void write_data_section_size(int, int &, int &) override;
  void write_data_section_pack(int, double **) override;
  void write_data_section_keyword(int, FILE *) override;
  void write_data_section(int, FILE *, int, double **, int) override;
  void read_data_section(char *, int, char *, tagint) override;
  bigint read_data_skip_lines(char *) override;
  double compute_array(int, int) override;
  double memory_usage() override;

  // flaws of local atom i: count and ascending activation strains
  int count(int i) const { return static_cast<int>(nflaws[i]); }
  const double *strains(int i) const { return pool.data() + flaw_first[i]; }

 private:
  bigint seed;
  double thickness;
  double k_override, m_override;
  int nbins;
  int seeded;      // 1 once seeded (also from a restart file)
  int capacity;    // largest flaw count of any atom (sizes of exchange and restart buffers)
  double *nflaws;
  // The flaws of all local atoms in one pool, each atom's strains contiguous
  // from flaw_first[i]: memory for the mean count, not the largest. Flaws do
  // not change once seeded, so an atom that moves to another slot keeps its
  // range, and a migrating atom appends its flaws; the ranges of atoms that
  // left are reclaimed when they make up a fifth of the pool.
  std::vector<double> pool;
  bigint *flaw_first;
  bigint pool_live_estimate;    // pool size after the last compaction
  double *append_flaws(int i, int n);    // a new range of n values for atom i
  void maybe_compact(int nvalid);        // atoms [0, nvalid) are live
  double **peratom;    // [count, weakest] for output
  std::vector<double> dist_eps, dist_seeded, dist_weibull;
  int nmax_old;
  bigint data_strains, data_strains_read;    // strain lines of the data file's second section
  bool data_warned;                         // the data file's lost global state was named

  void seed_all();
  void resize_capacity(int);
  void update_peratom(int i);
  void build_distribution(const std::vector<double> &kv, const std::vector<double> &m);
  // atoms whose state a data-file section gave: read_data resets the
  // attributes of the atoms it created (set_arrays) after reading all sections
  std::vector<char> from_data;
  bool keep_data_state(int i);
};

}    // namespace LAMMPS_NS

#endif
#endif
