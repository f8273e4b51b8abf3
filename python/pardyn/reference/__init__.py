"""Independent reference implementations (SymPy + NumPy), written without the C++.

They are slow and that is fine: they are the check. See docs/python.md, "The reference".
"""
from .delta import DeltaReference, derive_delta

__all__ = ["DeltaReference", "derive_delta"]
