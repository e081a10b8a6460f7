//! Library and header versions.

use demoplan_sys as sys;

use crate::ffi::string_from;

/// The header version this crate was generated from, `MAJOR*10000 + MINOR*100 + PATCH`.
pub const HEADER_VERSION: u32 = sys::DP_VERSION_NUMBER as u32;

/// Version of the library actually loaded, as [`HEADER_VERSION`] counts it.
pub fn version_number() -> u32 {
    // SAFETY: no arguments; thread-safe.
    unsafe { sys::dp_version_number() }
}

/// Version of the loaded library, "MAJOR.MINOR.PATCH".
pub fn version_string() -> String {
    // SAFETY: static storage, never NULL.
    string_from(unsafe { sys::dp_version_string() }).unwrap_or_default()
}
