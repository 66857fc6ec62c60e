//! Captures the commit this crate is built from as `NEEDLESTEER_COMMIT` (the short hash
//! of `git rev-parse`, or "unknown" outside a git checkout), so that a binary's report
//! names the commit it was built from, whatever directory it runs in. The build reruns
//! when the checkout's HEAD or refs move.

use std::path::{Path, PathBuf};
use std::process::Command;

/// `git ARGS` in this crate's directory, trimmed, if git succeeds.
fn git(args: &[&str]) -> Option<String> {
    let out = Command::new("git")
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .ok()?;
    out.status
        .success()
        .then(|| String::from_utf8_lossy(&out.stdout).trim().to_string())
        .filter(|s| !s.is_empty())
}

/// Asks cargo to rerun the build when `path` changes, if it exists (a path that does
/// not exist would rerun the build every time).
fn watch(path: &Path) {
    if path.exists() {
        println!("cargo:rerun-if-changed={}", path.display());
    }
}

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    let commit = git(&["rev-parse", "--short=12", "HEAD"]).unwrap_or_else(|| "unknown".into());
    let dir = |arg: &str| git(&["rev-parse", arg]).map(PathBuf::from);
    // A worktree's HEAD lies in its own git directory, the refs in the common one.
    if let (Some(git_dir), Some(common)) = (dir("--absolute-git-dir"), dir("--git-common-dir")) {
        let common = if common.is_absolute() {
            common
        } else {
            Path::new(env!("CARGO_MANIFEST_DIR")).join(common)
        };
        watch(&git_dir.join("HEAD"));
        if let Some(head_ref) = git(&["symbolic-ref", "-q", "HEAD"]) {
            watch(&common.join(head_ref));
        }
        watch(&common.join("packed-refs"));
    }
    println!("cargo:rustc-env=NEEDLESTEER_COMMIT={commit}");
}
