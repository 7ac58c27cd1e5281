"""tools/bench/progpy_head_to_head.py and its driver ehsa-pf-h2h (issue 15).

ProgPy is optional: in CI's .venv it is not installed, so the script must say so, run our side
and the reference, and exit 0. The driver must refuse a bad measurement file with file:line.
The timings are not checked (speed is Google Benchmark's business, apps/ehsa-bench).
"""
import importlib.util
import math
import os
import re
import subprocess
import sys

SOURCE = os.environ["EHSA_SOURCE"]
DRIVER = os.environ["EHSA_PF_H2H"]
SCRIPT = os.path.join(SOURCE, "tools", "bench", "progpy_head_to_head.py")


def test_script_runs_our_side_and_the_reference_and_says_whether_progpy_ran():
    r = subprocess.run([sys.executable, SCRIPT, "--driver", DRIVER, "--particles", "100",
                        "--rounds", "1", "--reference", "20000"],
                       capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    has_progpy = importlib.util.find_spec("progpy") is not None
    assert ("ProgPy is not installed" in r.stdout) == (not has_progpy), r.stdout
    ref = re.search(r"N = 20000: RUL mean ([0-9.]+) at t = 20, ([0-9.]+) at t = 40", r.stdout)
    assert ref, r.stdout
    # From t = 40 the truth (x0 = 0.01, a = 0.05, threshold 1) fails at t = 92: RUL 52; the
    # filter's prior (a ~ N(0.02, 0.02)) still pulls the estimate up after 80 measurements,
    # so only a broad band: positive, finite, within a factor 2 of the truth.
    rul40 = float(ref.group(2))
    assert math.isfinite(rul40) and 26.0 < rul40 < 104.0, r.stdout
    assert re.search(r"N = 100: ours update [0-9.]+ us/measurement", r.stdout), r.stdout
    assert "RUL mean ours" in r.stdout


def test_driver_names_the_file_and_line_of_a_bad_measurement(tmp_path):
    f = tmp_path / "m.txt"
    f.write_text("# t z\n0.5 0.01\n1.0 nan\n")
    r = subprocess.run([DRIVER, "--measurements", str(f), "--particles", "10"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode != 0
    assert f"{f}:3: expected two finite numbers" in r.stderr, r.stderr
    f.write_text("0.5 0.01\n0.5 0.02\n")
    r = subprocess.run([DRIVER, "--measurements", str(f), "--particles", "10"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode != 0 and f"{f}:2: t = 0.5" in r.stderr and "does not increase" in r.stderr
    r = subprocess.run([DRIVER, "--measurements", str(f), "--particles", "0"],
                       capture_output=True, text=True, timeout=60)
    assert r.returncode != 0 and "--particles = '0'" in r.stderr and "[1, 1000000]" in r.stderr
