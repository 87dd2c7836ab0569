"""What a study found: a one-screen table per controller, and figures (success rate against
each factor, a heat map over two factors, histograms of the metrics, percentile envelopes of
the heading error and of d over time from the stored traces).

A case is **stable** when it ran and did not diverge, and **tracks** when it is stable and its
end errors are within ``ANGLE_TOL`` (heading, rad) and ``DISTANCE_TOL`` (d, m) at the end of every
hold segment."""

from __future__ import annotations

from pathlib import Path

import numpy as np

ANGLE_TOL = np.radians(5.0)
DISTANCE_TOL = 0.25


def classify(df):
    df = df.copy()
    df["stable"] = df["ok"] & ~df["diverged"]
    df["tracks"] = df["stable"] & (df["end_error_angle_max"].fillna(np.inf) < ANGLE_TOL) & (df["end_error_distance_max"].fillna(np.inf) < DISTANCE_TOL)
    return df


def summary_table(df) -> str:
    df = classify(df)
    lines = [f"{'controller':<18} {'cases':>6} {'stable':>7} {'tracks':>7} {'rise med':>9} {'rise max':>9} {'peak|v| med':>11} {'peak|v| max':>11} {'out of box med':>14}"]
    for c, g in df.groupby("controller", sort=False):
        st = g[g["stable"]]
        med = lambda s: f"{np.nanmedian(s):.3g}" if s.notna().any() else "-"
        mx = lambda s: f"{np.nanmax(s):.3g}" if s.notna().any() else "-"
        lines.append(
            f"{c:<18} {len(g):>6} {100 * g['stable'].mean():>6.1f}% {100 * g['tracks'].mean():>6.1f}% {med(st['rise_max']):>9} {mx(st['rise_max']):>9} "
            f"{med(st['peak_v_cmd']):>11} {mx(st['peak_v_cmd']):>11} {med(st['time_out_of_design']):>14}"
        )
    return "\n".join(lines) + "\n"


def _factor_columns(df):
    return [c for c in df.columns if c.startswith("factor:") and df[c].nunique() > 1]


def _binned(x, bins=6):
    x = np.asarray(x)
    if x.dtype == bool or len(np.unique(x)) <= bins:
        return x, np.unique(x)
    edges = np.quantile(x, np.linspace(0, 1, bins + 1))
    idx = np.clip(np.searchsorted(edges, x, side="right") - 1, 0, bins - 1)
    centres = 0.5 * (edges[:-1] + edges[1:])
    return centres[idx], centres


