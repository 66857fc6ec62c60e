//! The `view` command: a self-contained 3D viewer page of an output folder.

use crate::args::ViewArgs;
use crate::outln;
use anyhow::Result;

/// `needlesteer view PATH`.
pub fn view(a: &ViewArgs) -> Result<()> {
    let out = a.out.clone().unwrap_or_else(|| a.path.join("view.html"));
    let (datasets, bytes) = needlesteer_experiments::view::write_page(&a.path, &out)?;
    outln!(
        "wrote {} ({datasets} dataset{}, {:.2} MB)",
        out.display(),
        if datasets == 1 { "" } else { "s" },
        bytes as f64 / 1e6
    );
    if a.open {
        if let Err(e) = std::process::Command::new("xdg-open").arg(&out).status() {
            eprintln!(
                "could not open the page ({e}): open {} in a browser",
                out.display()
            );
        }
    }
    Ok(())
}
