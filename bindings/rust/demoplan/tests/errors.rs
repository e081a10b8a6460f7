//! Bad input gives Err with the right status and the library's message naming what is
//! wrong; the status table matches the header; the pose helpers and the version.

mod common;

use common::{assert_err, assert_pose_close, example, scratch};
use demoplan::{
    compose, inverse, matrix_to_pose, pose_from_xyz_rpy, pose_to_matrix, quat_to_rpy, relative,
    rpy_to_quat, Demo, Mesh, MeshLoadDef, Pose, Scene, Status, IDENTITY,
};

fn line(n: usize) -> Vec<Pose> {
    (0..n)
        .map(|i| [0.01 * i as f64, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0])
        .collect()
}

#[test]
fn bad_demonstrations() {
    let mut poses = line(5);
    poses[3][3] = 2.0;
    assert_err(Demo::from_poses(&poses, None), Status::BadQuaternion, "3");
    let mut poses = line(5);
    poses[2][1] = f64::NAN;
    assert_err(Demo::from_poses(&poses, None), Status::NotFinite, "2");
    assert_err(Demo::from_poses(&line(1), None), Status::TooFewPoses, "");
    assert_err(
        Demo::from_poses(&line(3), Some(&[0.0, 1.0, 1.0])),
        Status::BadTimestamps,
        "2",
    );
    // The binding's own check: the C API would read past the end of `times`.
    assert_err(
        Demo::from_poses(&line(3), Some(&[0.0, 1.0])),
        Status::InvalidArgument,
        "times",
    );
}

#[test]
fn bad_files() {
    assert_err(
        Demo::load_csv("/nonexistent/demo.csv"),
        Status::Io,
        "/nonexistent/demo.csv",
    );
    let dir = scratch("bad_files");
    let ragged = dir.join("ragged.csv");
    std::fs::write(
        &ragged,
        "x,y,z,qw,qx,qy,qz\n0,0,0,1,0,0,0\n0,0,zero,1,0,0,0\n",
    )
    .unwrap();
    assert_err(Demo::load_csv(&ragged), Status::Parse, "zero");
    let columns = dir.join("columns.csv");
    std::fs::write(&columns, "a,b,c\n1,2,3\n4,5,6\n").unwrap();
    assert_err(Demo::load_csv(&columns), Status::UnknownName, "");
    assert_err(Scene::load(dir.join("none.json")), Status::Io, "none.json");
    let scene = dir.join("scene.json");
    std::fs::write(&scene, "{\"units\": \"m\", \"obstacles\": [").unwrap();
    assert_err(Scene::load(&scene), Status::Parse, "scene.json");
    assert_err(
        Demo::load_csv("bad\0name.csv"),
        Status::InvalidArgument,
        "NUL",
    );
}

#[test]
fn hostile_mesh_is_a_parse_error_not_a_crash() {
    let file = common::source_dir().join("tests/data/hostile/stl_facet_with_two_vertices.stl");
    assert_err(
        Mesh::load(&file, &MeshLoadDef::new()),
        Status::Parse,
        "stl_facet_with_two_vertices.stl",
    );
    assert_err(
        Mesh::load(
            example("scenes/l_insertion/G.stl"),
            &MeshLoadDef::new().scale(-1.0),
        ),
        Status::OutOfRange,
        "scale",
    );
    // The scale reaches the library: millimetres of the same file are 1000 times larger.
    let (_, m_max) = Mesh::load(example("scenes/l_insertion/G.stl"), &MeshLoadDef::new())
        .unwrap()
        .bounds()
        .unwrap();
    let mm = MeshLoadDef::new().scale(1000.0);
    let (_, mm_max) = Mesh::load(example("scenes/l_insertion/G.stl"), &mm)
        .unwrap()
        .bounds()
        .unwrap();
    for (a, b) in mm_max.iter().zip(&m_max) {
        assert!(
            (a - 1000.0 * b).abs() <= 1e-9 * a.abs().max(1.0),
            "{:?} vs {:?}",
            mm_max,
            m_max
        );
    }
}

#[test]
fn status_codes_match_the_header() {
    let codes = [
        (Status::InvalidArgument, -1),
        (Status::Parse, -7),
        (Status::InvalidState, -19),
        (Status::NoSolution, -23),
        (Status::Other(-99), -99),
    ];
    for (s, c) in codes {
        assert_eq!(s.code(), c);
        assert_eq!(Status::from_code(c), s);
    }
    for c in -23..=-1 {
        assert!(
            !matches!(Status::from_code(c), Status::Other(_)),
            "{} unknown",
            c
        );
        assert_eq!(Status::from_code(c).code(), c);
    }
    assert!(
        Status::Parse.description().starts_with("DP_ERR_PARSE"),
        "{}",
        Status::Parse.description()
    );
    let e = Demo::load_csv("/nonexistent.csv").unwrap_err();
    let text = e.to_string();
    assert!(
        text.starts_with("DP_ERR_IO") && text.contains("(-6)") && text.contains(e.message()),
        "{}",
        text
    );
}

#[test]
fn errors_are_per_thread() {
    // dp_last_error is thread-local: a failure on another thread does not reach this one.
    let here = Demo::load_csv("/nonexistent/a.csv").unwrap_err();
    let there = std::thread::spawn(|| Demo::load_csv("/nonexistent/b.csv").unwrap_err())
        .join()
        .unwrap();
    assert!(here.message().contains("a.csv") && there.message().contains("b.csv"));
}

#[test]
fn pose_helpers() {
    let a = pose_from_xyz_rpy([0.1, -0.2, 0.3], [0.2, -0.3, 1.0]).unwrap();
    let b = pose_from_xyz_rpy([0.0, 0.5, 0.0], [-0.4, 0.1, 0.2]).unwrap();
    assert_pose_close(
        &compose(&inverse(&a).unwrap(), &a).unwrap(),
        &IDENTITY,
        1e-12,
    );
    assert_pose_close(&compose(&a, &relative(&a, &b).unwrap()).unwrap(), &b, 1e-12);
    let rpy = quat_to_rpy([a[3], a[4], a[5], a[6]]).unwrap();
    for (x, y) in rpy.iter().zip([0.2, -0.3, 1.0]) {
        assert!((x - y).abs() < 1e-12, "{:?}", rpy);
    }
    let m = pose_to_matrix(&a).unwrap();
    assert_eq!((m[3], m[7], m[11], m[15]), (0.1, -0.2, 0.3, 1.0));
    assert_pose_close(&matrix_to_pose(&m).unwrap(), &a, 1e-12);
    let q = rpy_to_quat([0.0, 0.0, std::f64::consts::PI]).unwrap();
    assert!(
        q[0].abs() < 1e-12 && (q[3].abs() - 1.0).abs() < 1e-12,
        "{:?}",
        q
    );
    assert_err(
        compose(&[0.0, 0.0, 0.0, 0.5, 0.0, 0.0, 0.0], &IDENTITY),
        Status::BadQuaternion,
        "",
    );
    let mut bad = m;
    bad[15] = 2.0;
    assert_err(matrix_to_pose(&bad), Status::InvalidArgument, "");
}

#[test]
fn versions_agree() {
    let n = demoplan::version_number();
    assert_eq!(n, demoplan::HEADER_VERSION);
    assert_eq!(
        demoplan::version_string(),
        format!("{}.{}.{}", n / 10000, n / 100 % 100, n % 100)
    );
}
