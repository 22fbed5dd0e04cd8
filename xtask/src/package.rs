//! `dist/<ModelIdentifier>.fmu`: the model description written from the model's own variable
//! list, the release binary, and the documentation.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use flightfmu::fmi::{Causality, ModelInfo, Start, Variability};

use crate::{cargo, run};

/// One FMU: the cdylib crate that exports it, and its model.
pub struct Fmu {
    package: &'static str,
    pub info: &'static ModelInfo,
    /// HTML with a `<!-- VARIABLES -->` line where the variable table goes.
    documentation: &'static str,
}

pub const FMUS: &[Fmu] = &[
    Fmu {
        package: "f16-fmu",
        info: &flightfmu::models::f16::fmu::INFO,
        documentation: "src/models/f16/documentation.html",
    },
    Fmu {
        package: "ductedfan-fmu",
        info: &flightfmu::models::ductedfan::fmu::INFO,
        documentation: "src/models/ductedfan/documentation.html",
    },
    Fmu {
        package: "fixedwing-guidance-fmu",
        info: &flightfmu::models::fixedwing::guidance_fmu::INFO,
        documentation: "src/models/fixedwing/guidance.html",
    },
    Fmu {
        package: "fixedwing-autopilot-fmu",
        info: &flightfmu::models::fixedwing::autopilot_fmu::INFO,
        documentation: "src/models/fixedwing/autopilot.html",
    },
    Fmu {
        package: "sensors-fmu",
        info: &flightfmu::models::sensors::fmu::INFO,
        documentation: "src/models/sensors/documentation.html",
    },
    Fmu {
        package: "wind-fmu",
        info: &flightfmu::models::wind::fmu::INFO,
        documentation: "src/models/wind/documentation.html",
    },
    Fmu {
        package: "vtol-guidance-fmu",
        info: &flightfmu::models::vtol::guidance_fmu::INFO,
        documentation: "src/models/vtol/guidance.html",
    },
    Fmu {
        package: "vtol-attitude-fmu",
        info: &flightfmu::models::vtol::attitude_fmu::INFO,
        documentation: "src/models/vtol/attitude.html",
    },
];

/// Builds every FMU into `dist/`, then the systems of them (`dist/<System>.ssp`); returns
/// the paths written.
pub fn dist(root: &Path) -> Result<Vec<PathBuf>, String> {
    let mut build = Command::new(cargo());
    build
        .current_dir(root)
        .args(["build", "--release", "--quiet"]);
    for fmu in FMUS {
        build.args(["-p", fmu.package]);
    }
    run(&mut build)?;
    let dist = root.join("dist");
    std::fs::create_dir_all(&dist).map_err(|e| format!("{}: {e}", dist.display()))?;
    let mut built = FMUS
        .iter()
        .map(|fmu| package(root, fmu, &dist))
        .collect::<Result<Vec<_>, _>>()?;
    built.extend(crate::ssp::dist(&dist)?);
    Ok(built)
}

fn package(root: &Path, fmu: &Fmu, dist: &Path) -> Result<PathBuf, String> {
    let id = fmu.info.identifier;
    let library = root.join("target/release").join(format!("lib{id}.so"));
    let binary = std::fs::read(&library).map_err(|e| format!("{}: {e}", library.display()))?;
    let template = std::fs::read_to_string(root.join(fmu.documentation))
        .map_err(|e| format!("{}: {e}", fmu.documentation))?;
    let documentation = crate::documentation::page(id, &template, &variables_table(fmu.info));
    let path = dist.join(format!("{id}.fmu"));
    let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    let description = fmu.info.model_description_xml();
    let entries: [(String, &[u8]); 3] = [
        ("modelDescription.xml".into(), description.as_bytes()),
        (format!("binaries/linux64/{id}.so"), &binary),
        ("documentation/index.html".into(), documentation.as_bytes()),
    ];
    for (name, bytes) in entries {
        zip.start_file(name.as_str(), options)
            .map_err(|e| e.to_string())?;
        zip.write_all(bytes).map_err(|e| e.to_string())?;
    }
    zip.finish().map_err(|e| e.to_string())?;
    Ok(path)
}

/// The variable table of the documentation, from the same list as the model description.
fn variables_table(info: &ModelInfo) -> String {
    let mut rows = String::from(
        "<table>\n<tr><th>name</th><th>causality</th><th>variability</th><th>type</th><th>unit</th><th>start</th><th>valid range</th><th>description</th></tr>\n",
    );
    for v in info.variables {
        let start = match v.start {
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
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculated parameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        };
        let variability = match v.variability {
            Variability::Constant => "constant",
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Discrete => "discrete",
            Variability::Continuous => "continuous",
        };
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
