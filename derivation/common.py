"""What every derivation shares: its default folders, its command line and atomic file output."""
from __future__ import annotations

import argparse
from pathlib import Path
from typing import Callable

from spine_model import REPO
from spine_model.model.parameters import DATA_DIR


def default_shared() -> Path:
    """``<repo>/../shared``: the raw public sources."""
    return REPO.parent / "shared"


def default_out() -> Path:
    """The package's data folder (spine_model/model/data), where the model tables live."""
    return DATA_DIR


def run(doc: str, derive: Callable[[Path], dict], write_outputs: Callable[[dict, Path, Path], None],
        summary: Callable[[dict], None] | None = None, argv=None,
        figure: Callable[[dict, Path], None] | None = None) -> int:
    """The command line of a model-table derivation: --shared, --out, --quiet (and --figure where the
    derivation draws one); derive from the sources, write the outputs, print the summary."""
    ap = argparse.ArgumentParser(description=doc.splitlines()[0])
    ap.add_argument("--shared", type=Path, default=default_shared(), help="shared/ folder (default <repo>/../shared)")
    ap.add_argument("--out", type=Path, default=default_out(), help="output folder (default spine_model/model/data)")
    if figure is not None:
        ap.add_argument("--figure", type=Path, default=None, help="write the derivation's figure (PNG) here")
    ap.add_argument("--quiet", action="store_true", help="do not print the summary")
    args = ap.parse_args(argv)
    result = derive(args.shared)
    write_outputs(result, args.shared, args.out)
    if figure is not None and args.figure is not None:
        figure(result, args.figure)
    if summary is not None and not args.quiet:
        summary(result)
    return 0
