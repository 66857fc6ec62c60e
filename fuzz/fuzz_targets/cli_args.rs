//! The command line: any argument vector parses or is refused by clap, never a panic.
//! Arguments are the input split at NUL bytes.
#![no_main]
use clap::Parser;
use libfuzzer_sys::fuzz_target;

#[allow(dead_code)]
#[path = "../../crates/needlesteer-cli/src/args.rs"]
mod args;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let argv = std::iter::once("needlesteer").chain(text.split('\0'));
    match args::Cli::try_parse_from(argv) {
        Ok(_) => {}
        Err(e) => {
            let rendered = e.render().to_string();
            assert!(!rendered.is_empty());
        }
    }
});
