//! Rig calibration through the binding, on OpenCV's four real ChArUco views (shared
//! data; the board is the defaults' 5 x 7, 40 / 20 mm, DICT_6X6_250), then a capture of
//! those views with the rig file it wrote.

mod common;

use std::sync::atomic::AtomicBool;
use std::sync::Arc;

use common::{assert_err, scratch, shared};
use demoplan::{
    calibrate_rig, calibrate_rig_with_progress, CalibrationDef, Status, Tracker, TrackerDef,
};

#[test]
fn calibrates_opencvs_charuco_views_and_captures_with_the_rig() {
    let dir = scratch("calibration");
    let views = dir.join("views");
    std::fs::create_dir_all(&views).unwrap();
    for i in 0..4 {
        let name = format!("opencv_contrib_4.6.0/img_{:02}.jpg", i);
        let src = match shared(&format!("markers/{}", name)) {
            Some(p) => p,
            None => return,
        };
        std::fs::copy(&src, views.join(format!("img_{:02}.jpg", i))).unwrap();
    }
    let out = dir.join("rig");
    let mut calls = Vec::new();
    let cameras = calibrate_rig_with_progress(
        &[&views],
        &CalibrationDef::new(),
        Some(&out),
        |done, total| calls.push((done, total)),
    )
    .unwrap();
    assert_eq!(cameras.len(), 1);
    let c = &cameras[0];
    assert_eq!((c.width, c.height, c.views), (640, 480, 4));
    assert!(c.intrinsic_rms_px < 0.5, "rms {}", c.intrinsic_rms_px);
    // OpenCV's tutorial calibration of these views: fx 452.5, fy 456.8, cx 317.7.
    assert!(
        (c.camera_matrix[0][0] / 452.5 - 1.0).abs() < 0.1,
        "{:?}",
        c.camera_matrix
    );
    assert!(
        (c.camera_matrix[1][1] / 456.8 - 1.0).abs() < 0.1,
        "{:?}",
        c.camera_matrix
    );
    assert!(
        (c.camera_matrix[0][2] - 317.7).abs() < 15.0,
        "{:?}",
        c.camera_matrix
    );
    assert_eq!(c.world_t_camera, [0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0]);
    assert_eq!(calls.last(), Some(&(4, Some(4))));
    let mut written: Vec<String> = std::fs::read_dir(&out)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    written.sort();
    assert_eq!(written, vec!["camera0.yml", "rig.json"]);

    // The same without progress: the same calibration.
    let again = calibrate_rig(&[&views], &CalibrationDef::new(), None).unwrap();
    assert_eq!(again, cameras);

    // The rig file it wrote is a capture's: markers 0 and 1 of the board, 2 squares apart.
    let objects = dir.join("objects.json");
    std::fs::write(
        &objects,
        r#"{"dictionary": "DICT_6X6_250", "objects": [
            {"name": "m0", "markers": [{"id": 0, "side": 0.02}]},
            {"name": "m1", "markers": [{"id": 1, "side": 0.02}]}]}"#,
    )
    .unwrap();
    let tracker = Tracker::capture(out.join("rig.json"), &objects, &TrackerDef::new()).unwrap();
    assert_eq!((tracker.camera_count(), tracker.frame_count()), (1, 4));
    let demo = tracker.demo("m1", "m0", 0.0).unwrap();
    for pose in demo.poses().unwrap() {
        let d = (pose[0].powi(2) + pose[1].powi(2) + pose[2].powi(2)).sqrt();
        assert!((d - 0.08).abs() < 0.004, "markers {} m apart", d);
    }
}

#[test]
fn calibration_errors_name_what_is_wrong() {
    let dir = scratch("calibration_errors");
    let none: [&std::path::Path; 0] = [];
    assert_err(
        calibrate_rig(&none, &CalibrationDef::new(), None),
        Status::OutOfRange,
        "",
    );
    assert_err(
        calibrate_rig(&[dir.join("missing")], &CalibrationDef::new(), None),
        Status::Io,
        "missing",
    );
    let empty = dir.join("empty");
    std::fs::create_dir_all(&empty).unwrap();
    assert_err(
        calibrate_rig(&[&empty], &CalibrationDef::new(), None),
        Status::InvalidArgument,
        "",
    );
    assert_err(
        calibrate_rig(&[&empty], &CalibrationDef::new().sides(0.02, 0.04), None),
        Status::OutOfRange,
        "",
    );
    assert_err(
        calibrate_rig(
            &[&empty],
            &CalibrationDef::new().dictionary("DICT_9X9_7").unwrap(),
            None,
        ),
        Status::UnknownName,
        "DICT_9X9_7",
    );
    let stopped = CalibrationDef::new().stop_flag(Arc::new(AtomicBool::new(true)));
    assert_err(
        calibrate_rig(&[&empty], &stopped, None),
        Status::Cancelled,
        "",
    );
}
