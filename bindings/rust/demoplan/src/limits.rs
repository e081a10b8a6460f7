//! Input size limits (`dp_set_input_limit`): the largest file of each kind any load in
//! the process reads, files named inside other files included.

use demoplan_sys as sys;

use crate::error::{check, Result};

/// A kind of input file (`DP_INPUT_*`), each with its own limit.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum InputKind {
    /// Pose CSV and timestamps files (default 256 MiB).
    Csv,
    /// Scene, path, task, marker-object and rig JSON (default 256 MiB).
    Json,
    /// URDF and SRDF (default 64 MiB).
    Xml,
    /// Mesh files, glTF's .bin files included (default 1 GiB).
    Mesh,
    /// Camera calibration and dictionary files (default 16 MiB).
    Calibration,
    /// One image file (default 1 GiB).
    Image,
}

impl InputKind {
    fn code(self) -> i32 {
        match self {
            InputKind::Csv => sys::DP_INPUT_CSV,
            InputKind::Json => sys::DP_INPUT_JSON,
            InputKind::Xml => sys::DP_INPUT_XML,
            InputKind::Mesh => sys::DP_INPUT_MESH,
            InputKind::Calibration => sys::DP_INPUT_CALIBRATION,
            InputKind::Image => sys::DP_INPUT_IMAGE,
        }
    }
}

/// Sets the limit of `kind` in bytes for every later load in the process (0 restores
/// the default). Process-wide: set it once at start-up. A larger file is `Io` naming it,
/// found before it is read.
pub fn set_input_limit(kind: InputKind, max_bytes: u64) -> Result<()> {
    // SAFETY: a plain call; the kind is one the library knows.
    check(unsafe { sys::dp_set_input_limit(kind.code(), max_bytes) })
}

/// The limit of `kind` in bytes.
pub fn input_limit(kind: InputKind) -> u64 {
    // SAFETY: a plain call.
    unsafe { sys::dp_input_limit(kind.code()) }
}
