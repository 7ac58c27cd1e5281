"""The Python module ehsa_phm against the C++ results it wraps.

- The engine through Python reproduces the determinism vectors (tests/golden/determinism_*.txt,
  recorded by the C++ test on x86-64 and matched on aarch64 and the Cortex-M7) bit for bit, both
  on sensor frames (batched step) and on features.
- A batched step equals the same frames stepped one by one, and rewrites an earlier result
  in place when given it (out=).
- run_scenario() equals the golden CSV of ehsa-sim (step_1mm, seed 42) to its 9 digits.
- run_campaign() writes the same summary.json, byte for byte, as ehsa-campaign run with the same
  settings.
- Bad settings raise ValueError naming the key.

Run by ctest (tests/python/CMakeLists.txt) with PYTHONPATH at the built module and EHSA_SOURCE,
EHSA_CAMPAIGN in the environment.
"""
import csv
import os
import struct
import subprocess
import sys

import numpy as np
import pytest

import ehsa_phm

SOURCE = os.environ["EHSA_SOURCE"]
GOLDEN = os.path.join(SOURCE, "tests", "golden")

CHAIN_FIELDS = [  # the order of the vector lines (tests/engine/test_determinism_vectors.cpp)
    ("feature_new", "i"), ("feature", "r"), ("indicator", "r"), ("feature_count", "i"),
    ("detector_state", "i"), ("confidence", "r"), ("alarm", "i"), ("alarm_usage_h", "r"),
    ("prognosis_active", "i"), ("fault_mean", "r"), ("fault_lower", "r"), ("fault_upper", "r"),
    ("growth_rate_mean", "r"), ("rul_valid", "i"), ("rul_mean_h", "r"), ("rul_median_h", "r"),
    ("rul_lower_h", "r"), ("rul_upper_h", "r"), ("rul_beyond_horizon", "r"),
    ("rul_reference_usage_h", "r")]


def hexbits(x):
    return "%016x" % struct.unpack("<Q", struct.pack("<d", float(x)))[0]


def field(kind, x):
    return hexbits(x) if kind == "r" else str(int(x))


def report_line(tag, status, r, k):
    parts = [tag, "step_status=%d" % status[k], "time_us=%d" % r["time_us"][k],
             "usage_h=" + hexbits(r["usage_h"][k]), "status=%d" % r["status"][k],
             "frames_rejected=%d" % r["frames_rejected"][k]]
    parts += ["%s=%s" % (name, field(kind, r["chains"][name][k][0])) for name, kind in CHAIN_FIELDS]
    return " ".join(parts)


def golden_lines(name):
    with open(os.path.join(GOLDEN, name)) as f:
        return [line.rstrip("\n") for line in f if line.strip() and not line.startswith("#")]


def determinism_frames():
    """The frames of frame_lines() in test_determinism_vectors.cpp, built in Python: the same
    operations in the same order on IEEE doubles, the noise from the core's own Rng."""
    values0, valid = ehsa_phm.ehsa_frame_defaults()
    ch = ehsa_phm.EHSA_CHANNELS
    rng = ehsa_phm.Rng(11, 2)
    rows, times, usage, phase, window, reported = [], [], [], [], [], []
    t, k = 0, 0
    for bit in range(1, 7):
        gain = 2.0e11 * (1.0 - 0.02 * bit)
        n = 2000
        for i in range(n + 1):
            v = values0.copy()
            t += 1000
            v[ch["pos_m"]] = 0.01
            ph, w = ehsa_phm.PHASE_IDLE, 0
            if i < n:
                p = i / n
                tri = 4 * p - 1 if p < 0.5 else 3 - 4 * p
                ph, w = ehsa_phm.PHASE_BIT, bit
                v[ch["spool_m"]] = 40e-6 * tri
                v[ch["dp_pa"]] = gain * v[ch["spool_m"]] + 2e4 * rng.normal()
            rows.append(v)
            times.append(t)
            usage.append(2.0 * bit)
            phase.append(ph)
            window.append(w)
            if i % 250 == 0 or i == n:
                reported.append(k)
            k += 1
    return (np.array(times, dtype=np.uint64), np.array(usage), np.array(rows),
            np.full(len(rows), valid, dtype=np.uint64), np.array(phase), np.array(window), reported)


def test_batched_frames_reproduce_the_cpp_determinism_vector_bit_for_bit():
    t, u, values, valid, phase, window, reported = determinism_frames()
    engine = ehsa_phm.Engine.synthetic(7)
    r = engine.step_batch(t, u, values, valid=valid, phase=phase, window_id=window)
    assert r.dtype == ehsa_phm.report_dtype(1) and len(r) == len(t)
    got = [report_line("frame %d" % k, r["step_status"], r, k) for k in reported]
    want = golden_lines("determinism_frames.txt")
    assert len(got) == len(want)
    for g, w in zip(got, want):
        assert g == w


def test_features_reproduce_the_cpp_determinism_vector_bit_for_bit():
    h = ehsa_phm.synthetic_history(3)
    engine = ehsa_phm.Engine.synthetic(7)
    r = engine.step_feature_batch(h["usage_h"], h["feature"], finish_predictions=True)
    got = []
    for k in range(len(h["feature"])):
        got.append("in %d usage_h=%s feature=%s true_indicator=%s" % (
            k, hexbits(h["usage_h"][k]), hexbits(h["feature"][k]), hexbits(h["true_indicator"][k])))
        got.append(report_line("out %d" % k, r["step_status"], r, k))
    want = golden_lines("determinism_engine_h3_f7.txt")
    assert len(got) == len(want)
    for g, w in zip(got, want):
        assert g == w


