//! Stop flags: a caller's `Arc<AtomicBool>` as the C API's should_stop callback.

use std::os::raw::{c_int, c_void};
use std::ptr;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use demoplan_sys as sys;

/// A def's optional stop flag; the def keeps it alive while a call polls it.
#[derive(Clone, Default)]
pub(crate) struct StopFlag(Option<Arc<AtomicBool>>);

// Polled by the library on the calling thread; reads the flag that `user` points at.
unsafe extern "C" fn poll_stop_flag(user: *mut c_void) -> c_int {
    // SAFETY: user is the AtomicBool of a StopFlag that outlives the call (see raw()).
    let flag = &*(user as *const AtomicBool);
    flag.load(Ordering::Relaxed) as c_int
}

impl StopFlag {
    pub(crate) fn set(&mut self, flag: Arc<AtomicBool>) {
        self.0 = Some(flag);
    }

    /// The flag, if one was set.
    pub(crate) fn get(&self) -> Option<&AtomicBool> {
        self.0.as_deref()
    }

    /// (should_stop, user) for a def struct: the callback and the flag's address, valid
    /// while this StopFlag lives; (None, NULL) without a flag.
    pub(crate) fn raw(&self) -> (sys::dp_should_stop_fn, *mut c_void) {
        match &self.0 {
            Some(f) => (Some(poll_stop_flag), Arc::as_ptr(f) as *mut c_void),
            None => (None, ptr::null_mut()),
        }
    }
}
