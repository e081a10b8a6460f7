//! Demonstrations: poses of the moving part with times.

use std::path::Path;
use std::ptr;

use demoplan_sys as sys;

use crate::error::{check, invalid, Result};
use crate::ffi::{c_path, handle, out_handle, poses_ptr, read_items};
use crate::poses::Pose;
use crate::ranking::{RankDef, Ranking};

/// Spacing of a demonstration without timestamps: t_i = i / 30 s.
pub const DEFAULT_RATE_HZ: f64 = sys::DP_DEMO_DEFAULT_RATE_HZ;

handle!(
    /// A demonstration (`dp_demo`): n >= 2 poses of the moving part in the fixed part's
    /// (or the scene's) frame, with strictly increasing times. Immutable: share it
    /// across threads freely.
    Demo,
    sys::dp_demo,
    sys::dp_demo_destroy
);

// SAFETY: a dp_demo is immutable once made and documented as shareable across threads.
unsafe impl Send for Demo {}
unsafe impl Sync for Demo {}

impl Demo {
    /// A demonstration from poses (copied) and optional times (s, one per pose; None
    /// gives t_i = i / [`DEFAULT_RATE_HZ`]).
    pub fn from_poses(poses: &[Pose], times: Option<&[f64]>) -> Result<Demo> {
        if let Some(t) = times {
            if t.len() != poses.len() {
                return Err(invalid(format!(
                    "times has {} values for {} poses",
                    t.len(),
                    poses.len()
                )));
            }
        }
        let t = times.map_or(ptr::null(), |t| t.as_ptr());
        // SAFETY: poses holds n*7 doubles and t is NULL or n doubles; both are copied.
        out_handle(|out| unsafe { sys::dp_demo_from_poses(poses_ptr(poses), t, poses.len(), out) })
            .map(Demo::from_raw)
    }

    /// As [`Demo::from_poses`], with a confidence in [0, 1] per pose (a tracker's):
    /// ranking weights its fit by them and can leave poses below
    /// [`RankDef::min_confidence`] out.
    pub fn from_poses_with_confidence(
        poses: &[Pose],
        times: Option<&[f64]>,
        confidence: &[f64],
    ) -> Result<Demo> {
        for (what, len) in [
            ("times", times.map(|t| t.len())),
            ("confidence", Some(confidence.len())),
        ] {
            if let Some(len) = len {
                if len != poses.len() {
                    return Err(invalid(format!(
                        "{} has {} values for {} poses",
                        what,
                        len,
                        poses.len()
                    )));
                }
            }
        }
        let t = times.map_or(ptr::null(), |t| t.as_ptr());
        // SAFETY: poses holds n*7 doubles, t is NULL or n doubles, confidence n doubles;
        // all are copied.
        out_handle(|out| unsafe {
            sys::dp_demo_from_poses_ex(poses_ptr(poses), t, confidence.as_ptr(), poses.len(), out)
        })
        .map(Demo::from_raw)
    }

    /// Loads a pose CSV file (header row naming `t`, `x,y,z` or `x_mm..`, and `qw..`,
    /// `roll..`, `roll_deg..` or `r11..r33` columns: docs/file-formats.md).
    pub fn load_csv(path: impl AsRef<Path>) -> Result<Demo> {
        let p = c_path(path.as_ref())?;
        // SAFETY: p is a NUL-terminated path read during the call.
        out_handle(|out| unsafe { sys::dp_demo_load_csv(p.as_ptr(), out) }).map(Demo::from_raw)
    }

    /// Number of poses.
    pub fn len(&self) -> usize {
        // SAFETY: a live handle.
        unsafe { sys::dp_demo_count(self.raw()) }
    }

    /// Always false: a demonstration has at least 2 poses.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// True if the times came from the caller or a `t` column, false for the default spacing.
    pub fn has_times(&self) -> bool {
        // SAFETY: a live handle.
        unsafe { sys::dp_demo_has_times(self.raw()) != 0 }
    }

    /// All poses, in time order.
    pub fn poses(&self) -> Result<Vec<Pose>> {
        // SAFETY: the buffer holds `cap` poses of 7 doubles.
        read_items([0.0; 7], |buf, cap, n| unsafe {
            sys::dp_demo_poses(self.raw(), buf as *mut f64, cap, n)
        })
    }

    /// All times (s).
    pub fn times(&self) -> Result<Vec<f64>> {
        // SAFETY: the buffer holds `cap` doubles.
        read_items(0.0, |buf, cap, n| unsafe {
            sys::dp_demo_times(self.raw(), buf, cap, n)
        })
    }

    /// True if the poses carry confidences (a tracker's, a CSV `confidence` column).
    pub fn has_confidence(&self) -> bool {
        // SAFETY: a live handle.
        unsafe { sys::dp_demo_has_confidence(self.raw()) != 0 }
    }

    /// Per-pose confidences in [0, 1] (all 1 without confidences).
    pub fn confidence(&self) -> Result<Vec<f64>> {
        // SAFETY: the buffer holds `cap` doubles.
        read_items(0.0, |buf, cap, n| unsafe {
            sys::dp_demo_confidences(self.raw(), buf, cap, n)
        })
    }

    /// Pose `index` and its time.
    pub fn pose(&self, index: usize) -> Result<(Pose, f64)> {
        let mut pose = [0.0; 7];
        let mut t = 0.0;
        // SAFETY: pose has 7 doubles, t one.
        check(unsafe { sys::dp_demo_pose(self.raw(), index, pose.as_mut_ptr(), &mut t) })?;
        Ok((pose, t))
    }

    /// Fits the curve of `def`'s coordinate and ranks every pose by |D_n| (the key poses).
    pub fn rank(&self, def: &RankDef) -> Result<Ranking> {
        let raw = def.raw_with_stop();
        // SAFETY: a live handle and a def filled by dp_rank_def_init; its stop flag lives
        // in `def` during the call.
        out_handle(|out| unsafe { sys::dp_demo_rank(self.raw(), &raw, out) }).map(Ranking::from_raw)
    }
}
