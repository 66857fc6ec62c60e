"""The Python bindings against independent truth: numpy's own matrix exponential of the
needle's body screw, a controller loop closed in Python, numpy aggregates of the
per-trial table, and the command line's output for the same inputs."""

import json
import math
import os
import subprocess
from pathlib import Path

import numpy as np
import pytest

import needlesteer as ns

ROOT = Path(__file__).resolve().parents[2]
BIN = os.environ.get("NEEDLESTEER_BIN", str(ROOT / "target" / "release" / "needlesteer"))


def cli(*args):
    out = subprocess.run([BIN, *args], check=True, capture_output=True, text=True)
    return json.loads(out.stdout.strip().splitlines()[-1])


def expm(a):
    """Matrix exponential by scaling and squaring of a 30-term Taylor series."""
    s = max(0, int(math.ceil(math.log2(max(np.abs(a).sum(), 1.0)))) + 4)
    b = a / 2.0**s
    term = np.eye(4)
    out = np.eye(4)
    for k in range(1, 30):
        term = term @ b / k
        out = out + term
    for _ in range(s):
        out = out @ out
    return out


def screw(radius, twist):
    """The body-frame screw of the needle (Section III-B): angular velocity
    (1/r, 0, φ) (bending toward -y), linear velocity e_z, per unit insertion."""
    wx, wz = 1.0 / radius, twist
    m = np.zeros((4, 4))
    m[:3, :3] = [[0.0, -wz, 0.0], [wz, 0.0, -wx], [0.0, wx, 0.0]]
    m[2, 3] = 1.0
    return m


@pytest.mark.parametrize("twist,distance,radius", [(0.0, 1.0, 1.0), (1.0, 1.0, 1.0),
                                                    (-7.5, 2.3, 1.0), (0.4, 3.0, 5.0)])
def test_helix_is_the_screw_exponential(twist, distance, radius):
    r, p = ns.helix(twist, distance, radius=radius)
    assert r.shape == (3, 3) and p.shape == (3,)
    truth = expm(screw(radius, twist) * distance)
    np.testing.assert_allclose(r, truth[:3, :3], atol=1e-9)
    np.testing.assert_allclose(p, truth[:3, 3], atol=1e-9 * radius)


def test_helix_rejects_bad_input_with_the_value():
    with pytest.raises(ValueError, match="radius"):
        ns.helix(1.0, 1.0, radius=0.0)
    with pytest.raises(ValueError, match="distance"):
        ns.helix(1.0, -1.0)


def test_a_controller_loop_closed_in_python_reaches_the_target():
    """The lab's loop: image, step, execute (the exact model, advanced with helix),
    until Done. It ends where steer's trial ends, to rounding."""
    target = np.array([0.0, -1.2, 3.5])
    c = ns.Controller()
    pose = np.eye(4)
    steps = 0
    while True:
        out = c.step(pose, target)
        if isinstance(out, ns.Done):
            break
        assert isinstance(out, ns.Command)
        assert abs(out.twist_rate) <= 10 * math.pi + 1e-12
        assert 0.0 < out.insertion <= 0.02 + 1e-12
        r, p = ns.helix(out.twist_rate, out.insertion)
        step = np.eye(4)
        step[:3, :3], step[:3, 3] = r, p
        pose = pose @ step
        steps += 1
        assert steps < 10_000
    assert out.termination == "converged"
    assert not hasattr(out, "twist_rate") and not hasattr(out, "insertion")
    error = np.linalg.norm(pose[:3, 3] - target)
    trial = ns.steer(target)
    assert trial.iterations == steps
    assert abs(error - trial.final_error) < 1e-6
    assert error < 0.002
    # reset() makes the controller start afresh: the same first command again.
    c.reset()
    first = c.step(np.eye(4), target)
    again = ns.Controller().step(np.eye(4), target)
    assert (first.twist_rate, first.insertion) == (again.twist_rate, again.insertion)


def test_step_rejects_bad_shapes_and_values():
    c = ns.Controller()
    with pytest.raises(ValueError, match="shape"):
        c.step(np.eye(3), np.array([0.0, 0.0, 1.0]))
    with pytest.raises(ValueError, match="target"):
        c.step(np.eye(4), np.array([0.0, 1.0]))
    with pytest.raises(ValueError):
        c.step(np.eye(4), np.array([0.0, np.nan, 1.0]))
    with pytest.raises(ValueError, match="refresh"):
        ns.Controller(refresh=-1.0)


