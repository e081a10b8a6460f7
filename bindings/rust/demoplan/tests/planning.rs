//! Meshes, scenes and object planning: a hand-built scene of boxes whose distances are
//! known, and the L insertion planned from its demonstration.

mod common;

use common::{assert_err, assert_pose_close, example, scratch};
use demoplan::{
    plan_object, plan_params, planner_names, Demo, Fit, Mesh, PlanDef, PlanStatus, PlannedPath,
    RankDef, Scene, SceneBuilder, Status, IDENTITY,
};

fn at(x: f64, y: f64, z: f64) -> demoplan::Pose {
    [x, y, z, 1.0, 0.0, 0.0, 0.0]
}

/// A 10 cm wall at x = 0 (2 cm thick) and a 2 cm cube that goes round it, from x = -0.1
/// to x = +0.1.
fn wall_scene() -> demoplan::Result<Scene> {
    let wall = Mesh::cuboid([0.02, 0.1, 0.1])?;
    let part = Mesh::cuboid([0.02, 0.02, 0.02])?;
    let mut b = SceneBuilder::new()?;
    b.add_obstacle("wall", &wall, &at(0.0, 0.0, 0.0))?
        .set_object("cube", &part, None)?
        .set_start(&at(-0.1, 0.0, 0.0))?
        .set_goal(&at(0.1, 0.0, 0.0))?
        .set_bounds([-0.2, -0.2, -0.2], [0.2, 0.2, 0.2])?;
    Ok(b.commit()?)
}

#[test]
fn tuning_parameters_by_name_are_range_checked() {
    let params = plan_params();
    let growth = params.iter().find(|p| p.name == "budget_growth").unwrap();
    assert_eq!(
        (growth.min_value, growth.max_value, growth.default_value),
        (1.0, 1000.0, 2.0)
    );
    let def = PlanDef::new().param("budget_growth", 3.0).unwrap();
    assert_eq!(def.get_param("budget_growth").unwrap(), 3.0);
    for p in &params {
        assert_eq!(
            PlanDef::new().get_param(&p.name).unwrap(),
            p.default_value,
            "{}",
            p.name
        );
    }
    assert_err(
        PlanDef::new().param("budget_growth", 0.5).map(|_| ()),
        Status::OutOfRange,
        "[1, 1000]",
    );
    assert_err(
        PlanDef::new().param("no_such_knob", 1.0).map(|_| ()),
        Status::UnknownName,
        "no_such_knob",
    );
}

#[test]
fn mesh_from_arrays_reads_back() {
    let m = Mesh::cuboid([0.1, 0.2, 0.3]).unwrap();
    assert_eq!(
        (m.triangle_count(), m.vertex_count(), m.dropped_primitives()),
        (12, 8, 0)
    );
    let (lo, hi) = m.bounds().unwrap();
    assert_eq!((lo, hi), ([-0.05, -0.1, -0.15], [0.05, 0.1, 0.15]));
    assert_eq!(m.vertices().unwrap().len(), 8);
    let t = m.triangles().unwrap();
    assert_eq!(t.len(), 12);
    assert!(t.iter().flatten().all(|&i| i < 8));
    assert_err(
        Mesh::from_arrays(&[[0.0; 3]; 3], &[[0, 1, 3]]),
        Status::BadMesh,
        "3",
    );
}

#[test]
fn hand_built_scene_contacts_and_distances() {
    let scene = wall_scene().unwrap();
    scene.validate().unwrap();
    let obstacles = scene.obstacles().unwrap();
    assert_eq!(obstacles.len(), 1);
    assert_eq!(
        (obstacles[0].name.as_str(), obstacles[0].triangles),
        ("wall", 12)
    );
    assert_eq!(scene.object_name(), "cube");
    assert_eq!(scene.start().unwrap(), at(-0.1, 0.0, 0.0));

    let hit = scene.check_pose(&at(0.005, 0.0, 0.0)).unwrap();
    assert!(hit.colliding);
    assert_eq!(hit.obstacle, Some(0));
    // Faces 10 cm - 1 cm - 1 cm = 8 cm apart along x.
    let free = scene.distance(&at(-0.1, 0.0, 0.0)).unwrap();
    assert!(!free.colliding);
    assert!((free.distance - 0.08).abs() < 1e-9, "{}", free.distance);
    assert!(
        (free.point_object[0] - -0.09).abs() < 1e-9
            && (free.point_obstacle[0] - -0.01).abs() < 1e-9
    );
    assert!(scene
        .check_pose(&at(-0.1, 0.0, 0.0))
        .unwrap()
        .distance
        .is_nan());
}

