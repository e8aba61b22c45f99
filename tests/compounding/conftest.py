"""Make dopus_mapping importable before the launcher lists it in the venv's .pth file."""

from __future__ import annotations

import sys
from pathlib import Path

_SRC = Path(__file__).resolve().parents[2] / "ros2_ws" / "src" / "dopus_mapping"
if str(_SRC) not in sys.path:
    sys.path.insert(0, str(_SRC))
