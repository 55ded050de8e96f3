"""OpenMP threads: pair sph/solid/omp (package omp N, suffix omp or -sf omp)
and fix sph/solid, which threads its per-atom loops under package omp,
against the serial runs.

The threaded pair loops add in another order (each thread to its own copy of
the per-atom sums, added after the loop), so the results agree with the
serial ones to round-off, not bit for bit; the fix's per-atom loops are
identical.  Checked on the damaging, fragmenting strip of the state tests
(standard formulation with tensile, separate, flaws, damage and conversion),
on formulation crk in 2-D and 3-D, on a fluid, on 2 MPI ranks x 2 threads,
and across a restart written by a threaded run and read by a serial one.
"""

import os
import re

import numpy as np
import pytest

from sphfailure.dumps import read_frame
from sphtest import (POTENTIALS, STATE_DUMP, STRIP_ATOMS, STRIP_BOX, expect_error, run_lammps,
                     strip_styles)

OMP = "package omp 2\nsuffix omp\n"
TOL = 1e-9    # relative to the largest magnitude of each column


def state(path):
    frame = read_frame(str(path))[1]
    order = np.argsort(frame["id"])
    return {k: np.asarray(v)[order].astype(float) for k, v in frame.items()}


def assert_round_off(a, b, what):
    assert np.array_equal(a["id"], b["id"]), what
    assert np.array_equal(a["type"], b["type"]), what
    for col in a:
        scale = np.max(np.abs(a[col])) or 1.0
        err = np.max(np.abs(a[col] - b[col])) / scale
        assert err < TOL, f"{what}: column {col} differs by {err:.3g} of its largest value"


def threads_used(run):
    m = re.findall(r"with \d+ MPI tasks x (\d+) OpenMP threads", run.output)
    return int(m[-1]) if m else 1


def strip_script(omp, steps=300, extra=""):
    return ((OMP if omp else "") + STRIP_BOX + STRIP_ATOMS + strip_styles() + f"""
timestep 2e-8
run {steps}
""" + extra + STATE_DUMP.format(name="state.dump"))


def test_threaded_chain_matches_serial(tmp_path):
    serial = run_lammps(strip_script(False), str(tmp_path / "serial"))
    threaded = run_lammps(strip_script(True), str(tmp_path / "omp"))
    assert threads_used(serial) == 1 and threads_used(threaded) == 2
    assert "pair sph/solid/omp" in threaded.output
    assert "fix sph/solid sph: per-atom loops on 2 OpenMP threads" in threaded.output
    a, b = state(tmp_path / "serial" / "state.dump"), state(tmp_path / "omp" / "state.dump")
    # the run is not trivial: damage, conversion, plastic flow
    assert a["c_st[10]"].max() > 0.0 and np.any(a["type"] == 2) and a["c_st[8]"].max() > 0.0
    assert_round_off(a, b, "strip, 2 threads")


def test_threaded_chain_on_two_ranks(tmp_path):
    serial = run_lammps(strip_script(False), str(tmp_path / "serial"))
    hybrid = run_lammps(strip_script(True), str(tmp_path / "hybrid"), nprocs=2)
    assert threads_used(hybrid) == 2 and "with 2 MPI tasks" in hybrid.output
    assert_round_off(state(tmp_path / "serial" / "state.dump"),
                     state(tmp_path / "hybrid" / "state.dump"), "strip, 2 ranks x 2 threads")
    del serial


BLOCK = """
units si
dimension {dim}
boundary sm sm {zb}
atom_style atomic
atom_modify map array
variable dx equal 0.002
lattice {lat} ${{dx}} origin 0.5 0.5 {oz}
region box block -6 6 -4 4 {zr} units lattice
create_box 1 box
create_atoms 1 box
mass 1 $(7850*v_dx^{dim})
reset_atoms id sort yes
variable vx atom 300*x/0.012
variable vy atom -100*y/0.008
velocity all set v_vx v_vy 0 units box
pair_style sph/solid kernel cubic formulation {form}
pair_coeff * * {matfile} {mat}
fix sph all sph/solid h $(1.3*v_dx)
{fix2d}
neighbor $(0.5*v_dx) bin
timestep 5e-8
compute st all sph/property/atom rho e h p {stress}
run 150
write_dump all custom state.dump id type x y z vx vy vz {cols} modify format float %.17g
"""


