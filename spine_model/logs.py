"""Send a Snakemake job's stdout / stderr to its log file."""
from __future__ import annotations

import contextlib
import traceback
from pathlib import Path


@contextlib.contextmanager
def redirect_to_log(path):
    """Everything printed inside goes to ``path``; an exception is logged, then re-raised."""
    Path(path).parent.mkdir(parents=True, exist_ok=True)
    with open(path, "w") as stream, contextlib.redirect_stdout(stream), contextlib.redirect_stderr(stream):
        try:
            yield
        except BaseException:
            traceback.print_exc(file=stream)
            stream.flush()
            raise
