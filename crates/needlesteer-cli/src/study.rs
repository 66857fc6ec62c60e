//! The `reproduce`, `run` and `merge` commands, and what they share with `experiment`.

use crate::args::{MergeArgs, ReproduceArgs, RunArgs};
use crate::input_error;
use crate::outln;
use crate::progress::Bars;
use anyhow::Result;
use needlesteer_experiments::paper::{self, Partial, Row};
use needlesteer_experiments::report;
use needlesteer_experiments::{ReproduceOptions, Scenario, Shard};
use std::path::{Path, PathBuf};

/// Runs `f` in a rayon pool with `threads` workers (all cores if `None`).
pub fn with_threads<T: Send>(threads: Option<u32>, f: impl FnOnce() -> T + Send) -> Result<T> {
    match threads {
        None => Ok(f()),
        Some(n) => {
            let pool = rayon::ThreadPoolBuilder::new()
                .num_threads(n as usize)
                .build()?;
            Ok(pool.install(f))
        }
    }
}

pub fn parse_shard(s: &Option<String>) -> Result<Option<Shard>> {
    s.as_deref().map(|s| Ok(Shard::parse(s)?)).transpose()
}

pub fn partial_name(p: &Partial) -> String {
    let s = p.shard.expect("a shard");
    format!("partial-{}-{}-of-{}.json", p.experiment, s.index, s.count)
}

pub fn print_rows(rows: &[Row], json: bool) -> Result<()> {
    if json {
        outln!("{}", serde_json::json!({ "rows": rows }));
    } else {
        outln!("{}", report::markdown_table(rows).trim_end());
    }
    Ok(())
}

/// `needlesteer run SCENARIO.toml`.
pub fn run(a: &RunArgs) -> Result<()> {
    let path = &a.scenario;
    let text = std::fs::read_to_string(path)
        .map_err(|e| input_error!("cannot read scenario '{}': {e}", path.display()))?;
    let source = path.display().to_string();
    if text.lines().any(|l| l.trim() == "[insertion]") {
        return Err(input_error!(
            "{source} is a deformable-tissue scene: run it with `needlesteer tissue --scenario {source}`"
        ));
    }
    let text = a.overrides.library().apply(&text, &source)?;
    let grid = a.grid.map(|g| g as usize);
    let s = Scenario::parse(&text, &source, grid)?;
    let shard = parse_shard(&a.shard)?;
    let out = a.out.clone().unwrap_or_else(|| {
        PathBuf::from("out").join(
            path.file_stem()
                .map_or("scenario".into(), |s| s.to_string_lossy().into_owned()),
        )
    });
    let bars = Bars::default();
    needlesteer_experiments::Progress::begin(
        &bars,
        "run",
        paper::trial_count(std::slice::from_ref(&s), shard),
        "trials",
    );
    let tick = || needlesteer_experiments::Progress::tick(&bars);
    let p = with_threads(a.threads, || {
        paper::run(
            paper::RunHeader {
                experiment: paper::Study::SCENARIO,
                grid,
                seed: None,
                shard,
            },
            std::slice::from_ref(&s),
            vec![text.clone()],
            vec![source.clone()],
            &tick,
        )
    })??;
    needlesteer_experiments::Progress::end(&bars, "");
    if shard.is_some() {
        std::fs::create_dir_all(&out)
            .map_err(|e| input_error!("cannot create --out '{}': {e}", out.display()))?;
        let file = out.join(partial_name(&p));
        paper::write_json(&file, &p)?;
        eprintln!("wrote partial result {}", file.display());
        return Ok(());
    }
    let row = paper::finish_scenario(&p, &out)?;
    if let Some(sweep) = with_threads(a.threads, || {
        needlesteer_experiments::view::sweep_view(&s, &p.records[0])
    })?? {
        needlesteer_experiments::view::write_dataset(
            &out,
            &needlesteer_experiments::view::Dataset::Sweep(sweep),
        )?;
    }
    report_scenario(&row, &out, a.json)
}

fn report_scenario(row: &Row, out: &Path, json: bool) -> Result<()> {
    if json {
        outln!("{}", serde_json::to_string(row)?);
    } else {
        outln!(
            "{}",
            report::markdown_table(std::slice::from_ref(row)).trim_end()
        );
        outln!("wrote {}", out.display());
    }
    Ok(())
}

/// `needlesteer merge PARTS… --out DIR`.
pub fn merge(a: &MergeArgs) -> Result<()> {
    let parts = a
        .parts
        .iter()
        .map(|path| {
            let text = std::fs::read_to_string(path).map_err(|e| {
                input_error!("cannot read partial result '{}': {e}", path.display())
            })?;
            serde_json::from_str::<Partial>(&text)
                .map_err(|e| input_error!("'{}' is not a partial result: {e}", path.display()))
        })
        .collect::<Result<Vec<_>>>()?;
    let whole = paper::merge(parts)?;
    let exp = match whole.experiment {
        paper::Study::Experiment(exp) => exp,
        paper::Study::Scenario(_) => {
            let row = paper::finish_scenario(&whole, &a.out)?;
            return report_scenario(&row, &a.out, a.json);
        }
    };
    let done = paper::finish(exp, Some(&whole), &a.out)?;
    print_rows(&done.rows, a.json)
}

/// `needlesteer reproduce`: every table and figure, rigid and deformable, into
/// DIR/REPORT.md.
pub fn reproduce(a: &ReproduceArgs) -> Result<()> {
    let options = ReproduceOptions {
        out: a
            .out
            .clone()
            .unwrap_or_else(|| PathBuf::from("out").join("reproduce")),
        quick: a.quick,
        seed: a.seed,
    };
    let bars = Bars::default();
    let done = with_threads(a.threads, || {
        needlesteer_experiments::reproduce(&options, &bars)
    })??;
    outln!(
        "wrote {} ({} mode, {:.1} s)",
        done.report.display(),
        if a.quick { "quick" } else { "full" },
        done.wall_s
    );
    Ok(())
}
