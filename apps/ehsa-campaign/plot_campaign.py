#!/usr/bin/env python3
"""PNG plots of an ehsa-campaign output directory (matplotlib, Agg backend).

For every degraded history: the feature against flight hours with the failure-threshold band
and the detection time, and the RUL (median, interval) against time with the true RUL and the
alpha-lambda cone (1 +/- alpha) r*. Usage: plot_campaign.py OUT_DIR
"""
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read_rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(v):
    x = float(v)
    return x if math.isfinite(x) else float("nan")


def plot_history(out_dir, summary, h):
    rows = read_rows(os.path.join(out_dir, h["file"]))
    t = [num(r["usage_h"]) for r in rows]
    feat = [num(r["feature_m_pa"]) for r in rows]
    thr = summary["feature_threshold"]
    alpha = summary["metrics_parameters"]["alpha_lambda_alpha"]
    fig, (a1, a2) = plt.subplots(2, 1, figsize=(9, 7), sharex=True)
    a1.plot(t, feat, ".", ms=3, label="BIT feature (spool per pressure)")
    a1.axhspan(thr["lower"], thr["upper"], color="tab:red", alpha=0.12, label="hazard zone")
    a1.axhline(thr["mean"], color="tab:red", lw=1, label="failure threshold (mean)")
    if h.get("detection_h") is not None:
        a1.axvline(h["detection_h"], color="tab:green", ls="--", label="detection")
    if h.get("onset_h") is not None:
        a1.axvline(h["onset_h"], color="grey", ls=":", label="fault onset (truth)")
    a1.set_ylabel("feature (m/Pa)")
    a1.legend(loc="upper left", fontsize=8)
    a1.set_title("history %d (%s): detection and prognosis" % (h["id"], h["shape"]))

    pr = [r for r in rows if r["rul_valid"] == "1" and num(r["usage_h"]) >= (h.get("detection_h") or 0)]
    if pr:
        tp = [num(r["usage_h"]) for r in pr]
        med = [num(r["rul_median_h"]) for r in pr]
        lo = [num(r["rul_lower_h"]) for r in pr]
        hi = [num(r["rul_upper_h"]) for r in pr]
        true = [h["eol_h"] - x for x in tp]
        a2.fill_between(tp, [(1 - alpha) * r for r in true], [(1 + alpha) * r for r in true],
                        color="tab:grey", alpha=0.25, label="alpha cone (%.0f %%)" % (100 * alpha))
        a2.plot(tp, true, "k-", lw=1, label="true RUL")
        a2.plot(tp, med, "b.-", ms=3, lw=0.8, label="RUL median")
        top = max(true) * 2.0
        a2.fill_between(tp, lo, [min(x, top) for x in hi], color="tab:blue", alpha=0.15,
                        label="RUL interval")
        a2.set_ylim(0, top)
    a2.set_xlabel("flight hours")
    a2.set_ylabel("RUL (h)")
    a2.legend(loc="upper right", fontsize=8)
    fig.tight_layout()
    path = os.path.join(out_dir, h["file"].replace(".csv", ".png"))
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    out_dir = sys.argv[1]
    with open(os.path.join(out_dir, "summary.json")) as f:
        summary = json.load(f)
    for h in summary["histories"]:
        if h["kind"] == "degraded" and h["flights"] > 0:
            print(plot_history(out_dir, summary, h))
    return 0


if __name__ == "__main__":
    sys.exit(main())
