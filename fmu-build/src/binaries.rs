//! Checks of a built library, before it goes into an FMU: it exports exactly the FMI
//! functions (`nm -D` for ELF, `objdump -p` for PE), and the Windows DLL imports only
//! DLLs that every Windows has (no MinGW runtime such as libgcc_s_seh-1.dll or
//! libwinpthread-1.dll that an FMU would have to carry).

use std::path::Path;
use std::process::Command;

use crate::platform::Platform;
use crate::{FMI2_FUNCTIONS, fmi3};

type Result<T> = std::result::Result<T, String>;

/// DLLs of Windows itself (lower case). Rust's std links its C runtime and unwinder
/// statically on windows-gnu; what remains are these.
pub const SYSTEM_DLLS: &[&str] = &[
    "kernel32.dll",
    "ntdll.dll",
    "msvcrt.dll",
    "ucrtbase.dll",
    "bcrypt.dll",
    "bcryptprimitives.dll",
    "advapi32.dll",
    "userenv.dll",
    "ws2_32.dll",
    "user32.dll",
    "shell32.dll",
    "ole32.dll",
];

/// Whether a DLL name is part of Windows (also the `api-ms-win-*` API sets).
pub fn is_system_dll(name: &str) -> bool {
    let lower = name.to_ascii_lowercase();
    SYSTEM_DLLS.contains(&lower.as_str()) || lower.starts_with("api-ms-win-")
}

/// Every function the library exports (sorted): the FMI 2.0 and the FMI 3.0 functions;
/// both FMUs carry the same library.
pub fn expected_exports() -> Vec<String> {
    let mut names: Vec<String> = FMI2_FUNCTIONS
        .iter()
        .chain(fmi3::FUNCTIONS.iter())
        .map(|s| s.to_string())
        .collect();
    names.sort();
    names
}

fn output(program: &str, args: &[&str], file: &Path) -> Result<String> {
    let out = Command::new(program)
        .args(args)
        .arg(file)
        .output()
        .map_err(|e| format!("cannot run {program} (binutils for the platform): {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "{program} {args:?} {}: {}",
            file.display(),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// The binutils of a platform (`nm`, `objdump`).
fn tool(platform: Platform, name: &str) -> String {
    match platform {
        Platform::X86_64Linux => name.to_string(),
        Platform::X86_64Windows => format!("x86_64-w64-mingw32-{name}"),
        Platform::Aarch64Linux => format!("aarch64-linux-gnu-{name}"),
    }
}

/// The defined dynamic text symbols of an ELF library, sorted.
pub fn elf_exports(platform: Platform, lib: &Path) -> Result<Vec<String>> {
    let text = output(&tool(platform, "nm"), &["-D", "--defined-only"], lib)?;
    let mut names = Vec::new();
    for line in text.lines() {
        let fields: Vec<&str> = line.split_whitespace().collect();
        match fields.as_slice() {
            [_, "T", name] => names.push(name.to_string()),
            [_, kind, name] => return Err(format!("{name} is exported as a {kind} symbol")),
            _ => {}
        }
    }
    names.sort();
    Ok(names)
}

/// The `NEEDED` libraries of an ELF library.
pub fn elf_needed(platform: Platform, lib: &Path) -> Result<Vec<String>> {
    let text = output(&tool(platform, "objdump"), &["-p"], lib)?;
    Ok(text
        .lines()
        .filter_map(|l| l.trim().strip_prefix("NEEDED"))
        .map(|n| n.trim().to_string())
        .collect())
}

/// (exported names sorted, imported DLLs) of a PE library from `objdump -p`.
pub fn pe_exports_and_imports(lib: &Path) -> Result<(Vec<String>, Vec<String>)> {
    let text = output(&tool(Platform::X86_64Windows, "objdump"), &["-p"], lib)?;
    Ok(parse_pe(&text))
}

/// Parses `objdump -p` of a PE file: the name pointer table's entries
/// (`\t[   0] fmi2CancelStep`) and the `DLL Name:` lines.
pub fn parse_pe(text: &str) -> (Vec<String>, Vec<String>) {
    let mut exports = Vec::new();
    let mut imports = Vec::new();
    let mut in_names = false;
    for line in text.lines() {
        let t = line.trim();
        if t.starts_with("[Ordinal/Name Pointer] Table") {
            in_names = true;
            continue;
        }
        if in_names {
            match t.strip_prefix('[').and_then(|r| r.split_once(']')) {
                Some((_, name)) => exports.push(name.trim().to_string()),
                None => in_names = false,
            }
        }
        if let Some(dll) = t.strip_prefix("DLL Name:") {
            imports.push(dll.trim().to_string());
        }
    }
    exports.sort();
    (exports, imports)
}

/// The checks of one platform's library.
pub fn check(platform: Platform, lib: &Path) -> Result<()> {
    let expected = expected_exports();
    let exported = match platform {
        Platform::X86_64Windows => {
            let (exports, imports) = pe_exports_and_imports(lib)?;
            if let Some(bad) = imports.iter().find(|d| !is_system_dll(d)) {
                return Err(format!(
                    "{} imports {bad}, which is not part of Windows (imports: {})",
                    lib.display(),
                    imports.join(", ")
                ));
            }
            exports
        }
        _ => elf_exports(platform, lib)?,
    };
    if exported != expected {
        let missing: Vec<&String> = expected.iter().filter(|f| !exported.contains(f)).collect();
        let extra: Vec<&String> = exported.iter().filter(|f| !expected.contains(f)).collect();
        return Err(format!(
            "{} ({}) does not export exactly the FMI functions: missing {missing:?}, extra \
             {extra:?}",
            lib.display(),
            platform.name()
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn objdump_export_and_import_tables_parse() {
        let text = "\
The Import Tables (interpreted .idata section contents)
 vma:            Hint    Time      Forward  DLL       First
\tDLL Name: KERNEL32.dll
\tvma:  Hint/Ord Member-Name Bound-To
\t2a0d0\t  123  AddVectoredExceptionHandler

\tDLL Name: api-ms-win-core-synch-l1-2-0.dll

[Ordinal/Name Pointer] Table
\t[   0] fmi2CancelStep
\t[   1] fmi2DeSerializeFMUstate

The Function Table (interpreted .pdata section contents)
";
        let (exports, imports) = parse_pe(text);
        assert_eq!(exports, ["fmi2CancelStep", "fmi2DeSerializeFMUstate"]);
        assert_eq!(
            imports,
            ["KERNEL32.dll", "api-ms-win-core-synch-l1-2-0.dll"]
        );
        assert!(imports.iter().all(|d| is_system_dll(d)));
        assert!(!is_system_dll("libgcc_s_seh-1.dll"));
        assert!(!is_system_dll("libwinpthread-1.dll"));
    }
}
