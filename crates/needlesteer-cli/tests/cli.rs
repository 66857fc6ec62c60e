//! The `needlesteer` command line, exercised as a user would.

use std::process::{Command, Output};

fn run(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_needlesteer"))
        .args(args)
        .output()
        .expect("binary runs")
}

fn stdout(o: &Output) -> String {
    String::from_utf8_lossy(&o.stdout).into_owned()
}

fn json(o: &Output) -> serde_json::Value {
    serde_json::from_str(stdout(o).trim()).expect("one JSON line")
}

fn tmp_dir(name: &str) -> std::path::PathBuf {
    let d = tmp(name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// The shipped Figure 8 scene with the line `from` replaced by `to`, written to the
/// temporary file `name`.
fn fig8_scene_with(name: &str, from: &str, to: &str) -> std::path::PathBuf {
    let text = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/tissue-fig8.toml"
    ))
    .unwrap();
    assert!(
        text.contains(from),
        "the Figure 8 scene has no line {from:?}"
    );
    let path = tmp(name);
    std::fs::write(&path, text.replace(from, to)).unwrap();
    path
}

fn tmp(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("needlesteer-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Runs each command line (words split at spaces) and checks that it is refused: exit
/// code 2, one line on stderr containing the needle and no panic, nothing on stdout.
fn refused_each(cases: &[(String, String)]) {
    for (line, needle) in cases {
        let args: Vec<&str> = line.split(' ').collect();
        let t0 = std::time::Instant::now();
        let o = run(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{line}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{line}: {err}");
        assert!(
            err.contains(needle.as_str()) && err.len() < 300,
            "{line}: {err}"
        );
        assert!(!err.contains("panicked"), "{line}: {err}");
        assert!(stdout(&o).is_empty(), "{line} printed output");
        assert!(t0.elapsed().as_secs() < 20, "{line}: {:?}", t0.elapsed());
    }
}

/// `(line, needle)` pairs of [`refused_each`] from string slices.
fn cases(pairs: &[(&str, &str)]) -> Vec<(String, String)> {
    pairs
        .iter()
        .map(|(l, n)| (l.to_string(), n.to_string()))
        .collect()
}

/// The `helix` JSON is the screw exponential `exp(d V̂)`, computed here independently as
/// the series of the 4×4 matrix exponential (scaling and squaring).
#[test]
fn helix_json_matches_matrix_exponential() {
    for (phi, d, r) in [
        (3.0, 2.0, 1.0),
        (-7.5, 4.0, 1.0),
        (0.0, 1.0, 2.0),
        (40.0, 9.0, 1.0),
    ] {
        let o = run(&[
            "helix",
            "--twist",
            &phi.to_string(),
            "--distance",
            &d.to_string(),
            "--radius",
            &r.to_string(),
            "--json",
        ]);
        assert!(o.status.success());
        let v = json(&o);
        let m = nalgebra::Matrix4::new(
            0.0,
            -phi,
            0.0,
            0.0, //
            phi,
            0.0,
            -1.0 / r,
            0.0, //
            0.0,
            1.0 / r,
            0.0,
            1.0, //
            0.0,
            0.0,
            0.0,
            0.0,
        ) * d;
        // exp by scaling and squaring of a Taylor series.
        let s = 2f64.powi(16);
        let a = m / s;
        let mut term = nalgebra::Matrix4::<f64>::identity();
        let mut e = term;
        for k in 1..20 {
            term = term * a / k as f64;
            e += term;
        }
        for _ in 0..16 {
            e = e * e;
        }
        for i in 0..3 {
            let p = v["position"][i].as_f64().unwrap();
            assert!(
                (p - e[(i, 3)]).abs() < 1e-9,
                "position {i}: {p} vs {}",
                e[(i, 3)]
            );
            for j in 0..3 {
                let q = v["rotation"][i][j].as_f64().unwrap();
                assert!((q - e[(i, j)]).abs() < 1e-9);
            }
        }
    }
}

#[test]
fn steer_json_reports_a_converged_trial() {
    let o = run(&["steer", "--target", "0,-1.5,4", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v = json(&o);
    assert_eq!(v["termination"], "converged");
    assert!(v["final_error"].as_f64().unwrap() < 0.01);
    assert!(v["iterations"].as_u64().unwrap() > 10);
    assert!(v["inserted_length"].as_f64().unwrap() > 4.0);
}

#[test]
fn steer_targets_file_prints_one_line_per_target_in_order() {
    let path = tmp("targets.csv");
    std::fs::write(&path, "x,y,z\n0,-1,3\n# a comment\n\n0,1,4\n0.5,-2,5\n").unwrap();
    let o = run(&["steer", "--targets", path.to_str().unwrap(), "--json"]);
    assert!(o.status.success());
    let lines: Vec<serde_json::Value> = stdout(&o)
        .lines()
        .map(|l| serde_json::from_str(l).unwrap())
        .collect();
    assert_eq!(lines.len(), 3);
    assert_eq!(lines[1]["target"][2].as_f64(), Some(4.0));
    assert_eq!(lines[2]["target"][0].as_f64(), Some(0.5));
}

#[test]
fn steer_trace_has_header_and_dense_rows() {
    let path = tmp("trace.csv");
    let o = run(&[
        "steer",
        "--target",
        "0.5,-1,3",
        "--trace",
        path.to_str().unwrap(),
    ]);
    assert!(o.status.success());
    let text = std::fs::read_to_string(&path).unwrap();
    let mut lines = text.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    for col in ["s", "x", "y", "z", "twist"] {
        assert!(header.contains(&col), "missing {col}");
    }
    let s: Vec<f64> = lines
        .map(|l| l.split(',').next().unwrap().parse().unwrap())
        .collect();
    assert!(s.len() > 100);
    for w in s.windows(2) {
        assert!(w[1] - w[0] <= 0.005 + 1e-9);
    }
    assert!(!path.with_extension("csv.partial").exists());
}

/// Bad numbers and targets: one line on stderr naming the value, exit code 2, never a
/// panic, and a bad targets file runs nothing.
#[test]
fn bad_input_exits_2_with_one_line() {
    let missing = tmp("does-not-exist.csv");
    let bad_csv = tmp("bad.csv");
    std::fs::write(&bad_csv, "0,0,1\n0,zero,2\n").unwrap();
    let mut all = cases(&[
        ("helix --twist NaN --distance 1", "NaN"),
        ("helix --twist 1 --distance inf", "inf"),
        ("helix --twist 1 --distance -1", "-1"),
        ("helix --twist 1 --distance 1 --radius 0", "0"),
        ("helix --twist 1 --distance 1 --radius -2", "-2"),
        ("steer --target 0,0,1 --radius -1", "-1"),
        ("steer --target 0,0,1 --helices 0", "helices"),
        ("steer --target 0,0,1 --refresh 0", "refresh"),
        ("steer --target 0,0,1 --refresh -0.1", "-0.1"),
        ("steer --target 0,0,1 --epsilon 0", "epsilon"),
        ("steer --target 0,0,1 --max-twist -3", "-3"),
        ("steer --target 1,2", "1,2"),
        ("steer --target a,b,c", "a,b,c"),
        ("steer --target 0,nan,1", "nan"),
        ("bench --suite nonsense", "nonsense"),
        ("steer --target 0,0,1 --margin -1", "--margin"),
    ]);
    all.push((
        format!("steer --targets {}", missing.display()),
        "does-not-exist".into(),
    ));
    all.push((
        format!("steer --targets {}", bad_csv.display()),
        "line 2".into(),
    ));
    refused_each(&all);
}

/// Invalid shapes and a start outside the workspace: one line naming the value, exit 2.
#[test]
fn bad_shapes_exit_2_with_one_line() {
    let all = cases(&[
        (
            "steer --target 0,0,1 --obstacle sphere:0,0,2,-1",
            "sphere radius",
        ),
        (
            "steer --target 0,0,1 --obstacle sphere:0,0,2",
            "sphere:0,0,2",
        ),
        ("steer --target 0,0,1 --obstacle cone:0,0,2,1", "cone"),
        (
            "steer --target 0,0,1 --obstacle capsule:0,1,1,0,1,2,0",
            "capsule radius",
        ),
        (
            "steer --target 0,0,1 --workspace box:1,-1,-1,1,0,6",
            "inverted",
        ),
        (
            "steer --target 0,0,1 --workspace box:1,2,1,2,1,2",
            "outside",
        ),
        (
            "steer --target 0,0,1 --obstacle sphere:0,0,0,0.5",
            "inside an obstacle",
        ),
        ("steer --target 0,0,1 --workspace ball:0,0,0,1", "ball"),
    ]);
    refused_each(&all);
}

#[test]
fn bench_prints_latency_json() {
    for suite in ["unbounded", "box", "obstacles"] {
        let o = run(&["bench", "--suite", suite, "--json", "--samples", "1"]);
        assert!(o.status.success(), "{suite}");
        let v = json(&o);
        for k in ["iterations", "mean_us", "p50_us", "p99_us", "max_us"] {
            assert!(v[k].as_f64().unwrap() > 0.0, "{suite} {k}");
        }
        assert!(v["p50_us"].as_f64() <= v["p99_us"].as_f64());
        assert!(v["p99_us"].as_f64() <= v["max_us"].as_f64());
    }
}

/// The JSON line reports collision and clearance along the executed path.
#[test]
fn steer_in_a_workspace_reports_clearance() {
    let o = run(&[
        "steer",
        "--target",
        "0,0,4",
        "--workspace",
        "box:-3,3,-3,3,0,6",
        "--obstacle",
        "sphere:0,0,2,0.4",
        "--obstacle",
        "capsule:-1,1,3,1,1,3,0.2",
        "--obstacle",
        "box:1,2,-1,1,1,2",
        "--json",
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v = json(&o);
    assert_eq!(v["collided"], false);
    let c = v["min_clearance"].as_f64().unwrap();
    assert!(c >= 0.0);
    // Unbounded: no clearance to report.
    let v = json(&run(&["steer", "--target", "0,-1,3", "--json"]));
    assert!(v["min_clearance"].is_null());
}

#[test]
fn demo_prints_a_readable_summary() {
    let o = run(&["demo", "--grid", "3"]);
    assert!(o.status.success());
    let s = stdout(&o);
    assert!(s.contains("final error"));
    assert!(s.contains("% r"));
}

/// A table's JSON rows, in the paper's order, beside the paper's values.
#[test]
fn experiment_table_json() {
    let dir = tmp("exp-t1");
    let o = run(&[
        "experiment",
        "table1",
        "--grid",
        "2",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v = json(&o);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows[0]["name"], "Reference");
    assert_eq!(rows[3]["name"], "Bounded workspace");
    for r in rows {
        for k in [
            "mean_pct_r",
            "std_pct_r",
            "paper_mean_pct_r",
            "paper_std_pct_r",
            "trials",
        ] {
            assert!(r[k].is_number(), "{k}");
        }
        assert_eq!(r["trials"], 4);
    }
    assert!(dir.join("table1-reference.csv").exists());
    // Markdown without --json.
    let o = run(&[
        "experiment",
        "table1",
        "--grid",
        "1",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(stdout(&o).contains("| Reference |"));
}

/// `steer --controller` runs a baseline through the same trial: sliding mode and duty
/// cycling reach a region R target within 2 % r and end by their stopping rule.
#[test]
fn steer_runs_the_baselines() {
    for kind in ["sliding-mode", "duty-cycling"] {
        let o = run(&[
            "steer",
            "--target",
            "0,-1.5,4",
            "--controller",
            kind,
            "--json",
        ]);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        let v = json(&o);
        assert_eq!(v["termination"], "passed", "{kind}: {v}");
        assert!(v["final_error"].as_f64().unwrap() < 0.02, "{kind}: {v}");
    }
}

/// `experiment baselines` prints `{"rows": [...]}` with one row per controller and
/// condition under the documented names, and writes its CSV and figures; a grid past
/// its limit exits 2 naming the value.
#[test]
fn experiment_baselines_json() {
    let dir = tmp("baselines");
    let o = run(&[
        "experiment",
        "baselines",
        "--grid",
        "2",
        "--no-tissue",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v = json(&o);
    let rows = v["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 45);
    let names = |k: &str| {
        let mut n: Vec<String> = rows
            .iter()
            .map(|r| r[k].as_str().unwrap().to_string())
            .collect();
        n.dedup();
        n.sort();
        n.dedup();
        n
    };
    assert_eq!(
        names("controller"),
        [
            "duty-cycling",
            "helical-mpc",
            "helical-mpc-paper",
            "helical-mpc-robust",
            "sliding-mode"
        ]
    );
    assert_eq!(
        names("condition"),
        [
            "curvature-0.8",
            "curvature-1.2",
            "deflections",
            "obstacles",
            "pose-noise",
            "target-noise-2",
            "target-noise-4",
            "twist-lag",
            "unperturbed"
        ]
    );
    for r in rows {
        for k in [
            "mean_pct_r",
            "std_pct_r",
            "median_pct_r",
            "p95_pct_r",
            "success_rate",
            "length_ratio",
            "rotation_rad",
            "collisions",
            "step_us_median",
            "step_us_max",
        ] {
            assert!(r[k].is_number(), "{k}: {r}");
        }
        assert!(r.get("mean_mm").is_none());
    }
    for f in [
        "baselines.csv",
        "baselines-error.png",
        "baselines-rotation.png",
    ] {
        assert!(dir.join(f).exists(), "{f}");
    }
}

/// Each experiment takes only its own flags (clap refuses the others, naming the flag
/// and the command), and its values within their limits.
#[test]
fn experiments_refuse_flags_and_values_beyond_their_own() {
    refused_each(&cases(&[
        ("experiment baselines --grid 101 --no-tissue", "101"),
        ("experiment table1 --no-tissue", "'--no-tissue'"),
        // --cells sets the FEM mesh of the tissue bench only.
        ("bench --suite unbounded --cells 12", "--cells"),
        // The mesh-convergence study's trials are deterministic: no grid, seed or shard.
        ("experiment mesh-convergence --grid 2", "mesh-convergence"),
        ("experiment mesh-convergence --seed 2", "'--seed'"),
        ("experiment mesh-convergence --shard 0/2", "'--shard'"),
        // Its meshes: ascending, each 2 to 32 hexes per side; for it alone.
        ("experiment mesh-convergence --cells 8,6", "6"),
        ("experiment mesh-convergence --cells 6,33", "33"),
        ("experiment mesh-convergence --cells 8,8", "8"),
        ("experiment mesh-convergence --cells 1,8", "1"),
        (
            "experiment fig9 --cells 8",
            "'--cells' found for `needlesteer experiment fig9`",
        ),
        // Its closed-loop targets: 1 to 6, for it alone.
        (
            "experiment mesh-convergence --closed-targets 0",
            "'0' for '--closed-targets",
        ),
        (
            "experiment mesh-convergence --closed-targets 7",
            "'7' for '--closed-targets",
        ),
        ("experiment fig9 --closed-targets 2", "'--closed-targets'"),
        ("experiment baselines --shard 0/2", "'--shard'"),
    ]));
}

/// `run` of a user's scenario, sharded and merged, equals the whole run.
#[test]
fn run_scenario_sharded_and_merged() {
    let dir = tmp_dir("run-scn");
    let scenario = dir.join("study.toml");
    std::fs::write(
        &scenario,
        "name = \"my study\"\nseed = 3\n[targets]\ngrid = { x = 0.0, y = [-2.0, 2.0], z = [2.0, 5.0], n = [3, 2] }\n[perturbations]\ntarget_noise = 0.01\n[output]\nheatmap = true\n",
    )
    .unwrap();
    let sc = scenario.to_str().unwrap();
    let whole_dir = dir.join("whole");
    let o = run(&["run", sc, "--out", whole_dir.to_str().unwrap(), "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let whole = json(&o);
    assert_eq!(whole["trials"], 6);
    assert!(whole_dir.join("heatmap.png").exists());
    let parts_dir = dir.join("parts");
    for i in 0..3 {
        let shard = format!("{i}/3");
        let o = run(&[
            "run",
            sc,
            "--shard",
            &shard,
            "--out",
            parts_dir.to_str().unwrap(),
        ]);
        assert!(o.status.success());
    }
    let parts: Vec<String> = (0..3)
        .map(|i| {
            parts_dir
                .join(format!("partial-scenario-{i}-of-3.json"))
                .display()
                .to_string()
        })
        .collect();
    let mut args = vec!["merge"];
    args.extend(parts.iter().map(String::as_str));
    let merged_dir = dir.join("merged");
    args.extend(["--out", merged_dir.to_str().unwrap(), "--json"]);
    let o = run(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let merged = json(&o);
    assert_eq!(merged["mean_pct_r"], whole["mean_pct_r"]);
    assert_eq!(
        std::fs::read_to_string(whole_dir.join("trials.csv")).unwrap(),
        std::fs::read_to_string(merged_dir.join("trials.csv")).unwrap()
    );
    // A missing shard is refused.
    let o = run(&[
        "merge",
        &parts[0],
        &parts[1],
        "--out",
        merged_dir.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
}

#[test]
fn bad_scenarios_exit_2_naming_key_and_line() {
    let dir = tmp_dir("bad-scn");
    let cases = [
        ("unknown.toml", "name = \"x\"\n[controller]\nhelices = 10\nrefersh = 0.1\n[targets]\npoints = [[0.0, 0.0, 1.0]]\n", "refersh"),
        ("value.toml", "name = \"x\"\n[needle]\nradius = 0.0\n[targets]\npoints = [[0.0, 0.0, 1.0]]\n", "needle.radius"),
        ("syntax.toml", "name = \"x\n", "line 1"),
    ];
    for (file, text, needle) in cases {
        let path = dir.join(file);
        std::fs::write(&path, text).unwrap();
        let o = run(&["run", path.to_str().unwrap()]);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{file}: {err}");
        assert_eq!(err.trim_end().lines().count(), 1, "{err}");
        assert!(err.contains(needle) && err.contains(file), "{err}");
    }
    let o = run(&["run", dir.join("unknown.toml").to_str().unwrap()]);
    assert!(String::from_utf8_lossy(&o.stderr).contains("line 4"));
    let o = run(&["run", "/no/such/scenario.toml"]);
    assert_eq!(o.status.code(), Some(2));
    let o = run(&["experiment", "table1", "--shard", "2/2"]);
    assert_eq!(o.status.code(), Some(2));
}

/// `reproduce --quick` writes a complete report with every table and figure.
#[test]
fn reproduce_quick_writes_the_report() {
    let dir = tmp("repro");
    let o = run(&["reproduce", "--quick", "--out", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let report = std::fs::read_to_string(dir.join("REPORT.md")).unwrap();
    for needle in [
        "Table I",
        "Table II",
        "Figure 7",
        "Figure 4",
        "Figure 5",
        "commit",
        "wall time",
        "seed 2009",
        "logical cores",
    ] {
        assert!(report.contains(needle), "missing {needle}");
    }
    assert!(
        report.contains("Deformable tissue"),
        "no deformable section"
    );
    assert!(report.contains("Turning-radius calibration"));
    let cells = needlesteer_fem::mesh::DEFAULT_CELLS;
    let trials = ["fig8-closed", "fig8-open", "fig1-closed", "fig1-open"]
        .map(|t| format!("tissue/{t}-{cells}cells/trial.png"));
    for fig in [
        "fig4/fig4.png",
        "fig5/fig5.png",
        "fig7/fig7-x0.png",
        "fig7/fig7-x1.png",
        "fig7/fig7-x2.png",
    ]
    .into_iter()
    .chain(trials.iter().map(String::as_str))
    {
        assert!(report.contains(fig), "{fig} not embedded");
        assert!(dir.join(fig).exists(), "{fig} missing");
    }
    assert!(report.contains("Baselines"), "no baselines section");
    assert!(report.contains("Realistic sensing and shaft torsion"));
    // The reproduction's folder is a viewer page too: its eight deformable trials
    // (Figures 8 and 1 closed and open, the noisy and ultrasound scenes raw and filtered).
    let page = dir.join("view.html");
    let o = run(&[
        "view",
        dir.to_str().unwrap(),
        "--out",
        page.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(stdout(&o).contains("8 datasets"), "{}", stdout(&o));
}

/// `steer --out` writes a trial folder, and `view` makes one self-contained page of it
/// (the data and the embedded bundle, nothing from the network); a folder without
/// viewer data, or no folder, exits 2 with one line naming it.
#[test]
fn view_writes_a_self_contained_page() {
    let dir = tmp("view-trial");
    let o = run(&[
        "steer",
        "--target",
        "0,-1.5,4",
        "--workspace",
        "box:-3,3,-3,3,0,6",
        "--obstacle",
        "sphere:0.5,-1,2,0.3",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let data: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("view.json")).unwrap()).unwrap();
    assert_eq!(data["kind"], "trial");
    let frames = data["frames"].as_array().unwrap();
    assert!(frames.len() > 10);
    // The last frame is the trial's end: its error is the trial's.
    let steer = json(&run(&[
        "steer",
        "--target",
        "0,-1.5,4",
        "--workspace",
        "box:-3,3,-3,3,0,6",
        "--obstacle",
        "sphere:0.5,-1,2,0.3",
        "--json",
    ]));
    let last = frames.last().unwrap();
    assert!(
        (last["error"].as_f64().unwrap() - steer["final_error_pct_r"].as_f64().unwrap()).abs()
            < 1e-9
    );
    assert_eq!(data["workspace"]["spheres"].as_array().unwrap().len(), 1);
    let o = run(&["view", dir.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let page = std::fs::read_to_string(dir.join("view.html")).unwrap();
    assert!(page.contains("id=\"needlesteer-data\""));
    assert!(page.len() > 400_000, "the bundle is embedded");
    for bad in ["src=\"http", "href=\"http"] {
        assert!(!page.contains(bad));
    }
    for bad in [tmp("view-empty"), tmp("view-missing")] {
        if bad.ends_with("view-empty") {
            std::fs::create_dir_all(&bad).unwrap();
        }
        let o = run(&["view", bad.to_str().unwrap()]);
        assert_eq!(o.status.code(), Some(2));
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(err.lines().count() == 1 && err.contains("view-"), "{err}");
    }
}

/// `tissue --json` prints the documented fields, and `--out` writes the VTK
/// frames, the PNG rendering, the trace and the result.
#[test]
fn tissue_trial_json_and_outputs() {
    let dir = tmp_dir("tissue-fig8");
    let o = run(&[
        "tissue",
        "--scenario",
        "fig8",
        "--mode",
        "closed",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v = json(&o);
    for key in [
        "final_error_mm",
        "nodes",
        "tets",
        "steps",
        "sim_time_s",
        "wall_time_s",
        "inserted_length_mm",
    ] {
        assert!(
            v.get(key).is_some_and(|x| x.is_number()),
            "missing {key} in {v}"
        );
    }
    // The default mesh.
    let cells = needlesteer_fem::mesh::DEFAULT_CELLS;
    assert_eq!(v["nodes"], (cells + 1).pow(3));
    assert_eq!(v["tets"], 6 * cells.pow(3));
    assert!(v["final_error_mm"].as_f64().unwrap() <= 1.5, "{v}");
    // At 1 cm/s, the simulated time is the inserted length over the speed.
    let sim = v["sim_time_s"].as_f64().unwrap();
    let len = v["inserted_length_mm"].as_f64().unwrap();
    assert!((sim - len / 10.0).abs() < 0.05, "{sim} s for {len} mm");
    for f in [
        "trial.png",
        "trace.csv",
        "result.json",
        "frame_00_tissue.vtk",
        "frame_00_needle.vtk",
        "frame_00_target.vtk",
        "frame_00_predicted.vtk",
    ] {
        assert!(dir.join(f).exists(), "{f} missing");
    }
    let vtk = std::fs::read_to_string(dir.join("frame_00_tissue.vtk")).unwrap();
    assert!(vtk.starts_with("# vtk DataFile"), "not legacy VTK");
    let trace = std::fs::read_to_string(dir.join("trace.csv")).unwrap();
    assert!(trace.starts_with("inserted_mm,tip_x_mm"));
    assert!(trace.lines().count() > 50);
}

/// The calibration command measures a 5 cm ± 0.3 cm turning radius.
#[test]
fn calibrate_needle_json() {
    let o = run(&["calibrate-needle", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v = json(&o);
    let r = v["radius_cm"].as_f64().unwrap();
    assert!((r - 5.0).abs() <= 0.3, "{v}");
}

/// Figure 9 on a 1 x 1 grid writes its image, CSV and summary.
#[test]
fn fig9_writes_its_outputs() {
    let dir = tmp_dir("fig9");
    let o = run(&[
        "experiment",
        "fig9",
        "--grid",
        "1",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v = json(&o);
    assert_eq!(v["grid"], 1);
    for f in ["fig9.png", "fig9.csv", "fig9.json"] {
        assert!(dir.join(f).exists(), "{f} missing");
    }
}

/// Bad deformable-tissue input exits 2 with one line naming the value.
#[test]
fn bad_tissue_input_exits_2_with_one_line() {
    let bad = fig8_scene_with(
        "bad-scene.toml",
        "poisson_ratio = 0.45",
        "poisson_ratio = 0.7",
    );
    let missing = tmp("no-such-scene.toml");
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (vec!["tissue", "--scenario", "fig99"], "fig99"),
        (
            vec!["tissue", "--scenario", missing.to_str().unwrap()],
            "no-such-scene",
        ),
        (
            vec!["tissue", "--scenario", bad.to_str().unwrap()],
            "tissue.poisson_ratio",
        ),
        (vec!["tissue", "--time-step", "0"], "0"),
        (vec!["tissue", "--time-step", "nan"], "nan"),
        (vec!["tissue", "--mode", "sideways"], "sideways"),
        (vec!["tissue", "--cells", "0"], "0"),
        (vec!["experiment", "fig9", "--seed", "3"], "seed"),
        (vec!["experiment", "fig9", "--grid", "100"], "100"),
        (vec!["calibrate-needle", "--cells", "99"], "99"),
    ];
    for (args, needle) in cases {
        let o = run(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(needle), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
}

/// Closing stdout early (`needlesteer ... | head`) ends the program quietly instead of
/// panicking on the broken pipe. The run writes into a temporary folder: this test once
/// wrote its outputs into the crate's own directory, where they were committed.
#[test]
fn closed_stdout_is_not_a_panic_nor_a_write_into_the_crate() {
    use std::process::Stdio;
    let out = tmp_dir("closed-stdout");
    let mut child = Command::new(env!("CARGO_BIN_EXE_needlesteer"))
        .args(["experiment", "table1", "--grid", "3", "--out"])
        .arg(&out)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take());
    let done = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&done.stderr);
    assert!(!err.contains("panicked"), "{err}");
    let crate_out = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("out");
    assert!(!crate_out.exists(), "{} was written", crate_out.display());
}

/// Inputs just beyond the everyday, each once a crash or a hang: a huge finite target
/// coordinate panicked in the closest-point search, a huge twist bound failed inside
/// the controller, `--helices 100000000` ran without end, a 100000 x 100000 grid aborted
/// on allocation, and `-1e-15` was read as a flag. Each now gets a one-line error with
/// exit 2 naming the value and the limit, or its result.
#[test]
fn extreme_inputs_get_a_result_or_a_named_limit() {
    let big_grid = tmp("big-grid.toml");
    std::fs::write(
        &big_grid,
        "name = \"big\"\n[targets]\ngrid = { x = 0.0, y = [-3.0, 3.0], z = [1.5, 6.0], n = [100000, 100000] }\n",
    )
    .unwrap();
    let big = big_grid.display().to_string();
    let cases: Vec<(Vec<&str>, &str)> = vec![
        (
            vec!["steer", "--target", "0,0,1e200", "--json"],
            "MAX_COORDINATE",
        ),
        (
            vec![
                "steer",
                "--target",
                "0,0.5,3",
                "--max-twist",
                "1e300",
                "--json",
            ],
            "MAX_TWIST",
        ),
        (
            vec![
                "steer",
                "--target",
                "0,0,3",
                "--helices",
                "100000000",
                "--json",
            ],
            "MAX_HELICES",
        ),
        (vec!["run", big.as_str()], "MAX_TARGETS"),
    ];
    for (args, limit) in cases {
        let t0 = std::time::Instant::now();
        let o = run(&args);
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
        assert_eq!(err.trim().lines().count(), 1, "{args:?}: {err}");
        assert!(err.contains(limit) && err.len() < 300, "{args:?}: {err}");
        assert!(
            t0.elapsed().as_secs() < 20,
            "{args:?} took {:?}",
            t0.elapsed()
        );
    }
    // Every float syntax is a number, negative exponents included.
    let o = run(&["helix", "--twist", "-1e-15", "--distance", "1", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let o = run(&["helix", "--twist", "-31.4", "--distance", "1e-3", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    // A target at the coordinate limit: the trial runs to its length limit, fast, with
    // a finite error.
    let t0 = std::time::Instant::now();
    let o = run(&["steer", "--target", "0,0,1e12", "--json"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v = json(&o);
    assert!(v["final_error"].as_f64().unwrap().is_finite());
    assert_eq!(v["termination"], "length_limit");
    assert!(t0.elapsed().as_secs() < 20, "{:?}", t0.elapsed());
}

/// `helix --twist 1e300 --distance 1e300 --json` printed a tip frame of `null`s and
/// exited 0; a radius of 5e-324 did the same; a capsule with an endpoint at 1e300 made
/// the clearance NaN (printed `null`); `tissue --time-step 1e-300` ran without end.
/// Each now gives a one-line error naming the value with exit 2.
#[test]
fn overflowing_inputs_are_named_not_printed_as_null() {
    let slow = fig8_scene_with("slow-scene.toml", "speed_cm_s = 1.0", "speed_cm_s = 1e-300");
    let mut all = cases(&[
        (
            "helix --twist 1e300 --distance 1e300 --json",
            "--twist 1e300, --distance 1e300",
        ),
        ("helix --twist 1e300 --distance 1e300", "overflows"),
        (
            "helix --twist 1 --distance 1 --radius 5e-324",
            "--radius 5e-324",
        ),
        ("helix --twist 1 --distance -1e300", "--distance -1e300"),
        (
            "steer --target 0,-1.5,4 --obstacle capsule:1e300,0,0,-1e300,0,0,1",
            "1e300 exceeds",
        ),
        (
            "steer --target 0,-1.5,4 --workspace box:-inf,1,-1,1,0,6",
            "'-inf' is not a finite",
        ),
        ("tissue --time-step 1e-300", "1e-300"),
        ("tissue --time-step 1e300", "1e300"),
    ]);
    all.push((
        format!("tissue --scenario {}", slow.display()),
        "steps".into(),
    ));
    refused_each(&all);
}

/// The inputs beside those of [`overflowing_inputs_are_named_not_printed_as_null`] get
/// a finite tip frame: twelve numbers, no `null`, no NaN.
#[test]
fn huge_and_tiny_helix_inputs_give_a_finite_frame() {
    for line in [
        "helix --twist 1 --distance 1e300 --json",
        "helix --twist 1e300 --distance 1 --json",
        "helix --twist 1 --distance 1 --radius 1e300 --json",
        "helix --twist 5e-324 --distance 5e-324 --json",
    ] {
        let o = run(&line.split(' ').collect::<Vec<_>>());
        assert!(
            o.status.success(),
            "{line}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let text = stdout(&o);
        assert!(
            !text.contains("null") && !text.contains("NaN"),
            "{line}: {text}"
        );
        let v = json(&o);
        let rows = v["rotation"].as_array().unwrap().iter();
        let numbers: Vec<f64> = v["position"]
            .as_array()
            .unwrap()
            .iter()
            .chain(rows.flat_map(|r| r.as_array().unwrap()))
            .map(|x| x.as_f64().unwrap())
            .collect();
        assert_eq!(numbers.len(), 12, "{line}");
        assert!(numbers.iter().all(|x| x.is_finite()), "{line}: {text}");
    }
}

/// `run --lag-eta 1e300` stated the override as a 301-digit number in the row's
/// parameters; huge values are now shown in scientific notation, and the row is finite.
#[test]
fn a_huge_override_is_stated_briefly() {
    let scenario = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../scenarios/table1-reference.toml"
    );
    let dir = tmp_dir("huge-eta");
    let o = run(&[
        "run",
        scenario,
        "--lag-eta",
        "1e300",
        "--grid",
        "1",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let v = json(&o);
    let p = v["parameters"].as_str().unwrap();
    assert!(p.contains("lag eta 1e300 deg/r") && p.len() < 200, "{p}");
    assert!(v["mean_pct_r"].as_f64().unwrap().is_finite(), "{v}");
}

/// Ctrl-C (SIGINT) ends a long sweep cleanly: exit code 130, one line on stderr, and no
/// result file for the unfinished sweep (none that looks complete, none half-written).
#[test]
fn interrupt_ends_a_sweep_without_a_result_file() {
    use std::process::Stdio;
    let out = tmp_dir("interrupted");
    let scenario = format!(
        "{}/../../scenarios/table2-twist-lag.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let child = Command::new(env!("CARGO_BIN_EXE_needlesteer"))
        .args(["run", &scenario, "--grid", "200", "--out"])
        .arg(&out)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // 40 000 trials take minutes; interrupt after the sweep has started.
    std::thread::sleep(std::time::Duration::from_millis(1500));
    let killed = Command::new("kill")
        .args(["-INT", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let done = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&done.stderr);
    assert_eq!(done.status.code(), Some(130), "{err}");
    assert!(err.contains("interrupted"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
    let written: Vec<_> = std::fs::read_dir(&out)
        .map(|d| d.filter_map(|e| e.ok()).map(|e| e.file_name()).collect())
        .unwrap_or_default();
    assert!(written.is_empty(), "files written: {written:?}");
}
