//! `dist/<ModelIdentifier>.fmu`: the model description written from the model's own variable
//! list, a binary for every platform, and the documentation; `dist/fmi3/<ModelIdentifier>.fmu`
//! the same model as an FMI 3.0 FMU (its library from `fmus3/`, [`fmi3_package`]).
//!
//! The platforms (`flightfmu::fmi::PLATFORMS`): `linux64` (the host's own build), `win64`
//! (x86_64-pc-windows-gnu, MinGW-w64, its GNU runtime linked in), `aarch64-linux` (FMI 3.0's
//! name; FMI 2.0 names no ARM Linux) and `darwin64` (one universal binary of x86_64 and arm64:
//! `macos.rs`; in the FMI 2.0 archive in `aarch64-darwin` too, in the FMI 3.0 one each slice
//! alone in `x86_64-darwin` and `aarch64-darwin`). `toolchain.rs` checks that each one's tools
//! are there first.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use flightfmu::fmi::{fmi2, fmi3, Causality, ModelInfo, Platform, Start, PLATFORMS};

use crate::{cargo, run, toolchain};

pub use flightfmu::models::{Fmu, FMUS};

/// Which platforms' binaries go into the archives.
#[derive(Clone, Copy, PartialEq)]
pub enum Platforms {
    /// Every platform of `PLATFORMS`: `cargo xtask dist` and `test`.
    All,
    /// The host's only: `cargo xtask demo`, to stay quick.
    Host,
}

/// Builds every FMU for every platform into `dist/`, then the systems of them
/// (`dist/<System>.ssp`); returns the paths written.
pub fn dist(root: &Path) -> Result<Vec<PathBuf>, String> {
    dist_for(root, Platforms::All)
}

/// [`dist`] with the binaries of the given platforms.
pub fn dist_for(root: &Path, which: Platforms) -> Result<Vec<PathBuf>, String> {
    dist_into(root, which, &root.join("dist"))
}

/// [`dist_for`] into the folder `dist` (inside the repository: its archives' time is the
/// commit's).
pub fn dist_into(root: &Path, which: Platforms, dist: &Path) -> Result<Vec<PathBuf>, String> {
    let host = host()?;
    let platforms: Vec<&Platform> = match which {
        Platforms::All => PLATFORMS.iter().collect(),
        Platforms::Host => vec![host],
    };
    toolchain::check_builds(root, &platforms, host)?;
    for platform in &platforms {
        build(root, platform, host)?;
        install_engine(root, platform, host)?;
    }
    std::fs::create_dir_all(dist).map_err(|e| format!("{}: {e}", dist.display()))?;
    let mut built = FMUS
        .iter()
        .map(|fmu| package(root, fmu, &platforms, host, dist))
        .collect::<Result<Vec<_>, _>>()?;
    built.extend(crate::ssp::dist(dist, fmi2::model_description)?);
    let dist3 = dist.join("fmi3");
    std::fs::create_dir_all(&dist3).map_err(|e| format!("{}: {e}", dist3.display()))?;
    for fmu in FMUS {
        built.push(package_fmi3(root, fmu, &platforms, host, &dist3)?);
    }
    built.extend(crate::ssp::dist(&dist3, fmi3::model_description)?);
    Ok(built)
}

/// The platform the xtask runs on. Its FMUs are built without `--target`, so that
/// `cargo test --release` shares the build.
pub fn host() -> Result<&'static Platform, String> {
    Platform::running().ok_or_else(|| {
        let folders: Vec<&str> = PLATFORMS.iter().map(|p| p.folder).collect();
        format!(
            "the FMUs are built on {}, not on {} {}",
            folders.join(", "),
            std::env::consts::OS,
            std::env::consts::ARCH
        )
    })
}

/// The runner's native engine (`engine/`): its package and its library's name.
const ENGINE: (&str, &str) = ("flightfmu-engine", "flightfmu_engine");

