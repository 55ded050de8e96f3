/* ----------------------------------------------------------------------
   SPH-FAILURE package for LAMMPS
   MPI ABI family check of the plugin against its host (sph_mpi_check.h)
------------------------------------------------------------------------- */

#include "sph_mpi_check.h"

namespace SPHFailure {

namespace {
bool contains(const std::string &text, const char *word)
{
  return text.find(word) != std::string::npos;
}

// the first line of a (possibly multi-line) library version text, runs of
// blanks as one ("MPICH Version:      4.3.0" aligns its columns)
std::string first_line(const std::string &text)
{
  std::string line;
  for (const char c : text.substr(0, text.find_first_of("\r\n"))) {
    const bool blank = c == ' ' || c == '\t';
    if (blank && (line.empty() || line.back() == ' ')) continue;
    line += blank ? ' ' : c;
  }
  if (!line.empty() && line.back() == ' ') line.pop_back();
  return line;
}
}    // namespace

MPIFamily mpi_family(const std::string &text)
{
  // STUBS first: its version text is "MPI STUBS for LAMMPS ..."
  if (contains(text, "MPI STUBS")) return MPIFamily::Stubs;
  if (contains(text, "Open MPI") || contains(text, "OpenMPI")) return MPIFamily::OpenMpi;
  // Cray's text reads "CRAY MPICH", MVAPICH's "MVAPICH2 Version"
  if (contains(text, "MPICH") || contains(text, "MVAPICH") || contains(text, "Intel(R) MPI") ||
      contains(text, "Intel MPI"))
    return MPIFamily::MpichAbi;
  return MPIFamily::Unknown;
}

const char *mpi_family_name(MPIFamily family)
{
  switch (family) {
    case MPIFamily::MpichAbi:
      return "MPICH family";
    case MPIFamily::OpenMpi:
      return "Open MPI";
    case MPIFamily::Stubs:
      return "LAMMPS MPI STUBS (no MPI)";
    default:
      return "unknown MPI";
  }
}

std::string mpi_mismatch(const std::string &plugin_build, const std::string &plugin_runtime,
                         const std::string &host_build, const std::string &host_runtime)
{
  const MPIFamily plugin = mpi_family(plugin_build);
  if (plugin == MPIFamily::Unknown) return "";
  const auto differs = [plugin](const std::string &text) {
    const MPIFamily other = mpi_family(text);
    return other != MPIFamily::Unknown && other != plugin;
  };
  if (!differs(host_build) && !differs(host_runtime) && !differs(plugin_runtime)) return "";

  std::string host = first_line(host_build);
  if (host.empty()) host = "an unknown MPI";
  const std::string lib = first_line(host_runtime);
  if (!lib.empty() && lib != host) host += " (MPI library: " + lib + ")";
  std::string msg = "The SPH-FAILURE plugin was compiled with " + first_line(plugin_build);
  const std::string family = mpi_family_name(plugin);
  if (plugin_build.find(family) == std::string::npos) msg += " (" + family + ")";
  msg += ", but this LAMMPS uses " + host;
  const std::string bound = first_line(plugin_runtime);
  if (!bound.empty() && bound != lib && differs(plugin_runtime))
    msg += ", and the plugin's MPI calls go to " + bound;
  msg += ". MPI handles differ between these implementations, so the plugin cannot run in this "
         "LAMMPS: rebuild it with the MPI compiler wrapper (mpicxx) of the MPI that LAMMPS was "
         "built with (README.md, 'LAMMPS built from source')";
  return msg;
}

}    // namespace SPHFailure