def figures(df, out_dir, traces_dir=None, heat=("factor:parameters.K", "factor:parameters.m1")) -> list[Path]:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    df = classify(df)
    ctrls = list(dict.fromkeys(df["controller"]))
    written = []
    # success rate against each factor
    factors = _factor_columns(df)
    if factors:
        fig, axes = plt.subplots(1, len(factors), figsize=(3.2 * len(factors), 3.2), squeeze=False)
        for ax, f in zip(axes[0], factors):
            for c in ctrls:
                g = df[df["controller"] == c]
                b, levels = _binned(g[f].to_numpy())
                rate = [g["tracks"][b == lv].mean() for lv in levels]
                ax.plot(levels.astype(float), rate, "o-", label=c, ms=3)
            ax.set_xlabel(f.removeprefix("factor:"))
            ax.set_ylim(-0.05, 1.05)
            ax.grid(True, alpha=0.3)
        axes[0][0].set_ylabel("share of cases that track")
        axes[0][0].legend(fontsize=7)
        fig.tight_layout()
        p = out_dir / "success_by_factor.png"
        fig.savefig(p, dpi=100)
        plt.close(fig)
        written.append(p)
    # heat map over two factors
    if all(h in df.columns for h in heat):
        fig, axes = plt.subplots(1, len(ctrls), figsize=(3.2 * len(ctrls), 3.0), squeeze=False)
        for ax, c in zip(axes[0], ctrls):
            g = df[df["controller"] == c]
            bx, lx = _binned(g[heat[0]].to_numpy(), 5)
            by, ly = _binned(g[heat[1]].to_numpy(), 5)
            m = np.array([[g["tracks"][(bx == x) & (by == y)].mean() if ((bx == x) & (by == y)).any() else np.nan for x in lx] for y in ly])
            im = ax.imshow(m, origin="lower", vmin=0, vmax=1, cmap="RdYlGn", aspect="auto", extent=[0, len(lx), 0, len(ly)])
            ax.set_xticks(np.arange(len(lx)) + 0.5, [f"{v:.3g}" for v in lx], fontsize=7)
            ax.set_yticks(np.arange(len(ly)) + 0.5, [f"{v:.3g}" for v in ly], fontsize=7)
            ax.set_title(c, fontsize=8)
            ax.set_xlabel(heat[0].removeprefix("factor:"), fontsize=7)
        axes[0][0].set_ylabel(heat[1].removeprefix("factor:"), fontsize=7)
        fig.colorbar(im, ax=axes[0].tolist(), shrink=0.8, label="share that tracks")
        p = out_dir / "success_heatmap.png"
        fig.savefig(p, dpi=100)
        plt.close(fig)
        written.append(p)
    # histograms
    fig, axes = plt.subplots(1, 3, figsize=(12, 3.2))
    for ax, (col, label) in zip(axes, [("rise_max", "worst rise time (s)"), ("peak_v_cmd", "peak |v_cmd| (m/s, rad/s)"), ("time_out_of_design", "time out of the design box (s)")]):
        for c in ctrls:
            v = df[(df["controller"] == c) & df["stable"]][col].dropna()
            if len(v):
                ax.hist(v, bins=30, histtype="step", label=c)
        ax.set_xlabel(label)
        ax.grid(True, alpha=0.3)
    axes[0].set_ylabel("stable cases")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    p = out_dir / "metric_histograms.png"
    fig.savefig(p, dpi=100)
    plt.close(fig)
    written.append(p)
    # envelopes from the traces
    if traces_dir is not None and Path(traces_dir).is_dir():
        from .metrics import wrap_angle
        from .traces import read_trace

        grid = None
        fig, axes = plt.subplots(2, len(ctrls), figsize=(3.2 * len(ctrls), 5.5), sharex=True, squeeze=False)
        for k, c in enumerate(ctrls):
            rows_e, rows_d = [], []
            for case in df[(df["controller"] == c) & df["stable"]]["case"]:
                f = Path(traces_dir) / f"{case}.csv"
                if not f.is_file():
                    continue
                tr = read_trace(f)
                if grid is None:
                    grid = np.linspace(0.0, float(tr["time"][-1]), 241)
                e = np.abs(wrap_angle(tr["c_ref.theta_c"] - tr["c.theta_c"]))
                rows_e.append(np.interp(grid, tr["time"], e))
                rows_d.append(np.interp(grid, tr["time"], tr["c.d"]))
            if not rows_e:
                continue
            for ax, rows, lab in ((axes[0][k], rows_e, "|heading error| (deg)"), (axes[1][k], rows_d, "d (m)")):
                y = np.array(rows) * (180 / np.pi if rows is rows_e else 1.0)
                p5, p50, p95 = np.percentile(y, [5, 50, 95], axis=0)
                ax.fill_between(grid, p5, p95, alpha=0.3, label="5-95 %")
                ax.plot(grid, p50, lw=1.2, label="median")
                ax.grid(True, alpha=0.3)
                if k == 0:
                    ax.set_ylabel(lab)
            axes[0][k].set_title(f"{c} ({len(rows_e)} stable)", fontsize=8)
            axes[1][k].set_xlabel("t (s)")
        axes[0][0].legend(fontsize=7)
        fig.tight_layout()
        p = out_dir / "envelopes.png"
        fig.savefig(p, dpi=100)
        plt.close(fig)
        written.append(p)
    return written


def worst_cases(df, n=3) -> str:
    """The stable cases with the largest peak command and the failing ones, per controller."""
    df = classify(df)
    lines = []
    for c, g in df.groupby("controller", sort=False):
        fails = g[~g["tracks"]]
        lines.append(f"{c}: {len(fails)} of {len(g)} cases do not track")
        cols = [x for x in g.columns if x.startswith("factor:") and g[x].nunique() > 1]
        for _, r in fails.head(n).iterrows():
            lines.append("  " + ", ".join(f"{x.removeprefix('factor:')}={r[x]:.3g}" if isinstance(r[x], float) else f"{x.removeprefix('factor:')}={r[x]}" for x in cols) + ("  (diverged)" if r["diverged"] else ""))
    return "\n".join(lines) + "\n"
