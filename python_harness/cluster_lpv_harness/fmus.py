"""Where the built FMUs are."""

from __future__ import annotations

import os
from pathlib import Path

REPO = Path(__file__).resolve().parents[2]


def dist_dir() -> Path:
    """The folder of built FMUs: ``$CLUSTER_LPV_DIST``, else ``<repo>/dist``."""
    return Path(os.environ.get("CLUSTER_LPV_DIST", REPO / "dist"))


def fmu_path(model_identifier: str) -> Path:
    """Path of ``<model_identifier>.fmu``; a clear error if it has not been built."""
    p = dist_dir() / f"{model_identifier}.fmu"
    if not p.is_file():
        raise FileNotFoundError(
            f"{p} does not exist: build the FMUs first (scripts/main.sh, or "
            "`cluster-lpv build-fmus --out dist`)"
        )
    return p
