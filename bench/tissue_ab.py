#!/usr/bin/env python3
"""Steps per second of two or more `needlesteer` binaries on the tissue bench, in rounds.

On a shared VM the wall time drifts by 2x within minutes, so a single run of each binary
says little. This runs `BIN bench --suite tissue --cells N --json` for every binary in
every round, rotating which goes first, and prints per binary the median and range of
steps/s, the median p50 and p99 step (ms), and the CPU steal time the VM reported during
its runs (from /proc/stat, where there is one: the share of the time the host ran
something else on this VM's cores).

Usage (after building the binaries to compare, e.g. copies of target/release/needlesteer):
    bench/tissue_ab.py --cells 12 --rounds 6 /tmp/before /tmp/after

Prints one line per binary, or one JSON object per binary with --json. A binary given
twice is run and reported twice: an A/A comparison shows the noise.
"""
import argparse
import json
import statistics
import subprocess
import sys


def cpu_times():
    """(total, steal) jiffies over all cores, or None where /proc/stat is missing."""
    try:
        with open("/proc/stat") as f:
            fields = f.readline().split()
    except OSError:
        return None
    values = [int(v) for v in fields[1:]]
    # user nice system idle iowait irq softirq steal guest guest_nice: guest time is
    # already counted in user and nice.
    return sum(values[:8]), values[7] if len(values) > 7 else 0


def fail(message):
    """A one-line error and exit code 2."""
    print(f"error: {message}", file=sys.stderr)
    sys.exit(2)


def run(binary, cells):
    """One bench run: its JSON and the steal share (%) during it, or None."""
    before = cpu_times()
    try:
        out = subprocess.run(
            [binary, "bench", "--suite", "tissue", "--cells", str(cells), "--json"],
            capture_output=True,
            text=True,
        )
    except OSError as e:
        fail(f"cannot run binary '{binary}': {e.strerror}")
    after = cpu_times()
    if out.returncode != 0:
        last = (out.stderr.strip().splitlines() or [""])[-1]
        fail(f"'{binary}' exited with {out.returncode}: {last}")
    steal = None
    if before and after and after[0] > before[0]:
        steal = 100.0 * (after[1] - before[1]) / (after[0] - before[0])
    return json.loads(out.stdout), steal


def main():
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("binaries", nargs="+", help="needlesteer binaries to compare")
    p.add_argument("--cells", type=int, default=12, help="hexes per side (default 12)")
    p.add_argument("--rounds", type=int, default=6, help="rounds (default 6)")
    p.add_argument("--json", action="store_true", help="one JSON object per binary")
    a = p.parse_args()
    if not 1 <= a.rounds <= 100:
        fail(f"--rounds {a.rounds} is outside 1..=100")
    # By position, so that a binary given twice (an A/A run, to see the noise) counts twice.
    n = len(a.binaries)
    results = [[] for _ in range(n)]
    for i in range(a.rounds):
        for j in [(i + k) % n for k in range(n)]:
            results[j].append(run(a.binaries[j], a.cells))
    for b, runs in zip(a.binaries, results):
        rate = [d["steps_per_s"] for d, _ in runs]
        steal = [s for _, s in runs if s is not None]
        row = {
            "binary": b,
            "cells": a.cells,
            "rounds": a.rounds,
            "steps_per_s_median": statistics.median(rate),
            "steps_per_s_min": min(rate),
            "steps_per_s_max": max(rate),
            "p50_step_ms_median": statistics.median(d["p50_step_ms"] for d, _ in runs),
            "p99_step_ms_median": statistics.median(d["p99_step_ms"] for d, _ in runs),
            "steal_pct_range": [min(steal), max(steal)] if steal else None,
            "pcg_iterations_per_step": runs[0][0]["pcg_iterations_per_step"],
        }
        if a.json:
            print(json.dumps(row))
        else:
            st = row["steal_pct_range"]
            st = f"steal {st[0]:.0f}-{st[1]:.0f} %" if st else "steal unknown"
            print(
                f"{b}: {a.cells} cells, {row['steps_per_s_median']:.1f} steps/s median "
                f"({row['steps_per_s_min']:.1f}-{row['steps_per_s_max']:.1f}), p50 "
                f"{row['p50_step_ms_median']:.2f} ms, p99 {row['p99_step_ms_median']:.1f} ms, "
                f"{st}, {row['pcg_iterations_per_step']:.2f} CG iterations per step"
            )


if __name__ == "__main__":
    main()
