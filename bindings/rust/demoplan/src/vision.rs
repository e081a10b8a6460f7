//! Marker detection in one image (`dp_detect_markers_ex`): a caller's pixels or an image
//! file in, the markers of a dictionary out, with their corners, optional poses and how
//! each was decoded.

use std::ffi::CString;
use std::path::Path;
use std::ptr;
use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use demoplan_sys as sys;

use crate::error::{check, invalid, Result, Status};
use crate::ffi::{c_path, c_string, def_traits, init_def, opt_ptr};
use crate::poses::Pose;
use crate::stop::StopFlag;

/// The layout of an image's pixels (`DP_PIXEL_*`): 8 bits per channel.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PixelFormat {
    /// One channel.
    Gray8,
    /// Blue, green, red (OpenCV's order).
    Bgr8,
    /// Red, green, blue.
    Rgb8,
}

impl PixelFormat {
    fn channels(self) -> usize {
        match self {
            PixelFormat::Gray8 => 1,
            PixelFormat::Bgr8 | PixelFormat::Rgb8 => 3,
        }
    }

    fn code(self) -> i32 {
        match self {
            PixelFormat::Gray8 => sys::DP_PIXEL_GRAY8,
            PixelFormat::Bgr8 => sys::DP_PIXEL_BGR8,
            PixelFormat::Rgb8 => sys::DP_PIXEL_RGB8,
        }
    }
}

/// A caller's image, borrowed for the call it is passed to (the library copies what it
/// keeps). Rows are `stride` bytes apart; the first row starts at `data[0]`.
#[derive(Debug, Clone, Copy)]
pub struct Image<'a> {
    data: &'a [u8],
    width: u32,
    height: u32,
    stride: usize,
    format: PixelFormat,
}

impl<'a> Image<'a> {
    /// Tightly packed rows (`stride = width * channels`). Err (`InvalidArgument`) when
    /// `data` is shorter than the image; sizes the library refuses (0, over 65536) are
    /// its `OutOfRange` at the call.
    pub fn new(data: &'a [u8], width: u32, height: u32, format: PixelFormat) -> Result<Image<'a>> {
        Image::with_stride(
            data,
            width,
            height,
            width as usize * format.channels(),
            format,
        )
    }

    /// Rows `stride` bytes apart (padded rows, a crop of a larger buffer). Err
    /// (`InvalidArgument`) when `data` cannot hold `height` rows of that stride.
    pub fn with_stride(
        data: &'a [u8],
        width: u32,
        height: u32,
        stride: usize,
        format: PixelFormat,
    ) -> Result<Image<'a>> {
        let row = width as usize * format.channels();
        if stride < row {
            return Err(invalid(format!(
                "image stride {} is less than a row of {} px x {} channels",
                stride,
                width,
                format.channels()
            )));
        }
        // The last row needs only its pixels, not a whole stride.
        let needed = if height == 0 {
            0
        } else {
            stride * (height as usize - 1) + row
        };
        if data.len() < needed {
            return Err(invalid(format!(
                "image data has {} bytes; {} x {} {:?} with stride {} needs {}",
                data.len(),
                width,
                height,
                format,
                stride,
                needed
            )));
        }
        Ok(Image {
            data,
            width,
            height,
            stride,
            format,
        })
    }

    /// The C view of the image, valid while the borrowed data is.
    pub(crate) fn raw(&self) -> Result<sys::dp_image> {
        let side = |v: u32, what: &str| {
            i32::try_from(v).map_err(|_| {
                crate::error::Error::new(
                    Status::OutOfRange,
                    format!("image {} {} too large", what, v),
                )
            })
        };
        Ok(sys::dp_image {
            data: self.data.as_ptr(),
            width: side(self.width, "width")?,
            height: side(self.height, "height")?,
            stride: self.stride,
            format: self.format.code(),
        })
    }
}

/// How detected corners are refined (`DP_CORNERS_*`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Refinement {
    /// Line fits to the marker's four outer edges (default; unbiased on real photos).
    Edges,
    /// The detector's raw corners.
    None,
    /// OpenCV's cornerSubPix.
    Subpix,
    /// OpenCV's contour refinement.
    Contour,
    /// The AprilTag refinement (the library's edge refinement, or OpenCV's method).
    AprilTag,
}

