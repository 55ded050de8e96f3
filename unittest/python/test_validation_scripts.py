"""The measures of the examples' validation scripts (run_validation.sh ->
validate.py), against values worked out by hand."""

import importlib.util
import math
import os

import numpy as np
import pytest

from sphtest import ROOT


def load(example):
    path = os.path.join(ROOT, "examples", example, "validate.py")
    spec = importlib.util.spec_from_file_location(f"validate_{example}", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_l1_distance_of_two_single_fragment_distributions():
    rod = load("tensile_rod")
    total = 10.0
    # F_a jumps 0 -> 1 at x = 0.5, F_b at x = 0.7: linear distance 0.2, log
    # distance log10(0.7 / 0.5) / 4
    a = ("a", np.array([5.0]), np.array([1.0]), total)
    b = ("b", np.array([7.0]), np.array([1.0]), total)
    dlin, dlog = rod.l1_distances(a, b)
    assert dlin == pytest.approx(0.2, abs=1e-4)
    assert dlog == pytest.approx(math.log10(0.7 / 0.5) / 4.0, abs=1e-4)
    assert rod.l1_distances(a, a) == (0.0, 0.0)


def test_l1_distance_with_dust_steps():
    rod = load("tensile_rod")
    total = 1.0
    # a: half the mass as dust of 1e-3 each (F = 0.5 from x = 1e-3), the rest
    # one fragment; b: a single piece of the whole mass
    a = ("a", np.array([1e-3, 0.5]), np.array([0.5, 1.0]), total)
    b = ("b", np.array([1.0]), np.array([1.0]), total)
    dlin, dlog = rod.l1_distances(a, b)
    # |F_a - F_b| = 0.5 on [1e-3, 0.5), 1 on [0.5, 1)
    assert dlin == pytest.approx(0.5 * (0.5 - 1e-3) + 0.5, abs=1e-4)
    assert dlog == pytest.approx((0.5 * (math.log10(0.5) + 3.0) + (-math.log10(0.5))) / 4.0,
                                 abs=1e-4)


def test_run_names_are_parsed():
    rod = load("tensile_rod")
    m = rod.RUN_NAME.search("rod_400x100_v10")
    assert m and (m.group(1), m.group(2), m.group(3), m.group(4)) == ("400", "100", "10", None)
    m = rod.RUN_NAME.search("out/rod_200x50_v100_s17")
    assert m and (m.group(1), m.group(3), m.group(4)) == ("200", "100", "17")
    assert not rod.RUN_NAME.search("rod_200x50_v100_s17.old")
    m = rod.RUN_NAME.search("rod_800x200_v100_t200")
    assert m and (m.group(1), m.group(4), m.group(5)) == ("800", None, "200")
    disk = load("tensile_disk")
    m = disk.RUN_NAME.search("disk_nr200_pseudoplastic")
    assert m and (m.group(1), m.group(2)) == ("200", "pseudoplastic")


def test_rod_ratio_bounds_and_end_time(tmp_path):
    rod = load("tensile_rod")
    # the factor-1.5 band is closed at both ends and empty for a missing size
    assert rod.within(1.5) and rod.within(1 / 1.5) and rod.within(1.0)
    assert not rod.within(1.51) and not rod.within(0.66) and not rod.within(None)
    assert rod.ratio(None, 2.0) is None and rod.ratio(3.0, 2.0) == 1.5
    assert rod.ratio(float("nan"), 2.0) is None and rod.ratio(0.0, 2.0) == 0.0
    log = tmp_path / "rod_100x25_v10.log"
    log.write_text("Step Time\nTENSILE_ROD nx=100 v0=10 t=0.000200004 fragments=3 converted=4\n")
    assert rod.end_time(str(tmp_path / "rod_100x25_v10")) == pytest.approx(2.00004e-4)
    assert rod.end_time(str(tmp_path / "missing")) is None


def load_rate_scan():
    path = os.path.join(ROOT, "examples", "tensile_rod", "rate_scan.py")
    spec = importlib.util.spec_from_file_location("rate_scan", path)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_rate_scan_slope_names_and_targets():
    scan = load_rate_scan()
    # a pure power law size ~ rate^-0.467 gives that slope, whatever the prefactor
    rates = [100.0, 300.0, 1000.0, 3000.0]
    assert scan.fit_slope(rates, [2.0 * r ** -0.467 for r in rates]) == pytest.approx(-0.467)
    assert scan.fit_slope(rates[:1], [1.0]) is None
    assert scan.GK_SLOPE == pytest.approx(-2.63 / 5.63)
    assert scan.strain_rate(10.0) == pytest.approx(100.0)    # 2 v0 / L, L = 0.2 m
    m = scan.RUN_NAME.search("rod_200x50_v300_s7_vis-count")
    assert m and m.groups() == ("200", "50", "300", "7", "vis-count")
    m = scan.RUN_NAME.search("rod_100x25_v30")
    assert m and m.groups() == ("100", "25", "30", None, None)
    # the targets: within x1.5 at every rate, slope within 0.1, < 20 % failed at
    # 100 m/s, 2-5 major pieces at 10 m/s
    good = {"tag": "a", "nx": 200, "v0": [10.0, 100.0], "size_gk": [1.2, 0.7],
            "failed": [0.05, 0.15], "major_at_10": [3], "slope_all": -0.5}
    bad = dict(good, tag="b", size_gk=[1.2, 0.6], failed=[0.05, 0.25], major_at_10=[1],
               slope_all=-0.8)
    coarse = dict(good, tag="c", nx=100)
    (g, b) = scan.checks([good, bad, coarse])
    assert g["size_within_1.5_all_rates"] and g["slope_within_0.1"]
    assert g["failed_below_20pc_at_100"] and g["2_to_5_major_at_10"]
    assert not (b["size_within_1.5_all_rates"] or b["slope_within_0.1"] or
                b["failed_below_20pc_at_100"] or b["2_to_5_major_at_10"])


def test_rate_scan_seed_spread():
    scan = load_rate_scan()

    def run(seed, v0, size, failed, nx=200):
        return {"tag": "default", "nx": nx, "v0": v0, "seed": seed, "major": 3,
                "strain_rate": scan.strain_rate(v0), "size_cm": size, "failed": failed,
                "size_gk": size / 2.0}
    # seed 1: size ~ rate^-0.5; seed 2: half that size at 100 m/s only
    rows = [run(1, 10.0, 4.0, 0.1), run(1, 100.0, 4.0 / 10 ** 0.5, 0.2),
            run(2, 10.0, 4.0, 0.3), run(2, 100.0, 2.0 / 10 ** 0.5, 0.4),
            run(1, 10.0, 1.0, 0.5, nx=100)]    # one seed at 100: no spread
    (sp,) = scan.seed_spread(rows)
    assert sp["nx"] == 200 and sp["seeds"] == [1, 2]
    q10, q100 = sp["per_rate"]
    assert q10["size_gk_min"] == q10["size_gk_max"] == pytest.approx(2.0)
    assert q100["size_gk_min"] == pytest.approx(1.0 / 10 ** 0.5)
    assert q100["size_gk_max"] == pytest.approx(2.0 / 10 ** 0.5)
    assert (q100["failed_min"], q100["failed_max"]) == (0.2, 0.4)
    assert sp["slope_per_seed"]["1"] == pytest.approx(-0.5)
    assert sp["slope_per_seed"]["2"] == pytest.approx(-0.5 - np.log10(2.0))
