"""examples/ruu_delta_study.py runs and shows the paper's trends (docs/simulation.md)."""
import json
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


@pytest.fixture(scope="module")
def study(tmp_path_factory):
    out = tmp_path_factory.mktemp("ruu_study")
    subprocess.run([sys.executable, os.path.join(ROOT, "examples", "ruu_delta_study.py"), "--out", str(out)],
                   check=True, capture_output=True, timeout=600)
    with open(out / "summary.json") as f:
        return out, json.load(f)


def test_writes_the_plots(study):
    out, _ = study
    for name in ["step_response.png", "circle_joints.png", "payload_paths.png", "payload_error_pid.png",
                 "payload_error_computed_torque.png", "damping_effect.png", "controllers_vs_payload.png"]:
        assert (out / name).stat().st_size > 10_000


def test_paper_trends(study):
    _, s = study
    pid = s["sweeps"]["pid"]
    ct = s["sweeps"]["computed_torque"]
    loads = ["0.0", "3.0", "5.0", "8.0", "10.0", "15.0"]
    errs = [pid[k]["max_circle_pct"] for k in loads]
    assert all(b > a for a, b in zip(errs, errs[1:]))          # error grows with the payload
    assert pid["3.0"]["max_circle_pct_of_distance"] < 2.0       # the paper's "< 2% at 3 kg"
    assert pid["15.0"]["max_circle_pct_of_distance"] > 5.0      # and "> 5% at 15 kg"
    assert all(pid[k]["damping_effect_max_pct_points"] < 1.0 for k in loads)  # damping negligible
    assert all(ct[k]["max_circle_pct"] < 0.1 * pid[k]["max_circle_pct"] for k in loads)
    assert s["direct_drive_0kg"]["status"] != "ok"              # no gearbox: cannot hold itself
    assert all(st["settling_2pct_s"] < 0.5 for st in s["step"])
