# Type stubs for the compiled module utak._core (checked by `python -m mypy.stubtest utak._core`).
# One section per bindings file of crates/utak-python/src; keep each in step with its file.
from typing import Any

import numpy as np
import numpy.typing as npt

__version__: str

# --- tabletop ---

# --- senses ---

# --- skeleton ---

# --- shape ---
