#!/usr/bin/env python3
"""ProgPy's ParticleFilter + MonteCarlo predictor against ours, on one measurement file (issue 15).

Workload (the issue's): state x and growth rate a; x <- x exp(a dt), a a random walk;
z = x + N(0, 0.005); failure at x >= 1; 80 measurements at dt = 0.5 from the truth
x0 = 0.01, a = 0.05 (apps/ehsa-bench/bench_prognosis.cpp's synthetic numbers). Both filters
start from the same prior (x ~ N(0.01, 0.01), a ~ N(0.02, 0.02)) and use the same process
noise: ours is sd q sqrt(dt) per step with q = 0.002 (x) and 0.0005 (a) per sqrt(time unit);
ProgPy adds dt * N(0, p), so p = q / sqrt(dt).

Ours runs in a small C++ driver (ehsa-pf-h2h, apps/ehsa-bench/pf_head_to_head.cpp) on the same
file; ProgPy in this process. Rounds alternate (ProgPy, ours, ours, ProgPy, ...) so that both
see the machine in the same state; the medians of CPU time are compared:
  update:     CPU time of the 80 updates (ProgPy's estimate(), our update()), ratio ProgPy / ours;
              ours both with ProgPy's policy (residual resampling at every step) and with the
              engine's (systematic when ESS < N/2);
  prediction: one prediction from the posterior after the last measurement (ProgPy's
              MonteCarlo.predict with n_samples = N; our Predictor, 512 steps).
RUL means at t = 20 and t = 40 of both, against our filter at N = 10^6 (the reference).

ProgPy (PyPI: progpy) is optional and not a CI dependency: without it the script says so and
runs our side and the reference only (exit 0).

usage: python3 tools/bench/progpy_head_to_head.py --driver build/release/apps/ehsa-bench/ehsa-pf-h2h
           [--particles 100,1000,10000] [--rounds 3] [--reference 1000000]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

DT = 0.5
N_MEAS = 80
SIGMA = 0.005
X0, RATE = 0.01, 0.05
Q_X, Q_A = 0.002, 0.0005  # sd per sqrt(time unit)
RUL_AT = (20.0, 40.0)
HORIZON_STEPS = 512


def write_measurements(path, seed):
    rng = np.random.default_rng(seed)
    t = DT * np.arange(1, N_MEAS + 1)
    z = X0 * np.exp(RATE * t) + rng.normal(0.0, SIGMA, size=t.size)
    with open(path, "w") as f:
        f.write("# t z (issue 15 workload: x0 = 0.01, a = 0.05, sigma = 0.005)\n")
        for ti, zi in zip(t, z):
            f.write(f"{ti:.17g} {zi:.17g}\n")
    return t, z


def run_ours(driver, path, n, policy, scheme, repeat=1, rul=True):
    cmd = [driver, "--measurements", path, "--particles", str(n), "--policy", policy,
           "--scheme", scheme, "--repeat", str(repeat)]
    if rul:
        cmd += ["--rul-at", ",".join(str(x) for x in RUL_AT)]
    out = subprocess.run(cmd, capture_output=True, text=True, check=True).stdout
    return json.loads(out)


def progpy_side():
    try:
        from progpy import PrognosticsModel
        from progpy.predictors import MonteCarlo
        from progpy.state_estimators import ParticleFilter
        from progpy.uncertain_data import MultivariateNormalDist
    except ImportError:
        return None

    class Growth(PrognosticsModel):
        states = ["x", "a"]
        outputs = ["z"]
        events = ["failure"]
        is_vectorized = True
        default_parameters = {
            "x0": {"x": X0, "a": 0.02},
            "process_noise": {"x": Q_X / np.sqrt(DT), "a": Q_A / np.sqrt(DT)},
            "measurement_noise": {"z": SIGMA},
        }

        def next_state(self, x, u, dt):
            return self.StateContainer({"x": x["x"] * np.exp(x["a"] * dt), "a": x["a"]})

        def output(self, x):
            return self.OutputContainer({"z": x["x"]})

        def event_state(self, x):
            return {"failure": np.maximum(0.0, 1.0 - x["x"])}

        def threshold_met(self, x):
            return {"failure": x["x"] >= 1.0}

    def run(t, z, n, seed):
        np.random.seed(seed)
        m = Growth()
        x0 = MultivariateNormalDist(["x", "a"], [X0, 0.02], np.diag([0.01**2, 0.02**2]))
        pf = ParticleFilter(m, x0, num_particles=n, t0=0.0, measurement_noise={"z": SIGMA})
        mc = MonteCarlo(m)
        upd, pred, rul = 0.0, 0.0, {}
        for ti, zi in zip(t, z):
            c0 = time.process_time()
            pf.estimate(ti, {}, {"z": zi}, dt=DT)
            upd += time.process_time() - c0
            if any(abs(ti - r) < 0.5 * DT for r in RUL_AT):
                c0 = time.process_time()
                p = mc.predict(pf.x, dt=DT, horizon=HORIZON_STEPS * DT, n_samples=n,
                               save_freq=1e99, events=["failure"])
                pred = time.process_time() - c0  # the last one: after the final measurement
                toe = np.array([s["failure"] for s in p.time_of_event if s["failure"] is not None],
                               dtype=float)
                rul[ti] = float(np.mean(toe) - ti) if toe.size else float("nan")
        return {"update_s": upd, "predict_s": pred, "rul": rul}

    return run


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--driver", required=True, help="path of ehsa-pf-h2h")
    ap.add_argument("--particles", default="100,1000,10000")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--reference", type=int, default=1000000)
    ap.add_argument("--seed", type=int, default=15)
    a = ap.parse_args()
    sizes = [int(s) for s in a.particles.split(",")]
    progpy_run = progpy_side()
    if progpy_run is None:
        print("ProgPy is not installed (pip install progpy): our side and the reference only")

    with tempfile.TemporaryDirectory() as tmp:
        path = os.path.join(tmp, "measurements.txt")
        t, z = write_measurements(path, a.seed)
        ref = run_ours(a.driver, path, a.reference, "every", "systematic")
        ref_rul = {r["t"]: r["mean"] for r in ref["rul"]}
        print(f"reference: our filter, N = {a.reference}: RUL mean "
              + ", ".join(f"{v:.3f} at t = {k:g}" for k, v in ref_rul.items()))
        for n in sizes:
            times = {"progpy": [], "ours": [], "ours_ess": []}
            pp_last = ours_last = None
            for r in range(a.rounds):
                order = ("progpy", "ours") if r % 2 == 0 else ("ours", "progpy")
                for side in order:
                    if side == "progpy" and progpy_run is not None:
                        pp_last = progpy_run(t, z, n, a.seed + r)
                        times["progpy"].append(pp_last)
                    elif side == "ours":
                        ours_last = run_ours(a.driver, path, n, "every", "residual", repeat=3)
                        times["ours"].append(ours_last)
                        times["ours_ess"].append(
                            run_ours(a.driver, path, n, "ess", "systematic", repeat=3, rul=False))
            med = {k: (statistics.median(x["update_s"] for x in v) if v else float("nan"),
                       statistics.median(x["predict_s"] for x in v) if v else float("nan"))
                   for k, v in times.items()}
            ou, op = med["ours"]
            eu, _ = med["ours_ess"]
            print(f"N = {n}: ours update {1e6 * ou / N_MEAS:.2f} us/measurement "
                  f"({1e9 * ou / N_MEAS / n:.2f} ns/particle), ESS policy "
                  f"{1e9 * eu / N_MEAS / n:.2f} ns/particle; prediction {1e3 * op:.3f} ms")
            ours_rul = {r["t"]: r["mean"] for r in ours_last["rul"]}
            line = "    RUL mean ours " + ", ".join(
                f"{ours_rul[k]:.3f} ({100 * (ours_rul[k] / ref_rul[k] - 1):+.2f} %)" for k in ref_rul)
            if pp_last is not None:
                pu, pp = med["progpy"]
                print(f"    ProgPy update {1e6 * pu / N_MEAS:.1f} us/measurement, prediction "
                      f"{1e3 * pp:.1f} ms; ratio ProgPy / ours: update {pu / ou:.0f}x "
                      f"(ESS policy {pu / eu:.0f}x), prediction {pp / op:.0f}x")
                line += "; ProgPy " + ", ".join(
                    f"{pp_last['rul'].get(k, float('nan')):.3f} "
                    f"({100 * (pp_last['rul'].get(k, float('nan')) / ref_rul[k] - 1):+.2f} %)"
                    for k in ref_rul)
            print(line + "  (vs reference)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
