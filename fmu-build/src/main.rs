//! `cargo run --release -p fmu-build`: builds the release library, regenerates the
//! model descriptions, the C headers and the documentation, zips
//! `target/fmu/railride.fmu` (FMI 2.0) and `target/fmu/railride-fmi3.fmu` (FMI 3.0)
//! around the same libraries, validates what it wrote before reporting success, and
//! lays out the FMI cross-check folders of the FMI 2.0 FMU (Co-Simulation and Model
//! Exchange, each platform it carries) in `target/fmu/cross-check/`.
//!
//! ```text
//! fmu-build                      the native platform (x86_64-linux) only
//! fmu-build --all-platforms      x86_64-linux, x86_64-windows and aarch64-linux;
//!                                scripts/fmu-all-platforms.sh installs what it needs
//! fmu-build test-lib PLATFORM [CARGO TEST ARGS]
//!                                the library's unit tests built for PLATFORM (win64,
//!                                aarch64-linux) and run under wine or qemu
//! ```

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use fmu_build::platform::{self, Built, CrossToolchain, Platform};
use fmu_build::{
    HEADER_PATH, MODEL_DESCRIPTION_PATH, binaries, cross_check, documentation, fmi3, header,
    markdown, model_description, workspace_root, xml, xml3,
};
use railride::fmi::MODEL_IDENTIFIER;
use railride::fmi::variables::{guid, instantiation_token, table, table_with_time};

type Result<T> = std::result::Result<T, String>;

fn write(path: &Path, text: &str) -> Result<()> {
    if let Some(dir) = path.parent() {
        std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    }
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))
}

