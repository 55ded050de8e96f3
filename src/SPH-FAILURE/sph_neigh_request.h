/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: the NeighRequest functions the styles call

   neighbor.h names NeighRequest, the return type of add_request(), without
   declaring it; its header, neigh_request.h, is part of a LAMMPS source tree
   but not of the headers installed with the LAMMPS wheel.  The styles call
   two of its functions, set_cutoff(double) and set_id(int), which are public,
   not virtual and exported by the LAMMPS library: where the header is
   missing, a declaration of those functions alone lets the calls link (no
   object of the class is made here and no member is accessed).
------------------------------------------------------------------------- */

#ifndef LMP_SPH_NEIGH_REQUEST_H
#define LMP_SPH_NEIGH_REQUEST_H

#if __has_include("neigh_request.h")
#include "neigh_request.h"
#else
namespace LAMMPS_NS {
class NeighRequest {
 public:
  void set_cutoff(double);
  void set_id(int);
};
}    // namespace LAMMPS_NS
#endif

#endif
