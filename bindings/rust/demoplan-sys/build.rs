//! Links libdemoplan. The folder comes from DEMOPLAN_LIB_DIR (a build tree's `src/`, an
//! install's lib folder), else from `pkg-config --variable=libdir demoplan` (honours
//! PKG_CONFIG_PATH), else the linker's default search path. With a folder, binaries get
//! an rpath to it so they run without LD_LIBRARY_PATH, and the folder is passed on to
//! the build scripts of dependent crates as DEP_DEMOPLAN_LIBDIR (for their rpath: a
//! build script's link arguments reach only its own package's binaries).
use std::env;
use std::process::Command;

fn pkg_config_libdir() -> Option<String> {
    let out = Command::new("pkg-config")
        .args(["--variable=libdir", "demoplan"])
        .output()
        .ok()?;
    let dir = String::from_utf8(out.stdout).ok()?.trim().to_string();
    (out.status.success() && !dir.is_empty()).then(|| dir)
}

fn main() {
    println!("cargo:rerun-if-env-changed=DEMOPLAN_LIB_DIR");
    println!("cargo:rerun-if-env-changed=PKG_CONFIG_PATH");
    let dir = env::var("DEMOPLAN_LIB_DIR")
        .ok()
        .filter(|d| !d.is_empty())
        .or_else(pkg_config_libdir);
    if let Some(dir) = dir {
        // pkg-config's relocatable libdir has "..": the rpath gets the real folder.
        let dir = std::fs::canonicalize(&dir).map_or(dir, |d| d.display().to_string());
        println!("cargo:rustc-link-search=native={}", dir);
        println!("cargo:rustc-link-arg=-Wl,-rpath,{}", dir);
        println!("cargo:libdir={}", dir);
    }
    println!("cargo:rustc-link-lib=dylib=demoplan");
}
