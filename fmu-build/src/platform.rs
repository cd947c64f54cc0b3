//! The platforms the library is built for, and how each is built. One build per platform
//! serves every FMU of the workspace: the FMUs differ only in their folder names (FMI 2.0
//! `binaries/linux64`, `win64`; FMI 3.0 `binaries/x86_64-linux`, `x86_64-windows`,
//! `aarch64-linux`), so building ([`build`]) is separate from packaging and leaves each
//! library with its build record in a stage folder, `target/fmu/platforms/<platform>/`.
//!
//! The native library is built by the cargo that runs fmu-build. The cross libraries are
//! built by Debian's Rust (`/usr/bin/cargo`, `/usr/bin/rustc`; rustup has no targets
//! offline): win64 with the std compiled from Debian's sources (`-Z build-std`), aarch64
//! with Debian's prebuilt arm64 std unpacked into a private sysroot.
//! `scripts/platform-deps.sh` installs both.

use std::path::{Path, PathBuf};
use std::process::Command;

use railride::fmi::MODEL_IDENTIFIER;

type Result<T> = std::result::Result<T, String>;

/// A platform the library runs on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Platform {
    X86_64Linux,
    X86_64Windows,
    Aarch64Linux,
}

impl Platform {
    /// Every platform, native first.
    pub const ALL: [Platform; 3] = [
        Platform::X86_64Linux,
        Platform::X86_64Windows,
        Platform::Aarch64Linux,
    ];

    /// The FMI 3.0 platform tuple, also the stage folder's name.
    pub fn name(self) -> &'static str {
        match self {
            Platform::X86_64Linux => "x86_64-linux",
            Platform::X86_64Windows => "x86_64-windows",
            Platform::Aarch64Linux => "aarch64-linux",
        }
    }

    /// The folder under `binaries/` of an FMI 2.0 FMU; FMI 2.0 defines none for aarch64.
    pub fn fmi2_folder(self) -> Option<&'static str> {
        match self {
            Platform::X86_64Linux => Some("linux64"),
            Platform::X86_64Windows => Some("win64"),
            Platform::Aarch64Linux => None,
        }
    }

    /// The folder under `binaries/` of an FMI 3.0 FMU.
    pub fn fmi3_folder(self) -> &'static str {
        self.name()
    }

    /// Rust's target triple.
    pub fn rust_target(self) -> &'static str {
        match self {
            Platform::X86_64Linux => "x86_64-unknown-linux-gnu",
            Platform::X86_64Windows => "x86_64-pc-windows-gnu",
            Platform::Aarch64Linux => "aarch64-unknown-linux-gnu",
        }
    }

    /// The library's file name inside an FMU: the model identifier and the platform's
    /// shared-library extension.
    pub fn library_name(self) -> String {
        match self {
            Platform::X86_64Windows => format!("{MODEL_IDENTIFIER}.dll"),
            _ => format!("{MODEL_IDENTIFIER}.so"),
        }
    }

    /// What cargo names the cdylib.
    fn cargo_artifact(self) -> &'static str {
        match self {
            Platform::X86_64Windows => "railride.dll",
            _ => "librailride.so",
        }
    }

    /// The C compiler that also links the library (and compiles the C test hosts).
    pub fn c_compiler(self) -> &'static str {
        match self {
            Platform::X86_64Linux => "cc",
            Platform::X86_64Windows => "x86_64-w64-mingw32-gcc",
            Platform::Aarch64Linux => "aarch64-linux-gnu-gcc",
        }
    }

    /// The Debian packages whose versions the build record names.
    fn packages(self) -> &'static [&'static str] {
        match self {
            Platform::X86_64Linux => &["gcc", "binutils", "libc6-dev"],
            Platform::X86_64Windows => &[
                "rustc-web",
                "cargo-web",
                "rust-web-src",
                "gcc-mingw-w64-x86-64-win32",
                "binutils-mingw-w64-x86-64",
                "mingw-w64-x86-64-dev",
            ],
            Platform::Aarch64Linux => &[
                "rustc-web",
                "cargo-web",
                "gcc-aarch64-linux-gnu",
                "binutils-aarch64-linux-gnu",
                "libgcc-12-dev-arm64-cross",
                "libc6-dev-arm64-cross",
            ],
        }
    }

    /// Parses a platform name: the FMI 3.0 tuple, the FMI 2.0 folder or the triple.
    pub fn parse(name: &str) -> Option<Platform> {
        Platform::ALL
            .into_iter()
            .find(|p| p.name() == name || p.fmi2_folder() == Some(name) || p.rust_target() == name)
    }
}

