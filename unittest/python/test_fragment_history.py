"""Fragments only split: two bodies that pair sph/solid keeps apart never weld.

The settings are those of examples/tensile_rod/in.tensile_rod (cubic kernel,
formulation standard, tensile 0.3 4, separate frag 50, compute
sph/fragment/atom with its default link of one kernel support, h = 1.3 dx,
Steinberg-Guinan steel 304, Weibull flaws and Grady-Kipp damage).  Two steel
blocks start 2.9 dx apart, just beyond the link distance 2 h = 2.6 dx, and
approach at +-10 m/s.  They must stay two fragments through approach, contact
and rebound, bounce apart (contact transmits compression only), and do so on
1 and 2 ranks, across a restart and across a data file written while they
touch.  With history no the same run shows what the history prevents: the
blocks become one fragment before they touch, and then weld.
"""

import os

import numpy as np
import pytest

from sphtest import POTENTIALS, ROOT, run_lammps

V0 = 10.0
DX = 1.0e-3

BOX = """
units si
dimension 2
boundary s s p
atom_style atomic
atom_modify map array
variable dx equal {dx}
region box block -0.03 0.03 0 0.01 -0.5 0.5 units box
create_box 2 box
""".format(dx=DX)

# the blocks by position: they meet, and stay on their sides of, the
# midpoint of their facing rows at x = 0.95 dx
GROUPS = """
variable xl atom x<0.95*${dx}
group leftg variable xl
variable xr atom x>0.95*${dx}
group rightg variable xr
"""

ATOMS = """
lattice sq ${dx} origin 0.5 0.5 0.0
region left block -0.02 0 EDGE EDGE EDGE EDGE units box
region right block 0 0.02 EDGE EDGE EDGE EDGE units box
create_atoms 1 region left
create_atoms 1 region right
mass * $(7900*v_dx*v_dx)
reset_atoms id sort yes
# gap 2.9 dx: just beyond the link distance 2 h = 2.6 dx
group right region right
displace_atoms right move $(1.9*v_dx) 0 0 units box
""" + GROUPS + """velocity leftg set {v0} 0 0 units box
velocity rightg set -{v0} 0 0 units box
""".format(v0=V0)

STYLES = """
compute frag all sph/fragment/atom damaged_types 2 {history}
pair_style sph/solid kernel cubic formulation standard tensile 0.3 4 separate frag 50
pair_coeff * * {pot}/steinberg1996.sphmat steel_304 steel_304
fix sph all sph/solid {h} cfl 0.25
fix 2d all enforce2d
fix flaws all sph/flaws seed 4242
fix dmg all sph/damage flaws flaws convert 1 2 strain pseudoplastic
neighbor $(0.5*v_dx) bin
compute frags all sph/fragments frag
variable vl equal vcm(leftg,x)
variable gap equal bound(rightg,xmin)-bound(leftg,xmax)
variable tus equal time*1e6
thermo_style custom step v_tus c_frags v_vl v_gap
thermo_modify format float %.12g
thermo 50
"""

# the blocks meet through the kernel (node gap below 2 dx) from about 45 to 70 us
T_CONTACT_US = 55.0
T_END_US = 160.0


def styles(history="", h="h $(1.3*v_dx)"):
    return STYLES.format(history=history, pot=POTENTIALS, h=h)


def run_until(t_us):
    return ("fix stop all halt 10 v_tus > {t} error continue\nrun 100000\nunfix stop\n"
            .format(t=t_us))


FINAL = "write_dump all custom final.dump id c_frag x y modify sort id format float %.17g\n"


def load_final(workdir):
    rows = np.loadtxt(f"{workdir}/final.dump", skiprows=9)
    return rows[np.argsort(rows[:, 0])]


def check_bounce(thermo):
    """two fragments throughout; the blocks met and came apart again"""
    frags = np.concatenate([np.asarray(t["c_frags"]) for t in thermo])
    gap = np.concatenate([np.asarray(t["v_gap"]) for t in thermo])
    vl = np.concatenate([np.asarray(t["v_vl"]) for t in thermo])
    assert frags.min() == 2 and frags.max() == 2, f"fragment counts {sorted(set(frags))}"
    assert gap.min() < 2.0 * DX, f"the blocks never met (closest gap {gap.min() / DX:.2f} dx)"
    assert gap[-1] > gap.min() + 0.5 * DX, "the gap did not open again"
    # a partly plastic bounce (the contact stress, rho c v, exceeds the yield stress)
    assert vl[-1] < -0.3 * V0, f"no rebound: left block at {vl[-1]:.2f} m/s"


@pytest.mark.parametrize("nprocs", [1, 2])
def test_blocks_stay_two_fragments_and_bounce(tmp_path, nprocs):
    run = run_lammps(BOX + ATOMS + styles() + run_until(T_END_US) + FINAL,
                     str(tmp_path / f"np{nprocs}"), nprocs=nprocs)
    check_bounce(run.thermo)
    final = load_final(tmp_path / f"np{nprocs}")
    # the impact (rho c v above the yield stress) and its release waves fail a few
    # nodes at their weakest flaws (fragment ID 0); the rest of each block is one
    # fragment, named by the smallest atom ID it had when it was identified
    intact = final[:, 1] > 0
    assert set(final[intact, 1]) == {1, final[intact, 1].max()}
    assert (~intact).sum() < 0.05 * len(final)
    left = final[:, 2] < final[:, 2].mean()
    assert final[left & intact, 1].min() == final[left & intact, 1].max() == final[left, 0].min()
    assert final[~left & intact, 1].min() == final[~left & intact, 1].max() == final[~left, 0].min()


