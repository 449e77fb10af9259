"""Atomic file output: a result file either appears complete or not at all."""
from __future__ import annotations

import os
import tempfile
from pathlib import Path

import pandas as pd


def atomic_write_text(path: Path, text: str) -> None:
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    handle, temporary = tempfile.mkstemp(dir=path.parent, prefix=f".{path.name}.", suffix=".tmp")
    try:
        with os.fdopen(handle, "w") as stream:
            stream.write(text)
        os.replace(temporary, path)
    except BaseException:
        if os.path.exists(temporary):
            os.unlink(temporary)
        raise


def atomic_write_csv(path: Path, frame: pd.DataFrame, float_format: str | None = "%.6g") -> None:
    atomic_write_text(path, frame.to_csv(index=False, float_format=float_format, lineterminator="\n"))
