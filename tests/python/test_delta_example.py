"""examples/delta_torques.py runs, writes its figure, and shows what Brinker's Figure 6 shows:
the formulations agree and model A (nu1 = 2/3) is closer to the complete model than B."""
import os
import re
import subprocess
import sys

from conftest import ROOT


def test_delta_torques_example(tmp_path):
    out = tmp_path / "fig.png"
    run = subprocess.run([sys.executable, os.path.join(ROOT, "examples", "delta_torques.py"), "--out", str(out),
                          "--duration", "0.4"], capture_output=True, text=True, cwd=tmp_path, timeout=120)
    assert run.returncode == 0, run.stderr
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    agree = float(re.search(r"formulations agree to (\S+) N m", run.stdout).group(1))
    assert agree < 1e-9
    peak = {m: float(re.search(r"model %s: peak error (\S+) N m" % m, run.stdout).group(1)) for m in "AB"}
    assert 0 < peak["A"] < peak["B"]
