"""Writes the MJCF of the brinker2015 Delta for the engine benchmarks (bench/engines/).

Usage: python3 export_mjcf.py OUT.xml
Loads pardyn.engines straight from the source tree without importing pardyn's compiled core,
so the benchmark builds before (or without) `pip install .`.
"""
import pathlib
import sys
import types

SRC = pathlib.Path(__file__).resolve().parents[2] / "python" / "pardyn"
if "pardyn" not in sys.modules:
    pkg = types.ModuleType("pardyn")
    pkg.__path__ = [str(SRC)]
    sys.modules["pardyn"] = pkg

from pardyn.engines._spec import DeltaSpec  # noqa: E402
from pardyn.engines.mjcf import to_mjcf  # noqa: E402

# brinker2015 with the CONVENTIONS defaults (include/pardyn/delta/params.hpp).
BRINKER2015 = DeltaSpec(R=0.200, r=0.070, L=0.350, l=0.900, m1=0.650, m2=0.375, mP=2.500,
                        c1=0.175, I1=0.65 * 0.35 * 0.35 / 12)

if __name__ == "__main__":
    pathlib.Path(sys.argv[1]).write_text(to_mjcf(BRINKER2015, p0=(0.0, 0.0, -0.88)))
