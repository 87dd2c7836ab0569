"""How to choose omega_max, the heading-rate bound of an any-heading design: for each value,
synthesise LPV1 and LPV2 any heading (`cluster-lpv synth`, full verification), export the
controller FMU, run the paper scenario (`cluster-lpv paper`) and measure gamma_opt, the theta_c
rise time at d = 1 m and d = 5 m, the peak robot command and the peak measured heading rate
(the derivative of the plant's theta_c, not the scheduled value, which is clamped to the box).

    .venv/bin/python studies/omega_tradeoff.py            # about 15 minutes on 2 cores
    .venv/bin/python studies/omega_tradeoff.py --values 3,5

Writes out/omega-tradeoff/{table.md,results.csv,omega-tradeoff.png}; docs/omega-max.md shows
the figure and table of one run (copied to docs/figures/omega-tradeoff.png).
"""

from __future__ import annotations

import argparse
import csv
import re
import subprocess
import sys
from pathlib import Path

import numpy as np

REPO = Path(__file__).resolve().parents[1]
BASES = {"LPV1_any_heading": "lpv1-any-heading", "LPV2_any_heading": "lpv2-any-heading"}


def design_text(base: str, omega_max: float, name: str) -> str:
    text = (REPO / "designs" / f"{base}.toml").read_text()
    text, n1 = re.subn(r"(?m)^omega_max = .*$", f"omega_max = {omega_max!r}", text)
    text, n2 = re.subn(r'(?m)^name = ".*"$', f'name = "{name}"', text)
    if n1 != 1 or n2 != 1:
        raise SystemExit(f"designs/{base}.toml: expected one omega_max and one name line")
    return text


def step_rows(summary: Path, name: str) -> list[list[str]]:
    rows = []
    for line in summary.read_text().splitlines():
        parts = line.split()
        if parts and parts[0] == name:
            rows.append(parts)
    return rows


def measure(tool: Path, work: Path, base: str, omega_max: float) -> dict:
    name = f"{base.upper().replace('-', '_')}_w{omega_max:g}".replace(".", "p")
    d = work / name
    d.mkdir(parents=True, exist_ok=True)
    (d / "design.toml").write_text(design_text(base, omega_max, name))
    art = d / "controller.json"
    synth = subprocess.run([str(tool), "synth", "--design", str(d / "design.toml"), "--out", str(art)],
                           capture_output=True, text=True)
    (d / "synth.log").write_text(synth.stdout + synth.stderr)
    row = {"design": base, "omega_max": omega_max, "verified": synth.returncode == 0}
    m = re.search(r"gamma_opt\s+([0-9.]+)", synth.stdout)
    row["gamma_opt"] = float(m.group(1)) if m else float("nan")
    if synth.returncode != 0:
        errors = [ln for ln in (synth.stdout + synth.stderr).splitlines() if ln.startswith("error:")]
        row["failure"] = errors[-1][len("error: "):][:90] if errors else f"exit code {synth.returncode}"
        return row
    fmus = d / "fmus"
    subprocess.run([str(tool), "build-fmus", "--controller", str(art), "--out", str(fmus)],
                   check=True, capture_output=True)
    subprocess.run([str(tool), "paper", "--dist", str(fmus), "--controllers", name, "--out", str(d / "run"),
                    "--quiet"], check=True, capture_output=True)
    rows = step_rows(d / "run" / "paper_summary.txt", name)
    # rows: ctrl step t from -> to unit rise overshoot settle end unit peak
    theta = [r for r in rows if r[1] == "c_ref.theta_c" and r[3] == "0"]
    row["rise_d1"] = float(theta[0][7])   # the pulse at 1 s, d = 1 m
    row["rise_d5"] = float(theta[1][7])   # the pulse at 15 s, d = 5 m
    row["peak_v_cmd"] = max(float(r[-1]) for r in rows)
    trace = d / "run" / f"paper_{name.lower()}.csv"
    with trace.open() as f:
        rd = csv.reader(f)
        head = next(rd)
        data = np.array([[float(x) for x in r] for r in rd])
    col = {h: i for i, h in enumerate(head)}
    t = data[:, col["time"]]
    th = np.unwrap(data[:, col["c.theta_c"]])
    row["peak_heading_rate"] = float(np.max(np.abs(np.gradient(th, t))))
    ood = data[:, col["out_of_design"]]
    row["time_out_of_design"] = float(np.sum(np.diff(t) * (ood[:-1] > 0.5)))
    return row


