//! Multi-camera tracking of marker objects (`dp_tracker`, `dp_capture`): calibrated
//! cameras and a marker-object layout in, every object's pose per frame and the
//! demonstration fixed_T_moving out.

use std::ffi::CString;
use std::path::Path;
use std::ptr;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use demoplan_sys as sys;

use crate::demo::Demo;
use crate::error::{check, invalid, Error, Result, Status};
use crate::ffi::{
    c_path, c_paths, c_ptrs, c_string, def_traits, handle, init_def, opt_ptr, out_handle,
    poses_ptr, string_from,
};
use crate::poses::Pose;
use crate::progress::{FrameCallbacks, FrameProgress};
use crate::stop::StopFlag;
use crate::vision::{Detector, Image, Refinement};

/// Options of [`Tracker::create`] and [`Tracker::capture`] (`dp_tracker_def`), from
/// `dp_tracker_def_init`.
#[derive(Clone)]
pub struct TrackerDef {
    raw: sys::dp_tracker_def,
    moving: Option<CString>,
    fixed: Option<CString>,
    stop: StopFlag,
}

def_traits!(TrackerDef);

impl TrackerDef {
    /// The defaults: edge refinement, frame-to-frame tracking, 8 ms pairing, 4 px gates.
    pub fn new() -> TrackerDef {
        let raw = init_def(sys::dp_tracker_def_init);
        TrackerDef {
            raw,
            moving: None,
            fixed: None,
            stop: StopFlag::default(),
        }
    }

    /// Corner refinement (default [`Refinement::Edges`]).
    pub fn refinement(mut self, refinement: Refinement) -> TrackerDef {
        self.raw.refinement = refinement.code();
        self
    }

    /// Which detector (default [`Detector::Auto`]).
    pub fn detector(mut self, detector: Detector) -> TrackerDef {
        self.raw.detector = detector.code();
        self
    }

    /// true (default): follow markers from frame to frame; false: search every image.
    pub fn tracking(mut self, on: bool) -> TrackerDef {
        self.raw.tracking = on as i32;
        self
    }

    /// Images of different cameras within this of a frame's first image are one frame
    /// (s; default 0.008).
    pub fn sync_tolerance_s(mut self, seconds: f64) -> TrackerDef {
        self.raw.sync_tolerance_s = seconds;
        self
    }

    /// Reprojection residuals beyond this count linearly (px; default 1.5).
    pub fn huber_px(mut self, px: f64) -> TrackerDef {
        self.raw.huber_px = px;
        self
    }

    /// A marker whose RMS after the fit exceeds this is dropped (px; default 4).
    pub fn outlier_marker_px(mut self, px: f64) -> TrackerDef {
        self.raw.outlier_marker_px = px;
        self
    }

    /// A camera disagreeing with the others' fused pose by more than this is left out of
    /// the frame (px; default 4).
    pub fn reprojection_gate_px(mut self, px: f64) -> TrackerDef {
        self.raw.reprojection_gate_px = px;
        self
    }

    /// Markers whose size puts them farther than this are implausible (wrong units) and
    /// not used (m; default 10).
    pub fn max_marker_distance_m(mut self, metres: f64) -> TrackerDef {
        self.raw.max_marker_distance_m = metres;
        self
    }

    /// The objects the demonstration will be made of: checked against the layout before
    /// any frame is read (`UnknownName` listing the layout's names).
    pub fn objects(mut self, moving: &str, fixed: &str) -> Result<TrackerDef> {
        self.moving = Some(c_string("moving", moving)?);
        self.fixed = Some(c_string("fixed", fixed)?);
        Ok(self)
    }

    /// Wall-clock limit of [`Tracker::capture`] (s): `Err` with `Timeout` after it.
    pub fn time_limit_s(mut self, seconds: f64) -> TrackerDef {
        self.raw.time_limit_s = seconds;
        self
    }

    /// A flag [`Tracker::capture`] polls every half millisecond: setting it (from any
    /// thread) ends the capture with `Err` of `Cancelled`.
    pub fn stop_flag(mut self, flag: Arc<AtomicBool>) -> TrackerDef {
        self.stop.set(flag);
        self
    }

