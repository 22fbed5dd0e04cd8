//! The binaries inside every archive of `dist/`, read as files (ELF, PE, Mach-O): one library
//! per platform, each exporting the fmi2 functions of the interfaces its description declares
//! (34 for Co-Simulation, 44 with Model Exchange) and nothing else, for the right architecture
//! (the universal macOS one in `darwin64` and `aarch64-darwin`); those of `dist/fmi3/`, one
//! per FMI 3.0 platform folder, each exporting the 75 functions of `fmi3Functions.h` and
//! nothing else; and the workspace's `fmus/*` and `fmus3/*` crates, checked against the one
//! list of FMUs. The archives are those `cargo xtask dist` writes, with every platform.

mod common;

use std::collections::BTreeSet;
use std::io::Read;
use std::path::Path;

use flightfmu::fmi::{Platform, PLATFORMS};
use flightfmu::models::FMUS;
use object::read::macho::{FatArch, MachOFatFile32};
use object::{Architecture, BinaryFormat, NameOrOrdinal, Object};

/// FMI 2.0.4 §2.1.2: the functions of the Co-Simulation interface and the common ones.
const FMI2_CO_SIMULATION: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// FMI 2.0.4 §3.2.2: the functions Model Exchange adds.
const FMI2_MODEL_EXCHANGE: [&str; 10] = [
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

/// `fmi3Functions.h` of FMI 3.0: the 75 functions every FMI 3.0 library exports.
const FMI3_FUNCTIONS: [&str; 75] = [
    "fmi3GetVersion",
    "fmi3SetDebugLogging",
    "fmi3InstantiateModelExchange",
    "fmi3InstantiateCoSimulation",
    "fmi3InstantiateScheduledExecution",
    "fmi3FreeInstance",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3EnterEventMode",
    "fmi3Terminate",
    "fmi3Reset",
    "fmi3GetFloat32",
    "fmi3GetFloat64",
    "fmi3GetInt8",
    "fmi3GetUInt8",
    "fmi3GetInt16",
    "fmi3GetUInt16",
    "fmi3GetInt32",
    "fmi3GetUInt32",
    "fmi3GetInt64",
    "fmi3GetUInt64",
    "fmi3GetBoolean",
    "fmi3GetString",
    "fmi3GetBinary",
    "fmi3GetClock",
    "fmi3SetFloat32",
    "fmi3SetFloat64",
    "fmi3SetInt8",
    "fmi3SetUInt8",
    "fmi3SetInt16",
    "fmi3SetUInt16",
    "fmi3SetInt32",
    "fmi3SetUInt32",
    "fmi3SetInt64",
    "fmi3SetUInt64",
    "fmi3SetBoolean",
    "fmi3SetString",
    "fmi3SetBinary",
    "fmi3SetClock",
    "fmi3GetNumberOfVariableDependencies",
    "fmi3GetVariableDependencies",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3SerializedFMUStateSize",
    "fmi3SerializeFMUState",
    "fmi3DeserializeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetAdjointDerivative",
    "fmi3EnterConfigurationMode",
    "fmi3ExitConfigurationMode",
    "fmi3GetIntervalDecimal",
    "fmi3GetIntervalFraction",
    "fmi3GetShiftDecimal",
    "fmi3GetShiftFraction",
    "fmi3SetIntervalDecimal",
    "fmi3SetIntervalFraction",
    "fmi3SetShiftDecimal",
    "fmi3SetShiftFraction",
    "fmi3EvaluateDiscreteStates",
    "fmi3UpdateDiscreteStates",
    "fmi3EnterContinuousTimeMode",
    "fmi3CompletedIntegratorStep",
    "fmi3SetTime",
    "fmi3SetContinuousStates",
    "fmi3GetContinuousStateDerivatives",
    "fmi3GetEventIndicators",
    "fmi3GetContinuousStates",
    "fmi3GetNominalsOfContinuousStates",
    "fmi3GetNumberOfEventIndicators",
    "fmi3GetNumberOfContinuousStates",
    "fmi3EnterStepMode",
    "fmi3GetOutputDerivatives",
    "fmi3DoStep",
    "fmi3ActivateModelPartition",
];

/// The `modelDescription.xml` of `dist/<identifier>.fmu`.
fn description(identifier: &str) -> String {
    let file = std::fs::File::open(common::dist_fmu(identifier)).unwrap();
    let mut zip = zip::ZipArchive::new(file).unwrap();
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut xml)
        .unwrap();
    xml
}

/// The functions a library must export: those of the interfaces its archive's description
/// declares, which must be the model's own.
fn expected_exports(fmu: &flightfmu::models::Fmu) -> BTreeSet<String> {
    let id = fmu.info.identifier;
    let xml = description(id);
    assert!(xml.contains("<CoSimulation "), "{id}: no CoSimulation");
    let model_exchange = xml.contains("<ModelExchange ");
    assert_eq!(
        model_exchange, fmu.info.model_exchange,
        "{id}: ModelExchange"
    );
    let mut names: Vec<&str> = FMI2_CO_SIMULATION.to_vec();
    if model_exchange {
        names.extend(FMI2_MODEL_EXCHANGE);
    }
    names.iter().map(|s| s.to_string()).collect()
}