def test_one_and_two_ranks_agree(tmp_path):
    finals = []
    for n in (1, 2):
        run_lammps(BOX + ATOMS + styles() + run_until(T_END_US) + FINAL,
                   str(tmp_path / f"np{n}"), nprocs=n)
        finals.append(load_final(tmp_path / f"np{n}"))
    assert np.array_equal(finals[0][:, :2], finals[1][:, :2])
    assert np.max(np.abs(finals[0][:, 2:] - finals[1][:, 2:])) < 1e-9


def test_without_history_the_blocks_weld(tmp_path):
    """the test above can fail: without the memory the refresh joins the blocks"""
    run = run_lammps(BOX + ATOMS + styles(history="history no") + run_until(T_END_US),
                     str(tmp_path))
    th = run.thermo[0]
    frags = np.asarray(th["c_frags"])
    gap = np.asarray(th["v_gap"])
    assert frags[0] == 2 and frags[-1] == 1
    # joined as soon as they came within the link distance, before they touched
    first_one = np.argmax(frags == 1)
    assert gap[first_one] > 1.2 * DX
    # and welded: the weld holds the left block back (a bounce, check_bounce,
    # sends it back faster than 0.3 V0)
    assert th["v_vl"][-1] > -0.3 * V0


@pytest.mark.parametrize("via", ["restart", "data"])
def test_fragments_remembered_across_restart_and_data_file(tmp_path, via):
    """stopped while the blocks touch, within the link distance: without the
    stored fragment IDs the set-up of the next run would join them"""
    save = {"restart": "write_restart touch.restart\n", "data": "write_data touch.data\n"}[via]
    first = run_lammps(BOX + ATOMS + styles() + run_until(T_CONTACT_US + 2.0) + save,
                       str(tmp_path))
    gap = first.thermo[-1]["v_gap"][-1]
    assert gap < 2.0 * DX and 2 * gap > DX, f"gap {gap / DX:.2f} dx at the save: not within the link distance"
    if via == "restart":
        head = f"read_restart touch.restart\nvariable dx equal {DX}\n" + GROUPS + styles(h="")
    else:
        # the styles first, then the data file with the sections of the fixes
        head = BOX + styles(h="") + ("read_data touch.data add append fix sph NULL sph "
                                     "fix flaws NULL flaws fix flaws NULL flaws_strains "
                                     "fix dmg NULL dmg\n") + GROUPS
    second = run_lammps(head + run_until(T_END_US), str(tmp_path))
    check_bounce(first.thermo + second.thermo)


# ------------------------------------------------- a broken rod pushed back

PUSH_BACK = """
variable tus equal time*1e6
variable length equal bound(all,xmax)-bound(all,xmin)
compute held all sph/property/atom fragment
thermo_style custom step v_tus c_frags v_length
thermo 20
fix stop all halt 10 v_tus > 110 error continue
run 100000
unfix stop
# the fragments the pair holds apart (its last update), then the failed nodes
# in the cracks removed and every node sent towards the middle at 50 m/s: the
# pieces (and the held ends) run straight into each other
write_dump all custom broken.dump id c_held modify sort id
group failed type 2
delete_atoms group failed compress no
variable vxr atom -50*x/abs(x)
velocity all set v_vxr NULL NULL units box
fix stop all halt 10 v_tus > 260 error continue
run 100000
write_dump all custom pushed.dump id c_held modify sort id
"""


@pytest.mark.parametrize("nprocs", [1, 2])
def test_broken_rod_pushed_back_together_does_not_weld(tmp_path, nprocs):
    """the tensile rod's own input: after it has broken, its pieces are driven
    back into each other; they may break further but never join"""
    script = open(os.path.join(ROOT, "examples", "tensile_rod", "in.tensile_rod")).read() + \
        PUSH_BACK
    work = tmp_path / f"np{nprocs}"
    run = run_lammps(script, str(work), nprocs=nprocs,
                     variables={"nx": 80, "v0": 30.0, "out": "rod", "setup_only": 1})
    broken = np.loadtxt(work / "broken.dump", skiprows=9)
    pushed = np.loadtxt(work / "pushed.dump", skiprows=9)
    # the atoms that are left (the failed ones were deleted)
    kept = np.isin(broken[:, 0], pushed[:, 0])
    assert np.array_equal(broken[kept, 0], pushed[:, 0])
    before, after = broken[kept, 1], pushed[:, 1]
    assert len(np.unique(before[before > 0])) >= 2, "the rod did not break"
    # every fragment of the end lies within one fragment of the broken rod
    for fid in np.unique(after[after > 0]):
        sources = np.unique(before[after == fid])
        assert len(sources) == 1 and sources[0] > 0, (fid, sources)
    # (the fragment count may still fall: a small piece whose nodes all fail is gone)
    length = [t["v_length"] for t in run.thermo[-2:]]
    assert length[1][-1] < length[0][-1] - 2.0e-3, "the pieces were not pushed together"
