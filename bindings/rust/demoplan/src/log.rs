//! The process-wide log sink (`dp_set_log_callback`) as a Rust closure.
//!
//! The library holds one C trampoline of this module, never a Rust pointer: the closure
//! lives in a static slot the trampoline reads, so replacing or removing it while a
//! message is being delivered on another thread is safe (that delivery finishes with the
//! closure it took). The sink is process-wide, as in the C API.

use std::os::raw::{c_char, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::{Arc, Mutex};

use demoplan_sys as sys;

use crate::error::{check, Result};
use crate::ffi::string_from;

/// A message's level (`DP_LOG_*`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum LogLevel {
    /// Details of a computation.
    Debug,
    /// What a call did (e.g. a file's units).
    Info,
    /// Something the caller should look at (a dropped primitive, an unused field).
    Warning,
    /// A failure (also reported by the call's status).
    Error,
}

impl LogLevel {
    fn code(self) -> i32 {
        match self {
            LogLevel::Debug => sys::DP_LOG_DEBUG,
            LogLevel::Info => sys::DP_LOG_INFO,
            LogLevel::Warning => sys::DP_LOG_WARNING,
            LogLevel::Error => sys::DP_LOG_ERROR,
        }
    }

    fn from_code(code: i32) -> LogLevel {
        match code {
            c if c <= sys::DP_LOG_DEBUG => LogLevel::Debug,
            sys::DP_LOG_INFO => LogLevel::Info,
            sys::DP_LOG_WARNING => LogLevel::Warning,
            _ => LogLevel::Error,
        }
    }
}

type Sink = Arc<dyn Fn(LogLevel, &str) + Send + Sync>;

// The closure messages go to; locked only to clone or swap it, never while the closure
// runs (which may itself call demoplan and log).
static SINK: Mutex<Option<Sink>> = Mutex::new(None);
// Serialises the setters, so the library's sink and SINK change together. The library
// call is made without SINK locked: a message it logged would otherwise wait for it.
static SETTER: Mutex<()> = Mutex::new(());

fn lock<T>(m: &Mutex<T>) -> std::sync::MutexGuard<'_, T> {
    m.lock().unwrap_or_else(|poisoned| poisoned.into_inner())
}

unsafe extern "C" fn deliver(level: i32, message: *const c_char, _user: *mut c_void) {
    let sink = lock(&SINK).clone();
    if let Some(sink) = sink {
        let text = string_from(message).unwrap_or_default();
        // A panic must not unwind into the library's caller; the message is lost.
        let _ = catch_unwind(AssertUnwindSafe(|| sink(LogLevel::from_code(level), &text)));
    }
}

/// Sends the library's messages at `min_level` and above to `sink`, from whichever
/// thread calls into demoplan (hence `Send + Sync`). It replaces the previous sink. A
/// panic in `sink` is caught and the message dropped.
pub fn set_log_callback(
    sink: impl Fn(LogLevel, &str) + Send + Sync + 'static,
    min_level: LogLevel,
) -> Result<()> {
    let _setter = lock(&SETTER);
    *lock(&SINK) = Some(Arc::new(sink));
    // SAFETY: deliver is a plain function for the life of the process; user is unused.
    check(unsafe {
        sys::dp_set_log_callback(Some(deliver), std::ptr::null_mut(), min_level.code())
    })
}

/// Restores the default sink, which discards everything.
pub fn clear_log_callback() -> Result<()> {
    let _setter = lock(&SETTER);
    // SAFETY: NULL restores the library's default.
    let status =
        check(unsafe { sys::dp_set_log_callback(None, std::ptr::null_mut(), sys::DP_LOG_ERROR) });
    *lock(&SINK) = None;
    status
}