/// A built library and its build record.
#[derive(Clone, Debug)]
pub struct Built {
    pub platform: Platform,
    /// The staged copy, `target/fmu/platforms/<platform>/<model identifier>.<so|dll>`.
    pub library: PathBuf,
    /// `build-info.txt` beside it: toolchain, command, flags, packages, size, SHA-256.
    pub info: String,
}

/// The cargo target directory (honours `CARGO_TARGET_DIR`).
pub fn target_dir(root: &Path) -> PathBuf {
    std::env::var("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|_| root.join("target"))
}

/// Where [`build`] leaves each platform's library and record.
pub fn stage_dir(root: &Path, platform: Platform) -> PathBuf {
    target_dir(root)
        .join("fmu")
        .join("platforms")
        .join(platform.name())
}

/// The staged library of `platform` from an earlier [`build`], if there is one.
pub fn staged(root: &Path, platform: Platform) -> Result<Built> {
    let dir = stage_dir(root, platform);
    let library = dir.join(platform.library_name());
    let info = std::fs::read_to_string(dir.join("build-info.txt"))
        .map_err(|e| format!("{}: {e}", dir.display()))?;
    if !library.is_file() {
        return Err(format!("{} was not built", library.display()));
    }
    Ok(Built {
        platform,
        library,
        info,
    })
}

/// The win64 build's linker, relative to the workspace root: a wrapper of MinGW-w64's
/// gcc that keeps the DLL's bytes independent of the checkout's path.
pub const WINDOWS_LINKER: &str = "scripts/mingw-link.sh";

/// Debian's Rust, which builds the cross libraries.
#[derive(Clone, Debug)]
pub struct CrossToolchain {
    pub cargo: PathBuf,
    pub rustc: PathBuf,
    /// The unpacked `libstd-rust-web-dev:arm64` (its `usr`), passed as `--sysroot`.
    pub aarch64_sysroot: PathBuf,
}

impl CrossToolchain {
    /// `/usr/bin/cargo`, `/usr/bin/rustc` and `target/sysroot/aarch64/usr`, or
    /// `RAILRIDE_CROSS_CARGO`, `RAILRIDE_CROSS_RUSTC`, `RAILRIDE_AARCH64_SYSROOT`.
    pub fn find(root: &Path) -> Result<Self> {
        let var = |name: &str, default: PathBuf| {
            std::env::var_os(name).map(PathBuf::from).unwrap_or(default)
        };
        let tc = CrossToolchain {
            cargo: var("RAILRIDE_CROSS_CARGO", "/usr/bin/cargo".into()),
            rustc: var("RAILRIDE_CROSS_RUSTC", "/usr/bin/rustc".into()),
            aarch64_sysroot: var(
                "RAILRIDE_AARCH64_SYSROOT",
                target_dir(root).join("sysroot/aarch64/usr"),
            ),
        };
        let std_dir = tc
            .aarch64_sysroot
            .join("lib/rustlib/aarch64-unknown-linux-gnu/lib");
        for (what, path) in [
            ("Debian's cargo", &tc.cargo),
            ("Debian's rustc", &tc.rustc),
            ("the aarch64 std", &std_dir),
        ] {
            if !path.exists() {
                return Err(format!(
                    "{what} is missing ({}): scripts/fmu-all-platforms.sh installs the \
                     cross toolchains (scripts/platform-deps.sh) before it builds",
                    path.display()
                ));
            }
        }
        Ok(tc)
    }

    /// The target directory of the cross builds (the std built for win64 stays cached
    /// there between the library build and its unit tests).
    pub fn target_dir(root: &Path) -> PathBuf {
        target_dir(root).join("cross")
    }

    /// `rustc`'s flags for `platform` (remapped paths, linker, sysroot, PE timestamps).
    pub fn rustflags(&self, root: &Path, platform: Platform) -> Vec<String> {
        let linker = match platform {
            // MinGW's gcc with the target directory's inputs spelled relative to the
            // output, so that ld's order of the DLL's imports does not depend on where
            // the checkout is (the script says why)
            Platform::X86_64Windows => root.join(WINDOWS_LINKER).display().to_string(),
            _ => platform.c_compiler().to_string(),
        };
        let mut flags = vec![
            format!("-Clinker={linker}"),
            // the registry sources' paths (panic locations) say nothing of the machine
            format!("--remap-path-prefix={}=/cargo", cargo_home().display()),
        ];
        match platform {
            Platform::X86_64Windows => {
                flags.push(format!(
                    "--remap-path-prefix={}=/rustc/src",
                    self.std_sources().display()
                ));
                // a PE header carries the link time unless told not to
                flags.push("-Clink-arg=-Wl,--no-insert-timestamp".into());
                // the COFF symbol table (a third of the DLL; Microsoft's linker writes
                // none) is of no use to a host
                flags.push("-Cstrip=symbols".into());
            }
            Platform::Aarch64Linux => {
                flags.push(format!("--sysroot={}", self.aarch64_sysroot.display()));
            }
            Platform::X86_64Linux => {}
        }
        flags
    }

    fn std_sources(&self) -> PathBuf {
        sysroot_of(&self.rustc).join("lib/rustlib/src/rust")
    }

    /// A Debian `cargo SUBCOMMAND` for `platform` with its target, flags and (for `test`
    /// and `run`) the emulator as runner; the std is compiled from source for win64.
    pub fn cargo(&self, root: &Path, platform: Platform, subcommand: &str) -> Command {
        let mut cmd = Command::new(&self.cargo);
        cmd.current_dir(root);
        // rustup's proxies, the outer cargo's variables and the user's flags must not
        // reach Debian's cargo (CARGO_ENCODED_RUSTFLAGS below is the whole set)
        let keep = ["CARGO_HOME", "CARGO_NET_", "CARGO_HTTP_", "CARGO_REGISTR"];
        for (key, _) in std::env::vars_os() {
            let key = key.to_string_lossy().into_owned();
            let outer = key.starts_with("RUSTUP_")
                || key.starts_with("CARGO_")
                || ["CARGO", "RUSTC", "RUSTDOC", "RUSTFLAGS", "RUSTC_WRAPPER"].contains(&&*key);
            if outer && !keep.iter().any(|k| key.starts_with(k)) {
                cmd.env_remove(&key);
            }
        }
        let triple_env = platform.rust_target().replace('-', "_").to_uppercase();
        cmd.env("RUSTC", &self.rustc)
            .env("RUSTDOC", self.rustc.with_file_name("rustdoc"))
            .env("CARGO_TARGET_DIR", Self::target_dir(root))
            .env(
                "CARGO_ENCODED_RUSTFLAGS",
                self.rustflags(root, platform).join("\u{1f}"),
            )
            .env(
                format!("CARGO_TARGET_{triple_env}_RUNNER"),
                runner(root, platform).join(" "),
            )
            // the cc crate (C parts of test dependencies) uses the same compiler
            .env(
                format!("CC_{}", platform.rust_target().replace('-', "_")),
                platform.c_compiler(),
            )
            .arg(subcommand);
        if platform == Platform::X86_64Windows {
            cmd.env("RUSTC_BOOTSTRAP", "1")
                .arg("-Zbuild-std=std,panic_abort");
        }
        cmd.args(["--target", platform.rust_target(), "--release"]);
        cmd
    }
}

/// How a program of `platform` runs on this machine: natively, under wine (with the
/// test-only `bcryptprimitives.dll` shim on its path, which `scripts/wine-run.sh` builds
/// and puts on `WINEPATH`) or under qemu.
pub fn runner(root: &Path, platform: Platform) -> Vec<String> {
    match platform {
        Platform::X86_64Linux => vec![],
        Platform::X86_64Windows => {
            vec![root.join("scripts/wine-run.sh").display().to_string()]
        }
        Platform::Aarch64Linux => vec![
            "qemu-aarch64".into(),
            "-L".into(),
            "/usr/aarch64-linux-gnu".into(),
        ],
    }
}

fn cargo_home() -> PathBuf {
    std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            PathBuf::from(std::env::var_os("HOME").unwrap_or_default()).join(".cargo")
        })
}