/// The entries of `dist/<identifier>.fmu` under `binaries/`, with their bytes.
fn binaries(identifier: &str) -> Vec<(String, Vec<u8>)> {
    binaries_of(&common::dist_fmu(identifier))
}

/// The entries of `dist/fmi3/<identifier>.fmu` under `binaries/`.
fn fmi3_binaries(identifier: &str) -> Vec<(String, Vec<u8>)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    binaries_of(&root.join("dist/fmi3").join(format!("{identifier}.fmu")))
}

fn binaries_of(archive: &Path) -> Vec<(String, Vec<u8>)> {
    let file = std::fs::File::open(archive)
        .unwrap_or_else(|e| panic!("{}: {e}: run `cargo xtask dist`", archive.display()));
    let mut zip = zip::ZipArchive::new(file).unwrap();
    let mut entries = Vec::new();
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).unwrap();
        let name = entry.name().unwrap().to_string();
        if name.starts_with("binaries/") && !name.ends_with('/') {
            let mut bytes = Vec::new();
            entry.read_to_end(&mut bytes).unwrap();
            entries.push((name, bytes));
        }
    }
    entries
}

fn architecture(target: &str) -> Architecture {
    match target.split('-').next().unwrap() {
        "x86_64" => Architecture::X86_64,
        "aarch64" => Architecture::Aarch64,
        other => panic!("no architecture for {other}"),
    }
}

fn format(platform: &Platform) -> BinaryFormat {
    match platform.extension {
        "so" => BinaryFormat::Elf,
        "dll" => BinaryFormat::Pe,
        "dylib" => BinaryFormat::MachO,
        other => panic!("no format for .{other}"),
    }
}

/// The names a library exports, as C sees them (Mach-O prefixes an underscore).
fn exports(file: &object::File) -> BTreeSet<String> {
    file.exports()
        .unwrap()
        .map(|e| {
            let e = e.unwrap();
            let name = match e.name() {
                NameOrOrdinal::Name(name) => String::from_utf8(name.to_vec()).unwrap(),
                NameOrOrdinal::Ordinal(ordinal) => format!("(ordinal {ordinal})"),
            };
            match file.format() {
                BinaryFormat::MachO => name.strip_prefix('_').unwrap_or(&name).to_string(),
                _ => name,
            }
        })
        .collect()
}

/// Each library of `bytes` (the slices of a universal binary, or the one file), parsed.
fn slices(bytes: &[u8]) -> Vec<object::File<'_>> {
    match object::FileKind::parse(bytes).unwrap() {
        object::FileKind::MachOFat32 => MachOFatFile32::parse(bytes)
            .unwrap()
            .arches()
            .iter()
            .map(|arch| object::File::parse(arch.data(bytes).unwrap()).unwrap())
            .collect(),
        _ => vec![object::File::parse(bytes).unwrap()],
    }
}

#[test]
fn every_archive_carries_one_library_for_each_platform() {
    for fmu in FMUS {
        let id = fmu.info.identifier;
        let found: BTreeSet<String> = binaries(id).into_iter().map(|(name, _)| name).collect();
        let expected: BTreeSet<String> = PLATFORMS
            .iter()
            .flat_map(|p| p.fmi2_libraries(id))
            .collect();
        assert_eq!(found, expected, "{id}.fmu: run `cargo xtask dist`");
        let archive = binaries(id);
        let darwin: Vec<&Vec<u8>> = (archive.iter())
            .filter(|(name, _)| name.contains("darwin"))
            .map(|(_, bytes)| bytes)
            .collect();
        assert!(
            darwin.len() == 2 && darwin[0] == darwin[1],
            "{id}.fmu: the same universal library in darwin64 and aarch64-darwin"
        );
    }
}

#[test]
fn every_fmi3_archive_carries_one_library_for_each_fmi3_platform_exporting_the_75_functions() {
    let expected: BTreeSet<String> = FMI3_FUNCTIONS.iter().map(|s| s.to_string()).collect();
    assert_eq!(expected.len(), 75);
    for fmu in FMUS {
        let id = fmu.info.identifier;
        let archive = fmi3_binaries(id);
        let mut wanted = BTreeSet::new();
        for platform in PLATFORMS {
            for (folder, target) in platform.fmi3_folders.iter().zip(platform.targets) {
                let name = format!("binaries/{folder}/{id}.{}", platform.extension);
                wanted.insert(name.clone());
                let (_, bytes) = (archive.iter())
                    .find(|(n, _)| *n == name)
                    .unwrap_or_else(|| panic!("fmi3/{id}.fmu has no {name}"));
                let file = object::File::parse(&**bytes).unwrap();
                assert_eq!(file.format(), format(platform), "fmi3/{id}.fmu: {name}");
                assert_eq!(
                    file.architecture(),
                    architecture(target),
                    "fmi3/{id}.fmu: {name}"
                );
                assert_eq!(exports(&file), expected, "fmi3/{id}.fmu: {name}");
            }
        }
        let found: BTreeSet<String> = archive.into_iter().map(|(name, _)| name).collect();
        assert_eq!(found, wanted, "fmi3/{id}.fmu");
    }
}

