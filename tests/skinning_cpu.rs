//! CPU skinning: Dual Quaternion Skinning against rigid transforms and Linear Blend Skinning,
//! and the two classic LBS artefacts on the project's twist and bend limbs, measured on what
//! `sinew export --skinning lbs|dqs` writes.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

use glam::{DVec3, Mat3, Mat4, Quat, Vec3};
use sinew::scene::Primitive;
use sinew::skin::{self, DualQuat, JointDq};

// ---- helpers ---------------------------------------------------------------------------

/// xorshift64*: reproducible random numbers without a dependency.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    /// Uniform in [-1, 1).
    fn f(&mut self) -> f32 {
        (self.next_u64() >> 40) as f32 / (1u64 << 23) as f32 - 1.0
    }
    fn vec3(&mut self) -> Vec3 {
        Vec3::new(self.f(), self.f(), self.f())
    }
    fn rotation(&mut self) -> Quat {
        loop {
            let q = Quat::from_xyzw(self.f(), self.f(), self.f(), self.f());
            if q.length() > 0.1 {
                return q.normalize();
            }
        }
    }
    /// A random rotation with a translation in the unit cube.
    fn rigid(&mut self) -> Mat4 {
        Mat4::from_rotation_translation(self.rotation(), self.vec3())
    }
    /// A point in the cube of side 1 around the origin: with `rigid`, outputs stay below ~2,
    /// where f32 rounding is a few 1e-7 and a 1e-6 tolerance means "exact".
    fn point(&mut self) -> Vec3 {
        self.vec3() * 0.5
    }
}

/// A skinned primitive of one vertex per `(position, normal, joints, weights)`.
fn prim(verts: &[(Vec3, Vec3, [u16; 8], [f32; 8])]) -> Primitive {
    Primitive {
        positions: verts.iter().map(|v| v.0).collect(),
        normals: verts.iter().map(|v| v.1).collect(),
        joints: verts.iter().map(|v| v.2).collect(),
        weights: verts.iter().map(|v| v.3).collect(),
        indices: Vec::new(),
        ..Default::default()
    }
}

