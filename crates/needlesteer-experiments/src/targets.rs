//! Target lists as CSV text: one `x,y,z` per line (world frame, the study's length
//! unit); blank lines, `#` comments and an `x,y,z` header are skipped. The whole text is
//! validated before anything runs.

use crate::scenario::MAX_TARGETS;
use crate::ExperimentError;
use nalgebra::Point3;

/// The targets of CSV `text`; `origin` (a path) names it in errors, with the line.
pub fn parse_targets(text: &str, origin: &str) -> Result<Vec<Point3<f64>>, ExperimentError> {
    let bad = |line: usize, message: String| ExperimentError::Scenario {
        origin: origin.to_string(),
        line: Some(line),
        message,
    };
    let mut out = Vec::new();
    for (i, line) in text.lines().enumerate() {
        let t = line.trim();
        if t.is_empty() || t.starts_with('#') || (out.is_empty() && t.replace(' ', "") == "x,y,z") {
            continue;
        }
        if out.len() == MAX_TARGETS {
            return Err(bad(
                i + 1,
                format!("more targets than the limit MAX_TARGETS = {MAX_TARGETS}"),
            ));
        }
        out.push(parse_point(t).map_err(|m| bad(i + 1, m))?);
    }
    if out.is_empty() {
        return Err(ExperimentError::Scenario {
            origin: origin.to_string(),
            line: None,
            message: "holds no targets".into(),
        });
    }
    Ok(out)
}

/// `x,y,z` as a point of finite coordinates.
pub fn parse_point(s: &str) -> Result<Point3<f64>, String> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != 3 {
        return Err(format!(
            "invalid target '{s}': expected X,Y,Z (three numbers)"
        ));
    }
    let mut v = [0.0; 3];
    for (slot, p) in v.iter_mut().zip(&parts) {
        *slot = p
            .parse::<f64>()
            .ok()
            .filter(|x| x.is_finite())
            .ok_or_else(|| format!("invalid target '{s}': '{p}' is not a finite number"))?;
    }
    Ok(Point3::new(v[0], v[1], v[2]))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_targets_skip_headers_comments_and_blanks_and_name_bad_lines() {
        let t = parse_targets("x,y,z\n# a comment\n\n0,1,2\n 1e-3 , -4 , 5\n", "t.csv").unwrap();
        assert_eq!(
            t,
            vec![Point3::new(0.0, 1.0, 2.0), Point3::new(1e-3, -4.0, 5.0)]
        );
        let e = parse_targets("0,1,2\n0,nan,1\n", "t.csv")
            .unwrap_err()
            .to_string();
        assert!(e.contains("t.csv line 2") && e.contains("nan"), "{e}");
        let e = parse_targets("0,1\n", "t.csv").unwrap_err().to_string();
        assert!(e.contains("line 1") && e.contains("three numbers"), "{e}");
        assert!(parse_targets("# nothing\n", "t.csv").is_err());
    }
}
