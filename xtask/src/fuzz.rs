//! `cargo xtask fuzz [--seconds N] [--target NAME] [--update-corpus]`: every fuzz target of
//! `fuzz/` (cargo-fuzz, nightly, AddressSanitizer) for N seconds each (default 10).
//!
//! Each target starts from its hand-written seeds (`fuzz/seeds/<target>/`: whole flights
//! through the C API, the project's paths and missions), its checked-in corpus
//! (`fuzz/corpus/<target>/`) and every input that ever failed
//! (`fuzz/regressions/<target>/`); what it discovers goes to
//! `target/fuzz-corpus/<target>/`, outside the repository. An input that crashes, hangs
//! (10 s) or runs out of memory is copied to `fuzz/regressions/<target>/`, printed in hex, and
//! makes the command fail; `cargo test --test fuzz_corpus` replays it from then on.
//! `--update-corpus` then merges what was discovered into the smallest set of inputs with the
//! same coverage and writes it back to `fuzz/corpus/<target>/`.

use std::path::{Path, PathBuf};
use std::process::Command;

const TARGETS: &[&str] = &[
    "deserialize_state",
    "fmi_calls",
    "path_text",
    "mission_text",
    "trim",
];
/// A single input running longer than this is a hang.
const TIMEOUT_SECONDS: u32 = 10;
/// libFuzzer's input length limit: enough for a long call sequence or a long path text.
const MAX_LEN: u32 = 4096;

struct Options {
    seconds: u32,
    targets: Vec<String>,
    update_corpus: bool,
}

fn options(args: &[String]) -> Result<Options, String> {
    let mut o = Options {
        seconds: 10,
        targets: Vec::new(),
        update_corpus: false,
    };
    let mut args = args.iter();
    while let Some(arg) = args.next() {
        match arg.as_str() {
            "--seconds" => {
                let n = args.next().ok_or("--seconds needs a number")?;
                o.seconds = n
                    .parse()
                    .map_err(|_| format!("--seconds {n}: not a whole number of seconds"))?;
            }
            "--target" => {
                let t = args.next().ok_or("--target needs a name")?;
                if !TARGETS.contains(&t.as_str()) {
                    return Err(format!(
                        "no fuzz target {t}; the targets are {}",
                        TARGETS.join(", ")
                    ));
                }
                o.targets.push(t.clone());
            }
            "--update-corpus" => o.update_corpus = true,
            other => {
                return Err(format!(
                    "unknown option {other} (--seconds N, --target NAME, --update-corpus)"
                ))
            }
        }
    }
    if o.targets.is_empty() {
        o.targets = TARGETS.iter().map(|t| t.to_string()).collect();
    }
    Ok(o)
}

fn cargo_fuzz(root: &Path) -> Command {
    let mut command = Command::new("cargo");
    command.current_dir(root).args(["+nightly", "fuzz"]);
    // The xtask runs under stable cargo: its variables must not pick the toolchain.
    command.env_remove("RUSTUP_TOOLCHAIN").env_remove("CARGO");
    command
}

pub fn fuzz(root: &Path, args: &[String]) -> Result<(), String> {
    let o = options(args)?;
    let available = cargo_fuzz(root)
        .arg("--version")
        .output()
        .map(|out| out.status.success())
        .unwrap_or(false);
    if !available {
        return Err("cargo-fuzz on the nightly toolchain is needed: `rustup toolchain install nightly` and `cargo install cargo-fuzz` (.ci/run does both)".into());
    }
    crate::run(cargo_fuzz(root).arg("build"))?;
    let mut failures = Vec::new();
    for target in &o.targets {
        if let Some(failure) = fuzz_target(root, target, o.seconds)? {
            failures.push(failure);
        } else if o.update_corpus {
            update_corpus(root, target)?;
        }
    }
    if failures.is_empty() {
        Ok(())
    } else {
        Err(format!("fuzzing failed:\n{}", failures.join("\n")))
    }
}

fn corpus(root: &Path, target: &str) -> PathBuf {
    root.join("fuzz/corpus").join(target)
}

fn seeds(root: &Path, target: &str) -> PathBuf {
    root.join("fuzz/seeds").join(target)
}

fn regressions(root: &Path, target: &str) -> PathBuf {
    root.join("fuzz/regressions").join(target)
}

fn discovered(root: &Path, target: &str) -> PathBuf {
    root.join("target/fuzz-corpus").join(target)
}