fn one(j: u16) -> ([u16; 8], [f32; 8]) {
    ([j, 0, 0, 0, 0, 0, 0, 0], [1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
}

fn half_half(a: u16, b: u16) -> ([u16; 8], [f32; 8]) {
    ([a, b, 0, 0, 0, 0, 0, 0], [0.5, 0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0])
}

fn run_dqs(p: &Primitive, joints: &[JointDq]) -> (Vec<Vec3>, Vec<Vec3>) {
    let (mut pos, mut nrm) = (Vec::new(), Vec::new());
    skin::dqs(p, joints, &mut pos, &mut nrm);
    (pos, nrm)
}

fn run_lbs(p: &Primitive, palette: &[Mat4]) -> (Vec<Vec3>, Vec<Vec3>) {
    let (mut pos, mut nrm) = (Vec::new(), Vec::new());
    skin::lbs(p, palette, &mut pos, &mut nrm);
    (pos, nrm)
}

/// `m·p` computed in f64, the reference the f32 skinning is held to.
fn exact(m: Mat4, p: Vec3) -> DVec3 {
    m.as_dmat4().transform_point3(p.as_dvec3())
}

fn dist(a: Vec3, b: DVec3) -> f64 {
    (a.as_dvec3() - b).length()
}

/// The posed mesh as `sinew export` writes it.
struct Ply {
    positions: Vec<Vec3>,
    normals: Vec<Vec3>,
    triangles: Vec<[u32; 3]>,
}

/// A reader for exactly the ASCII PLY that `sinew export` writes (x y z nx ny nz; triangles).
fn read_ply(path: &Path) -> Ply {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let mut lines = text.lines();
    let (mut verts, mut faces) = (0usize, 0usize);
    assert_eq!(lines.next(), Some("ply"));
    for line in lines.by_ref() {
        let words: Vec<&str> = line.split_whitespace().collect();
        match words.as_slice() {
            ["element", "vertex", n] => verts = n.parse().unwrap(),
            ["element", "face", n] => faces = n.parse().unwrap(),
            ["end_header"] => break,
            _ => {}
        }
    }
    let (positions, normals): (Vec<Vec3>, Vec<Vec3>) = lines
        .by_ref()
        .take(verts)
        .map(|l| {
            let f: Vec<f32> = l.split_whitespace().map(|w| w.parse().unwrap()).collect();
            assert_eq!(f.len(), 6, "vertex line {l:?}");
            (Vec3::new(f[0], f[1], f[2]), Vec3::new(f[3], f[4], f[5]))
        })
        .unzip();
    let triangles = lines
        .take(faces)
        .map(|l| {
            let i: Vec<u32> = l.split_whitespace().map(|w| w.parse().unwrap()).collect();
            assert_eq!(i[0], 3, "face line {l:?}");
            [i[1], i[2], i[3]]
        })
        .collect::<Vec<_>>();
    assert_eq!((positions.len(), triangles.len()), (verts, faces), "truncated PLY");
    Ply { positions, normals, triangles }
}

/// Runs `sinew export ASSET --skinning SKINNING --clip CLIP --time TIME` and reads the PLY.
fn export(asset: &str, skinning: &str, clip: &str, time: f32) -> Ply {
    export_file(&common::asset(asset), skinning, clip, time)
}

/// [`export`] of any model file.
fn export_file(file: &Path, skinning: &str, clip: &str, time: f32) -> Ply {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR"));
    let asset = file.file_name().unwrap().to_string_lossy();
    let out = dir.join(format!("skinning-cpu-{}-{asset}-{skinning}-{clip}-{time}.ply", std::process::id()));
    let status = Command::new(common::sinew_bin())
        .arg("export")
        .arg(file)
        .args(["--skinning", skinning, "--clip", clip, "--time", &time.to_string(), "--out"])
        .arg(&out)
        .output()
        .expect("run sinew");
    assert!(status.status.success(), "sinew export failed: {}", String::from_utf8_lossy(&status.stderr));
    let ply = read_ply(&out);
    let _ = std::fs::remove_file(&out);
    ply
}

/// Signed volume of a closed triangle mesh (divergence theorem: Σ p0·(p1×p2) / 6).
fn volume(ply: &Ply) -> f64 {
    ply.triangles
        .iter()
        .map(|t| {
            let [a, b, c] = t.map(|i| ply.positions[i as usize].as_dvec3());
            a.dot(b.cross(c)) / 6.0
        })
        .sum()
}

/// Side vertices of the limbs: 41 rings of 32 (the caps follow, see `assets::cylinder`).
const SIDE_VERTICES: usize = 41 * 32;

// ---- single joint: DQS is exact ----------------------------------------------------------

#[test]
fn single_influence_dqs_is_the_rigid_transform() {
    let mut rng = Rng(0x5eed_1234_abcd_0001);
    for _ in 0..200 {
        let palette = [rng.rigid(), rng.rigid()];
        let mut joints = Vec::new();
        skin::joint_dqs(&palette, &mut joints);
        let (p, n) = (rng.point(), rng.vec3().normalize());
        let (ids, w) = one(1);
        let (pos, nrm) = run_dqs(&prim(&[(p, n, ids, w)]), &joints);
        let err = dist(pos[0], exact(palette[1], p));
        assert!(err < 1e-6, "DQS off the rigid transform by {err:e} for {:?}", palette[1]);
        let want_n = palette[1].transform_vector3(n).normalize();
        assert!(nrm[0].abs_diff_eq(want_n, 1e-6), "{:?} vs {want_n:?}", nrm[0]);
    }
}

#[test]
fn all_influences_on_one_joint_agree_with_lbs() {
    let mut rng = Rng(0x5eed_1234_abcd_0002);
    for _ in 0..200 {
        let palette = [rng.rigid(), rng.rigid(), rng.rigid()];
        let mut joints = Vec::new();
        skin::joint_dqs(&palette, &mut joints);
        // Four slots, all naming joint 2, weights summing to one.
        let ids = [2, 2, 2, 2, 0, 0, 0, 0];
        let w = [0.1, 0.2, 0.3, 0.4, 0.0, 0.0, 0.0, 0.0];
        let verts: Vec<_> = (0..4).map(|_| (rng.vec3(), rng.vec3().normalize(), ids, w)).collect();
        let pr = prim(&verts);
        let (dp, dn) = run_dqs(&pr, &joints);
        let (lp, ln) = run_lbs(&pr, &palette);
        for v in 0..verts.len() {
            assert!(dp[v].abs_diff_eq(lp[v], 1e-5), "position {:?} vs {:?}", dp[v], lp[v]);
            assert!(dn[v].abs_diff_eq(ln[v], 1e-5), "normal {:?} vs {:?}", dn[v], ln[v]);
        }
    }
}

#[test]
fn joint_dq_of_a_rigid_matrix_round_trips() {
    let mut rng = Rng(0x5eed_1234_abcd_0003);
    for _ in 0..500 {
        let m = rng.rigid();
        let j = skin::joint_dq(m);
        assert!(j.dq.real.is_normalized(), "{:?}", j.dq.real);
        assert!(j.scale.abs_diff_eq(Mat3::IDENTITY, 1e-6), "rigid joint has scale {:?}", j.scale);
        for _ in 0..4 {
            let p = rng.point();
            let err = dist(j.dq.transform_point3(p), exact(m, p));
            assert!(err < 1e-6, "round trip off by {err:e} for {m:?}");
        }
    }
    // The dual part is ½·(t, 0)·q.
    let (q, t) = (Quat::from_rotation_y(0.8), Vec3::new(1.0, 2.0, -3.0));
    let dq = DualQuat::from_rotation_translation(q, t);
    let want = Quat::from_xyzw(t.x, t.y, t.z, 0.0) * q * 0.5;
    assert!(dq.dual.abs_diff_eq(want, 1e-7));
    assert!(dq.translation().abs_diff_eq(t, 1e-6));
}

#[test]
fn non_uniform_joint_scale_is_applied_exactly() {
    let mut rng = Rng(0x5eed_1234_abcd_0004);
    for _ in 0..100 {
        let (r, t) = (rng.rotation(), rng.vec3());
        // Scale along the joint's own axes, and (second) along axes the rotation does not
        // share, which gives S shear terms.
        let m1 = Mat4::from_scale_rotation_translation(Vec3::new(2.0, 1.0, 1.0), r, t);
        let m2 = m1 * Mat4::from_quat(rng.rotation());
        for m in [m1, m2] {
            let joints = [skin::joint_dq(m)];
            let (p, n) = (rng.vec3(), rng.vec3().normalize());
            let (ids, w) = one(0);
            let pr = prim(&[(p, n, ids, w)]);
            let (pos, nrm) = run_dqs(&pr, &joints);
            let err = dist(pos[0], exact(m, p));
            assert!(err < 1e-5, "scaled joint off by {err:e}: {m:?}");
            // Normals go through the inverse transpose, as with LBS.
            let (_, ln) = run_lbs(&pr, &[m]);
            assert!(nrm[0].abs_diff_eq(ln[0], 1e-5), "{:?} vs {:?}", nrm[0], ln[0]);
        }
    }
}

// ---- blending ----------------------------------------------------------------------------

#[test]
fn antipodality_fix_matters() {
    let dqs_nofix = |p: &Primitive, joints: &[JointDq]| {
        let (mut pos, mut nrm) = (Vec::new(), Vec::new());
        skin::dqs_without_antipodality_fix(p, joints, &mut pos, &mut nrm);
        (pos, nrm)
    };
    let negate = |j: JointDq| JointDq { dq: DualQuat { real: -j.dq.real, dual: -j.dq.dual }, scale: j.scale };
    let (ids, w) = half_half(0, 1);
    let p = Vec3::new(0.6, 0.3, -0.2);
    let pr = prim(&[(p, Vec3::X, ids, w)]);

    // Case 1: both joints the same rigid transform, the second written as (−r, −d), which is
    // the same transform. The correct blend is that transform.
    let m = Mat4::from_rotation_translation(Quat::from_rotation_z(1.2), Vec3::new(0.5, 1.0, 0.0));
    let a = skin::joint_dq(m);
    let joints = [a, negate(a)];
    assert!(joints[1].transform_point3(p).abs_diff_eq(m.transform_point3(p), 1e-6), "same transform");
    let (fixed, _) = run_dqs(&pr, &joints);
    let err = dist(fixed[0], exact(m, p));
    assert!(err < 1e-6, "with the fix: off by {err:e}");
    let (unfixed, _) = dqs_nofix(&pr, &joints);
    let bad = dist(unfixed[0], exact(m, p));
    assert!(!bad.is_finite() || bad > 0.3, "without the fix the blend cancels, yet it is only {bad} off");

    // Case 2: identity and a 60° turn about Z given as −q. The correct 50/50 blend is the 30°
    // turn; without the fix the blend goes the long way round (210°).
    let b = skin::joint_dq(Mat4::from_rotation_z(60f32.to_radians()));
    let joints = [JointDq::IDENTITY, negate(b)];
    let want = exact(Mat4::from_rotation_z(30f32.to_radians()), p);
    let (fixed, fixed_n) = run_dqs(&pr, &joints);
    assert!(dist(fixed[0], want) < 1e-6, "with the fix: {:?} vs {want:?}", fixed[0]);
    assert!(fixed_n[0].abs_diff_eq(Quat::from_rotation_z(30f32.to_radians()) * Vec3::X, 1e-6));
    let (unfixed, _) = dqs_nofix(&pr, &joints);
    let bad = dist(unfixed[0], want);
    eprintln!("antipodality: without the fix the 50/50 vertex is {bad:.3} away from the right place");
    assert!(bad > 0.3, "without the fix: {:?}, only {bad} from {want:?}", unfixed[0]);
}

#[test]
fn heaviest_influence_is_the_antipodality_pivot() {
    // Blends worked out by hand in tests/common/dq_cases.rs; a light first influence must not
    // split the two heavy ones (the old rule pivoted on the first influence).
    use common::dq_cases;
    let joints: Vec<JointDq> = dq_cases::joint_quats()
        .into_iter()
        .map(|(real, dual)| JointDq { dq: DualQuat { real, dual }, scale: Mat3::IDENTITY })
        .collect();
    for case in dq_cases::CASES {
        let pr = prim(&[(dq_cases::P, dq_cases::N, case.joints, case.weights)]);
        let (p, n) = run_dqs(&pr, &joints);
        eprintln!("{}: p' = {:?} (by hand {:?}), n' = {:?}", case.name, p[0], case.position, n[0]);
        assert!(p[0].abs_diff_eq(case.position, 1e-5), "{}: {:?} vs {:?} by hand", case.name, p[0], case.position);
        assert!(n[0].abs_diff_eq(case.normal, 1e-5), "{}: normal {:?} vs {:?}", case.name, n[0], case.normal);
        assert!(p[0].distance(case.old_rule_position) > 0.1, "{}: the case does not tell the rules apart", case.name);
    }
}

#[test]
fn zero_weights_and_missing_joints_behave_like_lbs() {
    let palette = [Mat4::from_rotation_translation(Quat::from_rotation_x(0.5), Vec3::Y)];
    let mut joints = Vec::new();
    skin::joint_dqs(&palette, &mut joints);
    let p = Vec3::new(0.2, 0.4, 0.6);
    let (bad_ids, w) = one(7);
    let pr = prim(&[(p, Vec3::Z, [0; 8], [0.0; 8]), (p, Vec3::Z, bad_ids, w)]);
    let (dp, dn) = run_dqs(&pr, &joints);
    let (lp, ln) = run_lbs(&pr, &palette);
    assert_eq!((dp[0], dn[0]), (p, Vec3::Z), "all-zero weights: the vertex stays put");
    assert!(dp[1].abs_diff_eq(lp[1], 1e-6) && dn[1].abs_diff_eq(ln[1], 1e-6), "joint 7 of 1 is the identity");
}

// ---- the limbs: candy wrapper and elbow collapse ------------------------------------------

#[test]
fn committed_limb_assets_match_their_generators() {
    for (name, bytes) in
        [(sinew::assets::TWIST_MODEL, sinew::assets::twist()), (sinew::assets::BEND_MODEL, sinew::assets::bend())]
    {
        let on_disk = std::fs::read(common::asset(name)).unwrap_or_else(|e| panic!("assets/{name}: {e}"));
        assert!(on_disk == bytes, "assets/{name} is stale: run `sinew gen-assets assets`");
    }
}

/// Radii of the middle ring: the side vertices whose rest y is closest to 1.0 (the 50/50
/// blend), measured from the ring's centroid. Returns (min, mean).
fn ring_radii(ring: &[usize], ply: &Ply) -> (f64, f64) {
    let pts: Vec<DVec3> = ring.iter().map(|&i| ply.positions[i].as_dvec3()).collect();
    let c = pts.iter().sum::<DVec3>() / pts.len() as f64;
    let r: Vec<f64> = pts.iter().map(|p| (*p - c).length()).collect();
    (r.iter().copied().fold(f64::INFINITY, f64::min), r.iter().sum::<f64>() / r.len() as f64)
}

#[test]
fn twist_180_candy_wrapper_lbs_collapses_dqs_keeps_radius() {
    let rest = export(sinew::assets::TWIST_MODEL, "lbs", "twist", 0.0);
    let lbs = export(sinew::assets::TWIST_MODEL, "lbs", "twist", 2.0);
    let dqs = export(sinew::assets::TWIST_MODEL, "dqs", "twist", 2.0);
    assert_eq!(rest.positions.len(), lbs.positions.len());
    assert_eq!(rest.positions.len(), dqs.positions.len());
    let best = (0..SIDE_VERTICES).map(|i| (rest.positions[i].y - 1.0).abs()).fold(f32::INFINITY, f32::min);
    let ring: Vec<usize> = (0..SIDE_VERTICES).filter(|&i| (rest.positions[i].y - 1.0).abs() <= best + 1e-6).collect();
    assert_eq!(ring.len(), 32, "one ring of 32 side vertices at the middle");
    let (_, r0) = ring_radii(&ring, &rest);
    let (lbs_min, lbs_mean) = ring_radii(&ring, &lbs);
    let (dqs_min, dqs_mean) = ring_radii(&ring, &dqs);
    eprintln!(
        "twist 180°: middle ring radius, % of rest {r0:.4}: LBS mean {:.3}% (min {:.3}%), DQS mean {:.3}% (min {:.3}%)",
        100.0 * lbs_mean / r0,
        100.0 * lbs_min / r0,
        100.0 * dqs_mean / r0,
        100.0 * dqs_min / r0
    );
    assert!(lbs_mean < 0.2 * r0, "LBS should collapse the middle ring: {lbs_mean} of {r0}");
    assert!(dqs_min >= 0.95 * r0, "DQS should keep the middle ring: {dqs_min} of {r0}");
    // The twist leaves the ends alone: both methods agree on the rigidly bound bottom ring.
    for i in 0..32 {
        assert!(lbs.positions[i].abs_diff_eq(dqs.positions[i], 1e-5));
    }
}

#[test]
fn bend_120_dqs_loses_less_volume_than_lbs() {
    let rest = volume(&export(sinew::assets::BEND_MODEL, "lbs", "bend", 0.0));
    let lbs = volume(&export(sinew::assets::BEND_MODEL, "lbs", "bend", 2.0));
    let dqs = volume(&export(sinew::assets::BEND_MODEL, "dqs", "bend", 2.0));
    // A closed cylinder of radius 0.25 and height 2, less the polygon's shortfall.
    let cylinder = std::f64::consts::PI * 0.25 * 0.25 * 2.0;
    assert!((rest / cylinder - 1.0).abs() < 0.01, "rest volume {rest} vs cylinder {cylinder}");
    let (lbs_ratio, dqs_ratio) = (lbs / rest, dqs / rest);
    eprintln!("bend 120°: volume posed/rest: LBS {lbs_ratio:.4}, DQS {dqs_ratio:.4} (rest {rest:.5})");
    assert!(lbs_ratio < 0.99, "LBS should lose volume at the elbow: {lbs_ratio}");
    assert!((1.0 - dqs_ratio).abs() < (1.0 - lbs_ratio).abs(), "DQS {dqs_ratio} vs LBS {lbs_ratio}");
    assert!(dqs_ratio > lbs_ratio, "DQS {dqs_ratio} vs LBS {lbs_ratio}");
}

#[test]
fn rest_pose_is_the_same_under_both_methods() {
    let scene = sinew::scene::import_file(&common::asset(sinew::assets::TENTACLE_MODEL)).unwrap();
    let mut globals = Vec::new();
    sinew::anim::pose::global_matrices(&scene, &sinew::anim::pose::rest_pose(&scene), &mut globals);
    let lbs = skin::posed_world_with(&scene, &globals, skin::Skinning::Lbs);
    let dqs = skin::posed_world_with(&scene, &globals, skin::Skinning::Dqs);
    assert_eq!(skin::Skinning::default(), skin::Skinning::Lbs);
    for (l, d) in lbs.iter().zip(&dqs) {
        for (a, b) in l.positions.iter().zip(&d.positions) {
            assert!(a.abs_diff_eq(*b, 1e-5), "{a:?} vs {b:?}");
        }
    }
}

// ---- mirrored joints ----------------------------------------------------------------------

/// Outward direction of the limb's surface at `p` (side: away from the axis; caps: along y).
fn outward(p: Vec3, side: bool) -> Vec3 {
    if side { Vec3::new(p.x, 0.0, p.z) } else { Vec3::new(0.0, p.y - 1.0, 0.0) }
}

#[test]
fn mirrored_joints_give_outward_normals_under_lbs_and_dqs() {
    // The bend limb on a rig with root scale (−1, 1, 1): every joint matrix has det < 0. The
    // convention (skin::normal_matrix) is the inverse-transpose direction, outward, the side
    // glTF's front-face rule for mirrored nodes (clockwise winding is front) makes the front.
    let file = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join(format!("mirrored-bend-{}.glb", std::process::id()));
    std::fs::write(&file, sinew::assets::mirrored_bend()).unwrap();
    for time in [0.0, 1.0, 2.0] {
        let lbs = export_file(&file, "lbs", "bend", time);
        let dqs = export_file(&file, "dqs", "bend", time);
        assert_eq!(lbs.positions.len(), dqs.positions.len());
        let mut worst = 1.0f32;
        for (i, (l, d)) in lbs.normals.iter().zip(&dqs.normals).enumerate() {
            worst = worst.min(l.dot(*d));
            // Both unit; in the 50/50 band LBS and DQS bend differently, so only "same side".
            assert!(l.dot(*d) > 0.5, "t={time} vertex {i}: lbs normal {l:?}, dqs normal {d:?}");
        }
        eprintln!("mirrored bend t={time}: lbs·dqs normals ≥ {worst:.4}");
        if time == 0.0 {
            // Rest: the surface is the cylinder itself; every normal points out of it, and the
            // winding seen from that side is clockwise (the mirrored front face).
            for (name, ply) in [("lbs", &lbs), ("dqs", &dqs)] {
                for (i, (p, n)) in ply.positions.iter().zip(&ply.normals).enumerate() {
                    let out = outward(*p, i < SIDE_VERTICES).normalize();
                    assert!(n.dot(out) > 0.999, "{name} vertex {i} at {p:?}: normal {n:?}, outward {out:?}");
                }
                for t in &ply.triangles {
                    let [a, b, c] = t.map(|i| ply.positions[i as usize]);
                    let ccw = (b - a).cross(c - a);
                    let n = t.iter().map(|&i| ply.normals[i as usize]).sum::<Vec3>();
                    assert!(ccw.dot(n) < 0.0, "{name} triangle {t:?}: normals on its counter-clockwise side");
                }
            }
        }
    }
    let _ = std::fs::remove_file(&file);
}

#[test]
fn normal_matrix_is_the_inverse_transpose_direction() {
    let mut rng = Rng(0x5eed_1234_abcd_0077);
    for k in 0..200 {
        let s = Vec3::new(1.0 + rng.f().abs(), 0.5 + rng.f().abs(), 0.2 + rng.f().abs());
        let s = if k % 2 == 0 { s * Vec3::new(-1.0, 1.0, 1.0) } else { s };
        let a = Mat3::from_quat(rng.rotation()) * Mat3::from_diagonal(s) * Mat3::from_quat(rng.rotation());
        let n = rng.vec3().normalize();
        let want = (a.inverse().transpose() * n).normalize();
        let got = (skin::normal_matrix(a) * n).normalize();
        assert!(got.abs_diff_eq(want, 1e-4), "det {}: {got:?} vs {want:?}", a.determinant());
    }
    // Singular: the normal of the flattened surface, not NaN.
    let flat = Mat3::from_diagonal(Vec3::new(1.0, 0.0, 1.0));
    assert_eq!((skin::normal_matrix(flat) * Vec3::Y).normalize(), Vec3::Y);
}
