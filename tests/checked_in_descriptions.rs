//! `modelDescription/<id>.xml` is each FMU's model description exactly as the build writes it
//! into `dist/<id>.fmu`, and `modelDescription/fmi3/<id>.xml` the FMI 3.0 one of
//! `dist/fmi3/<id>.fmu`, so that every change to an interface shows in review. After changing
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
    archived_in(&common::dist_fmu(identifier))
}

fn archived_in(archive: &Path) -> String {
    let file = std::fs::File::open(archive)
        .unwrap_or_else(|e| panic!("{}: {e}: run `cargo xtask dist`", archive.display()));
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
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let fmi2 = identifiers().into_iter().map(|id| {
        let path = root.join("modelDescription").join(format!("{id}.xml"));
        (id, path, archived(id))
    });
    let fmi3 = identifiers().into_iter().map(|id| {
        let path = root.join("modelDescription/fmi3").join(format!("{id}.xml"));
        (
            id,
            path,
            archived_in(&root.join("dist/fmi3").join(format!("{id}.fmu"))),
        )
    });
    for (id, path, built) in fmi2.chain(fmi3) {
        let checked_in = std::fs::read_to_string(&path)
            .unwrap_or_else(|e| panic!("{}: {e}: {REGENERATE}", path.display()));
        if checked_in != built {
            let line = checked_in
                .lines()
                .zip(built.lines())
                .position(|(a, b)| a != b)
                .unwrap_or_else(|| checked_in.lines().count().min(built.lines().count()));
            panic!(
                "{} differs from the build's {id}.fmu from line {}:\n  checked in: {}\n  built:      {}\n{REGENERATE}",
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
    for entry in std::fs::read_dir(folder.join("fmi3")).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        let model = name.strip_suffix(".xml");
        assert!(
            model.is_some_and(|m| known.contains(&m)),
            "modelDescription/fmi3/{name}: no FMU of that name"
        );
    }
    for entry in std::fs::read_dir(&folder).unwrap() {
        let name = entry.unwrap().file_name().into_string().unwrap();
        if name == "fmi3" {
            continue;
        }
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
