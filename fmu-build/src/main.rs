//! `cargo run --release -p fmu-build`: builds the release library, regenerates the
//! model descriptions, the C headers and the documentation, zips
//! `target/fmu/railride.fmu` (FMI 2.0) and `target/fmu/railride-fmi3.fmu` (FMI 3.0)
//! around the same library, and validates what it wrote before reporting success.

use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, ExitCode};

use fmu_build::{
    FMI2_FUNCTIONS, HEADER_PATH, MODEL_DESCRIPTION_PATH, documentation, fmi3, header, markdown,
    model_description, workspace_root, xml, xml3,
};
use railride::fmi::MODEL_IDENTIFIER;
use railride::fmi::variables::{guid, instantiation_token, table, table_with_time};

type Result<T> = std::result::Result<T, String>;

fn build_library(root: &Path) -> Result<PathBuf> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(root)
        .args(["build", "--release", "--lib", "-p", "railride"])
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build of the library failed ({status})"));
    }
    let target = std::env::var("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|_| root.join("target"));
    let lib = target.join("release").join("librailride.so");
    if !lib.is_file() {
        return Err(format!("{} was not built", lib.display()));
    }
    Ok(lib)
}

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

/// The host platform's library exports every function in `functions`.
fn check_exports(lib: &[u8], functions: &[&str]) -> Result<()> {
    let path = std::env::temp_dir().join(format!("railride-fmu-build-{}.so", std::process::id()));
    std::fs::write(&path, lib).map_err(|e| e.to_string())?;
    let nm = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&path)
        .output()
        .map_err(|e| format!("cannot run nm to check the exported symbols: {e}"));
    let _ = std::fs::remove_file(&path);
    let symbols = String::from_utf8_lossy(&nm?.stdout).into_owned();
    for f in functions {
        if !symbols.lines().any(|l| l.ends_with(&format!(" T {f}"))) {
            return Err(format!("the library does not export {f}"));
        }
    }
    Ok(())
}

/// Re-reads the FMI 2.0 FMU: the entries, the model description against the table, and
/// the exported symbols of the host platform's library.
fn validate(fmu: &Path, expected: &[(String, Vec<u8>)], lib: &[u8]) -> Result<()> {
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
    check_exports(lib, &FMI2_FUNCTIONS)
}

/// Re-reads the FMI 3.0 FMU likewise.
fn validate_fmi3(fmu: &Path, expected: &[(String, Vec<u8>)], lib: &[u8]) -> Result<()> {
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
    check_exports(lib, &fmi3::FUNCTIONS)
}

/// One platform's build of the library and the folder each FMI version keeps it in.
/// Both FMUs carry the same binary: it exports the fmi2 and the fmi3 functions.
struct PlatformBinary {
    /// FMI 2.0's platform folder (`linux64`).
    fmi2_platform: &'static str,
    /// FMI 3.0's platform tuple (`x86_64-linux`).
    fmi3_platform: &'static str,
    /// The library's file name (`railride.so`).
    file_name: String,
    bytes: Vec<u8>,
}

/// The binaries the FMUs carry: the host platform's library (x86-64 Linux).
fn platform_binaries(lib: &Path) -> Result<Vec<PlatformBinary>> {
    Ok(vec![PlatformBinary {
        fmi2_platform: "linux64",
        fmi3_platform: "x86_64-linux",
        file_name: format!("{MODEL_IDENTIFIER}.so"),
        bytes: std::fs::read(lib).map_err(|e| format!("{}: {e}", lib.display()))?,
    }])
}

/// An FMU's entries: the model description, every platform's binary in the folder
/// `platform` names, the documentation.
fn entries(
    md: &str,
    binaries: &[PlatformBinary],
    platform: fn(&PlatformBinary) -> &'static str,
    doc: &str,
) -> Vec<(String, Vec<u8>)> {
    let mut files = vec![("modelDescription.xml".to_string(), md.as_bytes().to_vec())];
    for b in binaries {
        files.push((
            format!("binaries/{}/{}", platform(b), b.file_name),
            b.bytes.clone(),
        ));
    }
    files.push((
        "documentation/index.html".to_string(),
        doc.as_bytes().to_vec(),
    ));
    files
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

fn run() -> Result<Vec<PathBuf>> {
    let root = workspace_root();
    let lib = build_library(&root)?;
    let binaries = platform_binaries(&lib)?;
    let md = model_description();
    let md3 = fmi3::model_description();
    write(&root.join(MODEL_DESCRIPTION_PATH), &md)?;
    write(&root.join(HEADER_PATH), &header())?;
    write(&root.join(fmi3::MODEL_DESCRIPTION_PATH), &md3)?;
    write(&root.join(fmi3::HEADER_PATH), &fmi3::header())?;
    refresh_readme(&root)?;
    let target = std::env::var("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|_| root.join("target"));
    let dir = target.join("fmu");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let host = &binaries[0].bytes;

    let files = entries(&md, &binaries, |b| b.fmi2_platform, &documentation());
    let fmu = dir.join(format!("{MODEL_IDENTIFIER}.fmu"));
    zip_fmu(&fmu, &files)?;
    validate(&fmu, &files, host)?;

    let files3 = entries(&md3, &binaries, |b| b.fmi3_platform, &fmi3::documentation());
    let fmu3 = dir.join(fmi3::FMU_NAME);
    zip_fmu(&fmu3, &files3)?;
    validate_fmi3(&fmu3, &files3, host)?;
    Ok(vec![fmu, fmu3])
}

fn main() -> ExitCode {
    match run() {
        Ok(fmus) => {
            for fmu in fmus {
                println!("wrote and validated {}", fmu.display());
            }
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("fmu-build: {e}");
            ExitCode::FAILURE
        }
    }
}