def test_steer_matches_the_command_line_and_its_trace_ends_at_the_tip():
    target = [0.0, 0.5, 3.0]
    r = ns.steer(np.array(target), seed=3)
    line = cli("steer", "--target", "0,0.5,3", "--seed", "3", "--json")
    assert r.final_error == line["final_error"]
    assert r.iterations == line["iterations"]
    assert r.termination == line["termination"]
    t = r.trace
    n = len(t["s"])
    assert all(len(t[k]) == n for k in ("x", "y", "z", "twist", "iteration"))
    assert np.all(np.diff(t["s"]) > 0)
    end = np.array([t["x"][-1], t["y"][-1], t["z"][-1]])
    assert abs(np.linalg.norm(end - np.array(target)) - r.final_error) < 1e-9
    assert abs(t["s"][-1] - r.inserted_length) < 1e-9
    d = r.to_dict()
    assert d["final_error"] == r.final_error and set(d["trace"]) == set(t)


def test_steer_perturbations_use_the_scenario_schema_and_the_seed():
    noisy = {"target_noise": 0.02, "pose_noise": {"position": 0.01, "orientation_deg": 0.5}}
    a = ns.steer(np.array([0.0, 1.0, 4.0]), perturbations=noisy, seed=5, trace=False)
    b = ns.steer(np.array([0.0, 1.0, 4.0]), perturbations=noisy, seed=5, trace=False)
    c = ns.steer(np.array([0.0, 1.0, 4.0]), perturbations=noisy, seed=6, trace=False)
    assert a.final_error == b.final_error
    assert a.final_error != c.final_error
    assert len(a.trace["s"]) == 0
    with pytest.raises(ValueError, match="perturbations"):
        ns.steer(np.array([0.0, 1.0, 4.0]), perturbations={"no_such_model": {}})


def test_workspace_and_obstacles_are_respected():
    ws = ns.Box((-3.0, -3.0, 0.0), (3.0, 3.0, 6.0))
    spheres = [ns.Sphere((0.0, 0.0, 2.0), 0.3), ns.Capsule((1, -3, 1), (1, 3, 1), 0.1)]
    r = ns.steer(np.array([0.0, 0.3, 4.0]), workspace=ws, obstacles=spheres)
    assert not r.collided
    xyz = np.stack([r.trace["x"], r.trace["y"], r.trace["z"]], axis=1)
    assert np.all(np.linalg.norm(xyz - [0.0, 0.0, 2.0], axis=1) > 0.3)
    with pytest.raises(ValueError, match="obstacle"):
        ns.Controller(obstacles=[(0.0, 0.0, 2.0, 0.3)])


def test_run_scenario_rows_are_numpy_aggregates_of_its_trials():
    path = ROOT / "scenarios" / "table1-reference.toml"
    row = ns.run_scenario(str(path), grid=3, threads=1)
    t = row["trials"]
    assert row["trials"]["final_error"].shape == (9,)
    pct = 100.0 * t["final_error"]
    assert abs(row["mean_pct_r"] - pct.mean()) < 1e-9
    assert abs(row["std_pct_r"] - pct.std(ddof=0)) < 1e-9 or abs(
        row["std_pct_r"] - pct.std(ddof=1)) < 1e-9
    assert sum(row["terminations"].values()) == 9
    again = ns.run_scenario(str(path), grid=3, threads=2)
    np.testing.assert_array_equal(again["trials"]["final_error"], t["final_error"])
    line = cli("run", str(path), "--grid", "3", "--json", "--out", "/tmp/needlesteer-pytest-run")
    assert line["mean_pct_r"] == row["mean_pct_r"]


def test_tissue_trial_matches_the_command_line():
    d = ns.tissue_trial("fig8", mode="closed")
    line = cli("tissue", "--scenario", "fig8", "--json")
    assert d["final_error_mm"] == line["final_error_mm"]
    assert d["termination"] == line["termination"] == "converged"
    tr = d["trace"]
    assert len(tr["distance_mm"]) == d["controller_iterations"] or len(tr["distance_mm"]) > 10
    assert d["needle"].shape[1] == 3
    tip = d["needle"][-1] * 1e3
    last = np.array([tr["tip_x_mm"][-1], tr["tip_y_mm"][-1], tr["tip_z_mm"][-1]])
    assert np.linalg.norm(tip - last) < 2.0
    with pytest.raises(ValueError, match="mode"):
        ns.tissue_trial("fig8", mode="sideways")
    with pytest.raises(ValueError, match="unknown tissue scenario"):
        ns.tissue_trial("fig99")


