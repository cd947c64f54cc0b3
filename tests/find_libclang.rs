//! scripts/find-libclang.sh, the check that decides whether scripts/system-deps.sh installs
//! libclang, against fake directory trees: it must find what bindgen (clang-sys 1.9.1 at
//! run time) would load, and only if that really is libclang. Stubs built with
//! `gcc -shared` stand in for the libraries: one exports `clang_createIndex`, one does not.
//! The fresh Debian image that broke `scripts/test.sh` held only libclang-cpp.so.14, which
//! the old check (`libclang*.so*`) took for libclang.

use std::os::unix::fs::symlink;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// A fresh scratch directory for one test (tests run in parallel).
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("railride-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// A shared library built from `source` at `path` (directories created).
fn stub(path: &Path, source: &str) {
    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
    let c = path.with_extension("stub.c");
    std::fs::write(&c, source).unwrap();
    let out = Command::new("gcc")
        .args(["-shared", "-fPIC", "-o"])
        .arg(path)
        .arg(&c)
        .output()
        .expect("gcc is installed");
    assert!(
        out.status.success(),
        "gcc: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::remove_file(c).unwrap();
}

/// A stub that is libclang as far as bindgen's first call goes.
fn libclang(path: &Path) {
    stub(
        path,
        "void *clang_createIndex(int a, int b) { (void)a; (void)b; return 0; }\n",
    );
}

/// A shared library that is not libclang.
fn not_libclang(path: &Path) {
    stub(path, "int something_else(void) { return 0; }\n");
}

/// Runs `script` with `--root tree` and a controlled environment: no LIBCLANG_PATH,
/// LD_LIBRARY_PATH (cargo sets one for tests) or LIBRARY_PATH, and no llvm-config (the
/// machine's own would point at its real LLVM), unless `env` sets them.
fn run(script: &str, args: &[&str], tree: &Path, env: &[(&str, &str)]) -> Output {
    let mut c = Command::new(root().join("scripts").join(script));
    c.args(args).arg("--root").arg(tree);
    for v in ["LIBCLANG_PATH", "LD_LIBRARY_PATH", "LIBRARY_PATH"] {
        c.env_remove(v);
    }
    c.env("LLVM_CONFIG_PATH", tree.join("no-llvm-config"));
    for (k, v) in env {
        c.env(k, v);
    }
    c.output().expect("bash runs the script")
}

fn find(tree: &Path, env: &[(&str, &str)]) -> (i32, String, String) {
    let out = run("find-libclang.sh", &[], tree, env);
    (
        out.status.code().expect("exited"),
        String::from_utf8_lossy(&out.stdout).trim().to_string(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

fn found(tree: &Path, env: &[(&str, &str)]) -> PathBuf {
    let (code, stdout, stderr) = find(tree, env);
    assert_eq!(code, 0, "not found: {stderr}");
    PathBuf::from(stdout)
}

fn not_found(tree: &Path, env: &[(&str, &str)], expected_code: i32) -> String {
    let (code, stdout, stderr) = find(tree, env);
    assert_eq!(code, expected_code, "found {stdout:?} ({stderr})");
    assert!(stdout.is_empty(), "{stdout}");
    stderr
}

#[test]
fn the_fresh_image_with_only_libclang_cpp_has_no_libclang() {
    let tree = scratch("libclang-cpp-only");
    // even one that exports clang_createIndex: bindgen skips every name with "-cpp."
    libclang(&tree.join("usr/lib/llvm-14/lib/libclang-cpp.so.14"));
    libclang(&tree.join("usr/lib/x86_64-linux-gnu/libclang-cpp.so.14"));
    let why = not_found(&tree, &[], 1);
    assert!(why.contains("no libclang"), "{why}");
    // and system-deps installs it
    let out = run("system-deps.sh", &["--dry-run"], &tree, &[]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        text.contains("libclang1-14") && text.contains("libclang-common-14-dev"),
        "{text}"
    );
    let _ = std::fs::remove_dir_all(&tree);
}

#[test]
fn a_libclang_so_1_that_exports_clang_create_index_is_found() {
    let tree = scratch("libclang-so-1");
    libclang(&tree.join("usr/lib/llvm-14/lib/libclang.so.1"));
    libclang(&tree.join("usr/lib/llvm-14/lib/libclang-cpp.so.14"));
    assert_eq!(
        found(&tree, &[]),
        tree.join("usr/lib/llvm-14/lib/libclang.so.1")
    );
    let out = run("system-deps.sh", &["--dry-run"], &tree, &[]);
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(text.starts_with("missing:"), "{text}");
    assert!(!text.contains("libclang"), "{text}");
    let _ = std::fs::remove_dir_all(&tree);
}

#[test]
fn a_libclang_so_1_without_clang_create_index_is_not_libclang() {
    let tree = scratch("libclang-stub");
    not_libclang(&tree.join("usr/lib/x86_64-linux-gnu/libclang.so.1"));
    let why = not_found(&tree, &[], 1);
    assert!(why.contains("does not export clang_createIndex"), "{why}");
    let _ = std::fs::remove_dir_all(&tree);
}

#[test]
fn the_file_bindgen_picks_decides_the_highest_version_first() {
    // bindgen loads the highest version it reads from the names: libclang-15.so over
    // libclang.so.1, whatever the directories
    let tree = scratch("libclang-versions");
    libclang(&tree.join("usr/lib/llvm-14/lib/libclang.so.1"));
    not_libclang(&tree.join("usr/local/lib/libclang-15.so"));
    let why = not_found(&tree, &[], 1);
    assert!(why.contains("libclang-15.so"), "{why}");
    // the other way round it is found
    let tree2 = scratch("libclang-versions-2");
    not_libclang(&tree2.join("usr/lib/llvm-14/lib/libclang.so.1"));
    libclang(&tree2.join("usr/local/lib/libclang-15.so"));
    assert_eq!(
        found(&tree2, &[]),
        tree2.join("usr/local/lib/libclang-15.so")
    );
    // a symlink counts as the file it names; a dangling one, or a file that is not a
    // 64-bit ELF library (a linker script), does not count, whatever its version
    let tree3 = scratch("libclang-symlink");
    libclang(&tree3.join("store/libclang-real.so"));
    let lib = tree3.join("usr/lib/llvm-14/lib");
    std::fs::create_dir_all(&lib).unwrap();
    symlink(
        "../../../../store/libclang-real.so",
        lib.join("libclang.so.1"),
    )
    .unwrap();
    symlink("../../../../store/gone.so", lib.join("libclang.so.2")).unwrap();
    std::fs::write(tree3.join("usr/lib/libclang-99.so"), "INPUT(-lclang)\n").unwrap();
    assert_eq!(found(&tree3, &[]), lib.join("libclang.so.1"));
    for t in [tree, tree2, tree3] {
        let _ = std::fs::remove_dir_all(t);
    }
}

#[test]
fn libclang_path_is_the_only_place_bindgen_looks_when_it_is_set() {
    let tree = scratch("libclang-path");
    libclang(&tree.join("usr/lib/llvm-14/lib/libclang.so.1"));
    let own = tree.join("opt/clang/lib");
    libclang(&own.join("libclang.so.13"));
    not_libclang(&own.join("libclang.so.20"));
    let dir = own.to_str().unwrap();
    // a directory: its highest version, here not libclang
    let why = not_found(&tree, &[("LIBCLANG_PATH", dir)], 2);
    assert!(why.contains("libclang.so.20"), "{why}");
    // a file: exactly that one
    let file = own.join("libclang.so.13");
    assert_eq!(
        found(&tree, &[("LIBCLANG_PATH", file.to_str().unwrap())]),
        file
    );
    // a directory without libclang: not found, although the tree has one, and
    // system-deps says so instead of installing a libclang that bindgen would not see
    let empty = tree.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    let env = [("LIBCLANG_PATH", empty.to_str().unwrap())];
    not_found(&tree, &env, 2);
    let out = run("system-deps.sh", &["--dry-run"], &tree, &env);
    assert!(!out.status.success());
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("LIBCLANG_PATH"), "{err}");
    // unset, the tree's own is found
    assert_eq!(
        found(&tree, &[]),
        tree.join("usr/lib/llvm-14/lib/libclang.so.1")
    );
    let _ = std::fs::remove_dir_all(&tree);
}

#[test]
fn llvm_config_and_ld_library_path_are_searched() {
    let tree = scratch("libclang-llvm-config");
    let prefix = tree.join("opt/llvm-18");
    libclang(&prefix.join("lib/libclang.so.18.1"));
    let llvm_config = tree.join("llvm-config");
    std::fs::write(
        &llvm_config,
        format!("#!/bin/sh\necho {}\n", prefix.display()),
    )
    .unwrap();
    Command::new("chmod")
        .arg("+x")
        .arg(&llvm_config)
        .status()
        .unwrap();
    assert_eq!(
        found(
            &tree,
            &[("LLVM_CONFIG_PATH", llvm_config.to_str().unwrap())]
        ),
        prefix.join("lib/libclang.so.18.1")
    );
    not_found(&tree, &[], 1);
    let lib = prefix.join("lib");
    let path = format!("/nonexistent::{}", lib.display());
    assert_eq!(
        found(&tree, &[("LD_LIBRARY_PATH", &path)]),
        lib.join("libclang.so.18.1")
    );
    let _ = std::fs::remove_dir_all(&tree);
}
