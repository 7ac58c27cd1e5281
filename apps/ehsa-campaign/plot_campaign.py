#!/usr/bin/env python3
"""PNG plots of an ehsa-campaign output directory (matplotlib, Agg backend).

For every degraded history: the feature (m/Pa) against flight hours with the detection time;
the fault indicator the filter sees with the failure threshold's hazard zone, on the axis whose
units the threshold has (summary.json feature_threshold.units: the temperature-compensated
indicator for the campaign's mapped threshold, which has no single value in m/Pa since the
compensation depends on each BIT's oil temperature; the feature axis only for a threshold in
feature units); and the RUL (median, interval) against time with the true RUL and the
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


def threshold_in_feature_units(thr):
    """True when feature_threshold is in feature units (m/Pa), else it is in indicator units."""
    return thr.get("units", "feature") == "feature"


def plot_history(out_dir, summary, h):
    rows = read_rows(os.path.join(out_dir, h["file"]))
    t = [num(r["usage_h"]) for r in rows]
    feat = [num(r["feature_m_pa"]) for r in rows]
    thr = summary["feature_threshold"]
    alpha = summary["metrics_parameters"]["alpha_lambda_alpha"]
    fig, (a1, ai, a2) = plt.subplots(3, 1, figsize=(9, 9.5), sharex=True)
    a1.plot(t, feat, ".", ms=3, label="BIT feature (spool per pressure)")
    ai.set_ylabel("fault indicator (-)")
    if threshold_in_feature_units(thr):
        zone_axis = a1
    else:
        zone_axis = ai
        ai.set_ylabel("fault " + thr["units"].replace(" (", ", ").rstrip(")") + " (-)")
    # The indicator is 0 until the detector's baseline is complete: plot it from then on.
    ind = [(x, num(r["indicator"])) for x, r in zip(t, rows) if num(r["indicator"]) != 0.0]
    if ind:
        ai.plot([p[0] for p in ind], [p[1] for p in ind], ".", ms=3, color="tab:purple",
                label="fault indicator (filter input)")
    zone_axis.axhspan(thr["lower"], thr["upper"], color="tab:red", alpha=0.12, label="hazard zone")
    zone_axis.axhline(thr["mean"], color="tab:red", lw=1, label="failure threshold (mean)")
    for ax in (a1, ai):
        if h.get("detection_h") is not None:
            ax.axvline(h["detection_h"], color="tab:green", ls="--", label="detection")
        if h.get("onset_h") is not None:
            ax.axvline(h["onset_h"], color="grey", ls=":", label="fault onset (truth)")
        ax.legend(loc="upper left", fontsize=8)
    a1.set_ylabel("feature (m/Pa)")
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
