//! Targets CSV: finite points or a one-line error naming the file.
#![no_main]
use libfuzzer_sys::fuzz_target;
use needlesteer_experiments::targets::parse_targets;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match parse_targets(text, "fuzz.csv") {
        Ok(t) => {
            assert!(!t.is_empty());
            assert!(t.iter().all(|p| p.iter().all(|v| v.is_finite())));
        }
        Err(e) => {
            let m = e.to_string();
            assert!(m.starts_with("fuzz.csv") && !m.contains('\n'), "{m}");
        }
    }
});