/// Builds every FMU's library and the runner's native engine for `platform` (release).
fn build(root: &Path, platform: &Platform, host: &Platform) -> Result<(), String> {
    println!(
        "building the FMUs and the runner's engine for {}",
        platform.folder
    );
    let fmi3_packages: Vec<String> = FMUS.iter().map(fmi3_package).collect();
    let mut packages: Vec<&str> = FMUS.iter().map(|fmu| fmu.package).collect();
    packages.extend(fmi3_packages.iter().map(String::as_str));
    packages.push(ENGINE.0);
    if platform.folder == "darwin64" && !std::ptr::eq(platform, host) {
        let fmi3_libraries: Vec<String> = FMUS.iter().map(fmi3_library).collect();
        let mut identifiers: Vec<&str> = FMUS.iter().map(|fmu| fmu.info.identifier).collect();
        identifiers.extend(fmi3_libraries.iter().map(String::as_str));
        identifiers.push(ENGINE.1);
        return crate::macos::build(root, platform, &packages, &identifiers);
    }
    let mut build = Command::new(cargo());
    build
        .current_dir(root)
        .args(["build", "--release", "--quiet"]);
    if !std::ptr::eq(platform, host) {
        build.args(["--target", platform.targets[0]]);
    }
    for package in packages {
        build.args(["-p", package]);
    }
    run(&mut build)
}

/// Copies the engine's library for `platform` to where the Python runner looks for it:
/// `python/flightfmu/runner/native/<platform>/` (`runner/native.py`; not in git).
fn install_engine(root: &Path, platform: &Platform, host: &Platform) -> Result<(), String> {
    let built = built_library(root, platform, host, ENGINE.1);
    let folder = root
        .join("python/flightfmu/runner/native")
        .join(platform.folder);
    std::fs::create_dir_all(&folder).map_err(|e| format!("{}: {e}", folder.display()))?;
    let name = built
        .file_name()
        .ok_or("the engine's library has no name")?;
    std::fs::copy(&built, folder.join(name)).map_err(|e| format!("{}: {e}", built.display()))?;
    Ok(())
}

/// Where the library of `identifier` for `platform` is after [`build`].
fn built_library(root: &Path, platform: &Platform, host: &Platform, identifier: &str) -> PathBuf {
    let folder = if std::ptr::eq(platform, host) {
        root.join("target").join("release")
    } else if platform.folder == "darwin64" {
        crate::macos::output(root)
    } else {
        root.join("target")
            .join(platform.targets[0])
            .join("release")
    };
    let prefix = if platform.extension == "dll" {
        ""
    } else {
        "lib"
    };
    folder.join(format!("{prefix}{identifier}.{}", platform.extension))
}

/// The Cargo package of an FMU's FMI 3.0 library (`fmus3/<dir>/Cargo.toml`): the FMI 2.0
/// one's name with a 3.
pub fn fmi3_package(fmu: &Fmu) -> String {
    format!("{}3", fmu.package)
}

/// The name of an FMU's FMI 3.0 library as Cargo builds it (`<Id>_fmi3`, beside the FMI 2.0
/// one's `<Id>`); the archive names it `<Id>`.
pub fn fmi3_library(fmu: &Fmu) -> String {
    format!("{}_fmi3", fmu.info.identifier)
}

/// FMI 3.0's folders of `platform` in an archive, each with its library as built: one per
/// target (FMI 3.0 has no universal macOS folder: each gets its own architecture's slice),
/// the host's own only where the host's build has only its own.
fn fmi3_binaries(
    root: &Path,
    platform: &Platform,
    host: &Platform,
    library: &str,
) -> Vec<(&'static str, PathBuf)> {
    if std::ptr::eq(platform, host) {
        let arch = std::env::consts::ARCH;
        let folder = (platform.fmi3_folders.iter())
            .find(|f| f.starts_with(arch))
            .unwrap_or(&platform.fmi3_folders[0]);
        return vec![(folder, built_library(root, platform, host, library))];
    }
    if platform.folder != "darwin64" {
        return vec![(
            platform.fmi3_folders[0],
            built_library(root, platform, host, library),
        )];
    }
    (platform.fmi3_folders.iter().zip(platform.targets))
        .map(|(folder, target)| {
            let path = root.join("target").join(target).join("release");
            (
                *folder,
                path.join(format!("lib{library}.{}", platform.extension)),
            )
        })
        .collect()
}