def test_tissue_trial_is_the_same_on_one_or_two_threads_per_step():
    one = ns.tissue_trial("fig8", cells=8, step_threads="one")
    two = ns.tissue_trial("fig8", cells=8, step_threads="two")
    assert one["final_error_mm"] == two["final_error_mm"]
    np.testing.assert_array_equal(one["trace"]["distance_mm"], two["trace"]["distance_mm"])
    with pytest.raises(ValueError, match="step_threads 'four'"):
        ns.tissue_trial("fig8", cells=8, step_threads="four")


def test_the_readme_example_runs(monkeypatch):
    """README.md's Python example, executed as written (from the repository root)."""
    text = (ROOT / "README.md").read_text()
    code = text.split("```python\n", 1)[1].split("```", 1)[0]
    monkeypatch.chdir(ROOT)
    scope = {}
    exec(compile(code, "README.md", "exec"), scope)
    assert scope["out"].termination == "converged"
    assert np.linalg.norm(scope["pose"][:3, 3] - scope["target"]) < 0.002
    assert scope["row"]["trials"]["final_error"].shape == (100,)


def test_helix_matches_the_command_line_to_1e_12():
    for twist, distance in [(1.0, 1.0), (-3.7, 2.5), (31.4, 0.3)]:
        r, p = ns.helix(twist, distance)
        line = cli("helix", f"--twist={twist}", f"--distance={distance}", "--json")
        np.testing.assert_allclose(p, line["position"], rtol=0, atol=1e-12)
        np.testing.assert_allclose(r, line["rotation"], rtol=0, atol=1e-12)


def test_long_calls_release_the_gil():
    """A sweep in one thread while another runs Python: the other makes progress."""
    import threading
    import time

    ticks = []
    stop = threading.Event()

    def counter():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.001)

    t = threading.Thread(target=counter)
    t.start()
    path = ROOT / "scenarios" / "table1-reference.toml"
    start = time.perf_counter()
    # Long enough to see ticks whatever the machine's speed (144 trials took 0.18 s once,
    # too short for the check below to mean anything): 900 trials.
    ns.run_scenario(str(path), grid=30, threads=1)
    end = time.perf_counter()
    stop.set()
    t.join()
    during = [x for x in ticks if start < x < end]
    assert end - start > 0.2
    # Held GIL: no tick at all during the call. Released: ticks all along (at least one
    # per 20 ms on this 2-core machine, far below the 1 ms the loop asks for).
    assert len(during) > (end - start) / 0.02, (len(during), end - start)


def test_ctrl_c_interrupts_a_sweep_and_the_next_call_works():
    import signal
    import threading
    import time

    path = ROOT / "scenarios" / "table2-twist-lag.toml"
    # Python leaves SIGINT ignored when it starts with it ignored (a background job of a
    # non-interactive shell): install the handler that raises KeyboardInterrupt.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        timer = threading.Timer(0.5, lambda: os.kill(os.getpid(), signal.SIGINT))
        timer.start()
        start = time.perf_counter()
        with pytest.raises(KeyboardInterrupt):
            ns.run_scenario(str(path), grid=200)
        assert time.perf_counter() - start < 10.0
    finally:
        signal.signal(signal.SIGINT, previous)
    row = ns.run_scenario(str(ROOT / "scenarios" / "table1-reference.toml"), grid=2)
    assert row["trials"]["final_error"].shape == (4,)


@pytest.mark.parametrize("kind", ["sliding-mode", "duty-cycling"])
def test_a_baseline_steers_as_the_command_line_does(kind):
    r = ns.steer(np.array([0.0, -1.5, 4.0]), controller=kind)
    line = cli("steer", "--target", "0,-1.5,4", "--controller", kind, "--json")
    assert r.termination == line["termination"] == "passed"
    assert r.final_error == line["final_error"]
    assert r.final_error < 0.02
    # The base rotation is the integral of |twist| over the executed insertion, which
    # the trace samples piecewise (each row carries the twist of the segment ending
    # there).
    t = r.trace
    integral = float(np.sum(np.abs(t["twist"][1:]) * np.diff(t["s"])))
    assert abs(r.rotation - integral) < 1e-6 * r.rotation
    with pytest.raises(ValueError, match="spinning"):
        ns.steer(np.array([0.0, -1.5, 4.0]), controller="spinning")


def test_baselines_table_has_every_controller_and_condition():
    t = ns.baselines(grid=2)
    rows = t["rows"]
    assert len(rows) == 45
    assert {r["controller"] for r in rows} == {
        "sliding-mode", "duty-cycling", "helical-mpc-paper", "helical-mpc", "helical-mpc-robust"}
    assert all(0.0 <= r["success_rate"] <= 1.0 and r["trials"] >= 1 for r in rows)
    with pytest.raises(ValueError, match="101"):
        ns.baselines(grid=101)
