//! Scenario files: any text parses to a valid scenario or a one-line error naming the
//! file.
#![no_main]
use libfuzzer_sys::fuzz_target;
use needlesteer_experiments::scenario::MAX_TARGETS;
use needlesteer_experiments::Scenario;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match Scenario::parse(text, "fuzz.toml", None) {
        Ok(s) => {
            assert!(!s.targets.is_empty() && s.targets.len() <= MAX_TARGETS);
            assert!(s.targets.iter().all(|t| t.iter().all(|v| v.is_finite())));
            s.controller
                .validate()
                .expect("a parsed controller is valid");
            assert!(s.true_radius.is_finite() && s.true_radius > 0.0);
        }
        Err(e) => {
            let m = e.to_string();
            assert!(m.starts_with("fuzz.toml"), "{m}");
            assert!(!m.contains('\n'), "{m}");
        }
    }
});
