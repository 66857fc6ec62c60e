//! Joining the shards of a run into one complete [`Partial`].

use super::run::Partial;
use crate::{ExperimentError, TrialRecord};

/// Joins shards into one complete [`Partial`]. The parts must come from the same run
/// (experiment, scenarios, grid and seed), with shard counts that agree and every shard
/// present exactly once. The result equals an unsharded run.
pub fn merge(mut parts: Vec<Partial>) -> Result<Partial, ExperimentError> {
    let err = |m: String| ExperimentError::Merge(m);
    let first = parts
        .first()
        .cloned()
        .ok_or_else(|| err("no partial results given".into()))?;
    if first.shard.is_none() && parts.len() == 1 {
        return Ok(first);
    }
    let count = first
        .shard
        .ok_or_else(|| err("a whole (unsharded) result cannot be merged with others".into()))?
        .count;
    let mut seen = vec![false; count];
    for p in &parts {
        if p.experiment != first.experiment
            || p.scenarios != first.scenarios
            || p.grid != first.grid
            || p.seed != first.seed
        {
            return Err(err(format!(
                "parts come from different runs ({} vs {})",
                first.experiment, p.experiment
            )));
        }
        let s = p
            .shard
            .ok_or_else(|| err("a whole result among shards".into()))?;
        if s.count != count {
            return Err(err(format!("shard counts differ ({} vs {count})", s.count)));
        }
        if std::mem::replace(&mut seen[s.index], true) {
            return Err(err(format!("shard {}/{count} given twice", s.index)));
        }
    }
    if let Some(missing) = seen.iter().position(|s| !s) {
        return Err(err(format!("shard {missing}/{count} is missing")));
    }
    let mut records: Vec<Vec<TrialRecord>> = vec![Vec::new(); first.records.len()];
    for p in parts.drain(..) {
        for (k, r) in p.records.into_iter().enumerate() {
            records[k].extend(r);
        }
    }
    for r in &mut records {
        r.sort_by_key(|t| t.index);
    }
    Ok(Partial {
        shard: None,
        records,
        ..first
    })
}
