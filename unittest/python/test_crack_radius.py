"""The blocking radius of the crack visibility criterion on lattices.

A crack along a lattice axis is a line (a plane) of failed nodes one spacing
s apart; along a diagonal they are s sqrt(2) apart, and the pairs of
undamaged nodes on either side pass s / sqrt(2) from the nearest failed ones
(s sqrt(2/3) through the centroids of a (111) plane of the cubic lattice).
The package's blocking radius (0.85 s) must split a lattice across every such
crack one node thick, which s/2 does not, and a single failed node must stay a
hole that splits nothing.  The offline identification
(sphfailure.fragments.fragment_ids) and compute sph/fragment/atom use the same
criterion (SPHFailure::kCrackBlockRadius through the C API).
"""

import numpy as np
import pytest

from sphfailure import fragments
from sphfailure.fragments import fragment_ids

DX = 1.0e-3


def lattice(n, dim):
    axes = [np.arange(n) + 0.5] * dim
    grid = np.meshgrid(*axes, indexing="ij")
    pos = np.column_stack([g.ravel() for g in grid]) * DX
    if dim == 2:
        pos = np.column_stack([pos, np.zeros(len(pos))])
    return pos


def pieces(pos, failed, dim):
    h = np.full(len(pos), 1.3 * DX)
    vol = np.full(len(pos), DX**dim)
    ids = fragment_ids(pos, h=h, damage=failed.astype(float), visibility=True, volumes=vol)
    return len(np.unique(ids[ids > 0]))


def cracks():
    """(name, dim, lattice, failed mask) of cracks one node thick"""
    out = []
    p2 = lattice(16, 2)
    i2 = np.rint(p2[:, :2] / DX - 0.5).astype(int)
    out.append(("2-D axis", 2, p2, i2[:, 0] == 8))
    out.append(("2-D diagonal", 2, p2, i2[:, 0] == i2[:, 1]))
    p3 = lattice(9, 3)
    i3 = np.rint(p3 / DX - 0.5).astype(int)
    out.append(("3-D (100)", 3, p3, i3[:, 0] == 4))
    out.append(("3-D (110)", 3, p3, i3[:, 0] == i3[:, 1]))
    out.append(("3-D (111)", 3, p3, i3.sum(axis=1) == 12))
    return out


@pytest.mark.parametrize("name,dim,pos,failed", cracks(), ids=[c[0] for c in cracks()])
def test_the_package_radius_splits_every_lattice_crack(name, dim, pos, failed):
    assert fragments.CRACK_BLOCK_RADIUS == pytest.approx(0.85)
    assert pieces(pos, failed, dim) == 2


@pytest.mark.parametrize("name,dim,pos,failed", cracks()[1:2] + cracks()[3:],
                         ids=["2-D diagonal", "3-D (110)", "3-D (111)"])
def test_half_a_spacing_lets_diagonal_cracks_hold(monkeypatch, name, dim, pos, failed):
    """the radius s/2 of earlier versions: the diagonal cracks do not split"""
    monkeypatch.setattr(fragments, "CRACK_BLOCK_RADIUS", 0.5)
    assert pieces(pos, failed, dim) == 1


@pytest.mark.parametrize("dim", [2, 3])
def test_a_single_failed_node_is_a_hole(dim):
    pos = lattice(16 if dim == 2 else 9, dim)
    centre = np.argmin(np.linalg.norm(pos - pos.mean(axis=0), axis=1))
    failed = np.zeros(len(pos), dtype=bool)
    failed[centre] = True
    assert pieces(pos, failed, dim) == 1
