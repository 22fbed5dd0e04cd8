//! The `.ssp` archive: the SSD and a copy of every FMU the system uses.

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

pub(super) fn write_ssp(system: &Checked, dist: &Path) -> Result<PathBuf, String> {
    let path = dist.join(format!("{}.ssp", system.system.name));
    let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let mut entries: Vec<(String, Vec<u8>)> =
        vec![("SystemStructure.ssd".into(), system.ssd().into_bytes())];
    let used: BTreeMap<&str, &ModelInfo> = system
        .models
        .iter()
        .map(|info| (info.identifier, *info))
        .collect();
    for (id, info) in used {
        let fmu = dist.join(format!("{id}.fmu"));
        if description_in(&fmu)? != info.model_description_xml() {
            return Err(format!(
                "{}: its modelDescription.xml is not the one of this build; rebuild with `cargo xtask dist`",
                fmu.display()
            ));
        }
        let bytes = std::fs::read(&fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        entries.push((format!("resources/{id}.fmu"), bytes));
    }
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options)
            .map_err(|e| e.to_string())?;
        zip.write_all(&bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(path)
}