#[test]
fn every_library_exports_the_functions_of_its_interfaces_and_nothing_else_for_its_architecture() {
    assert!(
        FMUS.iter().all(|f| f.info.model_exchange),
        "every FMU is a Model Exchange FMU too"
    );
    for fmu in FMUS {
        let id = fmu.info.identifier;
        let expected = expected_exports(fmu);
        let archive = binaries(id);
        for platform in PLATFORMS {
            let name = platform.library(id);
            let (_, bytes) = archive
                .iter()
                .find(|(n, _)| *n == name)
                .unwrap_or_else(|| panic!("{id}.fmu has no {name}"));
            let files = slices(bytes);
            let architectures: Vec<Architecture> = files.iter().map(|f| f.architecture()).collect();
            let wanted: Vec<Architecture> =
                platform.targets.iter().map(|t| architecture(t)).collect();
            assert_eq!(architectures, wanted, "{id}.fmu: {name}");
            for file in &files {
                assert_eq!(file.format(), format(platform), "{id}.fmu: {name}");
                assert_eq!(
                    exports(file),
                    expected,
                    "{id}.fmu: {name} ({:?})",
                    file.architecture()
                );
            }
        }
    }
}

#[test]
fn the_windows_libraries_need_no_dll_beyond_windows_own() {
    let windows_own = |dll: &str| {
        let dll = dll.to_ascii_lowercase();
        ["kernel32.dll", "msvcrt.dll", "ntdll.dll"].contains(&dll.as_str())
            || dll.starts_with("api-ms-win-")
    };
    let win64 = PLATFORMS.iter().find(|p| p.folder == "win64").unwrap();
    let libraries = FMUS.iter().flat_map(|fmu| {
        let id = fmu.info.identifier;
        let fmi3 = format!("binaries/x86_64-windows/{id}.dll");
        [(binaries(id), win64.library(id)), (fmi3_binaries(id), fmi3)]
    });
    for (archive, name) in libraries {
        let (_, bytes) = archive.into_iter().find(|(n, _)| *n == name).unwrap();
        let file = object::File::parse(&*bytes).unwrap();
        let dlls: BTreeSet<String> = file
            .imports()
            .unwrap()
            .map(|i| String::from_utf8(i.unwrap().library().to_vec()).unwrap())
            .collect();
        assert!(
            dlls.iter().all(|d| windows_own(d)),
            "{name} imports {dlls:?}"
        );
        assert!(
            dlls.iter().any(|d| d.eq_ignore_ascii_case("kernel32.dll")),
            "{dlls:?}"
        );
    }
}

/// `name = "..."` in the `[section]` of a Cargo.toml.
fn manifest_name(manifest: &str, section: &str) -> Option<String> {
    let body = manifest.split(&format!("[{section}]\n")).nth(1)?;
    let body = body.split("\n[").next()?;
    let line = body.lines().find(|l| l.trim_start().starts_with("name"))?;
    Some(line.split('"').nth(1)?.to_string())
}

/// The (package, library) names of the crates in the workspace folder `folder`, sorted;
/// the workspace must take every crate there.
fn workspace_crates(folder: &str) -> Vec<(String, String)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let workspace = std::fs::read_to_string(root.join("Cargo.toml")).unwrap();
    assert!(
        workspace.contains(&format!("\"{folder}/*\"")),
        "the workspace takes every crate in {folder}/"
    );
    let mut crates: Vec<(String, String)> = std::fs::read_dir(root.join(folder))
        .unwrap()
        .map(|entry| {
            let manifest =
                std::fs::read_to_string(entry.unwrap().path().join("Cargo.toml")).unwrap();
            (
                manifest_name(&manifest, "package").unwrap(),
                manifest_name(&manifest, "lib").unwrap(),
            )
        })
        .collect();
    crates.sort();
    crates
}

#[test]
fn the_workspace_builds_one_cdylib_for_each_listed_fmu_named_after_its_model() {
    let crates = workspace_crates("fmus");
    let mut listed: Vec<(String, String)> = FMUS
        .iter()
        .map(|f| (f.package.to_string(), f.info.identifier.to_string()))
        .collect();
    listed.sort();
    assert_eq!(crates, listed, "fmus/* against flightfmu::models::FMUS");
}

#[test]
fn the_workspace_builds_one_fmi3_cdylib_for_each_listed_fmu() {
    let crates = workspace_crates("fmus3");
    // `cargo xtask dist` finds them by these names (xtask/src/package.rs).
    let mut listed: Vec<(String, String)> = FMUS
        .iter()
        .map(|f| {
            (
                format!("{}3", f.package),
                format!("{}_fmi3", f.info.identifier),
            )
        })
        .collect();
    listed.sort();
    assert_eq!(crates, listed, "fmus3/* against flightfmu::models::FMUS");
}
