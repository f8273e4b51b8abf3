"""The Python API contract: version, constructor keywords and defaults, read-only
properties, with_payload, model/method names, error messages."""
import importlib.metadata
import os
import re

import numpy as np
import pytest

import pardyn
from conftest import ROOT


def test_version_matches_cpp_header():
    with open(os.path.join(ROOT, "include", "pardyn", "version.hpp")) as f:
        header = re.search(r'PARDYN_VERSION_STRING\s+"([^"]+)"', f.read()).group(1)
    assert pardyn.__version__ == header
    assert importlib.metadata.version("pardyn") == header


def test_import_from_anywhere(tmp_path):
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-c", "import pardyn; print(pardyn.__version__, pardyn.__file__)"],
                         cwd=tmp_path, capture_output=True, text=True, check=True)
    assert out.stdout.split()[0] == pardyn.__version__


def test_constructor_defaults_follow_conventions():
    d = pardyn.Delta(R=0.2, r=0.07, L=0.35, l=0.9, m1=0.65, m2=0.375, mP=2.5)
    assert d.c1 == pytest.approx(0.35 / 2) and d.I1 == pytest.approx(0.65 * 0.35**2 / 12)
    assert d.Im == 0 and d.mE == 0 and d.g == 9.81 and d.w == pytest.approx(0.035)
    assert np.allclose(d.gamma, [0, 2 * np.pi / 3, 4 * np.pi / 3])
    assert np.allclose(d.rP, 0)
    b = pardyn.Delta.brinker2015()
    for k in ("R", "r", "L", "l", "m1", "m2", "mP", "c1", "I1", "Im", "mE", "g"):
        assert getattr(b, k) == pytest.approx(getattr(d, k), rel=1e-15), k
    p = np.array([0.05, -0.1, -0.9])
    assert np.array_equal(b.inverse_dynamics(p, p, p), d.inverse_dynamics(p, p, p))


def test_every_keyword():
    d = pardyn.Delta(R=0.16, r=0.05, L=0.3, l=0.8, m1=0.9, m2=0.3, mP=1.2, c1=0.11, I1=0.004, Im=0.002, mE=0.05,
                     gamma=[-np.pi / 2, np.pi / 6, 5 * np.pi / 6], g=9.80665, rP=[0, 0, -0.01], w=0.03)
    vals = dict(R=0.16, r=0.05, L=0.3, l=0.8, m1=0.9, m2=0.3, mP=1.2, c1=0.11, I1=0.004, Im=0.002, mE=0.05, g=9.80665,
                w=0.03)
    for k, v in vals.items():
        assert getattr(d, k) == v, k
    assert np.allclose(d.gamma, [-np.pi / 2, np.pi / 6, 5 * np.pi / 6]) and np.allclose(d.rP, [0, 0, -0.01])
    assert "R=0.16" in repr(d)


def test_properties_are_read_only(brinker):
    with pytest.raises(AttributeError):
        brinker.mP = 3.0


def test_with_payload(brinker):
    heavy = brinker.with_payload(0.5)
    assert heavy.mP == pytest.approx(3.0) and brinker.mP == 2.5
    p = np.array([0.0, 0.0, -0.9])
    # at rest on the axis the extra platform weight adds to the holding torque
    assert np.all(heavy.inverse_dynamics(p, 0 * p, 0 * p) < brinker.inverse_dynamics(p, 0 * p, 0 * p))
    for bad in (-0.1, np.nan, np.inf):
        with pytest.raises(ValueError, match="mass"):
            brinker.with_payload(bad)


@pytest.mark.parametrize("field,value,words", [
    ("R", 0.0, "R must be > 0"), ("r", -1.0, "r must be > 0"), ("L", np.nan, "L must be finite"),
    ("l", np.inf, "l must be finite"), ("m1", -0.1, "m1 must be >= 0"), ("m2", -1, "m2 must be >= 0"),
    ("mP", np.nan, "mP must be finite"), ("c1", np.nan, "c1 must be finite"), ("I1", -1e-3, "I1 must be >= 0"),
    ("Im", -1.0, "Im must be >= 0"), ("mE", -1.0, "mE must be >= 0"), ("g", -9.81, "g must be >= 0"),
    ("gamma", [0, 0, 0], "gamma"), ("gamma", [0, 1], "gamma must be three numbers"),
    ("l", 0.05, "no workspace"),
    ("L", 1e-16, "L = 1e-16 is below the robot's precision"), ("l", 1e-17, "l = 1e-17 is below the robot's precision"),
])
def test_invalid_parameters_raise_at_construction(field, value, words):
    kw = dict(R=0.2, r=0.07, L=0.35, l=0.9, m1=0.65, m2=0.375, mP=2.5)
    kw[field] = value
    if field == "l" and value == 0.05:
        kw["L"] = 0.05  # L + l < R - r: the legs cannot reach the axis
    with pytest.raises(ValueError, match=re.escape(words)):
        pardyn.Delta(**kw)


