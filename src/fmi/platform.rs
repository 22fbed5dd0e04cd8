//! The platforms whose binaries every `.fmu` carries, by the folder names of each FMI
//! version.

/// One platform: its `binaries/<folder>/` in an FMI 2.0 archive and in an FMI 3.0 one.
pub struct Platform {
    /// FMI 2.0's platform names (`linux64`, `win64`, `darwin64`); FMI 2.0 names no ARM Linux
    /// platform, so that one takes FMI 3.0's name, `aarch64-linux`.
    pub folder: &'static str,
    /// The Rust targets built into the library: the macOS one is universal, with a slice for
    /// each of its two targets.
    pub targets: &'static [&'static str],
    /// FMI 3.0's platform tuples (`<arch>-<os>`, FMI 3.0 section 2.5.1.4), one per target in
    /// the order of [`Platform::targets`]: the universal macOS library serves two.
    pub fmi3_folders: &'static [&'static str],
    /// The library's file extension.
    pub extension: &'static str,
}

pub const PLATFORMS: &[Platform] = &[
    Platform {
        folder: "linux64",
        targets: &["x86_64-unknown-linux-gnu"],
        fmi3_folders: &["x86_64-linux"],
        extension: "so",
    },
    Platform {
        folder: "win64",
        targets: &["x86_64-pc-windows-gnu"],
        fmi3_folders: &["x86_64-windows"],
        extension: "dll",
    },
    Platform {
        folder: "darwin64",
        targets: &["x86_64-apple-darwin", "aarch64-apple-darwin"],
        fmi3_folders: &["x86_64-darwin", "aarch64-darwin"],
        extension: "dylib",
    },
    Platform {
        folder: "aarch64-linux",
        targets: &["aarch64-unknown-linux-gnu"],
        fmi3_folders: &["aarch64-linux"],
        extension: "so",
    },
];

impl Platform {
    /// The library of the model `identifier` inside the FMI 2.0 archive.
    pub fn library(&self, identifier: &str) -> String {
        format!("binaries/{}/{identifier}.{}", self.folder, self.extension)
    }

    /// Every place of this platform's library in the FMI 2.0 archive: [`Platform::library`]
    /// and, for the universal macOS library, `aarch64-darwin` too (FMI 2.0.4's name for Apple
    /// silicon, where some importers look instead of `darwin64`, others only in `darwin64`).
    pub fn fmi2_libraries(&self, identifier: &str) -> Vec<String> {
        let mut names = vec![self.library(identifier)];
        if self.folder == "darwin64" {
            names.push(format!(
                "binaries/aarch64-darwin/{identifier}.{}",
                self.extension
            ));
        }
        names
    }

    /// The platform this code runs on, if the FMUs are built for it.
    pub fn running() -> Option<&'static Platform> {
        let folder = match (std::env::consts::OS, std::env::consts::ARCH) {
            ("linux", "x86_64") => "linux64",
            ("windows", "x86_64") => "win64",
            ("macos", "x86_64" | "aarch64") => "darwin64",
            ("linux", "aarch64") => "aarch64-linux",
            _ => return None,
        };
        PLATFORMS.iter().find(|p| p.folder == folder)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_fmi3_folder_is_the_architecture_and_system_of_its_target() {
        for p in PLATFORMS {
            assert_eq!(p.fmi3_folders.len(), p.targets.len(), "{}", p.folder);
            for (folder, target) in p.fmi3_folders.iter().zip(p.targets) {
                let arch = target.split('-').next().unwrap();
                let os = if target.contains("linux") {
                    "linux"
                } else if target.contains("windows") {
                    "windows"
                } else {
                    "darwin"
                };
                assert_eq!(*folder, format!("{arch}-{os}"), "{target}");
            }
        }
    }
}
