//! The FMU tests (every `tests/*_fmu.rs`: the built archives through the C API) against the
//! other platforms' binaries: win64 under Wine, aarch64-linux under qemu-user. The test
//! binaries are built for that platform too, so each loads its own platform's library from
//! the archives. macOS binaries cannot run here: tests/binaries.rs checks their exports.

use std::path::Path;
use std::process::{Command, Stdio};
use std::time::Instant;

use flightfmu::fmi::{Platform, PLATFORMS};

use crate::{cargo, run, toolchain};

/// The platforms whose binaries run here, with what runs them.
const RUNNABLE: &[&str] = &["win64", "aarch64-linux"];

pub fn test(root: &Path) -> Result<(), String> {
    let platforms: Vec<&Platform> = PLATFORMS
        .iter()
        .filter(|p| RUNNABLE.contains(&p.folder))
        .collect();
    toolchain::check_runs(&platforms)?;
    let tests = fmu_tests(root)?;
    for platform in platforms {
        let target = platform.targets[0];
        let mut command = Command::new(cargo());
        // Debug test binaries: they only drive the release libraries from the archives.
        command
            .current_dir(root)
            .stdin(Stdio::null())
            .args(["test", "--quiet", "--target", target]);
        for test in &tests {
            command.args(["--test", test]);
        }
        if platform.folder == "win64" {
            wine_prefix(root, &mut command)?;
        }
        println!(
            "running {} against the {} binaries ({target}, under {})",
            tests.join(", "),
            platform.folder,
            if platform.folder == "win64" {
                "Wine"
            } else {
                "qemu-user"
            }
        );
        let result = run(&mut command);
        if platform.folder == "win64" {
            // End our Wine server (this prefix's only).
            let mut kill = Command::new("wineserver");
            wine_prefix_env(root, &mut kill);
            let _ = kill.arg("-k").stdin(Stdio::null()).status();
        }
        result?;
    }
    Ok(())
}

/// The names of `tests/*_fmu.rs`.
fn fmu_tests(root: &Path) -> Result<Vec<String>, String> {
    let dir = root.join("tests");
    let mut tests: Vec<String> = std::fs::read_dir(&dir)
        .map_err(|e| format!("{}: {e}", dir.display()))?
        .filter_map(|entry| entry.ok()?.file_name().into_string().ok())
        .filter_map(|name| name.strip_suffix(".rs").map(str::to_string))
        .filter(|name| name.ends_with("_fmu"))
        .collect();
    tests.sort();
    Ok(tests)
}

/// A Wine prefix of our own under `target/`, made once (and timed), headless: no debug
/// output, no installers of Mono or Gecko, nothing read from stdin.
fn wine_prefix(root: &Path, command: &mut Command) -> Result<(), String> {
    wine_prefix_env(root, command);
    let prefix = root.join("target").join("wine");
    if !prefix.join("system.reg").exists() {
        let start = Instant::now();
        let mut boot = Command::new("wine");
        wine_prefix_env(root, &mut boot);
        run(boot
            .args(["wineboot", "--init"])
            .stdin(Stdio::null())
            .stdout(Stdio::null())
            .stderr(Stdio::null()))?;
        let mut wait = Command::new("wineserver");
        wine_prefix_env(root, &mut wait);
        let _ = wait.arg("-w").stdin(Stdio::null()).status();
        println!(
            "made the Wine prefix {} in {:.1} s",
            prefix.display(),
            start.elapsed().as_secs_f64()
        );
    }
    process_prng(&prefix)?;
    // One server for the whole run: started on demand, Wine's server lingers 3 s after its
    // last program, and a test program that connects as it quits loses its connection.
    let mut server = Command::new("wineserver");
    wine_prefix_env(root, &mut server);
    let _ = server.arg("--persistent").stdin(Stdio::null()).status();
    Ok(())
}

/// Rust's standard library on Windows draws its random numbers (the test binaries' hash maps;
/// the FMUs use none) from `ProcessPrng` in bcryptprimitives.dll, which Wine 8.0 (Debian 12)
/// lacks. Where the prefix has none, this one answers from Wine's `BCryptGenRandom`.
const PROCESS_PRNG: &str = r#"#include <windows.h>
#include <bcrypt.h>
BOOL WINAPI ProcessPrng(PBYTE data, SIZE_T length) {
    return BCryptGenRandom(NULL, data, (ULONG)length, BCRYPT_USE_SYSTEM_PREFERRED_RNG) == 0;
}
"#;

fn process_prng(prefix: &Path) -> Result<(), String> {
    let dll = prefix.join("drive_c/windows/system32/bcryptprimitives.dll");
    if dll.exists() {
        return Ok(());
    }
    let source = prefix.join("bcryptprimitives.c");
    std::fs::write(&source, PROCESS_PRNG).map_err(|e| format!("{}: {e}", source.display()))?;
    run(Command::new("x86_64-w64-mingw32-gcc")
        .args(["-shared", "-O2", "-o"])
        .arg(&dll)
        .arg(&source)
        .arg("-lbcrypt"))
}

fn wine_prefix_env(root: &Path, command: &mut Command) {
    command
        .env("WINEPREFIX", root.join("target").join("wine"))
        .env("WINEARCH", "win64")
        .env("WINEDEBUG", "-all")
        .env("WINEDLLOVERRIDES", "mscoree,mshtml=");
}
