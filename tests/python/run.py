"""CTest's entry to the Python tests (python.pytest): runs pytest on this folder, or exits 77
(CTest: skipped) with the reason when pytest or numpy is missing (Debian: python3-pytest,
python3-numpy; scripts/install-deps.sh installs both)."""
import os
import sys

try:
    import numpy  # noqa: F401
    import pytest
except ImportError as e:
    print(f"skipped: {e.name} is not installed for {sys.executable} (Debian: python3-{e.name})")
    sys.exit(77)
sys.exit(pytest.main(["-q", "-p", "no:cacheprovider", os.path.dirname(os.path.abspath(__file__))]))
