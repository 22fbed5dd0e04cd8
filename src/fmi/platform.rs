//! The platforms whose binaries every `.fmu` carries, by the folder names of the standard.

/// One `binaries/<folder>/` of an FMU archive.
pub struct Platform {
    /// FMI 2.0's platform names (`linux64`, `win64`, `darwin64`); FMI 2.0 names no ARM Linux
    /// platform, so that one takes FMI 3.0's name, `aarch64-linux`.
    pub folder: &'static str,
    /// The Rust targets built into the library: the macOS one is universal, with a slice for
    /// each of its two targets.
    pub targets: &'static [&'static str],
    /// The library's file extension.
    pub extension: &'static str,
}

pub const PLATFORMS: &[Platform] = &[
    Platform {
        folder: "linux64",
        targets: &["x86_64-unknown-linux-gnu"],
        extension: "so",
    },
    Platform {
        folder: "win64",
        targets: &["x86_64-pc-windows-gnu"],
        extension: "dll",
    },
    Platform {
        folder: "darwin64",
        targets: &["x86_64-apple-darwin", "aarch64-apple-darwin"],
        extension: "dylib",
    },
    Platform {
        folder: "aarch64-linux",
        targets: &["aarch64-unknown-linux-gnu"],
        extension: "so",
    },
];

impl Platform {
    /// The library of the model `identifier` inside the archive.
    pub fn library(&self, identifier: &str) -> String {
        format!("binaries/{}/{identifier}.{}", self.folder, self.extension)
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
