//! A long call's frame-progress closure and stop flag as the C API's two callbacks, which
//! share one `user` pointer (`dp_capture`, `dp_calibrate_rig`).

use std::any::Any;
use std::os::raw::{c_int, c_void};
use std::panic::{catch_unwind, resume_unwind, AssertUnwindSafe};
use std::sync::atomic::{AtomicBool, Ordering};

use demoplan_sys as sys;

/// A caller's progress closure: (items done, items in all when known).
pub(crate) type FrameProgress<'p> = &'p mut dyn FnMut(u64, Option<u64>);

/// What the callbacks' `user` points at during one call: the stop flag, the progress
/// closure, and a panic of the closure, kept to be resumed once the C call has returned
/// (it must never unwind through C).
pub(crate) struct FrameCallbacks<'s, 'p> {
    stop: Option<&'s AtomicBool>,
    progress: Option<FrameProgress<'p>>,
    panic: Option<Box<dyn Any + Send>>,
}

unsafe extern "C" fn should_stop(user: *mut c_void) -> c_int {
    // SAFETY: user is the FrameCallbacks of a call still running (see raw()).
    let cb = &*(user as *const FrameCallbacks);
    let stop = cb.stop.map_or(false, |f| f.load(Ordering::Relaxed));
    (stop || cb.panic.is_some()) as c_int
}

unsafe extern "C" fn progress(done: i64, total: i64, user: *mut c_void) {
    // SAFETY: as above; the library calls progress on the calling thread only, never at
    // the same time as should_stop.
    let cb = &mut *(user as *mut FrameCallbacks);
    if cb.panic.is_some() {
        return;
    }
    if let Some(f) = cb.progress.as_mut() {
        let total = u64::try_from(total).ok();
        if let Err(p) = catch_unwind(AssertUnwindSafe(|| f(done.max(0) as u64, total))) {
            cb.panic = Some(p);
        }
    }
}

impl<'s, 'p> FrameCallbacks<'s, 'p> {
    pub(crate) fn new(
        stop: Option<&'s AtomicBool>,
        progress: Option<FrameProgress<'p>>,
    ) -> FrameCallbacks<'s, 'p> {
        FrameCallbacks {
            stop,
            progress,
            panic: None,
        }
    }

    /// (should_stop, progress, user) for the C call, valid while self lives and is not
    /// moved. should_stop is set with a stop flag or a progress closure (whose panic must
    /// end the call), so the library then polls it, running the work on a worker thread;
    /// with neither, both are None and the call runs on this thread.
    pub(crate) fn raw(
        &mut self,
    ) -> (
        sys::dp_should_stop_fn,
        sys::dp_frame_progress_fn,
        *mut c_void,
    ) {
        let has_progress = self.progress.is_some();
        let stop_fn: sys::dp_should_stop_fn = if self.stop.is_some() || has_progress {
            Some(should_stop)
        } else {
            None
        };
        let progress_fn: sys::dp_frame_progress_fn =
            if has_progress { Some(progress) } else { None };
        (
            stop_fn,
            progress_fn,
            self as *mut FrameCallbacks as *mut c_void,
        )
    }

    /// After the C call: resumes a panic of the progress closure.
    pub(crate) fn finish(mut self) {
        if let Some(p) = self.panic.take() {
            resume_unwind(p);
        }
    }
}
