//! The Python side: a virtual environment in `.venv` with fmpy and what the demo and tests
//! use, created when missing.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::run;

/// Pinned so that a fresh machine gets what the tests were run with.
const REQUIREMENTS: &str = "python/requirements.txt";

/// The environment's interpreter, after making sure the requirements are installed.
pub fn environment(root: &Path) -> Result<PathBuf, String> {
    let venv = root.join(".venv");
    let python = venv.join("bin").join("python");
    let stamp = venv.join(".requirements-installed");
    let requirements = std::fs::read_to_string(root.join(REQUIREMENTS))
        .map_err(|e| format!("{REQUIREMENTS}: {e}"))?;
    if python.exists()
        && std::fs::read_to_string(&stamp).ok().as_deref() == Some(requirements.as_str())
    {
        return Ok(python);
    }
    if !python.exists() {
        let system = std::env::var("PYTHON").unwrap_or_else(|_| "python3".into());
        println!("creating the Python environment {}", venv.display());
        run(Command::new(&system).args(["-m", "venv"]).arg(&venv)).map_err(|e| {
            format!("{e}\n(needs Python 3 with the venv module: apt-get install python3-venv)")
        })?;
    }
    println!("installing {REQUIREMENTS} into {}", venv.display());
    run(Command::new(&python)
        .args([
            "-m",
            "pip",
            "install",
            "--quiet",
            "--disable-pip-version-check",
            "-r",
        ])
        .arg(root.join(REQUIREMENTS)))?;
    std::fs::write(&stamp, requirements).map_err(|e| e.to_string())?;
    Ok(python)
}
