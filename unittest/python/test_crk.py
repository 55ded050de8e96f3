"""formulation crk of pair sph/solid: linear consistency, conservation, input.

References:
- a linear velocity field v = A x has the exact velocity gradient A at every
  particle, also at free surfaces and corners of an irregular set: after one
  small step from S = 0 an elastic solid has S = 2 G dev(sym A) dt
  everywhere and rho = rho0 (1 - tr A dt) (Frontiere, Raskin & Owen 2017: the
  corrected kernel reproduces linear fields exactly); the standard kernel
  sums are off at the surface, which the test also shows;
- momentum is conserved pair by pair, in 2-D and 3-D, with damage;
- bad combinations are ERRORs naming both keywords.
"""

import numpy as np
import pytest

from sphfailure.dumps import read_frame
from sphtest import DATA, expect_error, run_lammps

MAT = """units si
material elastic_block
  eos linear
  rho0 2000
  K 4.0e9
  strength elastic
  G 2.0e9
end
"""

BLOCK = """
units si
dimension {dim}
boundary s s {zb}
atom_style atomic
atom_modify map array
variable dx equal 1.0e-3
lattice {lat} ${{dx}} origin 0.5 0.5 {oz}
region box block 0 {n} 0 {n} {z0} {nz} units lattice
create_box 1 box
create_atoms 1 box
mass 1 $(2000*v_dx^{dim})
reset_atoms id sort yes
displace_atoms all random $(0.2*v_dx) $(0.2*v_dx) {dz} 4711 units box
# v = A x: stretch, shear and rotation
variable vx atom 100*x+40*y{vxz}
variable vy atom -20*x-60*y{vyz}
{vzline}
velocity all set v_vx v_vy {vzset} units box
pair_style sph/solid kernel cubic alpha 0 beta 0 {form}
pair_coeff * * mat.sphmat elastic_block
fix sph all sph/solid h $(1.3*v_dx)
{twod}
neighbor $(0.5*v_dx) bin
compute st all sph/property/atom rho sxx syy szz sxy sxz syz
timestep 1.0e-10
run 1
write_dump all custom final.dump id x y z c_st[*] modify format float %.17g
"""


def _block(tmp_path, dim, form):
    tmp_path.mkdir(parents=True, exist_ok=True)
    (tmp_path / "mat.sphmat").write_text(MAT)
    if dim == 2:
        args = dict(lat="sq", oz=0.0, z0=-0.5, nz=0.5, zb="p", dz=0, vxz="", vyz="", vzline="", vzset="0", twod="fix 2d all enforce2d")
        n = 10
    else:
        args = dict(lat="sc", oz=0.5, z0=0, nz=6, zb="s", dz="$(0.2*v_dx)", vxz="+30*z", vyz="-10*z",
                    vzline="variable vz atom 10*x+5*y+20*z", vzset="v_vz", twod="")
        n = 6
    run_lammps(BLOCK.format(dim=dim, n=n, form=form, **args), str(tmp_path))
    return read_frame(str(tmp_path / "final.dump"))[1]


def _exact(dim):
    A = np.array([[100.0, 40.0, 0.0], [-20.0, -60.0, 0.0], [0.0, 0.0, 0.0]])
    if dim == 3:
        A[0, 2], A[1, 2], A[2] = 30.0, -10.0, (10.0, 5.0, 20.0)
    D = 0.5 * (A + A.T)
    dev = D - np.trace(D) / 3 * np.eye(3)
    return A, 2 * 2.0e9 * dev * 1.0e-10


@pytest.mark.parametrize("dim", [2, 3])
def test_linear_velocity_gradient_is_exact_at_surfaces(tmp_path, dim):
    a = _block(tmp_path / "crk", dim, "formulation crk")
    A, S = _exact(dim)
    comps = {"c_st[2]": S[0, 0], "c_st[3]": S[1, 1], "c_st[4]": S[2, 2], "c_st[5]": S[0, 1],
             "c_st[6]": S[0, 2], "c_st[7]": S[1, 2]}
    scale = np.abs(S).max()
    for col, want in comps.items():
        # every particle, the surface and corner ones included
        assert np.abs(a[col] - want).max() < 1e-4 * scale, col
    rho = 2000.0 * (1.0 - np.trace(A) * 1.0e-10)
    assert np.abs(a["c_st[1]"] - rho).max() < 1e-9 * 2000.0
    # the standard kernel sums are deficient at the surface (the test can fail)
    b = _block(tmp_path / "std", dim, "formulation standard")
    assert np.abs(b["c_st[2]"] - comps["c_st[2]"]).max() > 0.1 * scale