/// `rustc --print sysroot` of a rustc (Debian's lives in /usr).
fn sysroot_of(rustc: &Path) -> PathBuf {
    Command::new(rustc)
        .args(["--print", "sysroot"])
        .output()
        .ok()
        .filter(|o| o.status.success())
        .map(|o| PathBuf::from(String::from_utf8_lossy(&o.stdout).trim()))
        .unwrap_or_else(|| PathBuf::from("/usr"))
}

/// The first line a program prints for `args` (its version), or why there is none.
fn first_line(program: &Path, args: &[&str]) -> String {
    match Command::new(program).args(args).output() {
        Ok(o) if o.status.success() => String::from_utf8_lossy(&o.stdout)
            .lines()
            .next()
            .unwrap_or("")
            .to_string(),
        Ok(o) => format!("({} {args:?} failed: {})", program.display(), o.status),
        Err(e) => format!("({} not found: {e})", program.display()),
    }
}

/// `rustc -vV` without its `binary:` line.
fn rustc_version(rustc: &Path) -> String {
    Command::new(rustc)
        .arg("-vV")
        .output()
        .ok()
        .map(|o| {
            String::from_utf8_lossy(&o.stdout)
                .lines()
                .filter(|l| !l.starts_with("binary:"))
                .collect::<Vec<_>>()
                .join("; ")
        })
        .unwrap_or_else(|| format!("({} not found)", rustc.display()))
}

