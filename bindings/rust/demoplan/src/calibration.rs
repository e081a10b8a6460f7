//! Rig calibration from ChArUco board views (`dp_calibrate_rig`): per camera a folder of
//! images, out each camera's intrinsics and its pose in the rig, and optionally the
//! OpenCV calibration files and the rig file `Tracker::capture` reads.

use std::ffi::CString;
use std::path::Path;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use demoplan_sys as sys;

use crate::error::{check, Result};
use crate::ffi::{c_path, c_paths, c_ptrs, c_string, def_traits, init_def, opt_ptr};
use crate::poses::Pose;
use crate::progress::{FrameCallbacks, FrameProgress};
use crate::stop::StopFlag;

/// Options of [`calibrate_rig`] (`dp_calibration_def`), from `dp_calibration_def_init`.
#[derive(Clone)]
pub struct CalibrationDef {
    raw: sys::dp_calibration_def,
    dictionary: Option<CString>,
    stop: StopFlag,
}

def_traits!(CalibrationDef);

impl CalibrationDef {
    /// The defaults: OpenCV's tutorial board, 5 x 7 squares of 40 mm with 20 mm markers
    /// of DICT_6X6_250; views with at least 8 chessboard corners.
    pub fn new() -> CalibrationDef {
        CalibrationDef {
            raw: init_def(sys::dp_calibration_def_init),
            dictionary: None,
            stop: StopFlag::default(),
        }
    }

    /// Board squares along x and y.
    pub fn squares(mut self, x: i32, y: i32) -> CalibrationDef {
        self.raw.squares_x = x;
        self.raw.squares_y = y;
        self
    }

    /// Square and marker side (m); 0 < marker < square.
    pub fn sides(mut self, square_m: f64, marker_m: f64) -> CalibrationDef {
        self.raw.square_m = square_m;
        self.raw.marker_m = marker_m;
        self
    }

    /// A predefined dictionary name, or a dictionary file's path.
    pub fn dictionary(mut self, name_or_file: &str) -> Result<CalibrationDef> {
        self.dictionary = Some(c_string("dictionary", name_or_file)?);
        Ok(self)
    }

    /// Views with fewer chessboard corners are not used (at least 6).
    pub fn min_corners(mut self, corners: i32) -> CalibrationDef {
        self.raw.min_corners = corners;
        self
    }

    /// Wall-clock limit (s): `Err` with `Timeout` after it, nothing written.
    pub fn time_limit_s(mut self, seconds: f64) -> CalibrationDef {
        self.raw.time_limit_s = seconds;
        self
    }

    /// A flag polled every half millisecond: setting it (from any thread) ends the call
    /// with `Err` of `Cancelled`, nothing written.
    pub fn stop_flag(mut self, flag: Arc<AtomicBool>) -> CalibrationDef {
        self.stop.set(flag);
        self
    }
}

/// One camera's calibration (`dp_camera_calibration`).
#[derive(Debug, Clone, PartialEq)]
pub struct CameraCalibration {
    /// Image width (px).
    pub width: i32,
    /// Image height (px).
    pub height: i32,
    /// Images whose board was used.
    pub views: i32,
    /// Chessboard corners in them.
    pub corners: i32,
    /// [fx 0 cx; 0 fy cy; 0 0 1], rows.
    pub camera_matrix: [[f64; 3]; 3],
    /// k1 k2 p1 p2 k3.
    pub distortion: [f64; 5],
    /// cv::calibrateCamera's RMS over the camera's own views (px).
    pub intrinsic_rms_px: f64,
    /// RMS after the rig's bundle adjustment (px).
    pub rig_rms_px: f64,
    /// The camera in the rig; world = camera 0's frame.
    pub world_t_camera: Pose,
}

fn calibration_from(c: &sys::dp_camera_calibration) -> CameraCalibration {
    let k = &c.camera_matrix;
    CameraCalibration {
        width: c.width,
        height: c.height,
        views: c.views,
        corners: c.corners,
        camera_matrix: [[k[0], k[1], k[2]], [k[3], k[4], k[5]], [k[6], k[7], k[8]]],
        distortion: c.distortion,
        intrinsic_rms_px: c.intrinsic_rms_px,
        rig_rms_px: c.rig_rms_px,
        world_t_camera: c.world_T_camera,
    }
}

/// Calibrates one camera per image folder (files in name order; the f-th image of
/// every folder taken at the same instant). With `output_dir`, writes `camera<i>.yml`
/// and `rig.json` there (the folder is created). Thread-safe.
pub fn calibrate_rig(
    image_folders: &[impl AsRef<Path>],
    def: &CalibrationDef,
    output_dir: Option<&Path>,
) -> Result<Vec<CameraCalibration>> {
    calibrate_inner(image_folders, def, output_dir, None)
}

/// As [`calibrate_rig`], calling `progress(images_read, images_in_all)` on this thread.
/// A panic in `progress` stops the calibration and is resumed once the library returned.
pub fn calibrate_rig_with_progress(
    image_folders: &[impl AsRef<Path>],
    def: &CalibrationDef,
    output_dir: Option<&Path>,
    mut progress: impl FnMut(u64, Option<u64>),
) -> Result<Vec<CameraCalibration>> {
    calibrate_inner(image_folders, def, output_dir, Some(&mut progress))
}

fn calibrate_inner(
    image_folders: &[impl AsRef<Path>],
    def: &CalibrationDef,
    output_dir: Option<&Path>,
    progress: Option<FrameProgress>,
) -> Result<Vec<CameraCalibration>> {
    let folders = c_paths(image_folders)?;
    let ptrs = c_ptrs(&folders);
    let out_dir = output_dir.map(c_path).transpose()?;
    let mut cb = FrameCallbacks::new(def.stop.get(), progress);
    let (should_stop, progress_fn, user) = cb.raw();
    let mut raw = def.raw;
    if def.dictionary.is_some() {
        raw.dictionary = opt_ptr(&def.dictionary);
    }
    raw.should_stop = should_stop;
    raw.user = user;
    // SAFETY: a plain C struct, written by the call.
    let mut out: Vec<sys::dp_camera_calibration> =
        vec![unsafe { std::mem::zeroed() }; ptrs.len().max(1)];
    // SAFETY: ptrs holds live strings, out has room for every camera, raw's strings and
    // `cb` outlive the call; the callbacks run on this thread during the call only.
    let status = unsafe {
        sys::dp_calibrate_rig(
            ptrs.as_ptr(),
            ptrs.len(),
            &raw,
            opt_ptr(&out_dir),
            progress_fn,
            user,
            out.as_mut_ptr(),
        )
    };
    cb.finish();
    check(status)?;
    Ok(out[..ptrs.len()].iter().map(calibration_from).collect())
}