fn zip_fmu(fmu: &Path, files: &[(String, Vec<u8>)]) -> Result<()> {
    let file = std::fs::File::create(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    for (name, bytes) in files {
        zip.start_file(name.as_str(), options)
            .map_err(|e| format!("zip {name}: {e}"))?;
        zip.write_all(bytes)
            .map_err(|e| format!("zip {name}: {e}"))?;
    }
    zip.finish().map_err(|e| format!("zip: {e}"))?;
    Ok(())
}

/// Re-reads an FMU: every entry as written and nothing else.
fn check_entries(fmu: &Path, expected: &[(String, Vec<u8>)]) -> Result<()> {
    let file = std::fs::File::open(fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
    let mut zip = zip::ZipArchive::new(file).map_err(|e| format!("reading the FMU: {e}"))?;
    for (name, bytes) in expected {
        let mut entry = zip
            .by_name(name)
            .map_err(|e| format!("the FMU lacks {name}: {e}"))?;
        let mut read = Vec::new();
        entry
            .read_to_end(&mut read)
            .map_err(|e| format!("reading {name}: {e}"))?;
        if &read != bytes {
            return Err(format!("{name} in the FMU differs from what was written"));
        }
    }
    if zip.len() != expected.len() {
        return Err(format!(
            "the FMU has {} entries, expected {}",
            zip.len(),
            expected.len()
        ));
    }
    Ok(())
}

/// Re-reads the FMI 2.0 FMU: the entries, the model description against the table, and
/// every library as it is in the zip.
fn validate(fmu: &Path, expected: &[(String, Vec<u8>)]) -> Result<()> {
    check_entries(fmu, expected)?;
    let text = String::from_utf8(expected[0].1.clone()).map_err(|e| e.to_string())?;
    let md = xml::parse(&text).map_err(|e| format!("modelDescription.xml does not parse: {e}"))?;
    let vars = table();
    if md.guid != guid() || md.model_variables.variables.len() != vars.len() {
        return Err("modelDescription.xml does not match the variable table".into());
    }
    for (sv, v) in md.model_variables.variables.iter().zip(&vars) {
        if sv.name != v.name || sv.value_reference != v.vr {
            return Err(format!("variable {} is {} in the XML", v.name, sv.name));
        }
    }
    let n_outputs = vars
        .iter()
        .filter(|v| v.causality.as_str() == "output")
        .count();
    if md.model_structure.outputs.unknowns.len() != n_outputs {
        return Err("ModelStructure/Outputs does not list every output".into());
    }
    check_binaries(expected, |p| p.fmi2_folder())
}

/// Re-reads the FMI 3.0 FMU likewise.
fn validate_fmi3(fmu: &Path, expected: &[(String, Vec<u8>)]) -> Result<()> {
    check_entries(fmu, expected)?;
    let text = String::from_utf8(expected[0].1.clone()).map_err(|e| e.to_string())?;
    let md = xml3::parse(&text)
        .map_err(|e| format!("the FMI 3.0 modelDescription.xml does not parse: {e}"))?;
    let vars = table_with_time();
    if md.instantiation_token != instantiation_token()
        || md.model_variables.variables.len() != vars.len()
    {
        return Err("the FMI 3.0 modelDescription.xml does not match the variable table".into());
    }
    for (sv, v) in md.model_variables.variables.iter().zip(&vars) {
        if sv.common().name != v.name || sv.common().value_reference != v.vr {
            return Err(format!(
                "variable {} is {} in the XML",
                v.name,
                sv.common().name
            ));
        }
    }
    check_binaries(expected, |p| Some(p.fmi3_folder()))
}

/// The libraries of an FMU's entries as they are in the zip, checked again by their
/// platform's binutils; `folder` is the FMI version's platform folder.
fn check_binaries(
    expected: &[(String, Vec<u8>)],
    folder: fn(Platform) -> Option<&'static str>,
) -> Result<()> {
    let scratch = std::env::temp_dir().join(format!("railride-fmu-build-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).map_err(|e| format!("{}: {e}", scratch.display()))?;
    let checked = expected
        .iter()
        .filter_map(|(name, bytes)| {
            let f = name.strip_prefix("binaries/")?.split('/').next()?;
            let p = Platform::ALL.into_iter().find(|p| folder(*p) == Some(f))?;
            Some((p, name, bytes))
        })
        .try_for_each(|(p, name, bytes)| {
            let lib = scratch.join(p.library_name());
            std::fs::write(&lib, bytes).map_err(|e| e.to_string())?;
            binaries::check(p, &lib).map_err(|e| format!("{name}: {e}"))
        });
    let _ = std::fs::remove_dir_all(&scratch);
    checked
}

/// Rewrites the README's generated variable table (when it differs).
fn refresh_readme(root: &Path) -> Result<()> {
    let path = root.join(markdown::README_PATH);
    let readme = std::fs::read_to_string(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let fresh = markdown::with_current_table(&readme).ok_or_else(|| {
        format!(
            "{} lacks the markers {} ... {}",
            path.display(),
            markdown::BEGIN,
            markdown::END
        )
    })?;
    if fresh != readme {
        write(&path, &fresh)?;
    }
    Ok(())
}

/// An FMU's entries: the model description first, then each built platform in the
/// folder `folder` gives it (FMI 2.0 has none for aarch64), the documentation and the
/// build records of the libraries it carries.
fn entries(
    md: &str,
    doc: &str,
    built: &[Built],
    folder: fn(Platform) -> Option<&'static str>,
) -> Result<Vec<(String, Vec<u8>)>> {
    let mut files = vec![("modelDescription.xml".to_string(), md.as_bytes().to_vec())];
    let mut info = String::from(
        "Which toolchain built each library in this FMU (written by railride's fmu-build).\n\n",
    );
    for b in built {
        let Some(f) = folder(b.platform) else {
            continue;
        };
        let bytes =
            std::fs::read(&b.library).map_err(|e| format!("{}: {e}", b.library.display()))?;
        files.push((format!("binaries/{f}/{}", b.platform.library_name()), bytes));
        info.push_str(&b.info);
        info.push('\n');
    }
    files.push((
        "documentation/index.html".to_string(),
        doc.as_bytes().to_vec(),
    ));
    files.push((
        "documentation/build-info.txt".to_string(),
        info.into_bytes(),
    ));
    Ok(files)
}

/// Builds `platforms`, writes the generated files and both FMUs, and the FMI 2.0 FMU's
/// cross-check folders for both of its interfaces.
fn package(platforms: &[Platform]) -> Result<Vec<PathBuf>> {
    let root = workspace_root();
    let built = platform::build(&root, platforms)?;
    for b in &built {
        binaries::check(b.platform, &b.library)?;
    }
    let md = model_description();
    let md3 = fmi3::model_description();
    write(&root.join(MODEL_DESCRIPTION_PATH), &md)?;
    write(&root.join(HEADER_PATH), &header())?;
    write(&root.join(fmi3::MODEL_DESCRIPTION_PATH), &md3)?;
    write(&root.join(fmi3::HEADER_PATH), &fmi3::header())?;
    refresh_readme(&root)?;
    let dir = platform::target_dir(&root).join("fmu");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;

    let files = entries(&md, &documentation(), &built, |p| p.fmi2_folder())?;
    let fmu = dir.join(format!("{MODEL_IDENTIFIER}.fmu"));
    zip_fmu(&fmu, &files)?;
    validate(&fmu, &files)?;

    let files3 = entries(&md3, &fmi3::documentation(), &built, |p| {
        Some(p.fmi3_folder())
    })?;
    let fmu3 = dir.join(fmi3::FMU_NAME);
    zip_fmu(&fmu3, &files3)?;
    validate_fmi3(&fmu3, &files3)?;

    let folders: Vec<&str> = built
        .iter()
        .filter_map(|b| b.platform.fmi2_folder())
        .collect();
    cross_check::write(
        &dir.join("cross-check"),
        &fmu,
        &folders,
        &cross_check::Interface::ALL,
    )?;
    for b in &built {
        println!(
            "fmu-build: {} {} ({} bytes)",
            b.platform.name(),
            b.library.display(),
            std::fs::metadata(&b.library).map(|m| m.len()).unwrap_or(0)
        );
    }
    Ok(vec![fmu, fmu3])
}

/// `fmu-build test-lib PLATFORM [ARGS]`: `cargo test --lib` of the library for PLATFORM
/// with Debian's Rust, run under the platform's emulator.
fn test_lib(args: &[String]) -> Result<()> {
    let name = args
        .first()
        .ok_or("test-lib needs a platform: win64 or aarch64-linux")?;
    let p = Platform::parse(name).ok_or_else(|| format!("unknown platform {name}"))?;
    if p == Platform::X86_64Linux {
        return Err("test-lib is for the cross platforms; natively run cargo test --lib".into());
    }
    let root = workspace_root();
    let tc = CrossToolchain::find(&root)?;
    let mut cmd = tc.cargo(&root, p, "test");
    cmd.args(["--lib", "-p", "railride"]).args(&args[1..]);
    let status = cmd.status().map_err(|e| format!("cannot run cargo: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("the unit tests on {} failed ({status})", p.name()))
    }
}

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("test-lib") => test_lib(&args[1..]).map(|()| vec![]),
        Some("--all-platforms") if args.len() == 1 => package(&Platform::ALL),
        None => package(&[Platform::X86_64Linux]),
        Some(other) => Err(format!(
            "unknown argument {other}: fmu-build [--all-platforms | test-lib PLATFORM]"
        )),
    };
    match result {
        Ok(fmus) => {
            for fmu in &fmus {
                println!("wrote and validated {}", fmu.display());
            }
            if args.is_empty() {
                println!(
                    "fmu-build: built for x86_64-linux only; scripts/fmu-all-platforms.sh \
                     builds x86_64-windows and aarch64-linux too (installing the cross \
                     toolchains with apt-get)"
                );
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmu-build: {e}");
            ExitCode::FAILURE
        }
    }
}
