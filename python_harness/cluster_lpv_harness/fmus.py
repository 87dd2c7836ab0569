"""Where the built FMUs are, and the data that ships with the package (scenarios, designs,
preset controller artifacts)."""

from __future__ import annotations

import os
from importlib import resources
from pathlib import Path

DIST_ENV = "CLUSTER_LPV_DIST"


def dist_dir(dist: str | os.PathLike | None = None) -> Path:
    """The folder of built FMUs: ``dist`` if given, else ``$CLUSTER_LPV_DIST``, else ``./dist``
    in the current directory."""
    if dist is not None:
        return Path(dist)
    return Path(os.environ.get(DIST_ENV, "dist"))


def fmu_path(model_identifier: str, dist: str | os.PathLike | None = None) -> Path:
    """Path of ``<model_identifier>.fmu`` in the FMU folder; a clear error if it is not there."""
    d = dist_dir(dist)
    p = d / f"{model_identifier}.fmu"
    if not p.is_file():
        how = "the dist argument" if dist is not None else f"--dist / ${DIST_ENV} (default ./dist)"
        raise FileNotFoundError(
            f"{p} does not exist: build the FMUs (`cluster-lpv build-fmus --out {d}`, or the "
            f"repository's scripts/main.sh) or point {how} at the folder that holds them"
        )
    return p


def data_file(kind: str, name: str) -> Path:
    """A file shipped with the package: ``kind`` is ``scenarios``, ``designs`` or
    ``controllers``; ``name`` the file name (``paper.toml``)."""
    p = resources.files("cluster_lpv_harness") / "data" / kind / name
    path = Path(str(p))
    if not path.is_file():
        raise FileNotFoundError(f"no {kind} file '{name}' ships with cluster_lpv_harness (there are: {', '.join(data_names(kind))})")
    return path


def data_names(kind: str) -> list[str]:
    """The names of the files of one kind shipped with the package."""
    d = resources.files("cluster_lpv_harness") / "data" / kind
    return sorted(e.name for e in d.iterdir() if e.is_file()) if d.is_dir() else []


def scenario_path(name_or_path: str | os.PathLike) -> Path:
    """A scenario file: an existing path, or the name of a shipped scenario (``paper``,
    ``turning``)."""
    p = Path(name_or_path)
    if p.is_file():
        return p
    if p.suffix == "" and p.parent == Path("."):
        shipped = [n[:-5] for n in data_names("scenarios") if n.endswith(".toml")]
        if p.name in shipped:
            return data_file("scenarios", p.name + ".toml")
        raise FileNotFoundError(f"no scenario file at {p} and no shipped scenario of that name (shipped: {', '.join(shipped)})")
    raise FileNotFoundError(f"no scenario file at {p}")
