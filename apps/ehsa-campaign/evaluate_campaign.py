#!/usr/bin/env python3
"""Seed 000 evaluation over several campaign seeds (issue 12).

Runs `ehsa-campaign run` once per seed (degraded + healthy histories each), reads every
summary.json and prints, as Markdown:
  - one row per seed and the mean and sample sd over the seeds of: RA at lambda, alpha-lambda
    passes, median signed RUL error at t_lambda over the life after onset, mean leakage at
    detection (share of the failure leakage), healthy histories with a false alarm;
  - the same metrics per growth shape and per oil-temperature class, pooled over the seeds.

--wide applies issue 12's wider generator through life.yaml settings: all four growth shapes,
life after onset 60-1500 h, one of the cold / temperate / hot oil classes per history.
Tune on seeds 101-105 (--seeds 101-105), report on seeds 1-5 (the default).

Usage: evaluate_campaign.py --bin build/ci/apps/ehsa-campaign/ehsa-campaign [--wide]
       [--seeds 1-5] [--histories 10] [--healthy 10] [--jobs 1] [--out DIR]
       [--setting file:key=value ...] [--json results.json]
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys

WIDE = [
    "life:histories.shape_weight_exponential=1",
    "life:histories.shape_weight_power_law=1",
    "life:histories.shape_weight_linear=1",
    "life:histories.shape_weight_saturating=1",
    "life:histories.life_after_onset_min_h=60",
    "life:histories.life_after_onset_max_h=1500",
    "life:environment.temp_class_full_weight=0",
    "life:environment.temp_class_cold_weight=1",
    "life:environment.temp_class_temperate_weight=1",
    "life:environment.temp_class_hot_weight=1",
]


def parse_seeds(text):
    seeds = []
    for part in text.split(","):
        if "-" in part:
            lo, hi = part.split("-")
            seeds.extend(range(int(lo), int(hi) + 1))
        else:
            seeds.append(int(part))
    return seeds


def metrics(histories):
    """Metrics of a list of per-history records (summary.json 'histories' entries)."""
    deg = [h for h in histories if h["kind"] == "degraded"]
    healthy = [h for h in histories if h["kind"] == "healthy"]
    evaluated = [h for h in deg if h.get("alpha_lambda_pass") is not None]
    ra = [h["ra_at_lambda"] for h in evaluated if h.get("ra_at_lambda") is not None]
    err = [h["rul_error_at_lambda_h"] / (h["eol_h"] - h["onset_h"])
           for h in evaluated if h.get("rul_error_at_lambda_h") is not None]
    leak = [h["leak_fraction_at_detection"] for h in deg if h.get("detected")]
    return {
        "degraded": len(deg),
        "detected": sum(1 for h in deg if h.get("detected")),
        "alpha_lambda_pass": sum(1 for h in evaluated if h["alpha_lambda_pass"]),
        "alpha_lambda_evaluated": len(evaluated),
        "ra_mean": statistics.mean(ra) if ra else float("nan"),
        "median_signed_rul_error_of_life": statistics.median(err) if err else float("nan"),
        "early_predictions": sum(1 for e in err if e < 0.0),
        "leak_at_detection_mean": statistics.mean(leak) if leak else float("nan"),
        "healthy": len(healthy),
        "healthy_false_alarms": sum(1 for h in healthy if h.get("false_alarm")),
        "healthy_flights": sum(h.get("monitored_flights", 0) for h in healthy),
        "healthy_alarm_flights": sum(h.get("alarm_flights", 0) for h in healthy),
        "healthy_alarms_raised": sum(h.get("alarms_raised", 0) for h in healthy),
        "degraded_false_alarms": sum(1 for h in deg if h.get("false_alarm")),
    }


def count_alarm_flights(out, h):
    """Per-flight false alarms of a healthy history: flights after the detector's baseline
    (detector state monitoring or alarm, >= 2) and those of them on which an
    alarm was raised (the alarm column is set on the flight the detector latched)."""
    if h["kind"] != "healthy":
        return
    monitored = alarms = raised = 0
    last = 0
    with open(os.path.join(out, h["file"])) as f:
        for r in csv.DictReader(f):
            a = int(r["alarm"])
            raised += 1 if a and not last else 0
            last = a
            if r["bit_ran"] == "1" and int(r["detector_state"]) >= 2:
                monitored += 1
                alarms += a
    h["monitored_flights"] = monitored
    h["alarm_flights"] = alarms
    h["alarms_raised"] = raised


def row(name, m):
    return ("| {} | {}/{} | {:.1f} % | {}/{} | {:+.1f} % ({} early) | {:.1f} % | {}/{} | {} |"
            .format(name, m["detected"], m["degraded"], 100 * m["ra_mean"],
                    m["alpha_lambda_pass"], m["alpha_lambda_evaluated"],
                    100 * m["median_signed_rul_error_of_life"], m["early_predictions"],
                    100 * m["leak_at_detection_mean"], m["healthy_false_alarms"], m["healthy"],
                    m["degraded_false_alarms"]))


HEADER = ("| {} | detected | RA at lambda | alpha-lambda | median signed RUL error / life | "
          "leak at detection | healthy false alarms | degraded false alarms |\n"
          "|---|---|---|---|---|---|---|---|")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawTextHelpFormatter)
    ap.add_argument("--bin", required=True)
    ap.add_argument("--seeds", default="1-5")
    ap.add_argument("--histories", type=int, default=10)
    ap.add_argument("--healthy", type=int, default=10)
    ap.add_argument("--jobs", type=int, default=1)
    ap.add_argument("--wide", action="store_true")
    ap.add_argument("--setting", action="append", default=[])
    ap.add_argument("--out", default="evaluate-out")
    ap.add_argument("--json", default="")
    a = ap.parse_args()
    settings = (WIDE if a.wide else []) + a.setting
    per_seed = {}
    pooled = []
    for seed in parse_seeds(a.seeds):
        out = os.path.join(a.out, "seed_{}".format(seed))
        cmd = [a.bin, "run", "--seed", str(seed), "--histories", str(a.histories), "--healthy",
               str(a.healthy), "--jobs", str(a.jobs), "--no-plots", "--out", out]
        for s in settings:
            cmd += ["--setting", s]
        r = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
        if r.returncode != 0:
            sys.stderr.write(r.stdout)
            sys.exit("evaluate_campaign: seed {} failed (exit {})".format(seed, r.returncode))
        with open(os.path.join(out, "summary.json")) as f:
            hist = json.load(f)["histories"]
        for h in hist:
            h["seed"] = seed
            count_alarm_flights(out, h)
        pooled.extend(hist)
        per_seed[seed] = metrics(hist)
        sys.stderr.write("seed {} done\n".format(seed))

    print("Settings: {}\n".format(", ".join(settings) if settings else "built-in"))
    print(HEADER.format("seed"))
    for seed, m in per_seed.items():
        print(row(str(seed), m))
    keys = ["ra_mean", "median_signed_rul_error_of_life", "leak_at_detection_mean",
            "alpha_lambda_pass", "healthy_false_alarms"]
    print("\nOver {} seeds (mean +/- sd of the per-seed values):".format(len(per_seed)))
    summary = {}
    for k in keys:
        v = [m[k] for m in per_seed.values()]
        sd = statistics.stdev(v) if len(v) > 1 else 0.0
        summary[k] = {"mean": statistics.mean(v), "sd": sd}
        print("- {}: {:.4g} +/- {:.3g}".format(k, statistics.mean(v), sd))
    for field in ("shape", "temp_class"):
        print("\n" + HEADER.format(field))
        classes = sorted({h[field] for h in pooled if h["kind"] == "degraded"})
        for c in classes:
            print(row(c, metrics([h for h in pooled if h[field] == c])))
    print("\n" + HEADER.format("all"))
    print(row("all seeds", metrics(pooled)))
    pm = metrics(pooled)
    if pm["healthy_flights"]:
        print("\nHealthy flights showing a false alarm (latched, so every flight after it): {} of {} "
              "monitored ({:.3f} %); alarms raised: {} ({:.4f} % of flights)".format(
                  pm["healthy_alarm_flights"], pm["healthy_flights"],
                  100.0 * pm["healthy_alarm_flights"] / pm["healthy_flights"],
                  pm["healthy_alarms_raised"],
                  100.0 * pm["healthy_alarms_raised"] / pm["healthy_flights"]))
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"settings": settings, "per_seed": per_seed, "summary": summary,
                       "pooled": metrics(pooled)}, f, indent=1)


if __name__ == "__main__":
    main()
