//! Marker detection and tracking through the binding: markers drawn here, pixel by
//! pixel, from a custom dictionary (so every corner and pose is known exactly), and the
//! shipped two-camera recording against its ground truth.

mod common;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

use common::{assert_err, assert_pose_close, example, scratch};
use demoplan::{
    detect_markers, detect_markers_file, DetectDef, Detector, Image, PixelFormat, Pose, Status,
    Tracker, TrackerDef,
};

// Two 4x4 codes (row-major, 1 = white, as OpenCV writes dictionaries), each at least 6
// bits from its own rotations and 7 from the other's.
const CODES: [&str; 2] = ["1101110100000111", "1101101001101101"];
const WIDTH: u32 = 320;
const HEIGHT: u32 = 160;
const CELL: usize = 16; // px; a marker is 6 cells (code and black border): 96 px
const LEFT: [usize; 2] = [40, 184]; // the markers' first pixel column
const TOP: usize = 32;
// Pinhole camera without distortion: a 96 px marker of 48 mm is 0.2 m away.
const FOCAL: f64 = 400.0;
const SIDE: f64 = 0.048;

/// White background, marker i of CODES with its black border at (LEFT[i], TOP).
fn drawn_markers() -> Vec<u8> {
    let mut px = vec![255u8; (WIDTH * HEIGHT) as usize];
    for (code, left) in CODES.iter().zip(LEFT) {
        for cy in 0..6 {
            for cx in 0..6 {
                let inner = (1..5).contains(&cx) && (1..5).contains(&cy);
                let white = inner && code.as_bytes()[(cy - 1) * 4 + (cx - 1)] == b'1';
                for y in 0..CELL {
                    for x in 0..CELL {
                        let (row, col) = (TOP + cy * CELL + y, left + cx * CELL + x);
                        px[row * WIDTH as usize + col] = if white { 255 } else { 0 };
                    }
                }
            }
        }
    }
    px
}

/// The dictionary, the camera and a layout of two one-marker objects M (id 0) and F (id 1).
struct Files {
    dictionary: PathBuf,
    camera: PathBuf,
    objects: PathBuf,
}

fn write_files(dir: &Path) -> Files {
    let dictionary = dir.join("dictionary.yml");
    std::fs::write(
        &dictionary,
        format!(
            "%YAML:1.0\n---\nnmarkers: 2\nmarkersize: 4\nmaxCorrectionBits: 0\n\
             marker_0: \"{}\"\nmarker_1: \"{}\"\n",
            CODES[0], CODES[1]
        ),
    )
    .unwrap();
    let camera = dir.join("camera.yml");
    std::fs::write(
        &camera,
        format!(
            "%YAML:1.0\n---\nimage_width: {}\nimage_height: {}\n\
             camera_matrix: !!opencv-matrix\n   rows: 3\n   cols: 3\n   dt: d\n\
             \x20  data: [ {f}, 0., {cx}, 0., {f}, {cy}, 0., 0., 1. ]\n\
             distortion_coefficients: !!opencv-matrix\n   rows: 1\n   cols: 5\n   dt: d\n\
             \x20  data: [ 0., 0., 0., 0., 0. ]\n",
            WIDTH,
            HEIGHT,
            f = FOCAL,
            cx = (WIDTH as f64 - 1.0) / 2.0,
            cy = (HEIGHT as f64 - 1.0) / 2.0
        ),
    )
    .unwrap();
    let objects = dir.join("objects.json");
    std::fs::write(
        &objects,
        format!(
            r#"{{"dictionary": {{"file": "dictionary.yml"}}, "objects": [
                {{"name": "M", "markers": [{{"id": 0, "side": {s}}}]}},
                {{"name": "F", "markers": [{{"id": 1, "side": {s}}}]}}]}}"#,
            s = SIDE
        ),
    )
    .unwrap();
    Files {
        dictionary,
        camera,
        objects,
    }
}

/// Detection with the drawn camera and the markers' side: every marker gets a pose.
fn posed_def(files: &Files) -> DetectDef {
    DetectDef::new()
        .dictionary_file(&files.dictionary)
        .unwrap()
        .camera_file(&files.camera)
        .unwrap()
        .marker_side(SIDE)
}