impl Refinement {
    pub(crate) fn code(self) -> i32 {
        match self {
            Refinement::Edges => sys::DP_CORNERS_EDGES,
            Refinement::None => sys::DP_CORNERS_NONE,
            Refinement::Subpix => sys::DP_CORNERS_SUBPIX,
            Refinement::Contour => sys::DP_CORNERS_CONTOUR,
            Refinement::AprilTag => sys::DP_CORNERS_APRILTAG,
        }
    }
}

/// Which detector finds the markers (`DP_DETECTOR_*`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Detector {
    /// The AprilTag library for the AprilTag families, OpenCV otherwise (default).
    Auto,
    /// Always OpenCV's aruco module.
    OpenCv,
    /// Always the AprilTag library (AprilTag dictionaries only).
    AprilTag,
}

impl Detector {
    pub(crate) fn code(self) -> i32 {
        match self {
            Detector::Auto => sys::DP_DETECTOR_AUTO,
            Detector::OpenCv => sys::DP_DETECTOR_OPENCV,
            Detector::AprilTag => sys::DP_DETECTOR_APRILTAG,
        }
    }

    fn from_code(code: i32) -> Detector {
        match code {
            sys::DP_DETECTOR_OPENCV => Detector::OpenCv,
            sys::DP_DETECTOR_APRILTAG => Detector::AprilTag,
            _ => Detector::Auto,
        }
    }
}

/// Options of [`detect_markers`] (`dp_detect_def`), from `dp_detect_def_init`.
#[derive(Clone)]
pub struct DetectDef {
    raw: sys::dp_detect_def,
    dictionary: Option<CString>,
    camera_file: Option<CString>,
    stop: StopFlag,
}

def_traits!(DetectDef);

impl DetectDef {
    /// The defaults: DICT_6X6_250, edge refinement, no poses, no time limit.
    pub fn new() -> DetectDef {
        let raw = init_def(sys::dp_detect_def_init);
        DetectDef {
            raw,
            dictionary: None,
            camera_file: None,
            stop: StopFlag::default(),
        }
    }

    /// A predefined dictionary ("DICT_6X6_250", "DICT_APRILTAG_36h11", "tag36h11", ...).
    /// An unknown name is `UnknownName` at the call.
    pub fn dictionary(mut self, name: &str) -> Result<DetectDef> {
        self.dictionary = Some(c_string("dictionary", name)?);
        Ok(self)
    }

    /// A custom dictionary file (docs/file-formats.md), read during the call.
    pub fn dictionary_file(mut self, path: impl AsRef<Path>) -> Result<DetectDef> {
        self.dictionary = Some(c_path(path.as_ref())?);
        Ok(self)
    }

    /// Corner refinement (default [`Refinement::Edges`]).
    pub fn refinement(mut self, refinement: Refinement) -> DetectDef {
        self.raw.refinement = refinement.code();
        self
    }

    /// Which detector (default [`Detector::Auto`]).
    pub fn detector(mut self, detector: Detector) -> DetectDef {
        self.raw.detector = detector.code();
        self
    }

    /// The camera's calibration file (the image must have its size); with
    /// [`DetectDef::marker_side`], every marker gets its pose camera_T_marker.
    pub fn camera_file(mut self, path: impl AsRef<Path>) -> Result<DetectDef> {
        self.camera_file = Some(c_path(path.as_ref())?);
        Ok(self)
    }

    /// The markers' side (m, the black square's outer edge); 0 (default): no poses.
    pub fn marker_side(mut self, metres: f64) -> DetectDef {
        self.raw.marker_side = metres;
        self
    }

    /// Wall-clock limit of the call (s); the call then ends with `Timeout`.
    pub fn time_limit_s(mut self, seconds: f64) -> DetectDef {
        self.raw.time_limit_s = seconds;
        self
    }

    /// A flag polled every half millisecond: setting it (from any thread) ends the call
    /// with `Cancelled`.
    pub fn stop_flag(mut self, flag: Arc<AtomicBool>) -> DetectDef {
        self.stop.set(flag);
        self
    }

    fn raw(&self) -> sys::dp_detect_def {
        let mut raw = self.raw;
        if self.dictionary.is_some() {
            raw.dictionary = opt_ptr(&self.dictionary);
        }
        raw.camera_file = opt_ptr(&self.camera_file);
        (raw.should_stop, raw.user) = self.stop.raw();
        raw
    }
}

