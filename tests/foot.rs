//! Feet on the ground, on the project's own walk, measured here from the posed joints and
//! against computations written here: sliding from the ankle and toe positions frame by
//! frame, the knee angle from the hip, knee and ankle positions, the ground's height from the
//! plane's and slope's formulas and from the closed form of Gauss metaballs laid on one level.

mod common;

use glam::{DVec3, Mat4};
use sinew::anim::sample::RotationBlend;
use sinew::ik::contact::ContactSettings;
use sinew::ik::foot::{self, FootPlan, FootRig};
use sinew::ik::ground::{self, Ground};
use sinew::instance::Instance;
use sinew::model::Model;
use sinew::scene::{Scene, Transform};
use sinew::skin::Skinning;

fn character() -> Model {
    let scene = sinew::scene::import_file_with(&common::asset("sinew.glb"), Default::default()).unwrap();
    Model::from_scene(scene)
}

fn node(scene: &Scene, name: &str) -> usize {
    scene.nodes.iter().position(|n| n.name == name).unwrap_or_else(|| panic!("no {name}"))
}

fn walk(scene: &Scene) -> usize {
    scene.clips.iter().position(|c| c.name == "walk").expect("walk")
}

/// The rest-pose mesh's lowest point (the grid's plane), computed here.
fn rest_ground(model: &Model) -> f32 {
    let rest = Instance::new(&model.scene);
    let posed = rest.posed_world(&model.scene, Skinning::Lbs);
    posed.iter().flat_map(|p| p.positions.iter()).map(|p| p.y).fold(f32::INFINITY, f32::min)
}

/// The walk's plan on `spec`.
fn plan(model: &Model, spec: &str) -> FootPlan {
    let scene = &model.scene;
    let clip = walk(scene);
    let base = rest_ground(model);
    let rig = FootRig::find(scene, base).unwrap();
    let ground = ground::parse_ground(spec, base).unwrap();
    let mut inst = Instance::new(scene);
    let mut source = |t: f32, l: &mut Vec<Transform>, g: &mut Vec<Mat4>| {
        inst.pose_at(scene, Some(clip), t, RotationBlend::Slerp);
        *l = inst.local.clone();
        *g = inst.globals.clone();
    };
    foot::plan(scene, rig, ground, ContactSettings::default(), scene.clips[clip].duration, &mut source).unwrap()
}

/// The world positions of `names` at clip time `t`, with or without the lock.
fn joints_at(model: &Model, plan: Option<&FootPlan>, t: f32, names: &[usize]) -> Vec<DVec3> {
    let scene = &model.scene;
    let mut inst = Instance::new(scene);
    inst.pose_at(scene, Some(walk(scene)), t, RotationBlend::Slerp);
    if let Some(p) = plan {
        inst.apply_foot_lock(scene, p, t).unwrap();
    }
    names.iter().map(|&n| inst.globals[n].w_axis.truncate().as_dvec3()).collect()
}

/// The angle at `b` between `a` and `c`, degrees.
fn angle(a: DVec3, b: DVec3, c: DVec3) -> f64 {
    let (u, v) = ((a - b).normalize(), (c - b).normalize());
    u.dot(v).clamp(-1.0, 1.0).acos().to_degrees()
}

const SPECS: [&str; 3] = ["plane", "slope:10", "metaballs"];

#[test]
fn planted_feet_slide_at_most_a_millimetre() {
    let model = character();
    let scene = &model.scene;
    let feet = [(node(scene, "foot.L"), node(scene, "toe.L")), (node(scene, "foot.R"), node(scene, "toe.R"))];
    for spec in SPECS {
        let plan = plan(&model, spec);
        for (leg, locks) in plan.locks.iter().enumerate() {
            assert!(!locks.is_empty(), "{spec}: leg {leg} has no contact");
            for lock in locks {
                let (s, e) = (lock.phase.start, lock.phase.end);
                assert!(e - s >= 0.05, "{spec}: a {} s contact", e - s);
                // Every 1/480 s (four times finer than the plan's own step) through the contact.
                let steps = ((e - s) * 480.0).round() as usize;
                let times: Vec<f32> = (0..=steps).map(|i| s + (e - s) * i as f32 / steps as f32).collect();
                let (a, t) = feet[leg];
                let slide = |plan: Option<&FootPlan>| {
                    let first = joints_at(&model, plan, times[0], &[a, t]);
                    times
                        .iter()
                        .map(|&x| {
                            let p = joints_at(&model, plan, x, &[a, t]);
                            (p[0] - first[0]).length().max((p[1] - first[1]).length())
                        })
                        .fold(0.0, f64::max)
                };
                let (before, after) = (slide(None), slide(Some(&plan)));
                println!(
                    "{spec}: leg {leg} contact {s:.3}–{e:.3} s: slide {:.2} → {:.4} mm",
                    before * 1e3,
                    after * 1e3
                );
                assert!(before > 0.01, "{spec}: the clip itself slides only {before} m: nothing to lock");
                assert!(after <= 1e-3, "{spec}: leg {leg} slides {:.3} mm during {s}–{e} s", after * 1e3);
            }
        }
    }
}