def test_a_batch_equals_the_same_frames_stepped_one_by_one():
    t, u, values, valid, phase, window, _ = determinism_frames()
    n = 3000
    batch = ehsa_phm.Engine.synthetic(7).step_batch(t[:n], u[:n], values[:n], valid=valid[:n],
                                                    phase=phase[:n], window_id=window[:n])
    single = ehsa_phm.Engine.synthetic(7)
    for k in range(n):
        status, rep = single.step(int(t[k]), float(u[k]), values[k], valid=int(valid[k]),
                                  phase=int(phase[k]), window_id=int(window[k]))
        assert status == batch["step_status"][k]
        for name in ("time_us", "usage_h", "status", "frames_rejected", "bit_taint"):
            assert rep[name] == batch[name][k], (k, name)
        for name, _ in CHAIN_FIELDS:
            a, b = rep["chains"][0][name], batch["chains"][name][k][0]
            assert hexbits(a) == hexbits(b), (k, name)
    # The columns of an earlier call are written again in place (out=): same values.
    again = ehsa_phm.Engine.synthetic(7).step_batch(t[:n], u[:n], values[:n], valid=valid[:n],
                                                    phase=phase[:n], window_id=window[:n],
                                                    out=batch)
    assert again is batch
    with pytest.raises(ValueError, match="out"):
        ehsa_phm.Engine.synthetic(7).step_batch(t[:10], u[:10], values[:10], out=batch)


def test_run_scenario_equals_the_golden_ehsa_sim_csv():
    cols = ehsa_phm.run_scenario("step_1mm", duration_s=1.0, seed=42)
    with open(os.path.join(GOLDEN, "ehsa_sim_step_1mm_seed42.csv"), newline="") as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(cols["time_s"]) == 1000
    integer_columns = {"valid", "phase", "bit_id", "segment"}
    for name in rows[0]:
        for k, row in enumerate(rows):
            x = cols[name][k]
            text = str(int(x)) if name in integer_columns else "%.9g" % x
            assert text == row[name], (name, k, text, row[name])


def test_bad_settings_raise_value_errors_naming_the_key():
    with pytest.raises(ValueError, match="leakage.k1_m3_s_pa"):
        ehsa_phm.run_scenario("step_1mm", duration_s=0.01, params={"leakage.k1_m3_s_pa": -1.0})
    with pytest.raises(ValueError, match="no_such_key"):
        ehsa_phm.run_scenario("step_1mm", duration_s=0.01, params={"leakage": {"no_such_key": 1}})
    with pytest.raises(ValueError, match="particles"):
        ehsa_phm.Engine.campaign(settings={"campaign": {"particles": 0}})
    with pytest.raises(ValueError, match="values"):
        ehsa_phm.Engine.synthetic(7).step_batch(np.zeros(3, np.uint64), np.zeros(3), np.zeros((2, 9)))
    # The shape-estimating model runs on its own engine, which the module does not wrap.
    with pytest.raises(ValueError, match="growth_form 'shape'"):
        ehsa_phm.Engine.campaign(settings={"engine": {"campaign": {"growth_form": "shape"}}})
    # So does the filter-clogging model (seed 001's filter, not the EHSA).
    with pytest.raises(ValueError, match="growth_form 'clogging'"):
        ehsa_phm.Engine.campaign(settings={"engine": {"campaign": {"growth_form": "clogging"}}})


SMALL = {"campaign": {"degraded_histories": 2, "healthy_histories": 1, "threshold_samples": 4,
                      "seed": 5}}


def test_run_campaign_writes_the_summary_ehsa_campaign_writes(tmp_path):
    py_dir, cli_dir = tmp_path / "py", tmp_path / "cli"
    summary = ehsa_phm.run_campaign(str(py_dir), settings=SMALL, jobs=2)
    args = [os.environ["EHSA_CAMPAIGN"], "run", "--out", str(cli_dir), "--jobs", "1", "--no-plots"]
    for file, keys in SMALL.items():
        for k, v in keys.items():
            args += ["--setting", "%s:%s=%s" % (file, k, v)]
    subprocess.run(args, check=True, capture_output=True)
    assert (py_dir / "summary.json").read_bytes() == (cli_dir / "summary.json").read_bytes()
    assert summary["aggregate"]["degraded"] == 2 and summary["aggregate"]["healthy"] == 1
    assert summary["seed"] == 5


EXAMPLES = os.path.join(SOURCE, "examples")


def run_example(name, *args):
    return subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *args],
                          check=True, capture_output=True, text=True).stdout


def test_the_rul_cone_example_runs_on_a_plant_life(tmp_path):
    out = subprocess.run([sys.executable, os.path.join(EXAMPLES, "engine_rul_cone.py")],
                         cwd=tmp_path, check=True, capture_output=True, text=True).stdout
    assert "predictions" in out and (tmp_path / "rul_cone.png").stat().st_size > 10000


def test_the_progpy_example_runs_or_says_why_not():
    out = run_example("progpy_side_by_side.py")
    try:
        import progpy  # noqa: F401
        assert "true RUL" in out
    except ImportError:
        assert "ProgPy is not installed" in out
