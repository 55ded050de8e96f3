"""The SPH state through every LAMMPS path that stores or splits a run.

* write_data / read_data: the per-atom state of fix sph/solid, sph/flaws and
  sph/damage goes into data-file sections of the fixes and comes back bit for
  bit; the run continued from the data file follows the original run (to
  round-off on 2 ranks).  What data files cannot hold is named by a WARNING.
* restart files carry a layout signature: a file whose per-atom layout is not
  this version's is refused with an ERROR; a changed hmax, a changed material
  block and a fix of the restart file that is not re-declared are named by
  WARNINGs.
* a run split into two run commands with the adaptive time step (cfl) gives
  the same trajectory as one run (to round-off).
* the tensile-rod example gives the same atom IDs, positions and fragments on
  1 and 2 MPI ranks with the default processor grid.

References: the state dumped with %.17g before the operation; the
uninterrupted run; the 1-rank run.
"""

import glob
import os
import re

import numpy as np
import pytest

from sphfailure.dumps import read_frame
from sphtest import (ROOT, STATE_COLUMNS, STATE_DUMP, STRIP_ATOMS, STRIP_BOX, STRIP_MATFILE,
                     run_lammps, strip_styles)

BOX, ATOMS, MATFILE = STRIP_BOX, STRIP_ATOMS, STRIP_MATFILE
COLUMNS, DUMP = STATE_COLUMNS, STATE_DUMP
THERMO = """
thermo_style custom step dt time ke
thermo_modify format float %.17g
thermo 50
"""


def styles(h="h $(1.3*v_dx)", matfile=MATFILE):
    return strip_styles(h=h, matfile=matfile) + THERMO


def state(path):
    frame = read_frame(str(path))[1]
    order = np.argsort(frame["id"])
    return {k: np.asarray(v)[order] for k, v in frame.items()}


def assert_nontrivial(a):
    assert a["c_st[10]"].max() > 0.0          # damage
    assert np.any(a["type"] == 2)             # converted atoms
    assert a["c_st[8]"].max() > 0.0           # plastic strain
    assert a["f_dmg[2]"].max() > 0.0          # strain history
    assert a["f_flaws[1]"].min() >= 1         # every atom has flaws


def assert_close(a, b, rel, what):
    assert np.array_equal(a["id"], b["id"]), what
    for col in COLUMNS.split():
        scale = np.abs(a[col]).max() or 1.0
        err = np.abs(a[col] - b[col]).max() / scale
        assert err <= rel, (what, col, err)


# ---------------------------------------------------------------- data files

READ_DATA = ("read_data state.data add append fix sph NULL sph fix flaws NULL flaws "
             "fix flaws NULL flaws_strains fix dmg NULL dmg\n")


@pytest.mark.parametrize("nprocs", [1, 2])
def test_data_file_round_trip(tmp_path, nprocs):
    first = BOX + ATOMS + styles() + "run 200\nwrite_data state.data\n" + \
        'print "DT $(dt:%.17g)"\n' + DUMP.format(name="before.dump") + "run 100\n" + \
        DUMP.format(name="ref.dump")
    run = run_lammps(first, str(tmp_path), nprocs=nprocs)
    dt = re.search(r"^DT (\S+)", run.output, re.M).group(1)
    # what data files cannot hold is named when the file is written
    assert re.search(r"WARNING: Fix sph/flaws flaws: .*global flaw distribution", run.output)
    assert re.search(r"WARNING: Fix sph/damage dmg: .*counts of converted and bred atoms", run.output)
    assert re.search(r"WARNING: Fix sph/solid sph: .*adaptive time step", run.output)
    # a fresh script: the box, the styles and fixes, then the data file with
    # the sections of the fixes
    second = BOX + styles(h="") + READ_DATA + f"timestep {dt}\nrun 0\n" + \
        DUMP.format(name="after.dump") + "run 100\n" + DUMP.format(name="cont.dump")
    run = run_lammps(second, str(tmp_path), nprocs=nprocs)
    assert re.search(r"WARNING: Fix sph/damage dmg: .*converted and bred atoms.*start from 0", run.output)
    before, after = state(tmp_path / "before.dump"), state(tmp_path / "after.dump")
    assert_nontrivial(before)
    assert_close(before, after, 0.0, "state after read_data")
    # the continued run follows the original one (round-off on 2 ranks)
    assert_close(state(tmp_path / "ref.dump"), state(tmp_path / "cont.dump"), 1e-12,
                 "continued run")


def test_data_file_section_of_another_layout_is_refused(tmp_path):
    run_lammps(BOX + ATOMS + styles() + "run 20\nwrite_data state.data\n", str(tmp_path))
    text = open(tmp_path / "state.data").read()
    # a field this version does not know (a data file of another version)
    text = re.sub(r"^(\d+) eps_p_rate ", r"\1 eps_p_dot ", text, count=1, flags=re.M)
    open(tmp_path / "state.data", "w").write(text)
    second = BOX + styles(h="") + READ_DATA + "run 0\n"
    run = run_lammps(second, str(tmp_path), check=False)
    assert any("unknown field 'eps_p_dot'" in e for e in run.error_lines()), run.output[-2000:]


# ------------------------------------------------------------- restart files

def write_restart(tmp_path, nprocs=1):
    run_lammps(BOX + ATOMS + styles() + "run 100\nwrite_restart state.restart\n", str(tmp_path),
               nprocs=nprocs)


CONTINUE = "read_restart state.restart\nvariable dx equal 0.05/24\n"