/// Where marker i is seen from the camera: 0.2 m ahead, 72 px (0.036 m) left or right of
/// the principal point, its face towards the camera (180 degrees about x).
fn expected_camera_t_marker(i: usize) -> Pose {
    let x = if i == 0 { -0.036 } else { 0.036 };
    [x, 0.0, FOCAL * SIDE / 96.0, 0.0, 1.0, 0.0, 0.0]
}

#[test]
fn detects_drawn_markers_at_their_pixels() {
    let dir = scratch("vision_detect");
    let files = write_files(&dir);
    let pixels = drawn_markers();
    let image = Image::new(&pixels, WIDTH, HEIGHT, PixelFormat::Gray8).unwrap();
    let def = DetectDef::new().dictionary_file(&files.dictionary).unwrap();
    let mut markers = detect_markers(&image, &def).unwrap();
    markers.sort_by_key(|m| m.id);
    assert_eq!(markers.iter().map(|m| m.id).collect::<Vec<_>>(), vec![0, 1]);
    for (m, left) in markers.iter().zip(LEFT) {
        // The black square covers pixels left..left+95: its edges are half a pixel out.
        let (x0, y0) = (left as f64 - 0.5, TOP as f64 - 0.5);
        let (x1, y1) = (x0 + 96.0, y0 + 96.0);
        let expected = [[x0, y0], [x1, y0], [x1, y1], [x0, y1]];
        for (c, e) in m.corners.iter().zip(expected) {
            assert!(
                (c[0] - e[0]).abs() < 0.25 && (c[1] - e[1]).abs() < 0.25,
                "marker {} corner {:?}, expected {:?}",
                m.id,
                c,
                e
            );
        }
        assert!(m.refined);
        assert_eq!(m.pose, None, "no camera file: no pose");
        assert_eq!(
            m.quality.detector,
            Detector::OpenCv,
            "a custom dictionary is OpenCV's"
        );
        assert_eq!(m.quality.hamming, None);
    }

    // With the camera and the side, each marker's pose.
    let posed = posed_def(&files);
    let mut markers = detect_markers(&image, &posed).unwrap();
    markers.sort_by_key(|m| m.id);
    for (i, m) in markers.iter().enumerate() {
        let pose = m.pose.expect("a pose with camera file and side");
        assert_pose_close(&pose, &expected_camera_t_marker(i), 1e-3);
        assert!(m.rms_px < 0.5, "rms {}", m.rms_px);
    }

    // The same pixels as BGR in rows padded to 1000 bytes give the same markers.
    let stride = 1000;
    let mut bgr = vec![7u8; stride * HEIGHT as usize];
    for y in 0..HEIGHT as usize {
        for x in 0..WIDTH as usize {
            let v = pixels[y * WIDTH as usize + x];
            bgr[y * stride + 3 * x..y * stride + 3 * x + 3].copy_from_slice(&[v, v, v]);
        }
    }
    let padded = Image::with_stride(&bgr, WIDTH, HEIGHT, stride, PixelFormat::Bgr8).unwrap();
    let mut again = detect_markers(&padded, &def).unwrap();
    again.sort_by_key(|m| m.id);
    let mut gray = detect_markers(&image, &def).unwrap();
    gray.sort_by_key(|m| m.id);
    assert_eq!(again, gray);
}