def plot(rows: list[dict], out: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(2, 2, figsize=(10, 7), sharex=True)
    for base, style in zip(BASES.values(), ["o-", "s--"]):
        rs = sorted((r for r in rows if r["design"] == base and r["verified"]), key=lambda r: r["omega_max"])
        w = [r["omega_max"] for r in rs]
        ax[0, 0].plot(w, [r["gamma_opt"] for r in rs], style, label=base)
        ax[0, 1].plot(w, [r["rise_d1"] for r in rs], style, label=f"{base}, d = 1 m")
        ax[0, 1].plot(w, [r["rise_d5"] for r in rs], style, alpha=0.5, label=f"{base}, d = 5 m")
        ax[1, 0].plot(w, [r["peak_v_cmd"] for r in rs], style, label=base)
        ax[1, 1].plot(w, [r["peak_heading_rate"] for r in rs], style, label=base)
    lim = max(r["omega_max"] for r in rows)
    ax[1, 1].plot([0, lim], [0, lim], "k:", label="omega = omega_max")
    for a, title in zip(ax.flat, ["gamma_opt", "theta_c rise 10-90 % (s)", "peak |v_cmd| (m/s)",
                                  "peak measured heading rate (rad/s)"]):
        a.set_title(title)
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    for a in ax[1]:
        a.set_xlabel("omega_max (rad/s)")
    fig.suptitle("Any-heading designs against their heading-rate bound (paper scenario)")
    fig.tight_layout()
    fig.savefig(out, dpi=110)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--tool", type=Path, default=REPO / "target" / "release" / "cluster-lpv")
    ap.add_argument("--out", type=Path, default=REPO / "out" / "omega-tradeoff")
    ap.add_argument("--values", default="1,2,3,5,8,10,12", help="omega_max values (rad/s), comma separated")
    args = ap.parse_args(argv)
    if not args.tool.exists():
        print(f"error: {args.tool} not found: run scripts/build.sh", file=sys.stderr)
        return 2
    values = [float(v) for v in args.values.split(",")]
    from tqdm import tqdm

    rows = []
    jobs = [(b, w) for b in BASES.values() for w in values]
    for base, w in tqdm(jobs, desc="omega_max designs", unit="design"):
        rows.append(measure(args.tool, args.out, base, w))
    keys = ["design", "omega_max", "verified", "gamma_opt", "rise_d1", "rise_d5", "peak_v_cmd",
            "peak_heading_rate", "time_out_of_design"]
    with (args.out / "results.csv").open("w", newline="") as f:
        wr = csv.DictWriter(f, fieldnames=keys)
        wr.writeheader()
        for r in rows:
            wr.writerow({k: r.get(k, "") for k in keys})
    lines = ["| design | omega_max (rad/s) | gamma_opt | rise d = 1 m (s) | rise d = 5 m (s) | peak abs(v_cmd) (m/s) "
             "| peak heading rate (rad/s) | time out of design (s) |", "| --- " * 8 + "|"]
    for r in rows:
        if not r["verified"]:
            lines.append(f"| {r['design']} | {r['omega_max']:g} | {r['gamma_opt']:.4f} | not written: {r['failure']} | | | | |")
            continue
        lines.append(f"| {r['design']} | {r['omega_max']:g} | {r['gamma_opt']:.4f} | {r['rise_d1']:.3f} | "
                     f"{r['rise_d5']:.3f} | {r['peak_v_cmd']:.2f} | {r['peak_heading_rate']:.2f} | "
                     f"{r['time_out_of_design']:.3f} |")
    (args.out / "table.md").write_text("\n".join(lines) + "\n")
    print("\n".join(lines))
    plot(rows, args.out / "omega-tradeoff.png")
    print(f"wrote {args.out / 'omega-tradeoff.png'}, {args.out / 'table.md'}, {args.out / 'results.csv'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
