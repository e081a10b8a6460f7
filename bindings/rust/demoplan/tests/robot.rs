//! Robots: the project's Nextage-like model (FK/IK, collision, timing, the trajectory
//! that carries the L insertion's part along its planned path) and the real UR5e of the
//! shared data.

mod common;

use common::{
    assert_err, assert_pose_close, example, scratch, shared, OBJECT_T_TOOL, WORLD_T_BASE,
};
use demoplan::{
    compose, inverse, plan_object, plan_robot, Demo, Fit, IkDef, JointType, PlanDef, RankDef,
    Robot, RobotDef, RobotPlanDef, RobotPlanOutcome, Scene, Status, TimingDef,
};

const Q: [f64; 7] = [0.1, 0.1, 0.1, -0.5, 0.1, 0.1, 0.1];

fn arm() -> RobotDef {
    RobotDef::new().chain("WAIST", "RARM_JOINT5_Link").unwrap()
}

fn raised_arm() -> RobotDef {
    arm()
        .rest_joint("LARM_JOINT1", -0.01)
        .unwrap()
        .rest_joint("LARM_JOINT2", -1.57)
        .unwrap()
}

fn nextage(def: &RobotDef) -> Robot {
    Robot::load_urdf(example("robots/nextage_like.urdf"), def).unwrap()
}

#[test]
fn model_and_chain() {
    let r = nextage(&arm());
    assert_eq!(r.name(), "nextage_like");
    assert_eq!(r.dof(), 7);
    let mut want = vec!["CHEST_JOINT0".to_string()];
    want.extend((0..6).map(|i| format!("RARM_JOINT{}", i)));
    assert_eq!(r.chain_joint_names().unwrap(), want);
    assert!(r.link_names().iter().any(|l| l == "WAIST"));
    let joints = r.joints().unwrap();
    let j2 = joints.iter().find(|j| j.name == "RARM_JOINT2").unwrap();
    assert_eq!(j2.joint_type, JointType::Revolute);
    let (lo, hi) = j2.limits.unwrap();
    assert!(lo < hi);
    assert!((r.middle().unwrap()[3] - 0.5 * (lo + hi)).abs() < 1e-12);
    let (velocity, acceleration) = r.chain_limits().unwrap();
    assert!(velocity.iter().all(|&v| v > 0.0));
    assert!(acceleration.iter().all(|&a| a == 0.0)); // URDF has none
    assert_eq!(r.default_scaling().unwrap(), (1.0, 1.0));
}

#[test]
fn fk_and_ik_round_trip() {
    let r = nextage(&arm());
    let target = r.fk(&Q).unwrap();
    let s = r.ik(&target, &Q, &IkDef::new()).unwrap();
    assert!(s.solved);
    assert_eq!(s.attempts, 1); // the seed is the answer
    assert_pose_close(&r.fk(&s.q).unwrap(), &target, 1e-6);
    // From the middle of the ranges, restarts allowed, it still reaches the pose.
    let s = r
        .ik(&target, &r.middle().unwrap(), &IkDef::new().random_seed(7))
        .unwrap();
    assert!(s.solved && s.position_error < 1e-5, "{:?}", s);
    assert_pose_close(&r.fk(&s.q).unwrap(), &target, 1e-4);
}

#[test]
fn from_urdf_string_is_the_same_model() {
    let file = example("robots/nextage_like.urdf");
    let xml = std::fs::read_to_string(&file).unwrap();
    let a = nextage(&arm());
    let b = Robot::from_urdf_string(&xml, file.parent(), &arm()).unwrap();
    assert_eq!(a.fk(&Q).unwrap(), b.fk(&Q).unwrap());
    assert_err(
        Robot::from_urdf_string("<robot", None, &arm()),
        Status::Parse,
        "",
    );
}

#[test]
fn check_names_the_colliding_links() {
    let r = nextage(&arm());
    // All zeros: the left arm hangs into the waist.
    let c = r.check(&[0.0; 7], None, None).unwrap();
    assert!(c.colliding);
    let links = r.link_names();
    let mut pair = vec![
        links[c.link.unwrap()].as_str(),
        links[c.other_link.unwrap()].as_str(),
    ];
    pair.sort_unstable();
    assert_eq!(pair, ["LARM_JOINT3_Link", "WAIST"]);
    assert_eq!(c.obstacle, None);
    // The left arm raised out of the way: the middle is free.
    let raised = nextage(&raised_arm());
    let free = raised.check(&raised.middle().unwrap(), None, None).unwrap();
    assert!(!free.colliding && free.link.is_none());
}