    fn raw(&self) -> sys::dp_tracker_def {
        let mut raw = self.raw;
        raw.moving = opt_ptr(&self.moving);
        raw.fixed = opt_ptr(&self.fixed);
        raw
    }
}

/// One object in one closed frame (`dp_object_pose`).
#[derive(Debug, Clone, PartialEq)]
pub struct ObjectPose {
    /// The frame's time (s).
    pub t: f64,
    /// world_T_object; None when no camera saw it or no fit passed the gates.
    pub pose: Option<Pose>,
    /// Cameras, markers and corners used in the fit.
    pub cameras: i32,
    /// Markers used.
    pub markers: i32,
    /// Corners used.
    pub corners: i32,
    /// Markers dropped as outliers.
    pub rejected_markers: i32,
    /// A mirrored planar pose fitted almost as well (the one nearer the last was taken).
    pub ambiguous: bool,
    /// Reprojection RMS over its corners (px).
    pub rms_px: f64,
    /// 0..1 (inlier fraction, residuals; halved when ambiguous).
    pub confidence: f64,
    /// 1-sigma position uncertainty of the fit (m).
    pub sigma_position_m: f64,
    /// 1-sigma rotation uncertainty of the fit (rad).
    pub sigma_rotation_rad: f64,
}

/// Which cameras made an object's pose in a frame (`dp_tracker_object_cameras`): bit c
/// is camera c.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct ObjectCameras {
    /// The cameras whose views were fused.
    pub used: u64,
    /// Cameras that saw it but disagreed with the others and were left out.
    pub dropped: u64,
    /// Seen, but no pose passed the gate: the object is missing in that frame.
    pub rejected: bool,
}

/// What one camera contributed over the closed frames (`dp_camera_report`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct CameraReport {
    /// Images pushed.
    pub images: i64,
    /// Closed frames without an image of this camera.
    pub frames_without: i64,
    /// Object sightings shared with other cameras.
    pub compared: i64,
    /// ... in which it was left out by the gate.
    pub disagreed: i64,
    /// Object sightings by this camera alone.
    pub lone: i64,
    /// ... whose fit failed the gate.
    pub lone_rejected: i64,
    /// Markers not used: implausible size for the image.
    pub implausible_markers: i64,
}

handle!(
    /// A tracker (`dp_tracker`): cameras and marker objects in, per frame every object's
    /// pose out. A working object: `Send`, not `Sync` (the C API allows one thread at a
    /// time; `&mut self` on the calls that change it).
    Tracker,
    sys::dp_tracker,
    sys::dp_tracker_destroy
);

// SAFETY: a dp_tracker has no thread affinity; one thread at a time is what &mut gives.
unsafe impl Send for Tracker {}

/// The index of `object` among `names`, or `UnknownName` listing them.
fn index_of(names: &[String], object: &str) -> Result<usize> {
    names.iter().position(|n| n == object).ok_or_else(|| {
        Error::new(
            Status::UnknownName,
            format!("unknown object '{}'; objects: {}", object, names.join(", ")),
        )
    })
}

impl Tracker {
    /// A tracker for cameras given by their OpenCV calibration files at `world_t_cameras`
    /// (one pose each; None for a single camera at the origin) and a marker-object file.
    pub fn create(
        camera_files: &[impl AsRef<Path>],
        world_t_cameras: Option<&[Pose]>,
        objects_file: impl AsRef<Path>,
        def: &TrackerDef,
    ) -> Result<Tracker> {
        if let Some(poses) = world_t_cameras {
            if poses.len() != camera_files.len() {
                return Err(invalid(format!(
                    "world_t_cameras has {} poses for {} camera files",
                    poses.len(),
                    camera_files.len()
                )));
            }
        }
        let files = c_paths(camera_files)?;
        let ptrs = c_ptrs(&files);
        let poses = world_t_cameras.map_or(ptr::null(), poses_ptr);
        let objects = c_path(objects_file.as_ref())?;
        let raw = def.raw();
        // SAFETY: ptrs holds camera_files.len() live strings; poses is NULL or that many
        // poses; raw's strings live in `def`. All are read during the call only.
        out_handle(|out| unsafe {
            sys::dp_tracker_create(
                ptrs.as_ptr(),
                poses,
                ptrs.len(),
                objects.as_ptr(),
                &raw,
                out,
            )
        })
        .map(Tracker::from_raw)
    }

