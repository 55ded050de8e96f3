"""Helpers for the LAMMPS-level tests: run an input script with the installed
plugin on N MPI ranks and read back its thermo output (sphfailure.logs);
dumps are read with sphfailure.dumps."""

import os
import re
import subprocess
import sys
from dataclasses import dataclass, field

from sphfailure.logs import read_thermo

BIN = os.path.dirname(sys.executable)
LMP = os.path.join(BIN, "lmp")
MPIRUN = os.path.join(BIN, "mpirun")
DATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "data")
ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
POTENTIALS = os.path.join(ROOT, "potentials")


@dataclass
class Run:
    returncode: int
    output: str
    workdir: str
    thermo: list = field(default_factory=list)  # one dict of columns per run command

    def error_lines(self):
        return [l for l in self.output.splitlines() if l.startswith("ERROR")]

    def last(self, column, run=-1):
        return self.thermo[run][column][-1]


def run_lammps(script, workdir, nprocs=1, variables=None, check=True, timeout=900):
    """Write script to workdir/in.test and run it with lmp on nprocs MPI ranks."""
    os.makedirs(workdir, exist_ok=True)
    path = os.path.join(workdir, "in.test")
    with open(path, "w") as fh:
        fh.write(script)
    cmd = [LMP, "-in", "in.test", "-log", "log.lammps", "-nocite"]
    for k, v in (variables or {}).items():
        cmd += ["-var", str(k), str(v)]
    if nprocs > 1:
        cmd = [MPIRUN, "-np", str(nprocs)] + cmd
    env = dict(os.environ, OMP_NUM_THREADS="1")
    env.setdefault("LAMMPS_POTENTIALS", POTENTIALS)
    proc = subprocess.run(cmd, cwd=workdir, capture_output=True, text=True, env=env,
                          timeout=timeout)
    out = proc.stdout + proc.stderr
    log = os.path.join(workdir, "log.lammps")
    run = Run(proc.returncode, out, workdir, read_thermo(log) if os.path.exists(log) else [])
    if check and proc.returncode != 0:
        raise AssertionError(f"LAMMPS failed (rc={proc.returncode}):\n{out[-4000:]}")
    return run


def expect_error(script, workdir, pattern, nprocs=1):
    """Run a script that must stop with a LAMMPS ERROR matching pattern (regex)."""
    run = run_lammps(script, workdir, nprocs=nprocs, check=False)
    errors = run.error_lines()
    assert run.returncode != 0 or errors, f"expected an ERROR, run succeeded:\n{run.output[-2000:]}"
    assert errors, f"no ERROR line in output:\n{run.output[-3000:]}"
    assert any(re.search(pattern, e) for e in errors), (
        f"ERROR text {errors} does not match {pattern!r}")
    assert "Segmentation" not in run.output and "signal" not in run.output.lower()
    return errors[0]


# A damaging, fragmenting steel strip (2-D, 24 spacings long, stretched at
# 150 m/s and shaken across): every part of the SPH state becomes non-trivial
# within a few hundred steps.  Shared by the tests of restart files, data
# files and split runs.  (cracks none, growth fraction: with the package's
# defaults the strip fails too fast for plastic flow to remain at step 300;
# no per-atom state belongs to the crack model.)  STRIP_BOX + STRIP_ATOMS + strip_styles() is a run;
# the box alone is what read_data needs before the fixes.
STRIP_BOX = """
units si
dimension 2
boundary s s p
atom_style atomic
atom_modify map array
variable L equal 0.05
variable dx equal ${L}/24
region box block $(-0.5*v_L) $(0.5*v_L) 0 $(v_L/3) -0.5 0.5 units box
create_box 2 box
"""

STRIP_ATOMS = """
lattice sq ${dx} origin 0.5 0.5 0.0
create_atoms 1 box
mass * $(7900*v_dx*v_dx)
reset_atoms id sort yes
variable vx0 atom 150.0*x/(0.5*${L})
variable vy0 atom 20.0*sin(PI*y/(${L}/3))
velocity all set v_vx0 v_vy0 0 units box
"""

STRIP_MATFILE = os.path.join(POTENTIALS, "steinberg1996.sphmat")

_STRIP_STYLES = """
compute frag all sph/fragment/atom damaged_types 2
pair_style sph/solid kernel cubic tensile 0.3 4 separate frag 20 cracks none
pair_coeff * * {matfile} steel_304 steel_304
fix sph all sph/solid {h} cfl 0.25
fix 2d all enforce2d
fix flaws all sph/flaws seed 77
fix dmg all sph/damage flaws flaws convert 1 2 strain pseudoplastic growth fraction
neighbor $(0.5*v_dx) bin
compute st all sph/property/atom rho e h sxx syy szz sxy epsp epsp_rate damage p
"""


def strip_styles(h="h $(1.3*v_dx)", matfile=STRIP_MATFILE):
    """The strip's styles; h = "" after read_restart (the state has h)."""
    return _STRIP_STYLES.format(h=h, matfile=matfile)


# every per-atom quantity of the state, and a dump of it at full precision
STATE_COLUMNS = ("type x y vx vy c_st[1] c_st[2] c_st[3] c_st[4] c_st[5] c_st[6] c_st[7] "
                 "c_st[8] c_st[9] c_st[10] c_st[11] f_flaws[1] f_flaws[2] f_dmg[1] f_dmg[2] "
                 "f_dmg[3]")
STATE_DUMP = "write_dump all custom {name} id " + STATE_COLUMNS + " modify format float %.17g\n"