/// `name version` of each installed Debian package (`dpkg-query`), or `not installed`.
fn package_versions(packages: &[&str]) -> Vec<String> {
    packages
        .iter()
        .map(|p| {
            let v = Command::new("dpkg-query")
                .args(["-W", "-f=${Version}", p])
                .output()
                .ok()
                .filter(|o| o.status.success())
                .map(|o| String::from_utf8_lossy(&o.stdout).into_owned())
                .unwrap_or_else(|| "not installed".into());
            format!("{p} {v}")
        })
        .collect()
}

/// `sha256sum` of a file (coreutils), for the build record.
fn sha256(path: &Path) -> String {
    Command::new("sha256sum")
        .arg(path)
        .output()
        .ok()
        .filter(|o| o.status.success())
        .and_then(|o| {
            String::from_utf8_lossy(&o.stdout)
                .split_whitespace()
                .next()
                .map(String::from)
        })
        .unwrap_or_else(|| "(sha256sum not found)".into())
}

fn run(mut cmd: Command, what: &str) -> Result<()> {
    eprintln!("fmu-build: {what}");
    let status = cmd
        .status()
        .map_err(|e| format!("cannot run {:?}: {e}", cmd.get_program()))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{what} failed ({status})"))
    }
}

/// What the build record says about a toolchain, a command and its inputs.
struct Record<'a> {
    platform: Platform,
    rustc: &'a Path,
    cargo: &'a Path,
    command: String,
    rustflags: Vec<String>,
    std: String,
    packages: Vec<String>,
    /// Paths written as names in the record (`$CARGO_HOME`, the sysroot).
    placeholders: Vec<(PathBuf, &'static str)>,
}

impl Record<'_> {
    /// The text of `build-info.txt`. Paths inside the workspace are relative and the
    /// cargo home and the private sysroot are named, not spelled out, so the record does
    /// not depend on where the checkout, the sysroot or the cargo home live.
    fn text(&self, root: &Path, library: &Path) -> String {
        let rel = |s: &str| {
            let mut s = s.to_string();
            for (path, name) in &self.placeholders {
                s = s.replace(&path.display().to_string(), name);
            }
            s.replace(&format!("{}/", root.display()), "")
        };
        let size = std::fs::metadata(library).map(|m| m.len()).unwrap_or(0);
        let p = self.platform;
        let fmi2 = match p.fmi2_folder() {
            Some(folder) => format!("binaries/{folder}/{}", p.library_name()),
            None => "none (FMI 2.0 defines no such platform)".into(),
        };
        format!(
            "[{name}]\n\
             file: FMI 2.0 {fmi2}; FMI 3.0 binaries/{fmi3}/{lib}\n\
             target: {target}\n\
             rustc: {rustc}\n\
             cargo: {cargo}\n\
             command: {command}\n\
             rustflags: {flags}\n\
             linker: {linker}: {linker_version}\n\
             std: {std}\n\
             packages: {packages}\n\
             size: {size} bytes\n\
             sha256: {sha}\n",
            name = p.name(),
            fmi3 = p.fmi3_folder(),
            lib = p.library_name(),
            target = p.rust_target(),
            rustc = rustc_version(self.rustc),
            cargo = first_line(self.cargo, &["-V"]),
            command = rel(&self.command),
            flags = if self.rustflags.is_empty() {
                "(none)".to_string()
            } else {
                rel(&self.rustflags.join(" "))
            },
            linker = p.c_compiler(),
            linker_version = first_line(Path::new(p.c_compiler()), &["--version"]),
            std = self.std,
            packages = self.packages.join(", "),
            sha = sha256(library),
        )
    }
}

/// Copies the built library into its stage folder with its record.
fn stage(root: &Path, platform: Platform, built: &Path, record: Record) -> Result<Built> {
    let dir = stage_dir(root, platform);
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let library = dir.join(platform.library_name());
    std::fs::copy(built, &library).map_err(|e| format!("{}: {e}", built.display()))?;
    let info = record.text(root, &library);
    std::fs::write(dir.join("build-info.txt"), &info)
        .map_err(|e| format!("{}: {e}", dir.display()))?;
    Ok(Built {
        platform,
        library,
        info,
    })
}