#[test]
fn a_failed_commit_returns_the_builder() {
    let part = Mesh::cuboid([0.02, 0.02, 0.02]).unwrap();
    let mut b = SceneBuilder::new().unwrap();
    b.set_object("cube", &part, None)
        .unwrap()
        .set_start(&IDENTITY)
        .unwrap();
    b.set_bounds([-1.0; 3], [1.0; 3]).unwrap();
    let failed = b.commit().unwrap_err();
    assert_eq!(failed.error.status(), Status::InvalidState);
    assert!(
        failed.error.message().contains("goal"),
        "{}",
        failed.error.message()
    );
    let mut b = failed.builder;
    b.set_goal(&at(0.5, 0.0, 0.0)).unwrap();
    let scene = b.commit().unwrap();
    assert_eq!(scene.goal().unwrap(), at(0.5, 0.0, 0.0));
    assert_err(
        SceneBuilder::new()
            .unwrap()
            .set_bounds([1.0; 3], [0.0; 3])
            .map(|_| ()),
        Status::OutOfRange,
        "",
    );
}

#[test]
fn plans_around_the_wall_without_a_demonstration() {
    let scene = wall_scene().unwrap();
    let path = plan_object(&scene, None, &PlanDef::new().seed(3).checks_per_second(1e5)).unwrap();
    assert_eq!(path.status(), PlanStatus::Solved, "{}", path.message());
    let poses = path.poses().unwrap();
    assert_pose_close(&poses[0], &scene.start().unwrap(), 1e-9);
    assert_pose_close(poses.last().unwrap(), &scene.goal().unwrap(), 1e-9);
    for p in &poses {
        assert!(!scene.check_pose(p).unwrap().colliding, "{:?} collides", p);
    }
    let cert = path.certificate().unwrap();
    assert!(cert.min_clearance > 0.0, "{:?}", cert);
}

#[test]
fn planner_names_start_with_ddrrtconnect() {
    let names = planner_names();
    assert_eq!(names[0], "DDRRTConnect");
    assert!(names.iter().any(|n| n == "RRTConnect"), "{:?}", names);
}

fn l_insertion() -> (Scene, Demo) {
    let scene = Scene::load(example("scenes/l_insertion/scene.json")).unwrap();
    let demo = Demo::load_csv(example("scenes/l_insertion/demo.csv")).unwrap();
    (scene, demo)
}

fn guided() -> PlanDef {
    PlanDef::new()
        .seed(5)
        .checks_per_second(1e5)
        .time_limit(60.0)
        .rank(RankDef::new().fit(Fit::Spline))
}

