//! The release: `cargo xtask wheel` (the Python package with every FMU and system of `dist/`,
//! `packaging/wheel.py`) and `cargo xtask release` (`dist/release/flightfmu-<version>/`: the
//! FMUs, the systems, the wheel, the licences, the third-party notice from Cargo's metadata
//! (`packaging/notices.py`) and `SHA256SUMS`), both reproducible: every archive entry stamped
//! with the commit's time (or `SOURCE_DATE_EPOCH`), in a fixed order, with no path of the
//! build machine in the binaries ([`remap_flags`]); `cargo xtask reproduce` proves it by
//! building twice, in two clones of the commit at two paths, and comparing the bytes.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::{cargo, package, run};

/// The workspace's version: the one of every description, SSD, the wheel and
/// `flightfmu --version`.
pub const VERSION: &str = env!("CARGO_PKG_VERSION");

/// The time every archive entry is stamped with: `SOURCE_DATE_EPOCH`, else the commit's time,
/// else 1980-01-01 (the first a zip can hold).
pub fn epoch(root: &Path) -> i64 {
    if let Some(e) = std::env::var("SOURCE_DATE_EPOCH")
        .ok()
        .and_then(|v| v.trim().parse().ok())
    {
        return e;
    }
    Command::new("git")
        .current_dir(root)
        .args(["log", "-1", "--format=%ct"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| String::from_utf8_lossy(&o.stdout).trim().parse().ok())
        .unwrap_or(315_532_800)
}

/// The zip time of [`epoch`] (UTC; a zip holds 1980-2107 at two seconds' resolution).
pub fn zip_time(root: &Path) -> zip::DateTime {
    let seconds = epoch(root).clamp(315_532_800, 4_354_819_198);
    let (days, of_day) = (seconds.div_euclid(86_400), seconds.rem_euclid(86_400));
    // days since 1970-01-01 to the civil date (H. Hinnant's algorithm)
    let z = days + 719_468;
    let era = z.div_euclid(146_097);
    let doe = z - era * 146_097;
    let yoe = (doe - doe / 1460 + doe / 36_524 - doe / 146_096) / 365;
    let doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    let mp = (5 * doy + 2) / 153;
    let day = doy - (153 * mp + 2) / 5 + 1;
    let month = if mp < 10 { mp + 3 } else { mp - 9 };
    let year = yoe + era * 400 + i64::from(month <= 2);
    zip::DateTime::from_date_and_time(
        year as u16,
        month as u8,
        day as u8,
        (of_day / 3600) as u8,
        (of_day % 3600 / 60) as u8,
        (of_day % 60) as u8,
    )
    .unwrap_or_default()
}

/// The archive entries' options: deflated, stamped with [`zip_time`], read-only for all.
pub fn zip_options(root: &Path) -> zip::write::SimpleFileOptions {
    zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .last_modified_time(zip_time(root))
        .unix_permissions(0o644)
}

/// The compiler flags that keep the build machine's paths out of the binaries (the registry's
/// sources under CARGO_HOME, the checkout), set for every build the xtask starts.
pub fn remap_flags(root: &Path) -> String {
    let home = std::env::var("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|_| std::env::var("HOME").map(|h| Path::new(&h).join(".cargo")))
        .unwrap_or_else(|_| PathBuf::from("/nonexistent"));
    format!(
        "--remap-path-prefix={}=/cargo --remap-path-prefix={}=/flightfmu",
        home.display(),
        root.display()
    )
}

/// The interpreter of the packaging scripts: they need Python's standard library only.
fn system_python() -> String {
    std::env::var("PYTHON").unwrap_or_else(|_| "python3".into())
}

/// `dist/flightfmu-<version>-py3-none-any.whl` from `dist/` as it is.
pub fn wheel_of_dist(root: &Path) -> Result<PathBuf, String> {
    wheel_into(root, &root.join("dist"))
}

/// The wheel of the FMUs and systems in `dist`, written into `dist`.
fn wheel_into(root: &Path, dist: &Path) -> Result<PathBuf, String> {
    run(Command::new(system_python())
        .arg(root.join("packaging").join("wheel.py"))
        .arg("--root")
        .arg(root)
        .args(["--version", VERSION, "--epoch", &epoch(root).to_string()])
        .arg("--dist")
        .arg(dist)
        .arg("--out")
        .arg(dist))?;
    Ok(dist.join(format!("flightfmu-{VERSION}-py3-none-any.whl")))
}

/// `cargo xtask wheel`: every platform's FMUs and systems, then the wheel.
pub fn wheel(root: &Path) -> Result<(), String> {
    package::dist(root)?;
    wheel_of_dist(root).map(|_| ())
}

/// `cargo xtask release`: `dist/release/flightfmu-<version>/`.
pub fn release(root: &Path) -> Result<(), String> {
    let built = package::dist(root)?;
    let wheel = wheel_of_dist(root)?;
    let folder = root
        .join("dist")
        .join("release")
        .join(format!("flightfmu-{VERSION}"));
    if folder.exists() {
        std::fs::remove_dir_all(&folder).map_err(|e| format!("{}: {e}", folder.display()))?;
    }
    let mut files: Vec<PathBuf> = built;
    files.push(wheel);
    for name in ["LICENSE-MIT", "LICENSE-APACHE", "CHANGELOG.md"] {
        files.push(root.join(name));
    }
    for file in &files {
        // what is in dist/ keeps its place there (fmi3/...); the rest goes to the top
        let inside = file
            .strip_prefix(root.join("dist"))
            .map(Path::to_path_buf)
            .unwrap_or_else(|_| PathBuf::from(file.file_name().unwrap_or_default()));
        let target = folder.join(inside);
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent).map_err(|e| format!("{}: {e}", parent.display()))?;
        }
        std::fs::copy(file, &target).map_err(|e| format!("{}: {e}", file.display()))?;
    }
    run(Command::new(system_python())
        .arg(root.join("packaging").join("notices.py"))
        .arg("--root")
        .arg(root)
        .args(["--version", VERSION])
        .arg("--out")
        .arg(folder.join("THIRD-PARTY-NOTICES.txt")))?;
    run(Command::new(system_python())
        .arg(root.join("packaging").join("checksums.py"))
        .arg(&folder))?;
    println!("{}", folder.display());
    Ok(())
}

