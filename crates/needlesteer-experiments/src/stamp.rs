//! The stamp that opens `REPORT.md`: which build ran, on what machine, when, for how
//! long and in which mode, in at most [`MAX_LINES`] lines. The date appears here and
//! nowhere else in the report.

/// The commit this crate was built from (captured by `build.rs`; "unknown" outside a
/// git checkout).
pub const COMMIT: &str = env!("NEEDLESTEER_COMMIT");

/// The most lines the stamp takes, the title and blank lines included.
pub const MAX_LINES: usize = 12;

/// What the stamp states.
#[derive(Debug, Clone, PartialEq)]
pub struct Stamp {
    /// The report's title (without the leading `# `).
    pub title: String,
    /// The build's commit ([`COMMIT`]).
    pub commit: String,
    /// The machine ([`cpu_description`]).
    pub machine: String,
    /// Worker threads of the run.
    pub threads: usize,
    /// When the run ended ([`utc_now`]).
    pub date: String,
    /// The mode and its grids, seed and draws.
    pub mode: String,
    /// Wall time of the whole run, s.
    pub wall_s: f64,
    /// Wall time of each part: name, s.
    pub timings: Vec<(String, f64)>,
}

impl Stamp {
    /// The stamp as Markdown: the title, a blank line, five bullets and a blank line.
    pub fn markdown(&self) -> String {
        let parts = self
            .timings
            .iter()
            .map(|(n, t)| format!("{n} {t:.1} s"))
            .collect::<Vec<_>>()
            .join(", ");
        format!(
            "# {}\n\n- needlesteer {} (commit {})\n- machine: {}; {} worker threads\n- date: {}\n- mode: {}\n- wall time: {:.1} s ({parts})\n\n",
            self.title,
            env!("CARGO_PKG_VERSION"),
            self.commit,
            self.machine,
            self.threads,
            self.date,
            self.mode,
            self.wall_s,
        )
    }
}

/// The machine's CPU model (from `/proc/cpuinfo`) and logical core count.
pub fn cpu_description() -> String {
    let model = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|s| s.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    format!("{model}, {cores} logical cores")
}

/// The current time, UTC, as `YYYY-MM-DD HH:MM UTC`.
pub fn utc_now() -> String {
    let secs = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.as_secs());
    utc(secs)
}

/// `secs` since the Unix epoch as `YYYY-MM-DD HH:MM UTC` (the proleptic Gregorian
/// calendar: days to civil date after H. Hinnant).
pub fn utc(secs: u64) -> String {
    let days = (secs / 86_400) as i64;
    let (hour, minute) = ((secs % 86_400) / 3600, (secs % 3600) / 60);
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    format!("{year:04}-{month:02}-{day:02} {hour:02}:{minute:02} UTC")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn utc_dates_match_the_calendar() {
        assert_eq!(utc(0), "1970-01-01 00:00 UTC");
        assert_eq!(utc(951_782_400), "2000-02-29 00:00 UTC");
        assert_eq!(utc(1_709_210_096), "2024-02-29 12:34 UTC");
        assert_eq!(utc(4_102_444_799), "2099-12-31 23:59 UTC");
    }

    #[test]
    fn the_stamp_fits_in_its_lines() {
        let s = Stamp {
            title: "t".into(),
            commit: COMMIT.into(),
            machine: cpu_description(),
            threads: 2,
            date: utc_now(),
            mode: "quick".into(),
            wall_s: 1.0,
            timings: vec![("a".into(), 0.5)],
        }
        .markdown();
        assert!(s.lines().count() <= MAX_LINES, "{s}");
        assert!(s.starts_with("# t\n\n- needlesteer "), "{s}");
        assert!(!COMMIT.is_empty());
    }
}
