"""The repository's benchmark scripts against the command line they drive."""

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
BIN = os.environ.get("NEEDLESTEER_BIN", str(ROOT / "target" / "release" / "needlesteer"))
AB = ROOT / "bench" / "tissue_ab.py"


def ab(*args):
    return subprocess.run(
        [sys.executable, str(AB), *args], capture_output=True, text=True
    )


def test_tissue_ab_rounds_report_the_bench_of_every_binary():
    out = ab("--cells", "3", "--rounds", "3", "--json", BIN, BIN)
    assert out.returncode == 0, out.stderr
    rows = [json.loads(line) for line in out.stdout.splitlines()]
    # The same binary twice: two rows, in the order given.
    assert [r["binary"] for r in rows] == [BIN, BIN]
    bench = subprocess.run(
        [BIN, "bench", "--suite", "tissue", "--cells", "3", "--json"],
        check=True,
        capture_output=True,
        text=True,
    )
    truth = json.loads(bench.stdout)
    for r in rows:
        assert r["cells"] == 3 and r["rounds"] == 3
        # Deterministic: the bench's own count, whatever the timing.
        assert r["pcg_iterations_per_step"] == truth["pcg_iterations_per_step"]
        assert 0 < r["steps_per_s_min"] <= r["steps_per_s_median"] <= r["steps_per_s_max"]
        assert r["p50_step_ms_median"] <= r["p99_step_ms_median"]
        if r["steal_pct_range"] is not None:
            lo, hi = r["steal_pct_range"]
            assert 0.0 <= lo <= hi <= 100.0


def test_tissue_ab_refuses_bad_input_in_one_line_with_exit_code_2():
    for args, named in [
        (["--rounds", "0", BIN], "--rounds 0"),
        (["--cells", "3", "/nonexistent/needlesteer"], "/nonexistent/needlesteer"),
        (["--cells", "0", "--rounds", "1", BIN], "'0'"),
    ]:
        out = ab(*args)
        assert out.returncode == 2, (args, out.returncode, out.stderr)
        lines = out.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("error: "), out.stderr
        assert named in lines[0], lines[0]
