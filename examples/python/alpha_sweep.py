"""The alpha case study's slider forces, as in the paper's figure, with
matplotlib: python3 examples/python/alpha_sweep.py --out DIR (writes
DIR/alpha_slider_forces.png)."""
import argparse
import pathlib

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt

import hybridyn
from sweep_common import alpha_sweep


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", default="out", help="output folder")
    ap.add_argument("--step", type=float, default=0.5, help="sample step, deg (= s)")
    args = ap.parse_args()
    out = pathlib.Path(args.out)
    out.mkdir(parents=True, exist_ok=True)

    m = hybridyn.Model("3prs_rrp")
    t, U, t_singular = alpha_sweep(m, args.step)
    fig, ax = plt.subplots(figsize=(7, 4))
    for k, style in zip(range(3), ("-", "-", "--")):  # the sliders first in effort order
        ax.plot(t, U[:, k], style, label=m.effort_names[k])  # legs 2 and 3 mirror each other: F2 = F3
    if t_singular is not None:
        ax.axvline(t_singular, color="grey", ls="--", lw=0.8, label=f"type II singularity ({t_singular:.2f} deg)")
    ax.set_xlabel("alpha (deg)")
    ax.set_ylabel("slider force (N)")
    ax.set_title("3PRS-RRP, alpha case study: slider forces")
    ax.grid(True, lw=0.3)
    ax.legend()
    fig.tight_layout()
    png = out / "alpha_slider_forces.png"
    fig.savefig(png, dpi=120)
    print(f"wrote {png}: {len(t)} samples from alpha = 0 to {t[-1]:g} deg; "
          f"largest |slider force| {abs(U[:, :3]).max():.4g} N")


if __name__ == "__main__":
    main()
