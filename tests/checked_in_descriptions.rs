//! `modelDescription/<id>.xml` is each FMU's model description exactly as the build writes it
//! into `dist/<id>.fmu`, so that every change to an interface shows in review. After changing
//! a variable, `cargo xtask descriptions` rewrites them.

mod common;

use std::io::Read;
use std::path::Path;

const REGENERATE: &str = "run `cargo xtask descriptions` and review the diff";

fn identifiers() -> Vec<&'static str> {
    flightfmu::models::FMUS
        .iter()
        .map(|fmu| fmu.info.identifier)
        .collect()
}

fn archived(identifier: &str) -> String {
    let file = std::fs::File::open(common::dist_fmu(identifier)).unwrap();
    let mut archive = zip::ZipArchive::new(file).unwrap();
    let mut xml = String::new();
    archive
        .by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut xml)
        .unwrap();
    xml
}

#[test]
fn every_checked_in_description_is_the_archives_own() {
    let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    for id in identifiers() {
        let path = folder.join(format!("{id}.xml"));
        let checked_in = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e}: {REGENERATE}", path.display()));
        let built = archived(id);
        if checked_in != built {
            let line = checked_in
                .lines()
                .zip(built.lines())
                .position(|(a, b)| a != b)
                .unwrap_or_else(|| checked_in.lines().count().min(built.lines().count()));
            panic!(
                "{} differs from dist/{id}.fmu from line {}:\n  checked in: {}\n  built:      {}\n{REGENERATE}",
                path.display(),
                line + 1,
                checked_in.lines().nth(line).unwrap_or("(end of file)"),
                built.lines().nth(line).unwrap_or("(end of file)"),
            );
        }
    }
}

#[test]
fn nothing_else_is_checked_in_as_a_description() {
    let known = identifiers();
    let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("modelDescription");
    for entry in std::fs::read_dir(&folder).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        let model = name
            .strip_suffix(".xml")
            .or_else(|| name.strip_suffix("_ref.csv"))
            .unwrap_or_else(|| {
                panic!("modelDescription/{name}: neither <id>.xml nor <id>_ref.csv")
            });
        assert!(
            known.contains(&model),
            "modelDescription/{name}: no FMU {model}"
        );
    }
}
