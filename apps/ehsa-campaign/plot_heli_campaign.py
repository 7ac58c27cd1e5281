#!/usr/bin/env python3
"""PNG plots of an `ehsa-campaign heli` output directory (matplotlib, Agg backend).

- feature_vs_clogging.png: each solution's feature over its clean value against the truth
  clogging ratio, every flight of every degraded history, with the law the calibration fitted
  (F/F0 - 1 = kappa c / (1 - c)^n) and the end of life c_EoL;
- rul_<population>_<id>.png for each degraded history: the median RUL and its interval of both
  solutions against flight hours, the true RUL and the alpha-lambda cone (1 +/- alpha) r*.
Usage: plot_heli_campaign.py OUT_DIR
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

SOLUTIONS = (("s01", "solution-01", "F_fo1"), ("s02", "solution-02", "F_fo2"))


def num(v):
    try:
        return float(v)
    except ValueError:
        return math.nan


def main(out_dir):
    with open(os.path.join(out_dir, "summary.json")) as f:
        summary = json.load(f)
    with open(os.path.join(out_dir, "heli_histories.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    cal = summary["calibration"]
    c_eol = summary["config"]["c_eol"]
    alpha = summary["config"]["metrics"]["alpha"]

    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), sharey=True)
    for ax, (col, key, label) in zip(axes, SOLUTIONS):
        f0 = cal[key]["feature"][0]
        xs = [num(r["clogging"]) for r in rows if r["population"] == "degraded"]
        ys = [num(r[col + "_feature"]) / f0 for r in rows if r["population"] == "degraded"]
        ax.plot(xs, ys, ".", ms=3, alpha=0.5, label="flights (degraded histories)")
        k, n = cal[key]["kappa"], cal[key]["exponent"]
        grid = [i / 200.0 * 0.95 for i in range(201)]
        ax.plot(grid, [1.0 + k * c / (1.0 - c) ** n for c in grid], "k-", lw=1,
                label="calibration: 1 + %.3g c/(1-c)^%.3g" % (k, n))
        ax.axvline(c_eol, color="r", ls="--", lw=1, label="c_EoL")
        ax.set_xlabel("HS01 HP clogging ratio c (truth)")
        ax.set_title(label)
        ax.set_yscale("log")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("F / F0 (clean, 40 C)")
    axes[0].legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(out_dir, "feature_vs_clogging.png"), dpi=110)
    plt.close(fig)

    ids = sorted({r["id"] for r in rows if r["population"] == "degraded"}, key=int)
    for hid in ids:
        hr = [r for r in rows if r["population"] == "degraded" and r["id"] == hid]
        if not hr:
            continue
        eol = num(hr[0]["eol_h"])
        fig, ax = plt.subplots(figsize=(7, 4.2))
        t = [num(r["usage_h"]) for r in hr]
        ax.plot(t, [eol - x for x in t], "k-", lw=1, label="true RUL")
        ax.fill_between(t, [(1 - alpha) * (eol - x) for x in t], [(1 + alpha) * (eol - x) for x in t],
                        color="0.85", label="alpha = %.2g" % alpha)
        for (col, key, label), colour in zip(SOLUTIONS, ("C0", "C1")):
            pts = [(num(r["usage_h"]), num(r[col + "_rul_median_h"]), num(r[col + "_rul_lower_h"]),
                    num(r[col + "_rul_upper_h"])) for r in hr if r[col + "_rul_median_h"] != ""]
            if not pts:
                continue
            ax.plot([p[0] for p in pts], [p[1] for p in pts], "-", color=colour, lw=1.2, label=label + " median")
            ax.fill_between([p[0] for p in pts], [p[2] for p in pts], [min(p[3], 3 * eol) for p in pts],
                            color=colour, alpha=0.15)
        ax.set_xlabel("flight hours")
        ax.set_ylabel("RUL (FH)")
        ax.set_ylim(0, 1.6 * eol)
        ax.set_title("degraded history %s (x%s), t_EoL %.0f FH" % (hid, hr[0]["acceleration"], eol))
        ax.legend(fontsize=7)
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out_dir, "rul_degraded_%s.png" % hid), dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_heli_campaign.py OUT_DIR")
    main(sys.argv[1])