#[test]
fn guided_l_insertion_is_solved_collision_free_and_reproducible() {
    let (scene, demo) = l_insertion();
    scene.validate().unwrap();
    assert_eq!(scene.obstacles().unwrap()[0].name, "G");
    let a = plan_object(&scene, Some(&demo), &guided()).unwrap();
    let b = plan_object(&scene, Some(&demo), &guided()).unwrap();
    assert!(a.solved(), "{}", a.message());
    let poses = a.poses().unwrap();
    assert!(poses.len() >= 2);
    assert_eq!(poses, b.poses().unwrap()); // checks_per_second: bit for bit
    assert_pose_close(&poses[0], &scene.start().unwrap(), 1e-9);
    assert_pose_close(poses.last().unwrap(), &scene.goal().unwrap(), 1e-9);
    for p in &poses {
        assert!(!scene.check_pose(p).unwrap().colliding, "{:?} collides", p);
    }
    let segments = a.segments().unwrap();
    assert_eq!(segments[0].from, -1);
    assert_eq!(segments.last().unwrap().to, -2);
    assert!(segments.iter().all(|s| s.solved && !s.planner.is_empty()));
    let used = a.used_keyposes().unwrap();
    let mut sorted = used.clone();
    sorted.sort_unstable();
    assert_eq!(used, sorted); // visited in demonstration order
                              // Ranked candidates guide the path; subdivision may add other demonstration poses.
    let candidates = a.candidates().unwrap();
    assert!(
        used.iter().any(|u| candidates.contains(u)),
        "{:?} uses none of {:?}",
        used,
        candidates
    );
    assert!(used
        .iter()
        .chain(&candidates)
        .all(|&i| (i as usize) < demo.len()));
    assert_eq!(a.seed(), 5);
    assert_eq!(a.planner(), "DDRRTConnect");
    assert!(a.validity_checks() > 0 && a.total_time() > 0.0);
    assert!(a.raw_poses().unwrap().len() >= 2);
}

#[test]
fn path_json_round_trip() {
    let (scene, demo) = l_insertion();
    let path = plan_object(&scene, Some(&demo), &guided()).unwrap();
    let file = scratch("path_json").join("path.json");
    path.write_json(&file).unwrap();
    let back = PlannedPath::load_json(&file).unwrap();
    assert_eq!(back.status(), PlanStatus::Solved);
    assert_eq!(back.poses().unwrap(), path.poses().unwrap());
    assert_eq!(back.used_keyposes().unwrap(), path.used_keyposes().unwrap());
    assert_err(
        path.write_json(file.join("no/such/dir.json")),
        Status::Io,
        "",
    );
}

#[test]
fn the_checked_in_paths_load() {
    for name in ["l_insertion_seed1_path.json", "l_insertion_seed5_path.json"] {
        let p = PlannedPath::load_json(common::source_dir().join("tests/data").join(name)).unwrap();
        assert!(p.solved(), "{}: {}", name, p.message());
        assert!(p.poses().unwrap().len() >= 2);
    }
}

#[test]
fn a_check_budget_ends_in_timeout_not_an_error() {
    let (scene, _) = l_insertion();
    let path = plan_object(
        &scene,
        None,
        &PlanDef::new().max_checks(20).checks_per_second(1e5),
    )
    .unwrap();
    assert_eq!(path.status(), PlanStatus::Timeout, "{}", path.message());
    assert!(path.poses().unwrap().is_empty());
}

#[test]
fn bad_options_are_errors_naming_the_field() {
    let (scene, demo) = l_insertion();
    assert_err(
        plan_object(&scene, None, &PlanDef::new().planner("nope").unwrap()),
        Status::UnknownName,
        "nope",
    );
    assert_err(
        plan_object(&scene, None, &PlanDef::new().time_limit(0.0)),
        Status::OutOfRange,
        "time_limit",
    );
    assert_err(
        plan_object(&scene, None, &PlanDef::new().split_try_time(-1.0)),
        Status::OutOfRange,
        "split_try_time",
    );
    let bad_rank = guided().rank(RankDef::new().derivative(3));
    assert_err(
        plan_object(&scene, Some(&demo), &bad_rank),
        Status::OutOfRange,
        "derivative",
    );
}

#[test]
fn a_stop_flag_cancels_planning() {
    let (scene, demo) = l_insertion();
    let flag = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(true));
    let path = plan_object(&scene, Some(&demo), &guided().stop_flag(flag.clone())).unwrap();
    assert_eq!(path.status(), PlanStatus::Cancelled, "{}", path.message());
    assert!(path.poses().unwrap().is_empty());
    // The same def without the flag raised plans normally.
    flag.store(false, std::sync::atomic::Ordering::Relaxed);
    assert!(plan_object(&scene, Some(&demo), &guided().stop_flag(flag))
        .unwrap()
        .solved());
}