#[test]
fn detection_errors_name_what_is_wrong() {
    let dir = scratch("vision_detect_errors");
    let files = write_files(&dir);
    let pixels = drawn_markers();

    // A buffer too short for its size is refused by the binding, before the library.
    let e = Image::new(&pixels[..1000], WIDTH, HEIGHT, PixelFormat::Gray8).unwrap_err();
    assert_eq!(e.status(), Status::InvalidArgument);
    assert!(e.message().contains("1000 bytes"), "{}", e);
    let e = Image::with_stride(&pixels, WIDTH, HEIGHT, 100, PixelFormat::Gray8).unwrap_err();
    assert!(e.message().contains("stride 100"), "{}", e);

    let image = Image::new(&pixels, WIDTH, HEIGHT, PixelFormat::Gray8).unwrap();
    // The library's own checks: an unknown dictionary, an image whose size is not the
    // calibration's, a zero-sized image.
    let unknown = DetectDef::new().dictionary("DICT_9X9_7").unwrap();
    assert_err(
        detect_markers(&image, &unknown),
        Status::UnknownName,
        "DICT_9X9_7",
    );
    let half = Image::new(&pixels, WIDTH / 2, HEIGHT, PixelFormat::Gray8).unwrap();
    let posed = posed_def(&files);
    assert_err(
        detect_markers(&half, &posed),
        Status::InvalidArgument,
        "320",
    );
    let empty = Image::new(&[], 0, 0, PixelFormat::Gray8).unwrap();
    assert_err(
        detect_markers(&empty, &DetectDef::new()),
        Status::OutOfRange,
        "",
    );
    assert_err(
        detect_markers_file(dir.join("missing.png"), &DetectDef::new()),
        Status::Io,
        "missing.png",
    );

    // A stop flag already set cancels; the detection still works afterwards.
    let flag = Arc::new(AtomicBool::new(true));
    let stopped = DetectDef::new()
        .dictionary_file(&files.dictionary)
        .unwrap()
        .stop_flag(flag.clone());
    assert_err(detect_markers(&image, &stopped), Status::Cancelled, "");
    flag.store(false, Ordering::Relaxed);
    assert_eq!(detect_markers(&image, &stopped).unwrap().len(), 2);
}

#[test]
fn tracks_drawn_objects_and_makes_their_demonstration() {
    let dir = scratch("vision_tracker");
    let files = write_files(&dir);
    let pixels = drawn_markers();
    let image = Image::new(&pixels, WIDTH, HEIGHT, PixelFormat::Gray8).unwrap();
    let mut tracker =
        Tracker::create(&[&files.camera], None, &files.objects, &TrackerDef::new()).unwrap();
    assert_eq!(tracker.camera_count(), 1);
    assert_eq!(tracker.object_names(), vec!["M", "F"]);
    for k in 0..3 {
        tracker.push_frame(0, 0.1 * k as f64, &image).unwrap();
    }
    tracker.flush().unwrap();
    assert_eq!(tracker.frame_count(), 3);

    let m = tracker.object_index("M").unwrap();
    let f = tracker.object_index("F").unwrap();
    for (object, i) in [(m, 0), (f, 1)] {
        for (k, p) in tracker.object_poses(object).unwrap().iter().enumerate() {
            assert!((p.t - 0.1 * k as f64).abs() < 1e-12, "frame time {}", p.t);
            let pose = p.pose.expect("the object is seen in every frame");
            assert_pose_close(&pose, &expected_camera_t_marker(i), 1e-3);
            assert_eq!((p.cameras, p.markers, p.corners), (1, 1, 4));
            assert!(p.confidence > 0.0 && p.confidence <= 1.0);
        }
        let cams = tracker.object_cameras(2, object).unwrap();
        assert_eq!((cams.used, cams.dropped, cams.rejected), (1, 0, false));
        assert_eq!(tracker.sightings(0, object).unwrap(), 3);
    }
    tracker.check().unwrap();
    let report = tracker.camera_report(0).unwrap();
    assert_eq!((report.images, report.frames_without), (3, 0));

    // F_T_M: M is 72 mm to F's -x, with the same orientation.
    let demo = tracker.demo("M", "F", 0.0).unwrap();
    assert_eq!(demo.len(), 3);
    for pose in demo.poses().unwrap() {
        assert_pose_close(&pose, &[-0.072, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0], 2e-3);
    }

    // What the tracker refuses, leaving it as it was.
    let half = Image::new(&pixels, WIDTH / 2, HEIGHT, PixelFormat::Gray8).unwrap();
    assert_err(
        tracker.push_frame(0, 1.0, &half),
        Status::InvalidArgument,
        "160",
    );
    assert_err(
        tracker.push_frame(0, 0.05, &image),
        Status::BadTimestamps,
        "",
    );
    assert_err(
        tracker.push_frame(1, 1.0, &image),
        Status::OutOfRange,
        "camera",
    );
    assert_eq!(tracker.frame_count(), 3);
    assert_err(tracker.object_index("L"), Status::UnknownName, "M, F");
    assert_err(tracker.object_pose(3, m), Status::OutOfRange, "");
    assert_err(tracker.demo("M", "nope", 0.0), Status::UnknownName, "nope");
    assert_err(
        Tracker::create(
            &[&files.camera],
            Some(&[]),
            &files.objects,
            &TrackerDef::new(),
        ),
        Status::InvalidArgument,
        "0 poses for 1 camera",
    );
    assert_err(
        Tracker::create(
            &[&files.camera],
            None,
            &files.objects,
            &TrackerDef::new().objects("M", "G").unwrap(),
        ),
        Status::UnknownName,
        "G",
    );
}

