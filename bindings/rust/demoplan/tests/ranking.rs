//! Demonstrations and key-pose ranking: a synthetic demonstration whose sharpest change
//! is known, and the L insertion's recorded demonstration (examples/scenes/l_insertion).

mod common;

use common::{assert_err, example, scratch};
use demoplan::{rpy_to_quat, Coordinate, Demo, Fit, Pose, RankDef, Status, DEFAULT_RATE_HZ};

/// 91 poses at 30 Hz: x steps smoothly by 4 cm around t = 1.5 s (a tanh of `width` s),
/// y drifts slowly, the part turns slowly in yaw. Its sharpest change in x is at t = 1.5,
/// where dx/dt = 0.02 / width.
fn step_demo_of_width(width: f64) -> (Vec<Pose>, Vec<f64>) {
    let times: Vec<f64> = (0..91).map(|i| i as f64 / 30.0).collect();
    let poses = times
        .iter()
        .map(|&t| {
            let q = rpy_to_quat([0.0, 0.0, 0.1 * t]).unwrap();
            [
                0.02 * ((t - 1.5) / width).tanh(),
                0.001 * t,
                0.03,
                q[0],
                q[1],
                q[2],
                q[3],
            ]
        })
        .collect();
    (poses, times)
}

fn step_demo() -> (Vec<Pose>, Vec<f64>) {
    step_demo_of_width(0.05)
}

#[test]
fn from_poses_keeps_poses_and_times() {
    let (poses, times) = step_demo();
    let demo = Demo::from_poses(&poses, Some(&times)).unwrap();
    assert_eq!(demo.len(), poses.len());
    assert!(demo.has_times());
    assert_eq!(demo.times().unwrap(), times);
    let back = demo.poses().unwrap();
    for (a, b) in back.iter().zip(&poses) {
        common::assert_pose_close(a, b, 1e-12);
    }
    let (p, t) = demo.pose(10).unwrap();
    assert_eq!(t, times[10]);
    common::assert_pose_close(&p, &poses[10], 1e-12);
    assert_err(demo.pose(91), Status::OutOfRange, "91");
}

#[test]
fn default_times_are_30_hz() {
    let (poses, _) = step_demo();
    let demo = Demo::from_poses(&poses, None).unwrap();
    assert!(!demo.has_times());
    let t = demo.times().unwrap();
    assert!((t[30] - 30.0 / DEFAULT_RATE_HZ).abs() < 1e-12, "{}", t[30]);
}

#[test]
fn the_sharpest_change_ranks_first() {
    // A sharp step for the spline; a gentle one for the degree-7 polynomial, which cannot
    // follow a sharp one (it would bend most at the ends: the README's warning).
    for (fit, width) in [(Fit::Spline, 0.05), (Fit::Polynomial, 0.5)] {
        let (poses, times) = step_demo_of_width(width);
        let demo = Demo::from_poses(&poses, Some(&times)).unwrap();
        let def = RankDef::new()
            .coordinate(Coordinate::X)
            .fit(fit)
            .smoothing(1e-6);
        let ranking = demo.rank(&def).unwrap();
        assert_eq!(ranking.coordinate(), Coordinate::X);
        assert_eq!(ranking.derivative_order(), 1);
        let best = ranking.top(1).unwrap()[0];
        assert!(
            (best.t - 1.5).abs() <= 2.0 / 30.0,
            "{:?}: best key pose at t = {}",
            fit,
            best.t
        );
        assert_eq!(best.pose, poses[best.index]);
        assert_eq!(best.value, poses[best.index][0]);
        let peak = 0.02 / width;
        assert!(
            (best.derivative.abs() - peak).abs() < 0.3 * peak,
            "{:?}: D1 {} for {}",
            fit,
            best.derivative,
            peak
        );
    }
}

#[test]
fn auto_picks_the_coordinate_that_changes_sharply() {
    let (poses, times) = step_demo();
    let demo = Demo::from_poses(&poses, Some(&times)).unwrap();
    let ranking = demo.rank(&RankDef::new().fit(Fit::Spline)).unwrap();
    assert_eq!(ranking.coordinate(), Coordinate::X);
}

#[test]
fn l_insertion_ranking_is_ordered_and_complete() {
    let demo = Demo::load_csv(example("scenes/l_insertion/demo.csv")).unwrap();
    assert_eq!(demo.len(), 262); // the file's header comment says so
    let poses = demo.poses().unwrap();
    let ranking = demo.rank(&RankDef::new().fit(Fit::Spline)).unwrap();
    assert_ne!(ranking.coordinate(), Coordinate::Auto);
    assert!(
        ranking.fit_rms() > 0.0 && ranking.fit_rms() < 0.01,
        "{}",
        ranking.fit_rms()
    );
    let keys = ranking.keyposes().unwrap();
    assert_eq!(keys.len(), demo.len());
    assert_eq!(ranking.len(), demo.len());
    let mut seen = vec![false; demo.len()];
    for w in keys.windows(2) {
        assert!(
            w[0].derivative.abs() >= w[1].derivative.abs(),
            "{:?} before {:?}",
            w[0],
            w[1]
        );
    }
    for k in &keys {
        assert!(!seen[k.index], "index {} twice", k.index);
        seen[k.index] = true;
        assert_eq!(k.pose, poses[k.index]);
    }
    assert_eq!(ranking.top(5).unwrap(), keys[..5].to_vec());
}

