"""The model words that name a coefficient file shipped with the package rather than a table
compiled into the core: "wmmhr", WMMHR2025 (degree 133, NOAA/NCEI and BGS), whose 17955-row
table the C++ build leaves out of guest builds (the CMake option DIPOLE_WMMHR; 812 KB of
generated source). The package installs the repository's data/WMMHR2025.COF (534 KB) and reads
it at the first use (about 10 ms), as load_model() would."""
from __future__ import annotations

import pathlib
from typing import Any, Dict

from . import _core

#: word -> the file under the package's data/ directory
FILE_MODELS: Dict[str, str] = {"wmmhr": "WMMHR2025.COF"}
_loaded: Dict[str, Any] = {}


def file_model(word: str) -> Any:
    """The Model a file-backed word names (loaded once, then shared: a Model is immutable)."""
    if word not in _loaded:
        path = pathlib.Path(__file__).resolve().parent / "data" / FILE_MODELS[word]
        if not path.is_file():
            raise ValueError(f"model: '{word}' needs {path}, which this installation lacks; "
                             f"use model=dipole.load_model('data/{FILE_MODELS[word]}') with the "
                             "repository's file")
        _loaded[word] = _core.load_model(str(path))
    return _loaded[word]
