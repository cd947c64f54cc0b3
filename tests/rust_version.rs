//! `rust-version` in Cargo.toml is the true minimum and stays it: the larger of what the
//! code needs itself and the newest rust-version any package in the workspace's
//! dependency graph declares (all members, dev-dependencies included, from `cargo
//! metadata`). A dependency update that needs a newer Rust fails here until Cargo.toml
//! says so; so does a declaration above what anything needs. Std APIs newer than the
//! declaration are clippy's `incompatible_msrv` (CI denies warnings).
#![cfg(all(target_arch = "x86_64", target_os = "linux"))]

use serde_json::Value;
use std::process::Command;

/// What the code itself needs: let chains (`if let ... && let ...`, edition 2024),
/// stable in 1.88.
const CODE_NEEDS: (u32, u32, u32) = (1, 88, 0);

fn parse(v: &str) -> (u32, u32, u32) {
    let mut parts = v.split('.').map(|p| {
        p.parse::<u32>()
            .unwrap_or_else(|_| panic!("rust-version {v:?} is not a version"))
    });
    let major = parts.next().unwrap();
    let minor = parts.next().unwrap_or(0);
    let patch = parts.next().unwrap_or(0);
    assert!(parts.next().is_none(), "rust-version {v:?}");
    (major, minor, patch)
}

fn show((major, minor, patch): (u32, u32, u32)) -> String {
    if patch == 0 {
        format!("{major}.{minor}")
    } else {
        format!("{major}.{minor}.{patch}")
    }
}

#[test]
fn rust_version_is_the_newest_that_the_code_or_a_dependency_needs() {
    let out = Command::new(env!("CARGO"))
        .args(["metadata", "--format-version", "1"])
        // the platform the crate is built for; other platforms' packages may not even
        // be downloaded
        .args(["--filter-platform", "x86_64-unknown-linux-gnu"])
        .arg("--manifest-path")
        .arg(concat!(env!("CARGO_MANIFEST_DIR"), "/Cargo.toml"))
        .output()
        .expect("cargo runs");
    assert!(
        out.status.success(),
        "cargo metadata: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    let metadata: Value = serde_json::from_slice(&out.stdout).unwrap();
    let ours = parse(env!("CARGO_PKG_RUST_VERSION"));
    let members: Vec<&str> = metadata["workspace_members"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m.as_str().unwrap())
        .collect();
    let mut newest = (CODE_NEEDS, "the code itself (let chains)".to_string());
    for package in metadata["packages"].as_array().unwrap() {
        let name = package["name"].as_str().unwrap();
        let id = package["id"].as_str().unwrap();
        let declared = package["rust_version"].as_str().map(parse);
        if members.contains(&id) {
            assert_eq!(
                declared,
                Some(ours),
                "workspace member {name} must declare the workspace's rust-version \
                 (rust-version.workspace = true)"
            );
            continue;
        }
        if let Some(v) = declared.filter(|v| *v > newest.0) {
            let version = package["version"].as_str().unwrap();
            newest = (v, format!("{name} {version}"));
        }
    }
    assert!(
        members.len() >= 3,
        "railride, fmu-build and hosts: {members:?}"
    );
    assert_eq!(
        ours,
        newest.0,
        "Cargo.toml declares rust-version {}, but the newest that anything needs is {} \
         ({}): declare that",
        show(ours),
        show(newest.0),
        newest.1
    );
}
