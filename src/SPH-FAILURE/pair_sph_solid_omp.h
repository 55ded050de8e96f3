/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   pair sph/solid/omp: pair sph/solid with its loops on OpenMP threads
   (package omp N, or -sf omp / suffix omp).
------------------------------------------------------------------------- */

#ifdef PAIR_CLASS
// clang-format off
PairStyle(sph/solid/omp,PairSPHSolidOMP);
// clang-format on
#else

#ifndef LMP_PAIR_SPH_SOLID_OMP_H
#define LMP_PAIR_SPH_SOLID_OMP_H

#include "pair_sph_solid.h"

namespace LAMMPS_NS {

class PairSPHSolidOMP : public PairSPHSolid {
 public:
  PairSPHSolidOMP(class LAMMPS *);
  void init_style() override;
};

}    // namespace LAMMPS_NS

#endif
#endif
