//! Gives this crate's tests and examples an rpath to the library folder that
//! demoplan-sys found (DEP_DEMOPLAN_LIBDIR), so they run without LD_LIBRARY_PATH.
fn main() {
    println!("cargo:rerun-if-env-changed=DEP_DEMOPLAN_LIBDIR");
    if let Ok(dir) = std::env::var("DEP_DEMOPLAN_LIBDIR") {
        println!("cargo:rustc-link-arg=-Wl,-rpath,{}", dir);
    }
}