/// Writes one archive: its entries, in order.
fn write_archive(root: &Path, path: &Path, entries: Vec<(String, Vec<u8>)>) -> Result<(), String> {
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = crate::release::zip_options(root);
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options)
            .map_err(|e| e.to_string())?;
        zip.write_all(&bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(())
}

fn read(path: &Path) -> Result<Vec<u8>, String> {
    std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))
}

/// `dist/fmi3/<Id>.fmu`: the FMI 3.0 description, the FMI 3.0 library of every platform in
/// FMI 3.0's folders, the same documentation as the FMI 2.0 archive's.
fn package_fmi3(
    root: &Path,
    fmu: &Fmu,
    platforms: &[&Platform],
    host: &Platform,
    dist: &Path,
) -> Result<PathBuf, String> {
    let id = fmu.info.identifier;
    let mut entries: Vec<(String, Vec<u8>)> = vec![(
        "modelDescription.xml".into(),
        fmi3::model_description(fmu.info).into_bytes(),
    )];
    for platform in platforms {
        for (folder, library) in fmi3_binaries(root, platform, host, &fmi3_library(fmu)) {
            let name = format!("binaries/{folder}/{id}.{}", platform.extension);
            entries.push((name, read(&library)?));
        }
    }
    entries.push(("documentation/index.html".into(), documentation(root, fmu)?));
    let path = dist.join(format!("{id}.fmu"));
    write_archive(root, &path, entries)?;
    Ok(path)
}

/// The documentation page of an FMU, with the table of its variables.
fn documentation(root: &Path, fmu: &Fmu) -> Result<Vec<u8>, String> {
    let template = std::fs::read_to_string(root.join(fmu.documentation))
        .map_err(|e| format!("{}: {e}", fmu.documentation))?;
    let id = fmu.info.identifier;
    let page = crate::documentation::page(id, &template, &variables_table(fmu.info));
    Ok(page.into_bytes())
}

fn package(
    root: &Path,
    fmu: &Fmu,
    platforms: &[&Platform],
    host: &Platform,
    dist: &Path,
) -> Result<PathBuf, String> {
    let id = fmu.info.identifier;
    let mut entries: Vec<(String, Vec<u8>)> = vec![(
        "modelDescription.xml".into(),
        fmi2::model_description(fmu.info).into_bytes(),
    )];
    for platform in platforms {
        let library = read(&built_library(root, platform, host, id))?;
        for name in platform.fmi2_libraries(id) {
            entries.push((name, library.clone()));
        }
    }
    entries.push(("documentation/index.html".into(), documentation(root, fmu)?));
    let path = dist.join(format!("{id}.fmu"));
    write_archive(root, &path, entries)?;
    Ok(path)
}

/// The variable table of the documentation, from the same list as the model description.
fn variables_table(info: &ModelInfo) -> String {
    let mut rows = String::from(
        "<table>\n<tr><th>name</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>start</th><th>valid range</th><th>description</th></tr>\n",
    );
    for v in info.variables {
        let start = match v.start_value() {
            _ if !v.has_start() => String::new(),
            Start::Real(r) => format!("{r:.6}")
                .trim_end_matches('0')
                .trim_end_matches('.')
                .to_string(),
            Start::Integer(i) => i.to_string(),
            Start::Boolean(b) => b.to_string(),
            Start::String(s) => format!("\"{s}\""),
        };
        let range = if v.min.is_finite() || v.max.is_finite() {
            v.range_text()
        } else {
            String::new()
        };
        let causality = match v.causality {
            Causality::CalculatedParameter => "calculated parameter",
            other => other.name(),
        };
        let variability = v.variability.name();
        rows += &format!(
            "<tr><td><code>{}</code></td><td>{causality}</td><td>{variability}</td><td>{}</td><td>{}</td><td>{start}</td><td>{range}</td><td>{}</td></tr>\n",
            v.name,
            v.start.type_name(),
            v.unit,
            v.description.replace('<', "&lt;")
        );
    }
    rows + "</table>"
}
