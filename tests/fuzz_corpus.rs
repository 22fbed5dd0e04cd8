//! The fuzz targets' seeds (`fuzz/seeds/<target>/`), corpus (`fuzz/corpus/<target>/`) and
//! every input that ever made one fail (`fuzz/regressions/<target>/`), replayed through the same target bodies on the stable
//! toolchain, so that `cargo test` keeps every finding fixed. `cargo xtask fuzz` fuzzes.

#[path = "../fuzz/src/lib.rs"]
#[allow(dead_code)]
mod harness;

use std::path::Path;

fn replay(target: &str) {
    let (_, body) = harness::TARGETS
        .iter()
        .find(|(name, _)| *name == target)
        .unwrap();
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("fuzz");
    let mut count = 0;
    for folder in ["seeds", "corpus", "regressions"] {
        let Ok(entries) = std::fs::read_dir(root.join(folder).join(target)) else {
            continue;
        };
        let mut files: Vec<_> = entries.map(|e| e.unwrap().path()).collect();
        files.sort();
        for file in files {
            let input = std::fs::read(&file).unwrap();
            let outcome = std::panic::catch_unwind(|| body(&input));
            assert!(outcome.is_ok(), "{target} fails on {}", file.display());
            count += 1;
        }
    }
    assert!(count > 0, "no corpus for {target}");
}

#[test]
fn deserialize_state() {
    replay("deserialize_state");
}

#[test]
fn fmi_calls() {
    replay("fmi_calls");
}

#[test]
fn path_text() {
    replay("path_text");
}

#[test]
fn mission_text() {
    replay("mission_text");
}

#[test]
fn trim() {
    replay("trim");
}