/// The first pose of each row of truth.csv (t, x, y, z, qw, qx, qy, qz).
fn truth(path: &Path) -> Vec<(f64, Pose)> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .filter(|l| !l.starts_with('#') && !l.starts_with('t'))
        .map(|l| {
            let v: Vec<f64> = l.split(',').map(|x| x.parse().unwrap()).collect();
            (v[0], [v[1], v[2], v[3], v[4], v[5], v[6], v[7]])
        })
        .collect()
}

#[test]
fn captures_the_shipped_recording_close_to_its_truth() {
    let dir = example("recordings/l_insertion");
    let def = TrackerDef::new().objects("L", "G").unwrap();
    let mut calls = Vec::new();
    let tracker = Tracker::capture_with_progress(
        dir.join("rig.json"),
        dir.join("objects.json"),
        &def,
        |done, total| calls.push((done, total)),
    )
    .unwrap();
    assert_eq!(tracker.camera_count(), 2);
    assert_eq!(tracker.frame_count(), 88);
    assert!(!calls.is_empty());
    assert!(
        calls.windows(2).all(|w| w[0].0 < w[1].0),
        "progress in order: {:?}",
        calls
    );
    assert_eq!(calls.last().unwrap().0, 88);

    let demo = tracker.demo("L", "G", 0.0).unwrap();
    let truth = truth(&dir.join("truth.csv"));
    assert_eq!(demo.len(), truth.len(), "every frame has both objects");
    for (pose, (t, expected)) in demo.poses().unwrap().iter().zip(&truth) {
        // The README's check: largest error 0.99 mm and 0.56 degree.
        assert_pose_close(pose, expected, 2e-3);
        let _ = t;
    }
    assert_eq!(
        demo.times().unwrap(),
        truth.iter().map(|(t, _)| *t).collect::<Vec<_>>()
    );

    // The same recording without progress gives the same poses, byte for byte.
    let plain = Tracker::capture(dir.join("rig.json"), dir.join("objects.json"), &def).unwrap();
    assert_eq!(
        plain.demo("L", "G", 0.0).unwrap().poses().unwrap(),
        demo.poses().unwrap()
    );

    // A stop flag already set, a limit too short.
    let stopped = def.clone().stop_flag(Arc::new(AtomicBool::new(true)));
    assert_err(
        Tracker::capture(dir.join("rig.json"), dir.join("objects.json"), &stopped),
        Status::Cancelled,
        "",
    );
    let hurried = def.clone().time_limit_s(1e-4);
    assert_err(
        Tracker::capture(dir.join("rig.json"), dir.join("objects.json"), &hurried),
        Status::Timeout,
        "",
    );
}

#[test]
#[should_panic(expected = "progress closure panicked")]
fn a_panic_in_the_progress_closure_reaches_the_caller() {
    let dir = example("recordings/l_insertion");
    let _ = Tracker::capture_with_progress(
        dir.join("rig.json"),
        dir.join("objects.json"),
        &TrackerDef::new(),
        |_, _| panic!("progress closure panicked"),
    );
}

#[test]
fn detects_the_recording_frames_markers_from_a_file() {
    let dir = example("recordings/l_insertion");
    let def = DetectDef::new()
        .dictionary("DICT_5X5_100")
        .unwrap()
        .camera_file(dir.join("camera0.yml"))
        .unwrap()
        .marker_side(0.03);
    let markers = detect_markers_file(dir.join("camera0/frame_0000.jpg"), &def).unwrap();
    assert!(markers.len() >= 3, "{} markers", markers.len());
    let layout = std::fs::read_to_string(dir.join("objects.json")).unwrap();
    for m in &markers {
        assert!(
            layout.contains(&format!("\"id\": {},", m.id)),
            "id {} is not in the layout",
            m.id
        );
        assert!(m.pose.is_some());
    }
}