/// The knee may change by at most this much between frames 1/480 s apart: 1.5°, that is
/// 720°/s (the clip's own knee moves at up to 100°/s; the locked legs reach about 580°/s where
/// a swinging foot, moving at 2.4 m/s in this walk, rides over a metaball bump). And it must be
/// continuous: four times finer, the largest step is at most 0.35 of that (a jump — the knee
/// snapping as a lock engages, or its pole flipping — would keep its size at any step).
const KNEE_STEP_DEG: f64 = 1.5;

/// Each leg's knee bend (180° − the hip–knee–ankle angle) at `steps + 1` times over the walk.
fn knees(model: &Model, plan: Option<&FootPlan>, steps: usize) -> Vec<[f64; 2]> {
    let scene = &model.scene;
    let legs = [["thigh.L", "shin.L", "foot.L"], ["thigh.R", "shin.R", "foot.R"]];
    let ids: Vec<Vec<usize>> = legs.iter().map(|l| l.iter().map(|n| node(scene, n)).collect()).collect();
    let duration = scene.clips[walk(scene)].duration;
    (0..=steps)
        .map(|i| {
            let t = duration * i as f32 / steps as f32;
            let mut out = [0.0; 2];
            for (k, leg) in ids.iter().enumerate() {
                let p = joints_at(model, plan, t, leg);
                out[k] = 180.0 - angle(p[0], p[1], p[2]);
            }
            out
        })
        .collect()
}

/// The largest change of either knee between neighbouring frames.
fn largest_step(k: &[[f64; 2]]) -> f64 {
    k.windows(2).flat_map(|w| [(w[1][0] - w[0][0]).abs(), (w[1][1] - w[0][1]).abs()]).fold(0.0, f64::max)
}

#[test]
fn the_knee_angle_is_continuous_frame_to_frame() {
    let model = character();
    let clip = largest_step(&knees(&model, None, 480));
    println!("clip: largest knee step {clip:.3}° per 1/480 s");
    for spec in SPECS {
        let plan = plan(&model, spec);
        let k = knees(&model, Some(&plan), 480);
        let (worst, finer) = (largest_step(&k), largest_step(&knees(&model, Some(&plan), 1920)));
        let bent = k.iter().flat_map(|x| x.iter().copied()).fold(f64::INFINITY, f64::min);
        println!("{spec}: largest knee step {worst:.3}° per 1/480 s, {finer:.3}° per 1/1920 s; least bend {bent:.2}°");
        assert!(k.iter().flatten().all(|a| a.is_finite()), "{spec}: a knee angle is not finite");
        assert!(worst <= KNEE_STEP_DEG, "{spec}: the knee jumps {worst:.2}° in 1/480 s");
        assert!(finer <= 0.35 * worst, "{spec}: {finer:.3}° in 1/1920 s against {worst:.3}° in 1/480 s: a jump");
    }
}

/// The ground's height, written here: the plane, the slope, and for the metaballs the closed
/// form of Gauss blobs whose centres share one height c: Σ h·e^(−σ(d² + (y − c)²)) = τ at
/// y = c + sqrt(ln(S/τ)/σ), S = Σ h·e^(−σd²) with d the blob's horizontal distance.
fn oracle(g: &Ground, x: f32, z: f32) -> f64 {
    match g {
        Ground::Plane { height } => *height as f64,
        Ground::Slope { height, degrees } => *height as f64 + z as f64 * (*degrees as f64).to_radians().tan(),
        Ground::Metaballs(m) => {
            let f = &m.field;
            assert_eq!(f.kernel, sinew::mc::Kernel::Gauss);
            assert!(f.csg.is_none());
            let c = f.blobs[0].center.y as f64;
            assert!(f.blobs.iter().all(|b| b.center.y as f64 == c), "the blobs are not on one level");
            let (u, w) = (x as f64 / m.scale as f64, z as f64 / m.scale as f64);
            let s: f64 = f
                .blobs
                .iter()
                .map(|b| {
                    let d2 = (u - b.center.x as f64).powi(2) + (w - b.center.z as f64).powi(2);
                    b.strength as f64 * (-(b.size as f64) * d2).exp()
                })
                .sum();
            let tau = f.threshold as f64;
            let top = if s > tau { c + ((s / tau).ln() / f.blobs[0].size as f64).sqrt() } else { f64::NEG_INFINITY };
            m.base as f64 + m.flatten as f64 * m.scale as f64 * top.max(0.0)
        }
    }
}