@pytest.mark.parametrize("dim,form,material", [(2, "crk", "steel_304"), (3, "crk", "steel_304"),
                                               (2, "standard", "water")])
def test_threaded_formulations_match_serial(tmp_path, dim, form, material):
    matfile = os.path.join(POTENTIALS, "steinberg1996.sphmat")
    stress, cols = "sxx sxy", "c_st[1] c_st[2] c_st[3] c_st[4] c_st[5] c_st[6]"
    if material == "water":
        matfile = str(tmp_path / "water.sphmat")
        with open(matfile, "w") as fh:
            fh.write("units si\nmaterial water\n  eos linear\n  rho0 7850\n  K 1.6e11\n"
                     "  strength none\nend\n")
        stress, cols = "", "c_st[1] c_st[2] c_st[3] c_st[4]"
    script = BLOCK.format(dim=dim, zb="sm" if dim == 3 else "p", lat="sq" if dim == 2 else "sc",
                          oz="0.0" if dim == 2 else "0.5", zr="-3 3" if dim == 3 else "-0.5 0.5",
                          form=form, matfile=matfile, mat=material, stress=stress, cols=cols,
                          fix2d="fix 2d all enforce2d" if dim == 2 else "")
    run_lammps(script, str(tmp_path / "serial"))
    threaded = run_lammps(OMP + script, str(tmp_path / "omp"))
    assert threads_used(threaded) == 2
    a, b = state(tmp_path / "serial" / "state.dump"), state(tmp_path / "omp" / "state.dump")
    assert np.max(np.abs(a["vx"])) > 100.0
    assert_round_off(a, b, f"{dim}-D {form} {material}, 2 threads")


def test_restart_of_a_threaded_run_continues_serially(tmp_path):
    # a threaded run writes the restart; a serial run reads it: the fix's
    # state is taken up (no "unused" state) and continues as a serial one
    first = strip_script(True, steps=150, extra="write_restart r.restart\n")
    run_lammps(first, str(tmp_path / "omp"))
    serial_first = strip_script(False, steps=150, extra="write_restart r.restart\n")
    run_lammps(serial_first, str(tmp_path / "serial"))
    cont = ("read_restart r.restart\nvariable dx equal 0.05/24\n" + strip_styles(h="") +
            "timestep 2e-8\nrun 150\n" +
            STATE_DUMP.format(name="cont.dump"))
    a = run_lammps(cont, str(tmp_path / "serial"))
    b = run_lammps(cont, str(tmp_path / "omp"))
    for r in (a, b):
        assert "Unused restart file peratom fix info" not in r.output
    assert_round_off(state(tmp_path / "serial" / "cont.dump"),
                     state(tmp_path / "omp" / "cont.dump"), "restart of a threaded run")


@pytest.mark.parametrize("style,pattern", [
    ("pair_style sph/solid/omp kernel cubic\npair_coeff * * {m} steel_304\n"
     "fix sph all sph/solid h 0.0013\nrun 0",
     r"Pair style sph/solid/omp needs the OPENMP package's 'package omp N'"),
])
def test_omp_styles_need_package_omp(tmp_path, style, pattern):
    script = """
units si
dimension 2
boundary s s p
atom_style atomic
atom_modify map array
lattice sq 0.001 origin 0.5 0.5 0.0
region box block 0 10 0 5 -0.5 0.5
create_box 1 box
create_atoms 1 box
mass 1 $(7900*0.001*0.001)
fix 2d all enforce2d
""" + style.format(m=os.path.join(POTENTIALS, "steinberg1996.sphmat")) + "\n"
    expect_error(script, str(tmp_path), pattern)
