"""The paper's Figs. 3-8: each LPV controller (full line) against the PI (dashed), from
co-simulation traces. Fig. 3/6: cluster-space variables; Fig. 4/7: control action in cluster
space (J v_cmd); Fig. 5/8: control action in robot space (v_cmd). The same layout is drawn for
the any-heading designs (LPV1_any_heading in the places of LPV1's figures), and
:func:`turning_figure` shows the turning scenario, any-heading against paper-window."""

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
    """Writes fig3..fig8 PNGs for each (controller, baseline) pair; returns their paths. A pair
    whose baseline is None draws the controller alone."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    written = []
    for ctrl, base in pairs:
        # the paper's numbering: LPV1's weights Figs. 3-5, LPV2's Figs. 6-8
        fig_no = 6 if ctrl.upper().startswith("LPV2") else 3
        if ctrl not in traces or (base is not None and base not in traces):
            raise KeyError(f"need traces for {ctrl} and {base}; have {sorted(traces)}")
        a, b = traces[ctrl], (traces[base] if base is not None else None)
        for title, prefix, channels, ylabel in LAYOUT:
            fig, axes = plt.subplots(3, 2, figsize=(11, 8), sharex=True)
            for k, ch in enumerate(channels):
                ax = axes[k % 3][k // 3]
                s = _scale(ch)
                col = f"{prefix}.{ch}"
                ax.plot(a["time"], a[col] * s, "-", color="tab:blue", lw=1.4, label=ctrl)
                if b is not None:
                    ax.plot(b["time"], b[col] * s, "--", color="tab:red", lw=1.4, label=base)
                if prefix == "c" and f"c_ref.{ch}" in a.dtype.names:
                    ax.plot(a["time"], a[f"c_ref.{ch}"] * s, ":", color="0.4", lw=1.0, label="reference")
                ax.set_ylabel(ylabel.format(ch=ch, u=_unit(ch)))
                ax.grid(True, alpha=0.3)
            for ax in axes[-1]:
                ax.set_xlabel("t (s)")
            axes[0][0].legend(loc="best", fontsize=8)
            if b is not None:
                fig.suptitle(f"Fig. {fig_no}. {title}, {ctrl} vs. {base} (full vs. dashed line)")
                name = f"fig{fig_no}_{ctrl.lower()}_vs_{base.lower()}_{prefix}.png"
            else:
                fig.suptitle(f"Fig. {fig_no}. {title}, {ctrl}")
                name = f"fig{fig_no}_{ctrl.lower()}_{prefix}.png"
            fig.tight_layout()
            p = out_dir / name
            fig.savefig(p, dpi=110)
            plt.close(fig)
            written.append(p)
            fig_no += 1
    return written


def turning_figure(traces: dict[str, np.ndarray], out_dir: str | Path, any_heading=("LPV1_any_heading", "LPV2_any_heading"), window=("LPV1", "LPV2")) -> Path:
    """The turning scenario: heading (unwrapped) and its reference, the wrapped heading error,
    d, and the scheduling flag, for the any-heading designs (full lines) and the paper-window
    designs (dashed; their axes are clipped to the any-heading range, since they diverge once
    outside their window)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    have = [c for c in (*any_heading, *window) if c in traces]
    if not any(c in traces for c in any_heading):
        raise KeyError(f"need a trace of {' or '.join(any_heading)}; have {sorted(traces)}")
    colors = {"LPV1_any_heading": "tab:blue", "LPV2_any_heading": "tab:green", "LPV1": "tab:red", "LPV2": "tab:orange"}
    fig, axes = plt.subplots(2, 2, figsize=(12, 8), sharex=True)
    deg = 180.0 / np.pi
    ref = traces[have[0]]
    lim = {}
    for c in have:
        tr = traces[c]
        style = "-" if c in any_heading else "--"
        kw = dict(color=colors.get(c), lw=1.3, label=c)
        axes[0][0].plot(tr["time"], np.unwrap(tr["c.theta_c"]) * deg, style, **kw)
        axes[0][1].plot(tr["time"], tr["e.theta_c"] * deg, style, **kw)
        axes[1][0].plot(tr["time"], tr["c.d"], style, **kw)
        axes[1][1].plot(tr["time"], tr["out_of_design"].astype(float) + (0.02 * have.index(c)), style, **kw)
        if c in any_heading:
            for k, col in ((0, "c.theta_c"), (1, "e.theta_c"), (2, "c.d")):
                y = np.unwrap(tr[col]) * deg if col == "c.theta_c" else (tr[col] * deg if col == "e.theta_c" else tr[col])
                lo, hi = float(np.min(y)), float(np.max(y))
                a, b = lim.get(k, (lo, hi))
                lim[k] = (min(a, lo), max(b, hi))
    axes[0][0].plot(ref["time"], ref["c_ref.theta_c"] * deg, ":", color="0.4", lw=1.0, label="reference")
    axes[1][0].plot(ref["time"], ref["c_ref.d"], ":", color="0.4", lw=1.0, label="reference")
    for k, ax in enumerate((axes[0][0], axes[0][1], axes[1][0])):
        lo, hi = lim[k]
        pad = 0.15 * (hi - lo) + 1e-3
        ax.set_ylim(lo - pad, hi + pad)
    axes[0][0].set_ylabel("theta_c, unwrapped (deg)")
    axes[0][1].set_ylabel("e.theta_c, wrapped (deg)")
    axes[1][0].set_ylabel("d (m)")
    axes[1][1].set_ylabel("out_of_design")
    axes[1][1].set_ylim(-0.1, 1.3)
    for ax in axes.flat:
        ax.grid(True, alpha=0.3)
    for ax in axes[-1]:
        ax.set_xlabel("t (s)")
    axes[0][0].legend(loc="best", fontsize=8)
    fig.suptitle("Turning scenario: any-heading designs (full) vs. paper-window designs (dashed, clipped: they diverge outside 0..90 deg)")
    fig.tight_layout()
    p = out_dir / "turning.png"
    fig.savefig(p, dpi=110)
    plt.close(fig)
    return p