IMPACT = """
units si
dimension 3
boundary s s s
atom_style atomic
atom_modify map array
variable dx equal 1.0e-3
lattice sc ${dx} origin 0.5 0.5 0.5
region all block 0 11 0 6 0 6 units lattice
region a block 0 6 0 6 0 6 units lattice
region b block 6.5 10.5 1 5 1 5 units lattice
create_box 2 all
create_atoms 1 region a
create_atoms 2 region b
mass * $(7900*v_dx^3)
reset_atoms id sort yes
group b type 2
velocity b set -300 20 0 units box
pair_style sph/solid kernel wendland2 formulation crk
pair_coeff * * steinberg1996.sphmat steel_304 steel_304
fix sph all sph/solid h $(1.3*v_dx) cfl 0.25
neighbor $(0.5*v_dx) bin
variable px equal mass(all)*vcm(all,x)
variable py equal mass(all)*vcm(all,y)
thermo_style custom step ke pe etotal v_px v_py
thermo_modify format float %.15g
thermo 20
run 200
"""


def test_momentum_conserved_in_3d_impact(tmp_path):
    th = run_lammps(IMPACT, str(tmp_path)).thermo[0]
    p0 = th["v_px"][0]
    assert abs(p0) > 0
    assert np.abs(th["v_px"] - p0).max() < 1e-11 * abs(p0)
    assert np.abs(th["v_py"] - th["v_py"][0]).max() < 1e-11 * abs(p0)
    e = th["TotEng"]
    assert th["PotEng"][-1] > 0.05 * e[0]        # a real impact
    assert np.abs(e / e[0] - 1).max() < 2e-3


IMPACT_2D = """
units si
dimension 2
boundary s s p
atom_style atomic
atom_modify map array
variable dx equal 1.0e-3
lattice sq ${dx} origin 0.5 0.5 0.0
region all block 0 22 0 10 -0.5 0.5 units lattice
region a block 0 12 0 10 -0.5 0.5 units lattice
region b block 12.5 20.5 2 8 -0.5 0.5 units lattice
create_box 2 all
create_atoms 1 region a
create_atoms 2 region b
mass * $(7900*v_dx^2)
reset_atoms id sort yes
group b type 2
velocity b set -300 20 0 units box
pair_style sph/solid kernel wendland2 formulation crk
pair_coeff * * steinberg1996.sphmat steel_304 steel_304
fix sph all sph/solid h $(1.3*v_dx) cfl 0.25
fix 2d all enforce2d
neighbor $(0.5*v_dx) bin
thermo 20
run 200
"""


@pytest.mark.parametrize("dim", [2, 3])
def test_vector_pass_matches_scalar_pass(tmp_path, dim):
    """The default form (conservative, no artificial stress) runs a force
    pass that holds the vectors of a pair in SIMD vectors; with a vanishing
    artificial stress (tensile 1e-12) the scalar pass runs the same sums.
    An impact that compresses, shears and releases (limiter active) must end
    in the same state with either pass, to round-off, and so must the
    vectorised pass on 2 ranks."""
    script = IMPACT_2D if dim == 2 else IMPACT
    script += "write_dump all custom final.dump id x y z vx vy vz modify format float %.17g sort id\n"
    frames = []
    # the scalar pass, and the vectorised one on 2 ranks (corrections of ghosts)
    for tag, opts, nprocs in (("vector", "", 1), ("scalar", " tensile 1.0e-12 4", 1),
                              ("vector_np2", "", 2)):
        wd = tmp_path / tag
        run_lammps(script.replace("formulation crk", "formulation crk" + opts), str(wd), nprocs)
        frames.append(read_frame(str(wd / "final.dump"))[1])
    a = frames[0]
    # the impact has happened: many nodes between rest and the impact speed
    assert np.count_nonzero((np.abs(a["vx"]) > 10.0) & (np.abs(a["vx"]) < 250.0)) > 20
    for b in frames[1:]:
        assert np.array_equal(a["id"], b["id"])
        for c in ("vx", "vy", "vz")[:dim]:
            assert np.abs(a[c] - b[c]).max() < 1e-8 * 300.0, c
        for c in ("x", "y", "z")[:dim]:
            assert np.abs(a[c] - b[c]).max() < 1e-12, c


ERRORS = [
    ("formulation crk gradient corrected", r"formulation crk \(the default\) cannot be combined"),
    ("gradient corrected", r"formulation crk \(the default\) cannot be combined.*formulation standard"),
    ("formulation standard crk_momentum consistent", r"keyword crk_momentum needs formulation crk"),
    ("formulation standard limiter no", r"keyword limiter needs formulation crk"),
    ("formulation crkv", r"keyword formulation: expected standard or crk, got 'crkv'"),
    ("formulation crk crk_momentum both", r"keyword crk_momentum: expected symmetric or consistent"),
]


@pytest.mark.parametrize("opts,pattern", ERRORS, ids=[e[0] for e in ERRORS])
def test_bad_crk_input(tmp_path, opts, pattern):
    script = f"""
units si
dimension 2
boundary p p p
atom_style atomic
lattice sq 1.0e-3
region box block 0 6 0 6 -0.5 0.5
create_box 1 box
create_atoms 1 box
mass * 1.0e-3
pair_style sph/solid {opts}
pair_coeff * * {DATA}/hydro.sphmat stiff
fix sph all sph/solid h 1.3e-3
run 0
"""
    expect_error(script, str(tmp_path), pattern)