#[test]
fn robot_errors_carry_status_and_message() {
    let r = nextage(&arm());
    assert_err(
        r.fk(&[0.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0]),
        Status::OutOfRange,
        "RARM_JOINT2",
    );
    assert_err(r.fk(&[0.0; 6]), Status::InvalidArgument, "");
    assert_err(
        r.ik(&IDENTITY_BAD, &Q, &IkDef::new()),
        Status::BadQuaternion,
        "",
    );
    assert_err(
        Robot::load_urdf(
            example("robots/nextage_like.urdf"),
            &RobotDef::new().chain("WAIST", "nope").unwrap(),
        ),
        Status::UnknownName,
        "nope",
    );
    assert_err(
        Robot::load_urdf("/nonexistent.urdf", &arm()),
        Status::Io,
        "/nonexistent.urdf",
    );
    let model_only = nextage(&RobotDef::new());
    assert_eq!(model_only.dof(), 0);
    assert_err(model_only.fk(&[]), Status::InvalidState, "");
}

const IDENTITY_BAD: demoplan::Pose = [0.3, 0.0, 0.3, 2.0, 0.0, 0.0, 0.0];

#[test]
fn time_parameterize_keeps_the_limits() {
    let r = nextage(&arm());
    let waypoints = vec![vec![0.0; 7], vec![0.2, 0.1, 0.1, -0.3, 0.1, 0.1, 0.1]];
    assert_err(
        r.time_parameterize(&waypoints, &TimingDef::new()),
        Status::NullPointer,
        "max_acceleration",
    );
    assert_err(
        r.time_parameterize(&waypoints, &TimingDef::new().max_velocity(&[0.4; 6])),
        Status::InvalidArgument,
        "max_velocity",
    );
    let def = TimingDef::new()
        .max_velocity(&[0.4; 7])
        .max_acceleration(&[1.0; 7])
        .rate_hz(50.0);
    let t = r.time_parameterize(&waypoints, &def).unwrap();
    assert_eq!(t.outcome(), RobotPlanOutcome::Solved);
    let times = t.times().unwrap();
    assert!((times[1] - times[0] - 0.02).abs() < 1e-12);
    let q = t.positions().unwrap();
    for (row, want) in [(&q[0], &waypoints[0]), (q.last().unwrap(), &waypoints[1])] {
        for (a, b) in row.iter().zip(want.iter()) {
            assert!((a - b).abs() < 1e-9, "{:?} vs {:?}", row, want);
        }
    }
    let peak = t
        .velocities()
        .unwrap()
        .iter()
        .flatten()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(peak <= 0.4 + 1e-9 && peak > 0.2, "peak velocity {}", peak);
    let peak_a = t
        .accelerations()
        .unwrap()
        .iter()
        .flatten()
        .fold(0.0f64, |m, v| m.max(v.abs()));
    assert!(peak_a <= 1.0 + 1e-6, "peak acceleration {}", peak_a);
}