/// Builds the native (x86_64-linux) library with the cargo that runs fmu-build, in the
/// workspace's own target directory, so the tests reuse the build.
pub fn build_native(root: &Path) -> Result<Built> {
    let cargo = PathBuf::from(std::env::var("CARGO").unwrap_or_else(|_| "cargo".into()));
    let args = ["build", "--release", "--lib", "-p", "railride"];
    let mut cmd = Command::new(&cargo);
    cmd.current_dir(root).args(args);
    run(cmd, "cargo build --release --lib (x86_64-linux)")?;
    let lib = target_dir(root).join("release").join("librailride.so");
    if !lib.is_file() {
        return Err(format!("{} was not built", lib.display()));
    }
    let rustc = PathBuf::from(std::env::var("RUSTC").unwrap_or_else(|_| "rustc".into()));
    let rustflags = std::env::var("RUSTFLAGS")
        .map(|f| vec![f])
        .unwrap_or_default();
    let record = Record {
        platform: Platform::X86_64Linux,
        rustc: &rustc,
        cargo: &cargo,
        command: format!("cargo {}", args.join(" ")),
        rustflags,
        std: "the toolchain's prebuilt std".into(),
        packages: package_versions(Platform::X86_64Linux.packages()),
        placeholders: vec![],
    };
    stage(root, Platform::X86_64Linux, &lib, record)
}

/// Builds a cross library with Debian's Rust (see [`CrossToolchain::cargo`]).
pub fn build_cross(root: &Path, tc: &CrossToolchain, platform: Platform) -> Result<Built> {
    let mut cmd = tc.cargo(root, platform, "build");
    cmd.args(["--lib", "-p", "railride"]);
    let command = std::iter::once(cmd.get_program())
        .chain(cmd.get_args())
        .map(|a| a.to_string_lossy().into_owned())
        .collect::<Vec<_>>()
        .join(" ");
    run(cmd, &format!("{command} ({})", platform.name()))?;
    let lib = CrossToolchain::target_dir(root)
        .join(platform.rust_target())
        .join("release")
        .join(platform.cargo_artifact());
    if !lib.is_file() {
        return Err(format!("{} was not built", lib.display()));
    }
    let mut packages = package_versions(platform.packages());
    let std = match platform {
        Platform::X86_64Windows => format!(
            "compiled from source (-Z build-std, RUSTC_BOOTSTRAP=1) from {}",
            tc.std_sources().display()
        ),
        _ => {
            let stamp = tc
                .aarch64_sysroot
                .parent()
                .map(|p| p.join(".libstd-rust-web-dev-arm64"))
                .and_then(|p| std::fs::read_to_string(p).ok())
                .unwrap_or_else(|| "(unknown version)".into());
            packages.push(format!("libstd-rust-web-dev:arm64 {}", stamp.trim()));
            "Debian's prebuilt libstd-rust-web-dev:arm64, unpacked (dpkg-deb -x) into a \
             private <sysroot> (scripts/platform-deps.sh: target/sysroot/aarch64/usr)"
                .into()
        }
    };
    let record = Record {
        platform,
        rustc: &tc.rustc,
        cargo: &tc.cargo,
        command: format!("{} {command}", env_prefix(platform)),
        rustflags: tc.rustflags(root, platform),
        std,
        packages,
        placeholders: vec![
            (tc.aarch64_sysroot.clone(), "<sysroot>"),
            (cargo_home(), "$CARGO_HOME"),
        ],
    };
    stage(root, platform, &lib, record)
}

fn env_prefix(platform: Platform) -> &'static str {
    match platform {
        Platform::X86_64Windows => "RUSTC=/usr/bin/rustc RUSTC_BOOTSTRAP=1",
        _ => "RUSTC=/usr/bin/rustc",
    }
}

/// Builds the libraries of `platforms` (the native one with the running cargo).
pub fn build(root: &Path, platforms: &[Platform]) -> Result<Vec<Built>> {
    let cross = if platforms.iter().any(|p| *p != Platform::X86_64Linux) {
        Some(CrossToolchain::find(root)?)
    } else {
        None
    };
    platforms
        .iter()
        .map(|&p| match (p, &cross) {
            (Platform::X86_64Linux, _) => build_native(root),
            (_, Some(tc)) => build_cross(root, tc, p),
            (_, None) => unreachable!("a cross platform has a toolchain"),
        })
        .collect()
}
