//! Status codes and the error every fallible call returns.

use std::fmt;

use demoplan_sys as sys;

/// A `dp_status` error code of demoplan.h (values fixed forever by the C ABI).
///
/// Planner outcomes (timeout, infeasible, ...) are not errors: they are reported by
/// [`crate::PlannedPath::status`] and [`crate::Trajectory::outcome`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum Status {
    /// `DP_ERR_INVALID_ARGUMENT`: an argument is wrong in a way no other code names.
    InvalidArgument,
    /// `DP_ERR_NULL_POINTER`: a required pointer was NULL.
    NullPointer,
    /// `DP_ERR_OUT_OF_RANGE`: a number or size outside its allowed range.
    OutOfRange,
    /// `DP_ERR_NOT_FINITE`: a NaN or infinite number.
    NotFinite,
    /// `DP_ERR_BAD_QUATERNION`: a zero or non-unit quaternion, or not a rotation matrix.
    BadQuaternion,
    /// `DP_ERR_IO`: a file is missing, unreadable or unwritable.
    Io,
    /// `DP_ERR_PARSE`: a file or string is malformed.
    Parse,
    /// `DP_ERR_BUFFER_TOO_SMALL`: a buffer was too small (the binding sizes its own).
    BufferTooSmall,
    /// `DP_ERR_OUT_OF_MEMORY`.
    OutOfMemory,
    /// `DP_ERR_INTERNAL`: a bug in demoplan.
    Internal,
    /// `DP_ERR_UNKNOWN_NAME`: an unknown coordinate, planner, column, link, joint...
    UnknownName,
    /// `DP_ERR_BAD_TIMESTAMPS`: timestamps that go backwards or repeat.
    BadTimestamps,
    /// `DP_ERR_TOO_FEW_POSES`: not enough data for what was asked.
    TooFewPoses,
    /// `DP_ERR_BAD_STRUCT_SIZE`: a header/library mismatch.
    BadStructSize,
    /// `DP_ERR_BAD_MESH`: an empty mesh, a NaN vertex, an index out of range...
    BadMesh,
    /// `DP_ERR_UNSUPPORTED`: a file format or feature this build cannot handle.
    Unsupported,
    /// `DP_ERR_IN_COLLISION`: a pose that must be free is in collision.
    InCollision,
    /// `DP_ERR_OUT_OF_BOUNDS`: a position outside the scene bounds or constraints.
    OutOfBounds,
    /// `DP_ERR_INVALID_STATE`: e.g. editing a committed scene, a robot without a chain.
    InvalidState,
    /// `DP_ERR_CANCELLED`: a should_stop callback asked to stop.
    Cancelled,
    /// `DP_ERR_TIMEOUT`: a time limit ran out.
    Timeout,
    /// `DP_ERR_INCONSISTENT`: inputs that contradict each other.
    Inconsistent,
    /// `DP_ERR_NO_SOLUTION`: a pipeline's planning ran and found no solution.
    NoSolution,
    /// A code this binding does not know (a newer library).
    Other(i32),
}

// One table for both directions, so a code and its variant cannot drift apart.
const TABLE: [(Status, i32); 23] = [
    (Status::InvalidArgument, sys::DP_ERR_INVALID_ARGUMENT),
    (Status::NullPointer, sys::DP_ERR_NULL_POINTER),
    (Status::OutOfRange, sys::DP_ERR_OUT_OF_RANGE),
    (Status::NotFinite, sys::DP_ERR_NOT_FINITE),
    (Status::BadQuaternion, sys::DP_ERR_BAD_QUATERNION),
    (Status::Io, sys::DP_ERR_IO),
    (Status::Parse, sys::DP_ERR_PARSE),
    (Status::BufferTooSmall, sys::DP_ERR_BUFFER_TOO_SMALL),
    (Status::OutOfMemory, sys::DP_ERR_OUT_OF_MEMORY),
    (Status::Internal, sys::DP_ERR_INTERNAL),
    (Status::UnknownName, sys::DP_ERR_UNKNOWN_NAME),
    (Status::BadTimestamps, sys::DP_ERR_BAD_TIMESTAMPS),
    (Status::TooFewPoses, sys::DP_ERR_TOO_FEW_POSES),
    (Status::BadStructSize, sys::DP_ERR_BAD_STRUCT_SIZE),
    (Status::BadMesh, sys::DP_ERR_BAD_MESH),
    (Status::Unsupported, sys::DP_ERR_UNSUPPORTED),
    (Status::InCollision, sys::DP_ERR_IN_COLLISION),
    (Status::OutOfBounds, sys::DP_ERR_OUT_OF_BOUNDS),
    (Status::InvalidState, sys::DP_ERR_INVALID_STATE),
    (Status::Cancelled, sys::DP_ERR_CANCELLED),
    (Status::Timeout, sys::DP_ERR_TIMEOUT),
    (Status::Inconsistent, sys::DP_ERR_INCONSISTENT),
    (Status::NoSolution, sys::DP_ERR_NO_SOLUTION),
];

impl Status {
    /// The status of a negative `dp_status` code.
    pub fn from_code(code: i32) -> Status {
        TABLE
            .iter()
            .find(|(_, c)| *c == code)
            .map(|(s, _)| *s)
            .unwrap_or(Status::Other(code))
    }

    /// The `dp_status` code (negative).
    pub fn code(self) -> i32 {
        match self {
            Status::Other(code) => code,
            known => TABLE
                .iter()
                .find(|(s, _)| *s == known)
                .map(|(_, c)| *c)
                .unwrap(),
        }
    }

    /// The library's static description, e.g. `"DP_ERR_PARSE: malformed input"`.
    pub fn description(self) -> String {
        // SAFETY: dp_status_string returns static text, never NULL.
        crate::ffi::string_from(unsafe { sys::dp_status_string(self.code()) }).unwrap_or_default()
    }
}

/// A failed demoplan call: the status and the library's message (`dp_last_error()`),
/// which names the argument, index, row, column or field at fault.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Error {
    status: Status,
    message: String,
}

impl Error {
    /// An error with the given status and message.
    pub fn new(status: Status, message: impl Into<String>) -> Error {
        Error {
            status,
            message: message.into(),
        }
    }

    /// The status code.
    pub fn status(&self) -> Status {
        self.status
    }

    /// The message: the library's `dp_last_error()` text, or the binding's own for an
    /// argument it rejected before calling the library (e.g. a string with a NUL byte).
    pub fn message(&self) -> &str {
        &self.message
    }
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} ({}): {}",
            self.status.description(),
            self.status.code(),
            self.message
        )
    }
}

impl std::error::Error for Error {}

/// The result of every fallible call of this crate.
pub type Result<T> = std::result::Result<T, Error>;

/// Ok for DP_OK, else the error with this thread's last message (read at once, before
/// any other demoplan call can replace it).
pub(crate) fn check(status: sys::dp_status) -> Result<()> {
    if status == sys::DP_OK {
        return Ok(());
    }
    // SAFETY: dp_last_error never returns NULL; the text is copied before the next call.
    let message = crate::ffi::string_from(unsafe { sys::dp_last_error() }).unwrap_or_default();
    Err(Error::new(Status::from_code(status), message))
}

/// An error for an argument the binding rejects itself.
pub(crate) fn invalid(message: impl Into<String>) -> Error {
    Error::new(Status::InvalidArgument, message)
}
