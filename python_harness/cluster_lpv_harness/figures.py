"""The paper's Figs. 3-8: each LPV controller (full line) against the PI (dashed), from
co-simulation traces. Fig. 3/6: cluster-space variables; Fig. 4/7: control action in cluster
space (J v_cmd); Fig. 5/8: control action in robot space (v_cmd)."""

from __future__ import annotations

from pathlib import Path

import numpy as np

CLUSTER = ["xc", "yc", "theta_c", "d", "phi1", "phi2"]
ROBOT = ["x1", "y1", "theta1", "x2", "y2", "theta2"]
ANGLES = {"theta_c", "phi1", "phi2", "theta1", "theta2"}

# (figure numbers, quantity, variable prefix, channel names, y label)
LAYOUT = [
    ("Cluster space variables", "c", CLUSTER, "{ch} ({u})"),
    ("Control action in cluster space (J v_cmd)", "v_cmd_cluster", CLUSTER, "V_{ch} ({u}/s)"),
    ("Control action in robot space (v_cmd)", "v_cmd", ROBOT, "V_{ch} ({u}/s)"),
]


def _unit(ch: str) -> str:
    return "deg" if ch in ANGLES else "m"


def _scale(ch: str) -> float:
    return 180.0 / np.pi if ch in ANGLES else 1.0


def paper_figures(traces: dict[str, np.ndarray], out_dir: str | Path, pairs=(("LPV1", "PI"), ("LPV2", "PI"))) -> list[Path]:
    """Writes fig3..fig8 PNGs for each (controller, baseline) pair; returns their paths."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    fig_no = 3
    for ctrl, base in pairs:
        if ctrl not in traces or base not in traces:
            raise KeyError(f"need traces for {ctrl} and {base}; have {sorted(traces)}")
        a, b = traces[ctrl], traces[base]
        for title, prefix, channels, ylabel in LAYOUT:
            fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
            for k, ch in enumerate(channels):
                ax = axes[k % 3][k // 3]
                s = _scale(ch)
                col = f"{prefix}.{ch}"
                ax.plot(a["time"], a[col] * s, "-", color="tab:blue", lw=1.4, label=ctrl)
                ax.plot(b["time"], b[col] * s, "--", color="tab:red", lw=1.4, label=base)
                if prefix == "c" and f"c_ref.{ch}" in a.dtype.names:
                    ax.plot(a["time"], a[f"c_ref.{ch}"] * s, ":", color="0.4", lw=1.0, label="reference")
                ax.set_ylabel(ylabel.format(ch=ch, u=_unit(ch)))
                ax.grid(True, alpha=0.3)
            for ax in axes[-1]:
                ax.set_xlabel("t (s)")
            axes[0][0].legend(loc="best", fontsize=8)
            fig.suptitle(f"Fig. {fig_no}. {title}, {ctrl} vs. {base} (full vs. dashed line)")
            fig.tight_layout()
            p = out_dir / f"fig{fig_no}_{ctrl.lower()}_vs_{base.lower()}_{prefix}.png"
            fig.savefig(p, dpi=110)
            plt.close(fig)
            written.append(p)
            fig_no += 1
    return written
