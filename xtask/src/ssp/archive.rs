//! The `.ssp` archive: the SSD and a copy of every FMU the system uses (`resources/<Id>.fmu`),
//! and for a component with files of its own a copy of its own with them in the FMU's
//! `resources/` folder (`resources/<Component>/<Id>.fmu`).

use std::collections::BTreeMap;
use std::io::{Read, Write};
use std::path::{Path, PathBuf};

use flightfmu::fmi::ModelInfo;

use super::check::Checked;

/// The model description inside a built FMU, to make sure the archive holds the FMU the
/// system was checked against.
fn description_in(fmu: &Path) -> Result<String, String> {
    let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut entry = zip
        .by_name("modelDescription.xml")
        .map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut xml = String::new();
    entry
        .read_to_string(&mut xml)
        .map_err(|e| format!("{}: {e}", fmu.display()))?;
    Ok(xml)
}

pub(super) fn write_ssp(
    system: &Checked,
    dist: &Path,
    description: fn(&ModelInfo) -> String,
) -> Result<PathBuf, String> {
    let path = dist.join(format!("{}.ssp", system.system.name));
    let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let mut entries: Vec<(String, Vec<u8>)> =
        vec![("SystemStructure.ssd".into(), system.ssd().into_bytes())];
    // One copy of each FMU for the components without files of their own, one copy each for
    // the others, with their files in its resources/.
    let mut shared: BTreeMap<String, &ModelInfo> = BTreeMap::new();
    for (c, info) in system.system.components.iter().zip(&system.models) {
        let fmu = built_fmu(dist, info, description)?;
        let files: Vec<(&str, &str)> = (system.system.files.iter())
            .filter(|f| f.component == c.name)
            .map(|f| (f.name.as_str(), f.text.as_str()))
            .collect();
        if files.is_empty() {
            shared.insert(system.system.source(c), info);
        } else {
            entries.push((system.system.source(c), with_resources(&fmu, &files)?));
        }
    }
    for (source, info) in shared {
        let fmu = built_fmu(dist, info, description)?;
        entries.push((
            source,
            std::fs::read(&fmu).map_err(|e| format!("{}: {e}", fmu.display()))?,
        ));
    }
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options(dist))
            .map_err(|e| e.to_string())?;
        zip.write_all(&bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(path)
}

/// The entries' options of every archive (`release::zip_options`), from `dist/`'s repository.
fn options(dist: &Path) -> zip::write::SimpleFileOptions {
    crate::release::zip_options(dist.parent().unwrap_or(dist))
}

/// `dist/<Id>.fmu`, made sure to be the FMU of this build.
fn built_fmu(
    dist: &Path,
    info: &ModelInfo,
    description: fn(&ModelInfo) -> String,
) -> Result<PathBuf, String> {
    let fmu = dist.join(format!("{}.fmu", info.identifier));
    if description_in(&fmu)? != description(info) {
        return Err(format!(
            "{}: its modelDescription.xml is not the one of this build; rebuild with `cargo xtask dist`",
            fmu.display()
        ));
    }
    Ok(fmu)
}

/// A copy of the FMU `fmu` with `files` (name, text) in its `resources/`, over any of the
/// same name.
fn with_resources(fmu: &Path, files: &[(&str, &str)]) -> Result<Vec<u8>, String> {
    let at = |e: zip::result::ZipError| format!("{}: {e}", fmu.display());
    let mut original = zip::ZipArchive::new(
        std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?,
    )
    .map_err(at)?;
    let mut copy = zip::ZipWriter::new(std::io::Cursor::new(Vec::new()));
    let replaced: Vec<String> = files
        .iter()
        .map(|(name, _)| format!("resources/{name}"))
        .collect();
    for i in 0..original.len() {
        let entry = original.by_index_raw(i).map_err(at)?;
        let name = entry.name().map_err(at)?.to_string();
        if !replaced.contains(&name) {
            copy.raw_copy_file(entry).map_err(at)?;
        }
    }
    for (name, (_, text)) in replaced.iter().zip(files) {
        copy.start_file(name.as_str(), options(fmu.parent().unwrap_or(fmu)))
            .map_err(at)?;
        copy.write_all(text.as_bytes()).map_err(|e| e.to_string())?;
    }
    Ok(copy.finish().map_err(at)?.into_inner())
}
