"""Python harness for the cluster-lpv FMUs (fmpy based)."""

from .fmus import dist_dir, fmu_path

__all__ = ["dist_dir", "fmu_path"]