/// The whole job's last stage: the Nextage-like arm carries the L along its planned path.
#[test]
fn trajectory_along_the_l_insertion_path() {
    let scene = Scene::load(example("scenes/l_insertion/scene.json")).unwrap();
    let demo = Demo::load_csv(example("scenes/l_insertion/demo.csv")).unwrap();
    let def = PlanDef::new()
        .seed(5)
        .checks_per_second(1e5)
        .rank(RankDef::new().fit(Fit::Spline));
    let path = plan_object(&scene, Some(&demo), &def).unwrap();
    assert!(path.solved(), "{}", path.message());
    let poses = path.poses().unwrap();
    let robot = nextage(&raised_arm());
    let cell = RobotPlanDef::new()
        .world_t_base(WORLD_T_BASE)
        .object_t_tool(OBJECT_T_TOOL);
    let t = plan_robot(
        &robot,
        &scene,
        &poses,
        &cell.clone().random_seed(1).scaling(0.5, 1.0),
    )
    .unwrap();
    assert!(t.solved(), "{}", t.message());
    let report = t.report().unwrap();
    assert_eq!(report.ik_failures, 0);
    assert!(report.samples as usize > poses.len());
    assert_eq!(t.dof(), 7);
    assert_eq!(t.joint_names(), robot.chain_joint_names().unwrap());

    let (times, q, v) = (
        t.times().unwrap(),
        t.positions().unwrap(),
        t.velocities().unwrap(),
    );
    assert!(t.len() > 10);
    assert_eq!((times.len(), q.len(), v.len()), (t.len(), t.len(), t.len()));
    assert_eq!(times[0], 0.0);
    assert!((times[times.len() - 1] - t.duration()).abs() < 1e-9);
    assert!(times.windows(2).all(|w| w[1] > w[0]));
    for row in [&v[0], v.last().unwrap()] {
        assert!(row.iter().all(|x| x.abs() < 1e-9), "not at rest: {:?}", row); // rest to rest
    }
    let (limits, _) = robot.chain_limits().unwrap();
    for row in &v {
        for (x, limit) in row.iter().zip(&limits) {
            assert!(
                x.abs() <= 0.5 * limit + 1e-9,
                "{} over half of {}",
                x,
                limit
            );
        }
    }
    // The tool ends at goal * grasp, in the base frame; no sampled configuration collides.
    let goal_tool = compose(
        &compose(&inverse(&WORLD_T_BASE).unwrap(), &scene.goal().unwrap()).unwrap(),
        &OBJECT_T_TOOL,
    )
    .unwrap();
    assert_pose_close(&robot.fk(q.last().unwrap()).unwrap(), &goal_tool, 1e-3);
    for row in q.iter().step_by(10) {
        assert!(
            !robot
                .check(row, Some(&scene), Some(&WORLD_T_BASE))
                .unwrap()
                .colliding
        );
    }

    let dir = scratch("trajectory_files");
    t.write_json(dir.join("t.json")).unwrap();
    t.write_csv(dir.join("t.csv")).unwrap();
    let json = std::fs::read_to_string(dir.join("t.json")).unwrap();
    assert!(json.contains("\"joint_names\"") && json.contains("RARM_JOINT5"));
    let csv = std::fs::read_to_string(dir.join("t.csv")).unwrap();
    let rows: Vec<&str> = csv.lines().collect();
    assert!(
        rows[0].starts_with("time_from_start,position.CHEST_JOINT0"),
        "{}",
        rows[0]
    );
    assert_eq!(rows.len(), t.len() + 1);
    let last_t: f64 = rows[rows.len() - 1]
        .split(',')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert!((last_t - t.duration()).abs() < 1e-6);
    assert_err(t.write_json(dir.join("no/such/t.json")), Status::Io, "");

    // Bad options: the binding's length check, the library's range check.
    assert_err(
        plan_robot(&robot, &scene, &poses[..3], &cell.clone().seed(&[0.0; 6])),
        Status::InvalidArgument,
        "seed",
    );
    assert_err(
        plan_robot(&robot, &scene, &poses[..3], &cell.clone().scaling(2.0, 1.0)),
        Status::OutOfRange,
        "",
    );
    assert_err(
        plan_robot(&robot, &scene, &[], &cell),
        Status::TooFewPoses,
        "",
    );
    let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(true));
    let cancelled = plan_robot(&robot, &scene, &poses[..3], &cell.clone().stop_flag(stop)).unwrap();
    assert_eq!(
        cancelled.outcome(),
        RobotPlanOutcome::Cancelled,
        "{}",
        cancelled.message()
    );
    assert!(cancelled.is_empty());
}

#[test]
fn ur5e_fk_at_zero_is_the_official_position() {
    let urdf = match shared("robots/ur5e/ur_description/urdf/ur5e.urdf") {
        Some(u) => u,
        None => return,
    };
    let def = RobotDef::new()
        .chain("base", "tool0")
        .unwrap()
        .require_meshes(false)
        .package_dir(shared("robots/ur5e").unwrap())
        .unwrap();
    let r = Robot::load_urdf(urdf, &def).unwrap();
    assert_eq!(r.dof(), 6);
    let p = r.fk(&[0.0; 6]).unwrap();
    // ../shared/robots/README: base -> tool0 at all joints zero.
    for (got, want) in p[..3].iter().zip([-0.8172, -0.2329, 0.0628]) {
        assert!((got - want).abs() < 5e-4, "{:?}", p);
    }
}
