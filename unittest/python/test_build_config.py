"""CMake configuration against other LAMMPS builds: the LAMMPS version is read
from the headers it is given (a source tree's version.h, or the package files a
LAMMPS install or the wheel puts beside include/lammps) and configuring stops
with a clear message below the oldest supported version, 24 Mar 2022 (before
that the code fails with ~100 compiler errors).  The header directories here
are fakes: only the version files matter, nothing is compiled."""

import os
import re
import shutil
import subprocess
import sys

import pytest

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
CMAKE = shutil.which("cmake")
pytestmark = pytest.mark.skipif(CMAKE is None, reason="needs cmake")
TOO_OLD = re.compile(r"LAMMPS (\d+ \w{3} \d{4}) \([^)]*\) is too old for SPH-FAILURE: "
                     r"it needs LAMMPS 24 Mar 2022 or newer")


@pytest.fixture(scope="module")
def build_dir(tmp_path_factory):
    """One build directory for all: CMake then detects the compiler only once."""
    return tmp_path_factory.mktemp("cmake_build")


def configure(build_dir, header_dir, version_string=""):
    """Configure against header_dir; the output with CMake's line wrapping undone."""
    # SPHFAILURE_MPI_ROOT: the MPI include prefix; any directory stops CMake from
    # looking for a system MPI, which this configuration does not need
    mpi = build_dir / "mpi"
    mpi.mkdir(exist_ok=True)
    cmd = [CMAKE, "-S", ROOT, "-B", str(build_dir / "build"), f"-DLAMMPS_HEADER_DIR={header_dir}",
           f"-DLAMMPS_VERSION_STRING={version_string}", f"-DSPHFAILURE_MPI_ROOT={mpi}",
           f"-DPython3_EXECUTABLE={sys.executable}"]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=300)
    return proc.returncode, " ".join((proc.stdout + proc.stderr).split())


def source_tree(tmp_path, version):
    """A LAMMPS src/ directory: pair.h and version.h."""
    src = tmp_path / "lammps" / "src"
    src.mkdir(parents=True)
    (src / "pair.h").write_text("// fake\n")
    (src / "version.h").write_text(f'#define LAMMPS_VERSION "{version}"\n')
    return src


def install_tree(tmp_path, config_version=None, pc_version=None, libdir="lib"):
    """A LAMMPS install: include/lammps/pair.h, lib/cmake/LAMMPS, lib/pkgconfig."""
    inc = tmp_path / "prefix" / "include" / "lammps"
    inc.mkdir(parents=True)
    (inc / "pair.h").write_text("// fake\n")
    lib = tmp_path / "prefix" / libdir
    if config_version:
        (lib / "cmake" / "LAMMPS").mkdir(parents=True)
        (lib / "cmake" / "LAMMPS" / "LAMMPSConfigVersion.cmake").write_text(
            f'set(PACKAGE_VERSION "{config_version}")\n')
    if pc_version:
        (lib / "pkgconfig").mkdir(parents=True)
        (lib / "pkgconfig" / "liblammps.pc").write_text(
            f"Name: liblammps\nVersion: {pc_version}\nLibs: -llammps\n")
    return inc


@pytest.mark.parametrize("version", ["29 Sep 2021", "17 Feb 2022"])
def test_old_source_tree_stops_with_the_minimum(tmp_path, build_dir, version):
    rc, out = configure(build_dir, source_tree(tmp_path, version))
    assert rc != 0, out
    m = TOO_OLD.search(out)
    assert m, out
    assert m.group(1) == version


def test_supported_source_tree_configures(tmp_path, build_dir):
    # the oldest supported release itself
    rc, out = configure(build_dir, source_tree(tmp_path, "24 Mar 2022"))
    assert rc == 0, out
    assert "LAMMPS version: 24 Mar 2022 (" in out
    assert not TOO_OLD.search(out)


def test_install_tree_version_from_cmake_package_file(tmp_path, build_dir):
    # 29 Sep 2021, update 3, as LAMMPSConfigVersion.cmake writes it
    rc, out = configure(build_dir, install_tree(tmp_path, config_version="2021.9.29.3"))
    assert rc != 0, out
    m = TOO_OLD.search(out)
    assert m and m.group(1) == "29 Sep 2021", out


def test_install_tree_version_from_pkgconfig(tmp_path, build_dir):
    inc = install_tree(tmp_path, pc_version="2023.8.2.3", libdir="lib64")
    rc, out = configure(build_dir, inc)
    assert rc == 0, out
    assert "LAMMPS version: 2 Aug 2023 (" in out and "liblammps.pc" in out


def test_no_version_anywhere_asks_for_it(tmp_path, build_dir):
    inc = install_tree(tmp_path)
    rc, out = configure(build_dir, inc)
    assert rc != 0, out
    assert "Cannot tell the LAMMPS version" in out and "LAMMPS_VERSION_STRING" in out
    rc, out = configure(build_dir, inc, "9 Oct 2021")
    assert rc != 0 and TOO_OLD.search(out), out
    rc, out = configure(build_dir, inc, "22 Jul 2025")
    assert rc == 0, out
    assert "LAMMPS version: 22 Jul 2025 (-DLAMMPS_VERSION_STRING)" in out


def test_headers_override_a_wrong_version_string(tmp_path, build_dir):
    # the version of the headers decides, not a string given by hand
    rc, out = configure(build_dir, source_tree(tmp_path, "29 Sep 2021"), "22 Jul 2025")
    assert rc != 0 and TOO_OLD.search(out), out


def test_wheel_headers_give_the_wheel_version(build_dir):
    import lammps

    inc = os.path.join(os.path.dirname(lammps.__file__), "include", "lammps")
    rc, out = configure(build_dir, inc)
    assert rc == 0, out
    # the wheel's numeric version, 20250722, as LAMMPS_VERSION writes it
    v = str(lammps.__version__)
    months = "Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec".split()
    expected = f"{int(v[6:8])} {months[int(v[4:6]) - 1]} {v[0:4]}"
    assert f"LAMMPS version: {expected} (" in out, out