#[test]
fn curve_spans_the_demonstration() {
    let demo = Demo::load_csv(example("scenes/l_insertion/demo.csv")).unwrap();
    let times = demo.times().unwrap();
    let ranking = demo
        .rank(&RankDef::new().fit(Fit::Spline).coordinate(Coordinate::Z))
        .unwrap();
    let c = ranking.curve(50).unwrap();
    assert_eq!((c.t.len(), c.value.len(), c.derivative.len()), (50, 50, 50));
    assert_eq!(c.t[0], times[0]);
    assert!((c.t[49] - times[times.len() - 1]).abs() < 1e-12);
    // z falls from the start (4 cm) to the goal (0.9 mm): the fit follows.
    assert!(
        c.value[0] > 0.03 && c.value[49] < 0.005,
        "{} .. {}",
        c.value[0],
        c.value[49]
    );
    assert_err(ranking.curve(1), Status::OutOfRange, "samples");
}

#[test]
fn csv_round_trip_through_a_file() {
    let dir = scratch("csv_round_trip");
    let file = dir.join("demo.csv");
    std::fs::write(
        &file,
        "t,x_mm,y_mm,z_mm,roll_deg,pitch_deg,yaw_deg\n0,1,2,3,0,0,0\n0.5,4,5,6,0,0,90\n",
    )
    .unwrap();
    let demo = Demo::load_csv(&file).unwrap();
    assert_eq!(demo.times().unwrap(), vec![0.0, 0.5]);
    let (p, _) = demo.pose(1).unwrap();
    let h = 0.5f64.sqrt();
    common::assert_pose_close(&p, &[0.004, 0.005, 0.006, h, 0.0, 0.0, h], 1e-12);
}

#[test]
fn coordinate_names() {
    for c in [
        Coordinate::Auto,
        Coordinate::X,
        Coordinate::Pitch,
        Coordinate::Angle,
    ] {
        assert_eq!(Coordinate::from_name(&c.name()).unwrap(), c);
    }
    assert_eq!(Coordinate::Yaw.name(), "yaw");
    assert_err(
        Coordinate::from_name("sideways"),
        Status::UnknownName,
        "sideways",
    );
}

#[test]
fn a_stop_flag_cancels_the_ranking() {
    let demo = Demo::load_csv(example("scenes/l_insertion/demo.csv")).unwrap();
    let flag = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(true));
    let def = RankDef::new().fit(Fit::Spline).stop_flag(flag.clone());
    assert_err(demo.rank(&def), Status::Cancelled, "");
    flag.store(false, std::sync::atomic::Ordering::Relaxed);
    assert_eq!(demo.rank(&def).unwrap().len(), demo.len());
}

#[test]
fn poorly_tracked_poses_are_skipped() {
    // The step's own poses (t = 1.5 s, indices 44..46) marked as poorly tracked: with a
    // threshold they are not ranked, and the confidences come back as given.
    let (poses, times) = step_demo();
    let confidence: Vec<f64> = (0..poses.len())
        .map(|i| if (44..=46).contains(&i) { 0.1 } else { 0.9 })
        .collect();
    let demo = Demo::from_poses_with_confidence(&poses, Some(&times), &confidence).unwrap();
    assert!(demo.has_confidence());
    assert_eq!(demo.confidence().unwrap(), confidence);
    let def = RankDef::new()
        .coordinate(Coordinate::X)
        .fit(Fit::Spline)
        .smoothing(1e-4)
        .min_confidence(0.5);
    let ranking = demo.rank(&def).unwrap();
    assert_eq!(ranking.len(), poses.len() - 3);
    for k in ranking.keyposes().unwrap() {
        assert!(
            !(44..=46).contains(&k.index),
            "pose {} was left in",
            k.index
        );
    }
    assert!(!Demo::from_poses(&poses, Some(&times))
        .unwrap()
        .has_confidence());
    let mut bad = confidence.clone();
    bad[3] = 1.5;
    assert_err(
        Demo::from_poses_with_confidence(&poses, Some(&times), &bad),
        Status::OutOfRange,
        "confidence[3]",
    );
    assert_err(
        demo.rank(&RankDef::new().min_confidence(2.0)),
        Status::OutOfRange,
        "min_confidence",
    );
}
