/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS: unit tests of the MPI ABI family check
   that the plugin runs at load time (sph_mpi_check.h).  The texts are those
   the implementations print: MPI_Get_library_version() of MPICH 4.3,
   Open MPI 4.1 (Debian 12), Intel MPI, Cray MPICH, and LAMMPS's
   platform::mpi_vendor().
------------------------------------------------------------------------- */

#include "sph_mpi_check.h"

#include "gtest/gtest.h"

#include <string>

using namespace SPHFailure;

namespace {
const std::string kMpichLib = "MPICH Version:      4.3.0\nMPICH Release date: Mon Feb  3 09:09:47 "
                              "AM CST 2025\nMPICH ABI:          17:0:5\n";
const std::string kOpenMpiLib =
    "Open MPI v4.1.4, package: Debian OpenMPI, ident: 4.1.4, repo rev: v4.1.4, May 26, 2022";
const std::string kIntelLib = "Intel(R) MPI Library 2021.6 for Linux* OS\n";
const std::string kCrayLib = "MPI VERSION    : CRAY MPICH version 8.1.25.17 (ANL base 3.4a2)";
}    // namespace

TEST(MPICheck, Families)
{
  EXPECT_EQ(mpi_family("MPICH"), MPIFamily::MpichAbi);
  EXPECT_EQ(mpi_family("MPICH 4.3.0"), MPIFamily::MpichAbi);
  EXPECT_EQ(mpi_family(kMpichLib), MPIFamily::MpichAbi);
  EXPECT_EQ(mpi_family(kIntelLib), MPIFamily::MpichAbi);
  EXPECT_EQ(mpi_family("Intel MPI"), MPIFamily::MpichAbi);
  EXPECT_EQ(mpi_family(kCrayLib), MPIFamily::MpichAbi);
  EXPECT_EQ(mpi_family("MVAPICH2 Version      :\t2.3.7"), MPIFamily::MpichAbi);
  EXPECT_EQ(mpi_family("Open MPI"), MPIFamily::OpenMpi);
  EXPECT_EQ(mpi_family("Open MPI 4.1.4"), MPIFamily::OpenMpi);
  EXPECT_EQ(mpi_family(kOpenMpiLib), MPIFamily::OpenMpi);
  EXPECT_EQ(mpi_family("MPI STUBS"), MPIFamily::Stubs);
  EXPECT_EQ(mpi_family("MPI STUBS for LAMMPS version 3.1"), MPIFamily::Stubs);
  EXPECT_EQ(mpi_family("Unknown MPI implementation"), MPIFamily::Unknown);
  EXPECT_EQ(mpi_family(""), MPIFamily::Unknown);
}

// the wheel's case and a cluster's Open MPI build: nothing to report
TEST(MPICheck, SameMPIPasses)
{
  EXPECT_EQ(mpi_mismatch("MPICH 4.3.0", kMpichLib, "MPICH", kMpichLib), "");
  EXPECT_EQ(mpi_mismatch("Open MPI 4.1.4", kOpenMpiLib, "Open MPI", kOpenMpiLib), "");
  // other versions of one family share the ABI
  EXPECT_EQ(mpi_mismatch("Open MPI 4.1.4", "Open MPI v5.0.3", "Open MPI", "Open MPI v5.0.3"), "");
  // MPICH headers, an ABI-compatible derivative at run time
  EXPECT_EQ(mpi_mismatch("MPICH 4.1.2", kIntelLib, "MPICH", kIntelLib), "");
  EXPECT_EQ(mpi_mismatch("MPICH 3.4.1", kCrayLib, "MPICH", kCrayLib), "");
}

// Open MPI plugin in the MPICH wheel: an ERROR that names both
TEST(MPICheck, OpenMPIPluginInMPICHLammps)
{
  const std::string msg = mpi_mismatch("Open MPI 4.1.4", kMpichLib, "MPICH", kMpichLib);
  ASSERT_FALSE(msg.empty());
  EXPECT_NE(msg.find("compiled with Open MPI 4.1.4"), std::string::npos) << msg;
  EXPECT_NE(msg.find("this LAMMPS uses MPICH (MPI library: MPICH Version: 4.3.0)"),
            std::string::npos)
      << msg;
  EXPECT_NE(msg.find("mpicxx"), std::string::npos) << msg;
  // only the first line of a multi-line library text, blanks collapsed
  EXPECT_EQ(msg.find("Release date"), std::string::npos) << msg;
  EXPECT_EQ(msg.find("  "), std::string::npos) << msg;
}

// the other way round, and a plugin with MPI in a serial (STUBS) LAMMPS
TEST(MPICheck, MPICHPluginInOtherLammps)
{
  const std::string msg = mpi_mismatch("MPICH 4.3.0", kMpichLib, "Open MPI", kOpenMpiLib);
  ASSERT_FALSE(msg.empty());
  EXPECT_NE(msg.find("compiled with MPICH 4.3.0 (MPICH family)"), std::string::npos) << msg;
  EXPECT_NE(msg.find("this LAMMPS uses Open MPI (MPI library: Open MPI v4.1.4"), std::string::npos)
      << msg;
  EXPECT_NE(mpi_mismatch("MPICH 4.3.0", "", "MPI STUBS", "MPI STUBS for LAMMPS version 3.1"), "");
}

// each of the three other texts alone is enough to tell
TEST(MPICheck, AnyKnownTextDecides)
{
  // LAMMPS could not name its vendor, its library says Open MPI
  EXPECT_NE(mpi_mismatch("MPICH 4.3.0", "", "Unknown MPI implementation", kOpenMpiLib), "");
  // only the library the plugin's calls bind to is known
  const std::string msg = mpi_mismatch("Open MPI 4.1.4", kMpichLib, "", "");
  ASSERT_FALSE(msg.empty());
  EXPECT_NE(msg.find("the plugin's MPI calls go to MPICH Version: 4.3.0"), std::string::npos)
      << msg;
  // a plugin compiled with an MPI the check does not know: no conclusion
  EXPECT_EQ(mpi_mismatch("unknown MPI", kMpichLib, "MPICH", kMpichLib), "");
  EXPECT_EQ(mpi_mismatch("MPICH 4.3.0", "", "Unknown MPI implementation", ""), "");
}
