//! What is checked in beside the code so that every change to an interface or a behaviour shows
//! in review: `modelDescription/<id>.xml`, each FMU's model description exactly as the build
//! writes it into `dist/<id>.fmu`, and `modelDescription/<id>_ref.csv`, a short reference run
//! of each FMU alone (`python/flightfmu/reference.py`). `tests/checked_in_descriptions.rs` and
//! `python/tests/test_reference_results.py` fail when they differ from the build.

use std::io::Read;
use std::path::Path;
use std::process::Command;

use crate::package::{self, FMUS};
use crate::{python, run};

pub const FOLDER: &str = "modelDescription";

/// `cargo xtask descriptions`: builds `dist/` and copies each archive's `modelDescription.xml`
/// to `modelDescription/<id>.xml`.
pub fn descriptions(root: &Path) -> Result<(), String> {
    package::dist(root)?;
    let folder = root.join(FOLDER);
    std::fs::create_dir_all(&folder).map_err(|e| format!("{}: {e}", folder.display()))?;
    // FMI 2.0's in modelDescription/, FMI 3.0's in modelDescription/fmi3/.
    for (dist, folder) in [("dist", folder.clone()), ("dist/fmi3", folder.join("fmi3"))] {
        std::fs::create_dir_all(&folder).map_err(|e| format!("{}: {e}", folder.display()))?;
        for fmu in FMUS {
            let id = fmu.info.identifier;
            let xml = archived_description(&root.join(dist).join(format!("{id}.fmu")))?;
            let path = folder.join(format!("{id}.xml"));
            std::fs::write(&path, xml).map_err(|e| format!("{}: {e}", path.display()))?;
            println!("wrote {}", path.display());
        }
    }
    Ok(())
}

/// `cargo xtask references`: builds `dist/` and reruns every FMU's reference scenario with
/// fmpy, writing `modelDescription/<id>_ref.csv`.
pub fn results(root: &Path) -> Result<(), String> {
    let python = python::environment(root)?;
    package::dist(root)?;
    run(Command::new(&python)
        .current_dir(root)
        .env("PYTHONPATH", root.join("python"))
        .args(["-m", "flightfmu.reference", "--dist", "dist"])
        .args(["--out", FOLDER]))
}

fn archived_description(fmu: &Path) -> Result<String, String> {
    let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut archive = zip::ZipArchive::new(file).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut entry = archive
        .by_name("modelDescription.xml")
        .map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut xml = String::new();
    entry
        .read_to_string(&mut xml)
        .map_err(|e| format!("{}: {e}", fmu.display()))?;
    Ok(xml)
}