#[test]
fn the_metaball_ground_query_matches_the_closed_form() {
    let base = 0.0025;
    let g = ground::parse_ground("metaballs", base).unwrap();
    let mut highest = 0.0f64;
    for i in 0..=60 {
        for j in 0..=60 {
            let (x, z) = (-0.6 + 1.2 * i as f32 / 60.0, -0.6 + 1.2 * j as f32 / 60.0);
            let (want, got) = (oracle(&g, x, z), g.height(x, z) as f64);
            assert!((want - got).abs() < 1e-4, "at ({x}, {z}): the query says {got}, the closed form {want}");
            highest = highest.max(want - base as f64);
        }
    }
    println!("metaball ground: bumps up to {:.1} mm", highest * 1e3);
    assert!(highest > 0.03, "the metaball ground is nearly flat ({highest} m)");
}

#[test]
fn feet_never_go_below_the_ground() {
    let model = character();
    let scene = &model.scene;
    let base = rest_ground(&model);
    // Each foot point's height above the rest ground in the rest pose: the sole under it.
    let rest = Instance::new(scene);
    let points: Vec<(usize, f64)> = ["foot.L", "toe.L", "foot.R", "toe.R"]
        .iter()
        .map(|n| {
            let i = node(scene, n);
            (i, (rest.globals[i].w_axis.y - base) as f64)
        })
        .collect();
    let ids: Vec<usize> = points.iter().map(|p| p.0).collect();
    let duration = scene.clips[walk(scene)].duration;
    for spec in SPECS {
        let plan = plan(&model, spec);
        let (mut before, mut after) = (0.0f64, 0.0f64);
        for i in 0..=480 {
            let t = duration * i as f32 / 480.0;
            for (locked, worst) in [(None, &mut before), (Some(&plan), &mut after)] {
                let p = joints_at(&model, locked, t, &ids);
                for (q, (_, clearance)) in p.iter().zip(&points) {
                    let depth = oracle(&plan.ground, q.x as f32, q.z as f32) + clearance - q.y;
                    *worst = worst.max(depth);
                }
            }
        }
        println!("{spec}: deepest foot point {:.2} mm before, {:.4} mm after", before * 1e3, after * 1e3);
        assert!(after <= 1e-4, "{spec}: a foot goes {:.3} mm below the ground", after * 1e3);
        if spec != "plane" {
            assert!(before > 5e-3, "{spec}: the clip's feet were not below this ground ({before} m): a weak test");
        }
    }
}

#[test]
fn the_pose_at_a_time_is_the_same_whatever_ran_before() {
    let model = character();
    let scene = &model.scene;
    let (a, b) = (plan(&model, "metaballs"), plan(&model, "metaballs"));
    assert_eq!(a, b);
    let fresh = joints_at(&model, Some(&a), 0.3, &(0..scene.nodes.len()).collect::<Vec<_>>());
    let mut inst = Instance::new(scene);
    for t in [0.9, 0.1, 0.55, 0.3] {
        inst.pose_at(scene, Some(walk(scene)), t, RotationBlend::Slerp);
        inst.apply_foot_lock(scene, &b, t).unwrap();
    }
    let played: Vec<DVec3> = inst.globals.iter().map(|g| g.w_axis.truncate().as_dvec3()).collect();
    assert_eq!(fresh, played);
}