    /// Runs a whole recording (a rig file: cameras, their poses, image folders or videos)
    /// through a new tracker, and checks the rig's consistency (`Inconsistent` naming the
    /// camera and the likely cause).
    pub fn capture(
        rig_file: impl AsRef<Path>,
        objects_file: impl AsRef<Path>,
        def: &TrackerDef,
    ) -> Result<Tracker> {
        Tracker::capture_inner(rig_file.as_ref(), objects_file.as_ref(), def, None)
    }

    /// As [`Tracker::capture`], calling `progress(frames_done, frames_total)` on this
    /// thread as frames close (total None when unknown). A panic in `progress` stops the
    /// capture and is resumed once the library has returned.
    pub fn capture_with_progress(
        rig_file: impl AsRef<Path>,
        objects_file: impl AsRef<Path>,
        def: &TrackerDef,
        mut progress: impl FnMut(u64, Option<u64>),
    ) -> Result<Tracker> {
        Tracker::capture_inner(
            rig_file.as_ref(),
            objects_file.as_ref(),
            def,
            Some(&mut progress),
        )
    }

    fn capture_inner(
        rig_file: &Path,
        objects_file: &Path,
        def: &TrackerDef,
        progress: Option<FrameProgress>,
    ) -> Result<Tracker> {
        let rig = c_path(rig_file)?;
        let objects = c_path(objects_file)?;
        let raw = def.raw();
        let mut cb = FrameCallbacks::new(def.stop.get(), progress);
        let (should_stop, progress_fn, user) = cb.raw();
        // SAFETY: the strings and `cb` outlive the call; the library calls the two
        // callbacks on this thread, during the call only.
        let made = out_handle(|out| unsafe {
            sys::dp_capture(
                rig.as_ptr(),
                objects.as_ptr(),
                &raw,
                progress_fn,
                should_stop,
                user,
                out,
            )
        })
        .map(Tracker::from_raw);
        // Owned before a panic is resumed, so that the unwinding frees it.
        cb.finish();
        made
    }

    /// Pushes camera `camera`'s image taken at `t` (s); the image is not kept. A frame
    /// closes when an image later than its sync tolerance arrives, or at [`Tracker::flush`].
    pub fn push_frame(&mut self, camera: u32, t: f64, image: &Image) -> Result<()> {
        let img = image.raw()?;
        // SAFETY: a live handle; the image's bytes are borrowed for the call.
        check(unsafe { sys::dp_tracker_push_frame(self.raw(), camera, t, &img) })
    }

    /// As [`Tracker::push_frame`], reading an image file.
    pub fn push_file(&mut self, camera: u32, t: f64, path: impl AsRef<Path>) -> Result<()> {
        let p = c_path(path.as_ref())?;
        // SAFETY: a live handle and a string read during the call.
        check(unsafe { sys::dp_tracker_push_file(self.raw(), camera, t, p.as_ptr()) })
    }

    /// Closes the open frame, if any, so that its poses can be read.
    pub fn flush(&mut self) -> Result<()> {
        // SAFETY: a live handle.
        check(unsafe { sys::dp_tracker_flush(self.raw()) })
    }

    /// Cameras.
    pub fn camera_count(&self) -> usize {
        // SAFETY: a live handle.
        unsafe { sys::dp_tracker_camera_count(self.raw()) }
    }

    /// Closed frames.
    pub fn frame_count(&self) -> usize {
        // SAFETY: a live handle.
        unsafe { sys::dp_tracker_frame_count(self.raw()) }
    }

    /// The objects of the layout, in its order (the indices the other calls take).
    pub fn object_names(&self) -> Vec<String> {
        // SAFETY: a live handle; names are owned by the tracker and copied at once.
        let n = unsafe { sys::dp_tracker_object_count(self.raw()) };
        (0..n)
            .map(|i| {
                string_from(unsafe { sys::dp_tracker_object_name(self.raw(), i) })
                    .unwrap_or_default()
            })
            .collect()
    }