/// How a marker was decoded (`dp_marker_quality`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MarkerQuality {
    /// [`Detector::OpenCv`] or [`Detector::AprilTag`]: which one found it.
    pub detector: Detector,
    /// Bits the AprilTag library corrected (0..2); None for OpenCV.
    pub hamming: Option<i32>,
    /// The AprilTag library's decode margin (grey levels; higher is surer); None for
    /// OpenCV.
    pub decision_margin: Option<f64>,
}

/// One detected marker (`dp_marker`).
#[derive(Debug, Clone, PartialEq)]
pub struct Marker {
    /// Its id in the dictionary (several markers may share one).
    pub id: i32,
    /// false: the refinement was refused (e.g. a grazing view): the raw corners.
    pub refined: bool,
    /// (x, y) px, clockwise from the marker's top-left; pixel centres are integers.
    pub corners: [[f64; 2]; 4],
    /// camera_T_marker, with a camera file and a marker side.
    pub pose: Option<Pose>,
    /// The pose's reprojection RMS (px).
    pub rms_px: f64,
    /// The other planar solution's RMS: close to `rms_px` means an ambiguous pose.
    pub alternative_rms_px: f64,
    /// How it was decoded.
    pub quality: MarkerQuality,
}

fn marker_from(m: &sys::dp_marker, q: &sys::dp_marker_quality) -> Marker {
    let c = &m.corners;
    Marker {
        id: m.id,
        refined: m.refined != 0,
        corners: [[c[0], c[1]], [c[2], c[3]], [c[4], c[5]], [c[6], c[7]]],
        pose: if m.has_pose != 0 { Some(m.pose) } else { None },
        rms_px: m.rms_px,
        alternative_rms_px: m.alternative_rms_px,
        quality: MarkerQuality {
            detector: Detector::from_code(q.detector),
            hamming: if q.hamming >= 0 {
                Some(q.hamming)
            } else {
                None
            },
            decision_margin: if q.decision_margin >= 0.0 {
                Some(q.decision_margin)
            } else {
                None
            },
        },
    }
}

// Room for this many markers on the first call: a detection is not repeated to size the
// buffer unless an image holds more.
const FIRST_CAPACITY: usize = 64;

fn detect(
    image: Option<&sys::dp_image>,
    path: Option<&CString>,
    def: &DetectDef,
) -> Result<Vec<Marker>> {
    let raw = def.raw();
    let img = image.map_or(ptr::null(), |i| i as *const _);
    let p = path.map_or(ptr::null(), |p| p.as_ptr());
    // SAFETY: plain C structs, all fields written by the library before they are read.
    let mut markers: Vec<sys::dp_marker> = vec![unsafe { std::mem::zeroed() }; FIRST_CAPACITY];
    let mut quality: Vec<sys::dp_marker_quality> =
        vec![unsafe { std::mem::zeroed() }; FIRST_CAPACITY];
    let mut count = 0usize;
    loop {
        // SAFETY: img / p are live for the call; both buffers have markers.len() entries;
        // raw's strings live in `def`.
        let status = unsafe {
            sys::dp_detect_markers_ex(
                img,
                p,
                &raw,
                markers.as_mut_ptr(),
                quality.as_mut_ptr(),
                markers.len(),
                &mut count,
            )
        };
        if status == sys::DP_ERR_BUFFER_TOO_SMALL && count > markers.len() {
            // SAFETY: as above.
            markers.resize(count, unsafe { std::mem::zeroed() });
            quality.resize(count, unsafe { std::mem::zeroed() });
            continue;
        }
        check(status)?;
        break;
    }
    Ok(markers[..count]
        .iter()
        .zip(&quality[..count])
        .map(|(m, q)| marker_from(m, q))
        .collect())
}

/// The markers of `def`'s dictionary in a caller's image (no tracking). Thread-safe.
pub fn detect_markers(image: &Image, def: &DetectDef) -> Result<Vec<Marker>> {
    let raw = image.raw()?;
    detect(Some(&raw), None, def)
}

/// As [`detect_markers`], reading an image file (JPEG, PNG, ... as OpenCV decodes them).
pub fn detect_markers_file(path: impl AsRef<Path>, def: &DetectDef) -> Result<Vec<Marker>> {
    let p = c_path(path.as_ref())?;
    detect(None, Some(&p), def)
}