#[test]
fn cli_reports_before_and_after_and_refuses_bad_grounds() {
    let dir = common::temp_dir("foot_cli");
    let out = dir.join("posed.ply");
    let run = |args: &[&str]| std::process::Command::new(common::sinew_bin()).args(args).output().unwrap();
    let asset = common::asset("sinew.glb");
    let asset = asset.to_str().unwrap();
    let o = run(&[
        "export",
        asset,
        "--out",
        out.to_str().unwrap(),
        "--clip",
        "walk",
        "--time",
        "0.3",
        "--foot-lock",
        "--ground",
        "slope:10",
        "--foot-json",
    ]);
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{stderr}");
    for line in ["foot lock on slope 10°", "foot lock before: slide", "foot lock after: slide", "pelvis lowered"] {
        assert!(stderr.contains(line), "no {line:?} in {stderr}");
    }
    let json: serde_json::Value = serde_json::from_slice(&o.stdout).expect("--foot-json prints JSON");
    assert!(json["after"]["slide_max_mm"].as_f64().unwrap() <= 1.0, "{json}");
    assert!(json["before"]["penetration_max_mm"].as_f64().unwrap() > 1.0, "{json}");
    // The file's vertices are the library's locked pose at 0.3 s.
    let model = character();
    let scene = &model.scene;
    let plan = plan(&model, "slope:10");
    let mut inst = Instance::new(scene);
    inst.pose_at(scene, Some(walk(scene)), 0.3, RotationBlend::Slerp);
    inst.apply_foot_lock(scene, &plan, 0.3).unwrap();
    let posed = sinew::export::export_order(inst.posed_world(scene, Skinning::Lbs));
    let text = std::fs::read_to_string(&out).unwrap();
    let body = text.split("end_header\n").nth(1).unwrap();
    let first: Vec<f32> = body.lines().next().unwrap().split(' ').take(3).map(|x| x.parse().unwrap()).collect();
    assert_eq!(first, posed[0].positions[0].to_array().to_vec());
    for (args, why) in [
        (&["--foot-lock", "--ground", "hill"][..], "unknown ground \"hill\""),
        (&["--foot-lock", "--ground", "slope:80"][..], "between −60° and 60°"),
        (&["--foot-lock", "--ground", "slope"][..], "needs its angle"),
        (&["--ground", "plane"][..], "--foot-lock"),
    ] {
        let mut all = vec!["export", asset, "--out", out.to_str().unwrap()];
        all.extend_from_slice(args);
        let o = run(&all);
        let stderr = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(why), "{args:?}: {stderr}");
    }
}

#[test]
fn a_model_without_feet_is_refused_by_name() {
    let scene = sinew::scene::import_slice(&sinew::assets::tentacle(), "sinew-tentacle.glb", None).unwrap();
    let e = FootRig::find(&scene, 0.0).unwrap_err().to_string();
    assert!(e.contains("foot"), "{e}");
}

#[test]
fn a_contact_track_in_the_file_gives_the_phases() {
    // The walk with an empty per foot, `contact.foot.L` / `foot.R_contact`, whose translation
    // y is 1 while that foot is planted: here 0.40–0.60 s and 0.05–0.20 s, where the speed
    // finds no contact.
    let mut model = character();
    let scene = &mut model.scene;
    let mut tracks = Vec::new();
    for name in ["contact.foot.L", "foot.R_contact"] {
        let n = scene.nodes.len();
        let mut node = scene.nodes[0].clone();
        (node.name, node.parent, node.children, node.mesh, node.skin) = (name.into(), None, vec![], None, None);
        node.rest = Transform::IDENTITY;
        node.rest_matrix = None;
        scene.nodes.push(node);
        scene.roots.push(n);
        scene.order.push(n);
        tracks.push(n);
    }
    let scene = &model.scene;
    let clip = walk(scene);
    let windows = [(0.40f32, 0.60f32), (0.05, 0.20)];
    let base = rest_ground(&model);
    let rig = FootRig::find(scene, base).unwrap();
    let ground = ground::parse_ground("plane", base).unwrap();
    let mut inst = Instance::new(scene);
    let mut source = |t: f32, l: &mut Vec<Transform>, g: &mut Vec<Mat4>| {
        inst.pose_at(scene, Some(clip), t, RotationBlend::Slerp);
        for (&n, &(s, e)) in tracks.iter().zip(&windows) {
            inst.local[n].translation.y = if t >= s && t <= e { 1.0 } else { 0.0 };
        }
        *l = inst.local.clone();
        *g = inst.globals.clone();
    };
    let plan = foot::plan(scene, rig, ground, ContactSettings::default(), 1.0, &mut source).unwrap();
    assert_eq!(plan.tracks, vec![Some(tracks[0]), Some(tracks[1])]);
    for (leg, (s, e)) in windows.iter().enumerate() {
        let p: Vec<(f32, f32)> = plan.locks[leg].iter().map(|l| (l.phase.start, l.phase.end)).collect();
        assert_eq!(p.len(), 1, "leg {leg}: {p:?}");
        // The plan samples every 1/120 s: the phase is the samples inside the window.
        assert!((p[0].0 - s).abs() <= 1.0 / 120.0 && (p[0].1 - e).abs() <= 1.0 / 120.0, "leg {leg}: {p:?}");
    }
    // Locked there: the ankle stays put through the track's phase.
    let ankle = node(scene, "foot.L");
    let first = joints_at(&model, Some(&plan), plan.locks[0][0].phase.start, &[ankle])[0];
    for i in 0..=40 {
        let t = plan.locks[0][0].phase.start
            + (plan.locks[0][0].phase.end - plan.locks[0][0].phase.start) * i as f32 / 40.0;
        let d = (joints_at(&model, Some(&plan), t, &[ankle])[0] - first).length();
        assert!(d <= 1e-3, "the ankle slides {:.3} mm at {t} s", d * 1e3);
    }
}