    /// The index of a named object (`UnknownName` listing the layout's names).
    pub fn object_index(&self, name: &str) -> Result<usize> {
        index_of(&self.object_names(), name)
    }

    /// Object `object` (an index of [`Tracker::object_names`]) in closed frame `frame`.
    pub fn object_pose(&self, frame: usize, object: usize) -> Result<ObjectPose> {
        let mut t = 0.0;
        // SAFETY: a plain C struct, written by the call.
        let mut p: sys::dp_object_pose = unsafe { std::mem::zeroed() };
        // SAFETY: a live handle and two outputs of the call.
        check(unsafe { sys::dp_tracker_object_pose(self.raw(), frame, object, &mut t, &mut p) })?;
        Ok(ObjectPose {
            t,
            pose: if p.found != 0 { Some(p.pose) } else { None },
            cameras: p.cameras,
            markers: p.markers,
            corners: p.corners,
            rejected_markers: p.rejected_markers,
            ambiguous: p.ambiguous != 0,
            rms_px: p.rms_px,
            confidence: p.confidence,
            sigma_position_m: p.sigma_position_m,
            sigma_rotation_rad: p.sigma_rotation_rad,
        })
    }

    /// Object `object` in every closed frame.
    pub fn object_poses(&self, object: usize) -> Result<Vec<ObjectPose>> {
        (0..self.frame_count())
            .map(|f| self.object_pose(f, object))
            .collect()
    }

    /// Which cameras made object `object`'s pose in closed frame `frame`.
    pub fn object_cameras(&self, frame: usize, object: usize) -> Result<ObjectCameras> {
        let (mut used, mut dropped, mut rejected) = (0u64, 0u64, 0i32);
        // SAFETY: a live handle and three outputs of the call.
        check(unsafe {
            sys::dp_tracker_object_cameras(
                self.raw(),
                frame,
                object,
                &mut used,
                &mut dropped,
                &mut rejected,
            )
        })?;
        Ok(ObjectCameras {
            used,
            dropped,
            rejected: rejected != 0,
        })
    }

    /// Closed frames in which `camera` saw at least one marker of `object` (0 reveals a
    /// camera that never sees it).
    pub fn sightings(&self, camera: usize, object: usize) -> Result<usize> {
        let mut frames = 0usize;
        // SAFETY: a live handle and one output.
        check(unsafe { sys::dp_tracker_sightings(self.raw(), camera, object, &mut frames) })?;
        Ok(frames)
    }

    /// The rig's verdict over the closed frames: `Inconsistent` names each camera that
    /// mostly disagreed with the others (or objects of implausible marker size) and the
    /// likely cause. The poses are usable either way.
    pub fn check(&self) -> Result<()> {
        // SAFETY: a live handle.
        check(unsafe { sys::dp_tracker_check(self.raw()) })
    }

    /// What camera `camera` contributed.
    pub fn camera_report(&self, camera: usize) -> Result<CameraReport> {
        // SAFETY: a plain C struct, written by the call.
        let mut r: sys::dp_camera_report = unsafe { std::mem::zeroed() };
        // SAFETY: a live handle and one output.
        check(unsafe { sys::dp_tracker_camera_report(self.raw(), camera, &mut r) })?;
        Ok(CameraReport {
            images: r.images,
            frames_without: r.frames_without,
            compared: r.compared,
            disagreed: r.disagreed,
            lone: r.lone,
            lone_rejected: r.lone_rejected,
            implausible_markers: r.implausible_markers,
        })
    }

    /// The demonstration fixed_T_moving over the closed frames where both objects were
    /// found (each pose with the lower of their confidences), smoothed by a Gaussian of
    /// `smoothing_sigma_s` (0: none; gaps are never filled). It does not refer to the
    /// tracker.
    pub fn demo(&self, moving: &str, fixed: &str, smoothing_sigma_s: f64) -> Result<Demo> {
        let m = c_string("moving", moving)?;
        let f = c_string("fixed", fixed)?;
        // SAFETY: a live handle and strings read during the call.
        out_handle(|out| unsafe {
            sys::dp_tracker_demo(self.raw(), m.as_ptr(), f.as_ptr(), smoothing_sigma_s, out)
        })
        .map(Demo::from_raw)
    }
}
