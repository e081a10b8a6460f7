//! Shared by the integration tests: where the project's data is, scratch files,
//! assertions on poses and errors.
#![allow(dead_code)]

use std::path::PathBuf;

use demoplan::{Error, Pose, Status};

/// The project's source tree: DEMOPLAN_SOURCE_DIR (set by ctest), else three levels
/// above this crate (bindings/rust/demoplan).
pub fn source_dir() -> PathBuf {
    std::env::var_os("DEMOPLAN_SOURCE_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../.."))
}

/// A file of the project's examples/.
pub fn example(rel: &str) -> PathBuf {
    source_dir().join("examples").join(rel)
}

/// A file of the shared data (DEMOPLAN_SHARED_DIR, default <source>/../shared), or None
/// when it is missing: the test then skips, except under CI=true, where it fails.
pub fn shared(rel: &str) -> Option<PathBuf> {
    let dir = std::env::var_os("DEMOPLAN_SHARED_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| source_dir().join("../shared"));
    let p = dir.join(rel);
    if p.exists() {
        return Some(p);
    }
    assert!(
        std::env::var("CI").map_or(true, |v| v != "true"),
        "shared data {:?} missing under CI",
        p
    );
    eprintln!(
        "skipped: shared data {:?} missing (set DEMOPLAN_SHARED_DIR)",
        p
    );
    None
}

/// A fresh scratch directory for one test, inside cargo's target directory.
pub fn scratch(name: &str) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// The L insertion's cell: the robot's base in the scene and the grasp on the part.
pub const WORLD_T_BASE: Pose = [-0.45, 0.2, 0.0, 1.0, 0.0, 0.0, 0.0];
pub const OBJECT_T_TOOL: Pose = [-0.046, 0.0, 0.15, 1.0, 0.0, 0.0, 0.0];

/// Asserts two poses are the same rigid transform within `tol` (m, and |q.q'| for the
/// rotation, sign-free).
pub fn assert_pose_close(a: &Pose, b: &Pose, tol: f64) {
    let dp = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
    let dot: f64 = (3..7).map(|i| a[i] * b[i]).sum();
    assert!(
        dp <= tol,
        "positions differ by {} m: {:?} vs {:?}",
        dp,
        a,
        b
    );
    assert!(
        1.0 - dot.abs() <= tol,
        "rotations differ (|q.q'| = {}): {:?} vs {:?}",
        dot.abs(),
        a,
        b
    );
}

/// Asserts `r` failed with `status` and a message that contains `needle`; returns the error.
pub fn assert_err<T: std::fmt::Debug>(
    r: demoplan::Result<T>,
    status: Status,
    needle: &str,
) -> Error {
    let e = r.expect_err("expected an error");
    assert_eq!(e.status(), status, "wrong status: {}", e);
    assert!(!e.message().is_empty(), "empty message for {:?}", status);
    assert!(
        e.message().contains(needle),
        "message {:?} does not name {:?}",
        e.message(),
        needle
    );
    e
}