def test_restart_of_another_layout_is_refused(tmp_path):
    write_restart(tmp_path)
    raw = open(tmp_path / "state.restart", "rb").read()
    # the signature names every per-atom field with its size: one field of
    # another size is another layout
    assert raw.count(b" stress:6 ") == 1
    open(tmp_path / "state.restart", "wb").write(raw.replace(b" stress:6 ", b" stress:5 "))
    run = run_lammps(CONTINUE + styles(h="") + "run 0\n", str(tmp_path), check=False)
    assert run.returncode != 0
    assert any(re.search(r"Fix sph/solid sph: the restart file's per-atom layout .*stress:5.* "
                         r"differs from this version's .*stress:6", e)
               for e in run.error_lines()), run.output[-2000:]


def test_restart_warns_about_overridden_hmax_and_changed_material(tmp_path):
    write_restart(tmp_path)
    changed = tmp_path / "changed.sphmat"
    text = open(MATFILE).read()
    block = re.search(r"material steel_304\n.*?\nend\n", text, re.S).group(0)
    text = text.replace(block, block.replace("G0             77.0e9", "G0             70.0e9"))
    changed.write_text(text)
    run = run_lammps(CONTINUE + styles(h="hmax 1.5", matfile=str(changed)) + "run 0\n",
                     str(tmp_path))
    assert re.search(r"WARNING: Fix sph/solid sph: keyword hmax 1.5 differs from the restart "
                     r"file's 1", run.output)
    assert re.search(r"WARNING: Fix sph/solid sph: the material block of steel_304 \(type 1\) "
                     r"differs", run.output)
    # the same file and settings: no warning
    run = run_lammps(CONTINUE + styles(h="") + "run 0\n", str(tmp_path))
    assert "differs" not in run.output


RENAMED = CONTINUE + """
compute frag all sph/fragment/atom damaged_types 2
pair_style sph/solid kernel cubic tensile 0.3 4 separate frag 20
pair_coeff * * {matfile} steel_304 steel_304
fix sph all sph/solid cfl 0.25
fix 2d all enforce2d
fix flaws2 all sph/flaws seed 77
fix dmg all sph/damage flaws flaws2 convert 1 2 strain pseudoplastic
neighbor $(0.5*v_dx) bin
run 50
write_dump all custom after.dump id {columns}
""".replace("{matfile}", MATFILE)


@pytest.mark.parametrize("nprocs", [1, 2])
@pytest.mark.parametrize("columns", ["f_flaws[1]", "f_flaws[*]"])
def test_renamed_fix_after_restart(tmp_path, nprocs, columns):
    write_restart(tmp_path, nprocs=nprocs)
    run = run_lammps(RENAMED.replace("{columns}", columns), str(tmp_path), nprocs=nprocs,
                     check=False)
    # the dropped flaws are named, and the dump that names the old fix stops
    # with an ERROR, not a signal
    assert re.search(r"WARNING: Fix sph/flaws with ID 'flaws' of the restart file is not "
                     r"re-declared .*the flaws of every atom", run.output), run.output[-3000:]
    assert run.returncode == 1, run.output[-3000:]
    assert any("flaws" in e for e in run.error_lines()), run.output[-3000:]


# ---------------------------------------------------------------- split runs

@pytest.mark.parametrize("nprocs", [1, 2])
def test_split_runs_with_adaptive_step_continue_exactly(tmp_path, nprocs):
    base = BOX + ATOMS + styles()
    one = run_lammps(base + "run 100\n" + DUMP.format(name="one.dump"), str(tmp_path / "one"),
                     nprocs=nprocs)
    two = run_lammps(base + "run 50\nrun 50\n" + DUMP.format(name="two.dump"),
                     str(tmp_path / "two"), nprocs=nprocs)
    a, b = state(tmp_path / "one" / "one.dump"), state(tmp_path / "two" / "two.dump")
    assert_nontrivial(a)
    assert_close(a, b, 1e-12, "split run")
    dt_one, dt_two = one.thermo[0]["Dt"][-1], two.thermo[1]["Dt"][-1]
    assert dt_one != one.thermo[0]["Dt"][0]    # the step did adapt
    assert abs(dt_one - dt_two) <= 1e-12 * dt_one


# ------------------------------------------------- decomposition independence

def test_example_inputs_number_atoms_independently_of_the_ranks():
    for path in glob.glob(os.path.join(ROOT, "examples", "*", "in.*")):
        lines = [l.split("#")[0].strip() for l in open(path)]
        creates = [i for i, l in enumerate(lines) if re.search(r"\bcreate_atoms\b", l)]
        if not creates:
            continue    # read_data: the IDs of the data file
        resets = [i for i, l in enumerate(lines) if re.match(r"reset_atoms\s+id\s+sort\s+yes", l)]
        assert resets and resets[-1] > creates[-1], path


def test_tensile_rod_same_on_one_and_two_ranks(tmp_path):
    script = open(os.path.join(ROOT, "examples", "tensile_rod", "in.tensile_rod")).read() + \
        "write_dump all custom exact.dump id type x y vx vy c_frag modify format float %.17g\n"
    frames = {}
    for n in (1, 2):
        run_lammps(script, str(tmp_path / f"np{n}"), nprocs=n,
                   variables={"nx": 60, "v0": 100.0, "tend": 25e-6, "out": "rod"})
        frames[n] = state(tmp_path / f"np{n}" / "exact.dump")
    a, b = frames[1], frames[2]
    assert np.array_equal(a["id"], b["id"])
    assert np.array_equal(a["type"], b["type"])
    for col in ("x", "y", "vx", "vy"):
        scale = np.abs(a[col]).max()
        assert np.abs(a[col] - b[col]).max() <= 1e-12 * scale, col
    # the same fragments, atom by atom
    assert np.array_equal(a["c_frag"], b["c_frag"])
    assert len(np.unique(a["c_frag"][a["c_frag"] > 0])) >= 5
