"""The restart layout of the SPH-FAILURE fixes.

A restart file written in the middle of a failing run and read back must give
back every per-atom quantity bit for bit: the integrated state of fix sph/solid
(rho, e, h, S, eps_p and its rate, D), the flaws of fix sph/flaws and the strain
history of fix sph/damage, whatever the number of MPI ranks that wrote or read
the file.  Reference: the state dumped just before write_restart; after
read_restart and ``run 0`` (a setup without a step, which integrates nothing)
every column must be identical.
"""

import numpy as np
import pytest

from sphfailure.dumps import read_frame
from sphtest import STATE_COLUMNS, STATE_DUMP, STRIP_ATOMS, STRIP_BOX, run_lammps, strip_styles

SETUP = STRIP_BOX + STRIP_ATOMS
COLUMNS, DUMP = STATE_COLUMNS, STATE_DUMP


def styles(h):
    return strip_styles(h=h) + "thermo 100\n"


def _state(path):
    return read_frame(str(path))[1]


@pytest.mark.parametrize("write_np,read_np", [(1, 1), (2, 1), (1, 2)])
def test_restart_gives_back_every_field(tmp_path, write_np, read_np):
    first = SETUP + styles(h="h $(1.3*v_dx)") + "run 300\n" + \
        DUMP.format(name="before.dump") + "write_restart state.restart\n"
    run_lammps(first, str(tmp_path), nprocs=write_np)
    second = "read_restart state.restart\nvariable dx equal 0.05/24\n" + styles(h="") + \
        "run 0\n" + \
        DUMP.format(name="after.dump")
    run_lammps(second, str(tmp_path), nprocs=read_np)
    a, b = _state(tmp_path / "before.dump"), _state(tmp_path / "after.dump")
    assert np.array_equal(a["id"], b["id"])
    # the run got far enough that every part of the state is non-trivial
    assert a["c_st[10]"].max() > 0.0          # damage
    assert np.any(a["type"] == 2)             # converted atoms
    assert a["c_st[8]"].max() > 0.0           # plastic strain
    assert a["c_st[9]"].max() > 0.0           # and its rate
    assert np.abs(a["c_st[4]"]).max() > 0.0   # deviatoric stress
    assert a["f_dmg[2]"].max() > 0.0          # strain history
    for col in COLUMNS.split():
        assert np.array_equal(a[col], b[col]), col
