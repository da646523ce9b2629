"""A small design study: the largest slider force over the alpha sweep from
0 to 45 deg (before the forward singularity of every design here) as a
function of the rod length a6, each design a copy of the model with one
parameter changed, mapped over processes (models pickle by name and
parameter values): python3 examples/python/design_study.py --out DIR
(writes DIR/design_a6.png and prints the table)."""
import argparse
import multiprocessing
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np

import hybridyn
from sweep_common import alpha_sweep


END_DEG = 45.0


def largest_slider_force(model):
    t, U, t_singular = alpha_sweep(model, step_deg=0.5, end_deg=END_DEG)
    if t[-1] < END_DEG:
        raise RuntimeError(f"a6 = {model.parameter('a6')}: the sweep ends at {t[-1]} deg, before {END_DEG} deg")
    return float(np.abs(U[:, :3]).max()), float(t[-1]), t_singular


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default="out", help="output folder")
    ap.add_argument("--designs", type=int, default=7, help="number of rod lengths")
    ap.add_argument("--processes", type=int, default=2)
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    base = hybridyn.Model("3prs_rrp")
    a6_paper = base.parameter("a6")
    lengths = np.linspace(0.9 * a6_paper, 1.1 * a6_paper, args.designs)
    designs = [base.with_parameter("a6", a6) for a6 in lengths]
    with multiprocessing.get_context("fork").Pool(args.processes) as pool:
        results = pool.map(largest_slider_force, designs)
    print(" a6 (m)   largest |slider force| (N)   sweep to alpha (deg)   singular at (deg)")
    for a6, (f, end, ts) in zip(lengths, results):
        print(f" {a6:.4f}   {f:26.4f}   {end:20.1f}   {ts if ts is None else round(ts, 3)}")
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.plot(lengths * 1e3, [r[0] for r in results], "o-")
    ax.axvline(a6_paper * 1e3, color="grey", ls="--", lw=0.8, label="paper's a6")
    ax.set_xlabel("rod length a6 (mm)")
    ax.set_ylabel(f"largest |slider force|, alpha 0..{END_DEG:g} deg (N)")
    ax.set_title("3PRS-RRP design study")
    ax.grid(True, lw=0.3)
    ax.legend()
    fig.tight_layout()
    png = out / "design_a6.png"
    fig.savefig(png, dpi=120)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
