"""pair_style sph/solid keyword cracks: a line of failed nodes stops tension.

An elastic steel strip, 40 x 10 nodes, whose two halves move apart at
+-1 m/s, with a column of failed nodes (D = 1) between them, one node wide.
Failed nodes carry no tension themselves, but the kernel (2 h = 2.6 dx)
reaches across the column, so without the keyword the undamaged nodes on
either side still pull on each other and the halves are held together.
With *cracks visibility* no pair whose line of sight crosses the failed
column carries tension, and the halves fly apart freely; with *cracks pair*
only the pairs that include a failed node are cut, and the pairs 2 dx apart
across the column still hold.  A single failed node in the strip, a hole
rather than a crack, must not cut it.  A diagonal crack, failed nodes
s sqrt(2) apart, must cut it too (the blocking radius of a failed node,
0.85 s, exceeds s / sqrt(2)).
"""

import numpy as np
import pytest

from sphtest import DATA, expect_error, run_lammps

SCRIPT = """
variable dx equal 1.0e-3
units si
dimension 2
boundary s s p
atom_style atomic
atom_modify map array
lattice sq ${{dx}} origin 0.5 0.5 0.0
region box block -20 20 0 10 -0.5 0.5
create_box 1 box
create_atoms 1 box
mass 1 $(7850*v_dx*v_dx)
reset_atoms id sort yes
variable crack atom {crack}
variable xl atom x<0
group left variable xl
variable xr atom x>0
group right variable xr
velocity left set -1 0 0 units box
velocity right set 1 0 0 units box
pair_style sph/solid kernel cubic formulation {formulation} {cracks}
pair_coeff * * {data}/solids.sphmat elastic_steel
fix sph all sph/solid h $(1.3*v_dx) damage v_crack
fix 2d all enforce2d
neighbor $(0.5*v_dx) bin
variable vl equal vcm(left,x)
thermo_style custom step time etotal v_vl
thermo_modify format float %.12g
thermo 100
timestep 4e-8
run 1500
"""

# one column of nodes at x = 0 (nodes sit at half spacings, so |x| < dx/2 picks the
# column at -dx/2, which then belongs to the left half)
COLUMN = "(x>-v_dx)*(x<0)"
HOLE = "(x>-v_dx)*(x<0)*(y>4*v_dx)*(y<5*v_dx)"


# the diagonal x = y through the right half (the nodes i = j), with the halves
# on either side of it
DIAGONAL = "abs(x-y)<0.5*v_dx"
DIAGONAL_HALVES = ("variable xl atom (x-y)<0.5*v_dx", "variable xr atom (x-y)>0.5*v_dx")


def left_velocity(tmp_path, cracks, crack=COLUMN, formulation="standard", nprocs=1,
                  halves=None):
    script = SCRIPT.format(data=DATA, cracks=cracks, crack=crack, formulation=formulation)
    if halves:
        script = script.replace("variable xl atom x<0", halves[0])
        script = script.replace("variable xr atom x>0", halves[1])
    th = run_lammps(script, str(tmp_path), nprocs=nprocs).thermo[0]
    assert abs(th["TotEng"][-1] / th["TotEng"][0] - 1) < 2e-3
    return np.asarray(th["v_vl"])


@pytest.mark.parametrize("formulation", ["standard", "crk"])
def test_visibility_cuts_a_crack_one_node_wide(tmp_path, formulation):
    held = left_velocity(tmp_path / "none", "cracks none", formulation=formulation)
    cut = left_velocity(tmp_path / "vis", "cracks visibility", formulation=formulation)
    # held together across the column: the halves stop and come back
    assert held.max() > -0.2
    # cut: the left half keeps moving away (the failed column drags on it a
    # little: it moves with the left half and meets the right one only in contact)
    assert cut.max() < -0.9


@pytest.mark.parametrize("formulation", ["standard", "crk"])
def test_visibility_cuts_a_diagonal_crack(tmp_path, formulation):
    held = left_velocity(tmp_path / "none", "cracks none", crack=DIAGONAL,
                         formulation=formulation, halves=DIAGONAL_HALVES)
    cut = left_velocity(tmp_path / "vis", "cracks visibility", crack=DIAGONAL,
                        formulation=formulation, halves=DIAGONAL_HALVES)
    assert held.max() > -0.2
    assert cut.max() < -0.9


def test_pair_mode_leaves_pairs_across_the_crack(tmp_path):
    pair = left_velocity(tmp_path / "pair", "cracks pair")
    assert pair.max() > -0.2


@pytest.mark.parametrize("nprocs", [1, 2])
def test_a_hole_does_not_cut_the_strip(tmp_path, nprocs):
    hole = left_velocity(tmp_path / f"hole{nprocs}", "cracks visibility", crack=HOLE,
                         nprocs=nprocs)
    assert hole.max() > -0.2


def test_two_ranks_cut_as_one(tmp_path):
    one = left_velocity(tmp_path / "np1", "cracks visibility")
    two = left_velocity(tmp_path / "np2", "cracks visibility", nprocs=2)
    assert np.max(np.abs(one - two)) < 1e-9


def test_bad_cracks_value(tmp_path):
    expect_error(SCRIPT.format(data=DATA, cracks="cracks yes", crack=COLUMN,
                               formulation="standard"), str(tmp_path),
                 r"keyword cracks: expected auto, none, pair or visibility, got 'yes'")


def test_default_cuts_cracks_where_a_damage_fix_is_defined(tmp_path):
    """cracks auto (the default): visibility with fix sph/damage, none without"""
    # flaws that never activate (strains above 2): the column is failed from the start
    damage = ("fix fl all sph/flaws seed 1 weibull 1e3 9\n"
              "fix dmg all sph/damage flaws fl\n")
    script = SCRIPT.format(data=DATA, cracks="", crack=COLUMN, formulation="standard")
    with_fix = script.replace("fix 2d all enforce2d\n", "fix 2d all enforce2d\n" + damage)
    th = run_lammps(with_fix, str(tmp_path / "dmg")).thermo[0]
    assert np.max(th["v_vl"]) < -0.9
    th = run_lammps(script, str(tmp_path / "plain")).thermo[0]
    assert np.max(th["v_vl"]) > -0.2
