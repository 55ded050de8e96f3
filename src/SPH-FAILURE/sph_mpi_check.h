/* -*- c++ -*- ----------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   Does the MPI library the plugin was compiled against belong to the same
   ABI family as the MPI of the LAMMPS that loads it?

   MPI handles are not portable between implementations: an MPICH
   communicator is an int, an Open MPI one a pointer.  A plugin compiled with
   one and loaded into a LAMMPS built with the other aborts in its first MPI
   call ("Invalid communicator") or crashes.  This check compares only strings
   (the vendor of the plugin's mpi.h, LAMMPS's platform::mpi_vendor(), the
   text of MPI_Get_library_version()), so that it can run before any MPI call
   that takes a handle.  No LAMMPS or MPI dependency: unit-tested alone.
------------------------------------------------------------------------- */

#ifndef SPH_FAILURE_MPI_CHECK_H
#define SPH_FAILURE_MPI_CHECK_H

#include <string>

namespace SPHFailure {

// Implementations that can exchange compiled code: MPICH and its ABI-compatible
// derivatives (Intel MPI, MVAPICH, Cray MPICH: the MPICH ABI initiative) form
// one family; Open MPI another; LAMMPS's serial MPI STUBS a third.
enum class MPIFamily { Unknown, MpichAbi, OpenMpi, Stubs };

// the family named by a vendor or library version text, e.g. "MPICH",
// "Open MPI v4.1.4, package: ...", "Intel(R) MPI Library 2021.6", "MPI STUBS";
// Unknown for anything else (no conclusion is drawn from it)
MPIFamily mpi_family(const std::string &text);
const char *mpi_family_name(MPIFamily family);

// empty when all known texts name the same family (unknown ones are passed
// over); otherwise the text of an error message that names what the plugin was
// compiled with and what the host uses.
//   plugin_build:    the MPI of the plugin's mpi.h, e.g. "Open MPI 4.1.4"
//   plugin_runtime:  MPI_Get_library_version() as the plugin's calls see it
//   host_build:      the MPI LAMMPS was compiled with (platform::mpi_vendor())
//   host_runtime:    the MPI library LAMMPS reports (platform::mpi_info())
// Runtime texts may be empty when not known.
std::string mpi_mismatch(const std::string &plugin_build, const std::string &plugin_runtime,
                         const std::string &host_build, const std::string &host_runtime);

}    // namespace SPHFailure

#endif