def test_model_and_method_names(brinker):
    p = np.array([0.05, -0.1, -0.9])
    tau = {m: brinker.inverse_dynamics(p, p, p, model=m) for m in ("complete", "A", "B", 2 / 3, 0.5)}
    assert np.array_equal(tau["A"], tau[2 / 3]) or np.allclose(tau["A"], tau[2 / 3], rtol=1e-15)
    assert np.allclose(tau["B"], tau[0.5], rtol=1e-15)
    assert not np.allclose(tau["A"], tau["complete"])
    for bad, words in (("C", "model must be"), (1.5, "nu1 must be in [0, 1]"), ("lagrange", "model must be")):
        with pytest.raises(ValueError, match=re.escape(words)):
            brinker.inverse_dynamics(p, p, p, model=bad)
    with pytest.raises(ValueError, match="method must be"):
        brinker.inverse_dynamics(p, p, p, method="kane")


def test_error_names_problem_and_first_bad_row(brinker):
    p = np.tile([0.0, 0.0, -0.9], (5, 1))
    p[3] = [0.0, 0.0, 2.0]
    p[4] = [np.nan, 0, 0]
    with pytest.raises(ValueError, match=r"inverse_dynamics: unreachable at row 3 \(p = \[0, 0, 2\]"):
        brinker.inverse_dynamics(p, 0 * p, 0 * p)
    p[3] = [0.0, 0.0, -0.9]
    with pytest.raises(ValueError, match="non-finite input at row 4"):
        brinker.inverse_kinematics(p)
    with pytest.raises(ValueError, match=r"wrong shape: pd has shape \(4, 3\) but p has shape \(5, 3\)"):
        brinker.inverse_dynamics(p, np.zeros((4, 3)), 0 * p)
    with pytest.raises(ValueError, match=r"wrong shape: p must have shape \(3,\) or \(N, 3\), got \(2,\)"):
        brinker.inverse_kinematics([0.0, 1.0])
    with pytest.raises(ValueError, match="must be an array of numbers"):
        brinker.inverse_kinematics("abc")
    # a serial singularity: every forearm in line with its upper arm (legs fully stretched)
    a, c = brinker.r - brinker.R, -np.sqrt((brinker.L + brinker.l) ** 2 - (brinker.R - brinker.r) ** 2)
    stretched = np.arctan2(-c, a)
    th = np.array([[0.1, 0.2, 0.3], [stretched] * 3])
    with pytest.raises(ValueError, match="singular at row 1"):
        brinker.mass_matrix(th)


def test_list_and_integer_input(brinker):
    a = brinker.inverse_kinematics([0, 0, -1])
    b = brinker.inverse_kinematics(np.array([0.0, 0.0, -1.0]))
    assert a.dtype == np.float64 and np.array_equal(a, b)


def test_trajectory_rows_equal_single_calls(brinker):
    rng = np.random.default_rng(3)
    p = np.column_stack([rng.uniform(-0.2, 0.2, 20), rng.uniform(-0.2, 0.2, 20), rng.uniform(-1, -0.7, 20)])
    pd, pdd = rng.normal(size=(20, 3)), rng.normal(size=(20, 3))
    many = brinker.inverse_dynamics(p, pd, pdd, method="newton_euler")
    for i in range(20):
        assert np.array_equal(many[i], brinker.inverse_dynamics(p[i], pd[i], pdd[i], method="newton_euler"))
    # non-contiguous views are accepted
    P = np.asfortranarray(p)
    assert np.array_equal(brinker.inverse_kinematics(P), brinker.inverse_kinematics(p))


def test_internal_forces_balance(brinker):
    """Newton-Euler cut forces: the three platform-joint forces carry the platform's weight and
    inertia, and the torques equal the inverse dynamics."""
    p, pd, pdd = np.array([0.05, -0.1, -0.9]), np.array([0.3, 0.1, -0.2]), np.array([2.0, -1.0, 3.0])
    F = brinker.internal_forces(p, pd, pdd)
    g = np.array([0, 0, -brinker.g])
    assert np.allclose(-F["platform_joint"].sum(axis=0) + brinker.mP * g, brinker.mP * pdd)
    assert np.allclose(F["tau"], brinker.inverse_dynamics(p, pd, pdd))
    assert F["rods_resolved"]


def test_non_numbers_raise_value_error():
    kw = dict(R=0.2, r=0.07, L=0.35, l=0.9, m1=0.65, m2=0.375, mP=2.5)
    for field, value in (("Im", None), ("R", "0.2"), ("mP", True), ("g", [9.81])):
        with pytest.raises(ValueError, match="Delta: %s must be a number" % field):
            pardyn.Delta(**dict(kw, **{field: value}))
    assert pardyn.Delta(**dict(kw, m1=np.float32(0.65), mP=3)).mP == 3.0


def test_to_dict_and_pickle_round_trip(loaded):
    import pickle

    again = pardyn.Delta(**loaded.to_dict())
    copy = pickle.loads(pickle.dumps(loaded))
    p, pd, pdd = np.array([0.02, -0.05, -0.8]), np.array([0.3, 0.1, -0.2]), np.array([2.0, -1.0, 3.0])
    tau = loaded.inverse_dynamics(p, pd, pdd)
    assert np.array_equal(again.inverse_dynamics(p, pd, pdd), tau)
    assert np.array_equal(copy.inverse_dynamics(p, pd, pdd), tau)
    assert set(loaded.to_dict()) == {"R", "r", "L", "l", "m1", "m2", "mP", "c1", "I1", "Im", "mE", "gamma", "g",
                                     "rP", "w"}