/// Fuzzes one target; `Some(description)` if an input failed.
fn fuzz_target(root: &Path, target: &str, seconds: u32) -> Result<Option<String>, String> {
    let artifacts = root.join("fuzz/artifacts").join(target);
    let work = discovered(root, target);
    for dir in [
        &artifacts,
        &work,
        &corpus(root, target),
        &seeds(root, target),
        &regressions(root, target),
    ] {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    let before = files(&artifacts);
    let log = root.join("target").join(format!("fuzz-{target}.log"));
    let output = cargo_fuzz(root)
        .args(["run", target])
        .arg(&work)
        .arg(corpus(root, target))
        .arg(seeds(root, target))
        .arg(regressions(root, target))
        .arg("--")
        .arg(format!("-max_total_time={seconds}"))
        .arg(format!("-timeout={TIMEOUT_SECONDS}"))
        .arg(format!("-max_len={MAX_LEN}"))
        // Call sequences need long inputs from the start (libFuzzer otherwise grows them slowly).
        .args([
            "-rss_limit_mb=2048",
            "-print_final_stats=1",
            "-len_control=0",
        ])
        .output()
        .map_err(|e| format!("cannot run cargo fuzz: {e}"))?;
    let stderr = String::from_utf8_lossy(&output.stderr);
    std::fs::write(&log, stderr.as_bytes()).map_err(|e| format!("{}: {e}", log.display()))?;
    let stat = |name: &str| {
        stderr
            .lines()
            .find_map(|l| l.strip_prefix(&format!("stat::{name}:")))
            .map_or("?".to_string(), |v| v.trim().to_string())
    };
    println!(
        "fuzz {target}: {seconds} s, {} executions ({}/s), corpus {} inputs; log {}",
        stat("number_of_executed_units"),
        stat("average_exec_per_sec"),
        files(&work).len() + files(&corpus(root, target)).len(),
        log.display()
    );
    if output.status.success() {
        return Ok(None);
    }
    let new: Vec<PathBuf> = files(&artifacts)
        .into_iter()
        .filter(|f| !before.contains(f))
        .collect();
    let tail: Vec<&str> = stderr
        .lines()
        .rev()
        .take(40)
        .collect::<Vec<_>>()
        .into_iter()
        .rev()
        .collect();
    eprintln!("{}", tail.join("\n"));
    let mut description = format!("{target}: exit {}", output.status);
    for artifact in new {
        let kept = regressions(root, target).join(artifact.file_name().unwrap());
        std::fs::copy(&artifact, &kept).map_err(|e| format!("{}: {e}", kept.display()))?;
        let bytes = std::fs::read(&kept).map_err(|e| format!("{}: {e}", kept.display()))?;
        eprintln!(
            "the input ({} bytes), kept as {}:\n{}",
            bytes.len(),
            kept.display(),
            hex(&bytes)
        );
        description += &format!(
            "\n  input {} (replay: cargo +nightly fuzz run {target} {}, or cargo test --test fuzz_corpus)",
            kept.display(),
            kept.display()
        );
    }
    Ok(Some(description))
}

/// Merges the checked-in corpus and what was discovered into a small set covering the same
/// edges (set cover, hit counts ignored: the repository keeps a few hundred small files), and
/// writes it back to `fuzz/corpus/<target>/`.
fn update_corpus(root: &Path, target: &str) -> Result<(), String> {
    let merged = root.join("target/fuzz-merged").join(target);
    let _ = std::fs::remove_dir_all(&merged);
    std::fs::create_dir_all(&merged).map_err(|e| format!("{}: {e}", merged.display()))?;
    let output = cargo_fuzz(root)
        .args(["run", target])
        .arg(&merged)
        .arg(corpus(root, target))
        .arg(discovered(root, target))
        .args([
            "--",
            "-set_cover_merge=1",
            "-use_counters=0",
            &format!("-max_len={MAX_LEN}"),
            &format!("-timeout={TIMEOUT_SECONDS}"),
        ])
        .output()
        .map_err(|e| format!("cannot run cargo fuzz: {e}"))?;
    if !output.status.success() {
        return Err(format!(
            "merging the corpus of {target} failed:\n{}",
            String::from_utf8_lossy(&output.stderr)
        ));
    }
    let kept = corpus(root, target);
    for old in files(&kept) {
        std::fs::remove_file(&old).map_err(|e| format!("{}: {e}", old.display()))?;
    }
    let mut bytes = 0;
    let new = files(&merged);
    for file in &new {
        bytes += std::fs::metadata(file).map(|m| m.len()).unwrap_or(0);
        std::fs::copy(file, kept.join(file.file_name().unwrap()))
            .map_err(|e| format!("{}: {e}", file.display()))?;
    }
    println!(
        "fuzz {target}: corpus minimized to {} inputs, {bytes} bytes, in {}",
        new.len(),
        kept.display()
    );
    Ok(())
}

fn files(dir: &Path) -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(dir)
        .map(|entries| {
            entries
                .filter_map(|e| e.ok())
                .map(|e| e.path())
                .filter(|p| p.is_file())
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    files
}

/// A hex dump, 32 bytes a line, with the printable bytes beside.
fn hex(bytes: &[u8]) -> String {
    bytes
        .chunks(32)
        .map(|line| {
            let hex: Vec<String> = line.iter().map(|b| format!("{b:02x}")).collect();
            let text: String = line
                .iter()
                .map(|&b| {
                    if (0x20..0x7f).contains(&b) {
                        b as char
                    } else {
                        '.'
                    }
                })
                .collect();
            format!("{:<96} {text}", hex.join(" "))
        })
        .collect::<Vec<_>>()
        .join("\n")
}
