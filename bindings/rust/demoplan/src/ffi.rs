//! The binding's plumbing over demoplan-sys: strings, paths, buffers and handles. Every
//! `unsafe` of the crate lives next to a call of the C API; none is public.

use std::ffi::{CStr, CString};
use std::os::raw::c_char;
use std::os::unix::ffi::OsStrExt;
use std::path::Path;
use std::ptr::{self, NonNull};

use demoplan_sys as sys;

use crate::error::{check, invalid, Error, Result, Status};
use crate::poses::Pose;

/// A library-owned string copied into Rust (None for NULL); invalid UTF-8 is replaced.
pub(crate) fn string_from(p: *const c_char) -> Option<String> {
    if p.is_null() {
        return None;
    }
    // SAFETY: the library's strings are NUL-terminated and live at least until the next
    // call on this thread; the text is copied here.
    Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
}

/// A Rust string for the C API; a NUL byte inside is the caller's error.
pub(crate) fn c_string(what: &str, s: &str) -> Result<CString> {
    CString::new(s).map_err(|_| invalid(format!("{} contains a NUL byte", what)))
}

/// A file path for the C API (the bytes of the OS string, as the library opens them).
pub(crate) fn c_path(p: &Path) -> Result<CString> {
    CString::new(p.as_os_str().as_bytes())
        .map_err(|_| invalid(format!("path {:?} contains a NUL byte", p)))
}

/// File paths for the C API, one string each.
pub(crate) fn c_paths(paths: &[impl AsRef<Path>]) -> Result<Vec<CString>> {
    paths.iter().map(|p| c_path(p.as_ref())).collect()
}

/// The pointers of C strings, as an array argument `const char *const *` (valid while
/// the strings are).
pub(crate) fn c_ptrs(strings: &[CString]) -> Vec<*const c_char> {
    strings.iter().map(|c| c.as_ptr()).collect()
}

/// Pointer of an optional C string (NULL for None).
pub(crate) fn opt_ptr(s: &Option<CString>) -> *const c_char {
    s.as_ref().map_or(ptr::null(), |c| c.as_ptr())
}

/// Pointer of an optional array (NULL for None).
pub(crate) fn opt_slice_ptr(v: &Option<Vec<f64>>) -> *const f64 {
    v.as_ref().map_or(ptr::null(), |v| v.as_ptr())
}

/// Poses as the C API's flat n*7 array ([f64; 7] is laid out as 7 contiguous doubles).
pub(crate) fn poses_ptr(poses: &[Pose]) -> *const f64 {
    poses.as_ptr() as *const f64
}

/// Reads a buffer with the header's rule: a NULL buffer asks for the count, then a
/// buffer of that many items is filled. `fill` calls the C function.
pub(crate) fn read_items<T: Copy>(
    zero: T,
    mut fill: impl FnMut(*mut T, usize, &mut usize) -> sys::dp_status,
) -> Result<Vec<T>> {
    let mut count = 0usize;
    check(fill(ptr::null_mut(), 0, &mut count))?;
    let mut out = vec![zero; count];
    if count > 0 {
        check(fill(out.as_mut_ptr(), count, &mut count))?;
        out.truncate(count);
    }
    Ok(out)
}

/// Calls a C constructor that writes a handle to `*out`; Ok only with a non-NULL handle.
pub(crate) fn out_handle<R>(
    make: impl FnOnce(&mut *mut R) -> sys::dp_status,
) -> Result<NonNull<R>> {
    let mut p: *mut R = ptr::null_mut();
    check(make(&mut p))?;
    NonNull::new(p).ok_or_else(|| Error::new(Status::Internal, "DP_OK with a NULL handle"))
}

/// `count` rows of `width` values from a flat row-major array.
pub(crate) fn rows(flat: &[f64], width: usize) -> Vec<Vec<f64>> {
    if width == 0 {
        return Vec::new();
    }
    flat.chunks(width).map(|r| r.to_vec()).collect()
}

/// An owned handle: the pointer, a Drop that calls the C destroy function, and Debug.
macro_rules! handle {
    ($(#[$doc:meta])* $name:ident, $raw:ty, $destroy:path) => {
        $(#[$doc])*
        pub struct $name {
            ptr: std::ptr::NonNull<$raw>,
        }

        impl $name {
            pub(crate) fn from_raw(ptr: std::ptr::NonNull<$raw>) -> $name {
                $name { ptr }
            }

            pub(crate) fn raw(&self) -> *mut $raw {
                self.ptr.as_ptr()
            }
        }

        impl Drop for $name {
            fn drop(&mut self) {
                // SAFETY: the handle is owned and destroyed exactly once.
                unsafe { $destroy(self.ptr.as_ptr()) }
            }
        }

        impl std::fmt::Debug for $name {
            fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
                write!(f, concat!(stringify!($name), "({:p})"), self.ptr.as_ptr())
            }
        }
    };
}
pub(crate) use handle;

/// A def's C struct with its `dp_*_def_init` defaults.
pub(crate) fn init_def<T>(init: unsafe extern "C" fn(*mut T)) -> T {
    let mut raw = std::mem::MaybeUninit::<T>::zeroed();
    // SAFETY: a plain C struct of numbers and pointers (all-zero is a valid value), and
    // the init function fills every field.
    unsafe {
        init(raw.as_mut_ptr());
        raw.assume_init()
    }
}

/// What every def type has: `Default` (its `new()`: the library's defaults), and `Send`
/// and `Sync`.
macro_rules! def_traits {
    ($name:ident) => {
        impl Default for $name {
            fn default() -> $name {
                $name::new()
            }
        }

        // SAFETY: the def's C struct holds NULL or the library's static default strings;
        // only the copy made for a call points at the def's own strings and arrays and
        // at its stop flag (an atomic), which the def keeps alive and unchanged then.
        unsafe impl Send for $name {}
        unsafe impl Sync for $name {}
    };
}
pub(crate) use def_traits;
