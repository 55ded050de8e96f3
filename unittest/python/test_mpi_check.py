"""The plugin's load-time MPI check: a plugin compiled with another MPI than
the LAMMPS that loads it stops at `plugin load` with an ERROR naming both,
instead of an MPI abort ("Invalid communicator") in its first MPI call.  The
check itself is unit-tested in unittest/cpp/test_mpi_check.cpp; here: the
wheel's MPICH build loads cleanly, and the Open MPI build that
scripts/check-openmpi-build.sh compiles (build/openmpi) is refused."""

import os
import re
import subprocess
import sys

import pytest

import sphfailure
from sphtest import MPIRUN, ROOT, run_lammps

OPENMPI_PLUGIN = os.environ.get("SPHFAILURE_OPENMPI_PLUGIN",
                                os.path.join(ROOT, "build", "openmpi", "sphfailureplugin.so"))


@pytest.mark.parametrize("nprocs", [1, 2])
def test_mpich_plugin_loads_in_the_mpich_wheel(tmp_path, nprocs):
    plugin = os.path.join(sphfailure.plugin_dir(), "sphfailureplugin.so")
    assert os.path.exists(plugin)
    run = run_lammps(f"plugin load {plugin}\nplugin list\n", str(tmp_path), nprocs=nprocs)
    assert not run.error_lines(), run.output
    assert "pair style plugin sph/solid" in run.output
    assert "Open MPI" not in run.output and "MPI handles differ" not in run.output


def run_plain_lammps(script, workdir, nprocs):
    """The wheel's lmp binary itself, without the automatic loading of the
    installed plugin (the lmp wrapper's LAMMPS_PLUGIN_PATH): the plugin under
    test is then the only SPH-FAILURE build in the process, as on a cluster."""
    import lammps

    binary = os.path.join(os.path.dirname(lammps.__file__), "lmp")
    libdir = os.path.join(sys.prefix, "lib")    # the mpich wheel's libmpi.so.12
    env = {k: v for k, v in os.environ.items() if k != "LAMMPS_PLUGIN_PATH"}
    env["LD_LIBRARY_PATH"] = ":".join(p for p in (libdir, env.get("LD_LIBRARY_PATH")) if p)
    env["OMP_NUM_THREADS"] = "1"
    os.makedirs(workdir, exist_ok=True)
    with open(os.path.join(workdir, "in.test"), "w") as fh:
        fh.write(script)
    cmd = [binary, "-in", "in.test", "-log", "none", "-nocite"]
    if nprocs > 1:
        cmd = [MPIRUN, "-np", str(nprocs)] + cmd
    proc = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, env=env, timeout=300)
    return proc.returncode, proc.stdout + proc.stderr


@pytest.mark.parametrize("nprocs", [1, 2])
def test_openmpi_plugin_is_refused_by_the_mpich_wheel(tmp_path, nprocs):
    if not os.path.exists(OPENMPI_PLUGIN):
        if "SPHFAILURE_OPENMPI_PLUGIN" in os.environ:
            pytest.fail(f"SPHFAILURE_OPENMPI_PLUGIN={OPENMPI_PLUGIN} does not exist")
        pytest.skip("no Open MPI build of the plugin (scripts/check-openmpi-build.sh)")
    rc, out = run_plain_lammps(f"plugin load {OPENMPI_PLUGIN}\nplugin list\n", str(tmp_path),
                               nprocs)
    errors = [line for line in out.splitlines() if line.startswith("ERROR")]
    assert rc != 0 and errors, out
    assert re.search(r"SPH-FAILURE plugin was compiled with Open MPI \d+\.\d+\.\d+, but this "
                     r"LAMMPS uses MPICH \(MPI library: MPICH Version: \d", errors[0]), out
    assert "mpicxx" in errors[0]
    # stopped before any MPI call of its own and before registering a style
    assert "Invalid communicator" not in out and "Abort(" not in out, out
    assert "pair style plugin sph/solid" not in out


def test_the_same_binary_loads_the_mpich_plugin(tmp_path):
    """The counterpart of the test above on the same path: the wheel's build of
    the plugin passes the check there."""
    plugin = os.path.join(sphfailure.plugin_dir(), "sphfailureplugin.so")
    rc, out = run_plain_lammps(f"plugin load {plugin}\nplugin list\n", str(tmp_path), 2)
    assert rc == 0, out
    assert "pair style plugin sph/solid" in out and "ERROR" not in out
