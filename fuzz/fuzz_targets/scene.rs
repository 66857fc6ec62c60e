//! Deformable scene files: a valid scene (SI, inside the cube) or a one-line error.
#![no_main]
use libfuzzer_sys::fuzz_target;
use needlesteer_experiments::deformable::{Scene, MAX_CELLS};

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match Scene::parse(text, "fuzz.toml") {
        Ok(s) => {
            assert!((1..=MAX_CELLS).contains(&s.cells));
            s.material.validate().expect("a parsed material is valid");
            s.needle
                .validate()
                .expect("parsed needle parameters are valid");
            for v in s.entry.iter().chain(s.target.iter()) {
                assert!((0.0..=0.1).contains(v), "{v}");
            }
            assert!(s.speed > 0.0 && s.time_step > 0.0 && s.max_insertion > 0.0);
            assert!((s.heading.norm() - 1.0).abs() < 1e-9);
        }
        Err(e) => {
            let m = e.to_string();
            assert!(m.starts_with("fuzz.toml"), "{m}");
            assert!(!m.contains('\n'), "{m}");
        }
    }
});