/// `cargo xtask reproduce`: the host's archives and the wheel of the checked-out commit built
/// twice, here (`target/reproduce/here/`) and in a fresh clone at another path with a target
/// folder of its own (`target/reproduce/clone/`), compared byte for byte. Fails naming every
/// file that differs.
pub fn reproduce(root: &Path) -> Result<(), String> {
    let base = root.join("target").join("reproduce");
    let here = base.join("here");
    let clone = base.join("clone");
    for folder in [&here, &clone] {
        if folder.exists() {
            std::fs::remove_dir_all(folder).map_err(|e| format!("{}: {e}", folder.display()))?;
        }
    }
    std::fs::create_dir_all(&base).map_err(|e| format!("{}: {e}", base.display()))?;
    run(Command::new("git")
        .args(["clone", "--quiet", "--no-hardlinks"])
        .arg(root)
        .arg(&clone))?;
    let clone_dist = clone.join("reproduced");
    println!("building the host's archives in {}", clone.display());
    run(Command::new(cargo())
        .current_dir(&clone)
        .env_remove("CARGO_BUILD_RUSTFLAGS")
        .env_remove("CARGO_TARGET_DIR")
        .args([
            "run",
            "--quiet",
            "--package",
            "xtask",
            "--",
            "dist",
            "--host",
            "--out",
        ])
        .arg(&clone_dist))?;
    wheel_into(&clone, &clone_dist)?;
    println!("building the host's archives in {}", here.display());
    package::dist_into(root, package::Platforms::Host, &here)?;
    wheel_into(root, &here)?;
    // The files of the build, and those of its fmi3/ folder as fmi3/<name>.
    let files_in = |folder: &Path, prefix: &str| -> Result<Vec<String>, String> {
        Ok(std::fs::read_dir(folder)
            .map_err(|e| format!("{}: {e}", folder.display()))?
            .filter_map(|e| e.ok())
            .filter(|e| e.path().is_file())
            .filter_map(|e| Some(format!("{prefix}{}", e.file_name().into_string().ok()?)))
            .collect())
    };
    let mut names = files_in(&here, "")?;
    names.extend(files_in(&here.join("fmi3"), "fmi3/")?);
    names.sort();
    let mut differ = Vec::new();
    for name in &names {
        let a = std::fs::read(here.join(name)).map_err(|e| format!("{name}: {e}"))?;
        match std::fs::read(clone_dist.join(name)) {
            Ok(b) if a == b => println!("identical  {name}  ({} bytes)", a.len()),
            Ok(_) => differ.push(format!("{name} differs")),
            Err(_) => differ.push(format!("{name} is missing from the clone's build")),
        }
    }
    if names.is_empty() || !differ.is_empty() {
        return Err(format!("not reproducible: {}", differ.join("; ")));
    }
    println!(
        "{} archives identical, built at {} and at {}",
        names.len(),
        root.display(),
        clone.display()
    );
    Ok(())
}

/// The wheel of `dist/` installed and tried as a user would (`packaging/check_wheel.py`): in
/// a fresh virtual environment outside the repository, with no cargo or rustc on PATH; its
/// `flightfmu run F16PaperPath` compared with the repository runner's result to the byte.
pub fn check_wheel(root: &Path, repository_python: &Path) -> Result<(), String> {
    let wheel = wheel_of_dist(root)?;
    let work = std::env::temp_dir().join("flightfmu-wheel-check");
    if work.exists() {
        std::fs::remove_dir_all(&work).map_err(|e| format!("{}: {e}", work.display()))?;
    }
    std::fs::create_dir_all(&work).map_err(|e| format!("{}: {e}", work.display()))?;
    let reference = work.join("reference.csv");
    run(Command::new(repository_python)
        .current_dir(root)
        .env("PYTHONPATH", root.join("python"))
        .args([
            "-m",
            "flightfmu.runner",
            "dist/F16PaperPath.ssp",
            "--quiet",
            "--out",
        ])
        .arg(&reference))?;
    let venv = work.join("venv");
    run(Command::new(system_python())
        .args(["-m", "venv"])
        .arg(&venv))?;
    let bin = venv.join("bin");
    // PATH with the environment and the system's folders only: no cargo, no rustc.
    let path = format!("{}:/usr/local/bin:/usr/bin:/bin", bin.display());
    println!("installing {} into {}", wheel.display(), venv.display());
    run(Command::new(bin.join("python"))
        .env("PATH", &path)
        .args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
        ])
        .arg(&wheel))?;
    run(Command::new(bin.join("python"))
        .current_dir(&work)
        .env("PATH", &path)
        .env_remove("PYTHONPATH")
        .env_remove("CARGO")
        .env_remove("RUSTUP_TOOLCHAIN")
        .arg(root.join("packaging").join("check_wheel.py"))
        .args(["--version", VERSION, "--reference"])
        .arg(&reference)
        .arg("--work")
        .arg(work.join("run")))
}
