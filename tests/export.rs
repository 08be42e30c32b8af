//! `sinew export` end to end: world-space PLY/OBJ of the posed model, vertex for vertex.

mod common;

use std::process::Command;

use glam::Vec3;

/// Vertex positions of an ASCII PLY written by sinew.
fn read_ply(text: &str) -> (Vec<Vec3>, usize) {
    let mut lines = text.lines();
    let (mut verts, mut faces) = (0usize, 0usize);
    for l in lines.by_ref() {
        if let Some(n) = l.strip_prefix("element vertex ") {
            verts = n.trim().parse().unwrap();
        } else if let Some(n) = l.strip_prefix("element face ") {
            faces = n.trim().parse().unwrap();
        } else if l == "end_header" {
            break;
        }
    }
    let pos = lines
        .by_ref()
        .take(verts)
        .map(|l| {
            let v: Vec<f32> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            Vec3::new(v[0], v[1], v[2])
        })
        .collect();
    (pos, faces)
}

/// Vertex normals of an ASCII PLY written by sinew.
fn ply_normals(text: &str) -> Vec<Vec3> {
    let verts: usize = text.lines().find_map(|l| l.strip_prefix("element vertex ")).unwrap().trim().parse().unwrap();
    text.lines()
        .skip_while(|l| *l != "end_header")
        .skip(1)
        .take(verts)
        .map(|l| {
            let v: Vec<f32> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            Vec3::new(v[3], v[4], v[5])
        })
        .collect()
}

fn export(file: &std::path::Path, out: &std::path::Path, extra: &[&str]) -> std::process::Output {
    Command::new(common::sinew_bin())
        .args(["export", file.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .args(extra)
        .output()
        .unwrap()
}

#[test]
fn cesium_man_export_moves_over_the_clip() {
    let Some(file) = common::sample("CesiumMan.glb") else { return };
    let dir = common::temp_dir("export");
    let mut boxes = Vec::new();
    for t in ["0", "0.5", "1.0", "1.5"] {
        let out = dir.join(format!("cesium-{t}.ply"));
        let run = export(&file, &out, &["--clip", "0", "--time", t]);
        assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
        let (pos, faces) = read_ply(&std::fs::read_to_string(&out).unwrap());
        assert_eq!(pos.len(), 3273, "as many vertices as the file has");
        assert_eq!(faces, 4672);
        assert!(pos.iter().all(|p| p.is_finite()));
        let (mn, mx) =
            pos.iter().fold((Vec3::splat(f32::MAX), Vec3::splat(f32::MIN)), |(a, b), p| (a.min(*p), b.max(*p)));
        boxes.push((mn, mx));
    }
    // The walk moves the limbs: the bounding box changes over the clip.
    let moved = boxes
        .windows(2)
        .filter(|w| (w[0].0 - w[1].0).abs().max_element() > 0.01 || (w[0].1 - w[1].1).abs().max_element() > 0.01)
        .count();
    assert!(moved >= 2, "bounding box barely changes: {boxes:?}");
}

#[test]
fn export_obj_and_ply_agree_and_bad_arguments_are_refused() {
    let file = common::asset(sinew::assets::TENTACLE_MODEL);
    let dir = common::temp_dir("export-formats");
    let (ply, obj) = (dir.join("t.ply"), dir.join("t.obj"));
    assert!(export(&file, &ply, &["--time", "0.7"]).status.success());
    assert!(export(&file, &obj, &["--clip", "wave", "--time", "0.7"]).status.success());
    let (pos, _) = read_ply(&std::fs::read_to_string(&ply).unwrap());
    let obj_pos: Vec<Vec3> = std::fs::read_to_string(&obj)
        .unwrap()
        .lines()
        .filter_map(|l| l.strip_prefix("v "))
        .map(|l| {
            let v: Vec<f32> = l.split_whitespace().map(|x| x.parse().unwrap()).collect();
            Vec3::new(v[0], v[1], v[2])
        })
        .collect();
    assert_eq!(pos, obj_pos, "both formats carry the same f32 values");

    // Written values are the CPU reference exactly (shortest round-trip floats).
    let model = sinew::model::Model::load(&file).unwrap();
    let mut pose = model.instance();
    pose.pose_at(&model.scene, Some(0), 0.7, sinew::anim::sample::RotationBlend::Slerp);
    let posed = sinew::skin::posed_world(&model.scene, &pose.globals);
    assert_eq!(posed[0].positions, pos);

    assert_eq!(export(&file, &dir.join("x.stl"), &[]).status.code(), Some(2), "unknown extension");
    assert_eq!(export(&file, &ply, &["--clip", "nope"]).status.code(), Some(2), "unknown clip");
    assert_eq!(export(&file, &ply, &["--time", "nan"]).status.code(), Some(2), "bad time");
}

/// A rigid (unskinned) mesh on a child of an animated node follows the animation.
#[test]
fn rigid_prop_follows_its_animated_parent() {
    use sinew::anim::{Clip, Interpolation, Keys, Property, Track};
    use sinew::scene::{Mesh, Node, Primitive, Scene, Transform};
    let node = |name: &str, parent, children, mesh| Node {
        name: name.into(),
        parent,
        children,
        rest: Transform { translation: Vec3::new(0.0, 1.0, 0.0), ..Transform::IDENTITY },
        rest_matrix: None,
        mesh,
        skin: None,
    };
    let prim = Primitive {
        positions: vec![Vec3::ZERO, Vec3::X, Vec3::Z],
        normals: vec![Vec3::Y; 3],
        uvs: vec![[0.0; 2]; 3],
        indices: vec![0, 1, 2],
        ..Default::default()
    };
    let scene = Scene {
        name: "prop".into(),
        nodes: vec![node("arm", None, vec![1], None), node("prop", Some(0), vec![], Some(0))],
        roots: vec![0],
        order: vec![0, 1],
        meshes: vec![Mesh { name: "prop".into(), primitives: vec![prim], ..Default::default() }],
        clips: vec![Clip {
            name: "slide".into(),
            duration: 1.0,
            tracks: vec![Track {
                node: 0,
                property: Property::Translation,
                interpolation: Interpolation::Linear,
                times: vec![0.0, 1.0],
                keys: Keys::Vec3(vec![Vec3::ZERO, Vec3::new(4.0, 0.0, 0.0)]),
            }],
        }],
        ..Default::default()
    };
    let model = sinew::model::Model::from_scene(scene);
    let mut pose = model.instance();
    let blend = sinew::anim::sample::RotationBlend::Slerp;
    pose.pose_at(&model.scene, Some(0), 0.0, blend);
    let at0 = sinew::skin::posed_world(&model.scene, &pose.globals)[0].positions.clone();
    pose.pose_at(&model.scene, Some(0), 0.5, blend);
    let at_half = sinew::skin::posed_world(&model.scene, &pose.globals)[0].positions.clone();
    // Parent slides to x = 2 at t = 0.5; the child adds its own rest offset of y = 1.
    assert!((at0[0] - Vec3::new(0.0, 1.0, 0.0)).length() < 1e-6, "{:?}", at0[0]);
    assert!((at_half[0] - Vec3::new(2.0, 1.0, 0.0)).length() < 1e-6, "{:?}", at_half[0]);
    assert!((at_half[1] - Vec3::new(3.0, 1.0, 0.0)).length() < 1e-6);
}

// ---- export against an independent glTF evaluation -----------------------------------------

/// glTF evaluated from the raw accessors, in f64, without any of sinew's import, sampling,
/// pose or skinning code: Appendix C sampling (STEP, LINEAR with slerp, CUBICSPLINE), the node
/// hierarchy, joint matrices `inverse(global(mesh node)) · global(joint) · IBM`, and LBS.
mod reference {
    use glam::{DMat4, DQuat, DVec3, DVec4};
    use gltf::animation::Interpolation;
    use gltf::animation::util::ReadOutputs;

    /// Where `t` falls on `times`: a held key, or key `k` and the fraction `s` of the way to
    /// key `k + 1`, `td` seconds later.
    enum Span {
        Hold(usize),
        Between { k: usize, s: f64, td: f64 },
    }

    fn span(times: &[f32], t: f64) -> Span {
        let last = times.len() - 1;
        if last == 0 || t <= times[0] as f64 {
            return Span::Hold(0);
        }
        if t >= times[last] as f64 {
            return Span::Hold(last);
        }
        let k = times.iter().rposition(|&x| x as f64 <= t).unwrap();
        let (t0, t1) = (times[k] as f64, times[k + 1] as f64);
        Span::Between { k, s: (t - t0) / (t1 - t0), td: t1 - t0 }
    }

    /// Cubic Hermite of glTF Appendix C: key entries are (in-tangent, value, out-tangent).
    fn hermite(v: &[DVec4], k: usize, s: f64, td: f64) -> DVec4 {
        let (s2, s3) = (s * s, s * s * s);
        v[3 * k + 1] * (2.0 * s3 - 3.0 * s2 + 1.0)
            + v[3 * k + 2] * (td * (s3 - 2.0 * s2 + s))
            + v[3 * (k + 1) + 1] * (-2.0 * s3 + 3.0 * s2)
            + v[3 * (k + 1)] * (td * (s3 - s2))
    }

    /// Shortest-arc slerp in f64.
    fn slerp(a: DVec4, b: DVec4, s: f64) -> DVec4 {
        let b = if a.dot(b) < 0.0 { -b } else { b };
        let omega = 2.0 * (a - b).length().atan2((a + b).length());
        if omega < 1e-12 {
            return a;
        }
        (a * ((1.0 - s) * omega).sin() + b * (s * omega).sin()) / omega.sin()
    }

    /// One channel's value at `t`: vectors as `DVec4` (xyz, or a quaternion's xyzw).
    fn sample(times: &[f32], v: &[DVec4], interp: Interpolation, rotation: bool, t: f64) -> DVec4 {
        let cubic = interp == Interpolation::CubicSpline;
        let value = |k: usize| if cubic { v[3 * k + 1] } else { v[k] };
        match span(times, t) {
            Span::Hold(k) => value(k),
            Span::Between { k, .. } if interp == Interpolation::Step => value(k),
            Span::Between { k, s, .. } if interp == Interpolation::Linear => {
                if rotation {
                    slerp(v[k], v[k + 1], s)
                } else {
                    v[k] + (v[k + 1] - v[k]) * s
                }
            }
            Span::Between { k, s, td } => {
                let p = hermite(v, k, s, td);
                if rotation { p.normalize() } else { p }
            }
        }
    }

    #[derive(Clone, Copy)]
    enum Local {
        Matrix(DMat4),
        Trs(DVec3, DQuat, DVec3),
    }

    /// World-space positions (and unit normals, where the file has them) of every mesh
    /// primitive of the default scene at `time` of animation number `clip`, ordered as `sinew
    /// export` writes them (by mesh, then node, then primitive; vertices in accessor order).
    pub fn posed(bytes: &[u8], clip: Option<usize>, time: f32) -> Vec<(DVec3, Option<DVec3>)> {
        let gltf = gltf::Gltf::from_slice(bytes).expect("parse");
        let blob = gltf.blob.as_deref();
        let get = |b: gltf::Buffer| match b.source() {
            gltf::buffer::Source::Bin => blob,
            gltf::buffer::Source::Uri(_) => None,
        };
        let doc = &gltf.document;
        let d3 = |v: [f32; 3]| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64);
        let d4 = |v: [f32; 4]| DVec4::new(v[0] as f64, v[1] as f64, v[2] as f64, v[3] as f64);
        let mut local: Vec<Local> = doc
            .nodes()
            .map(|n| match n.transform() {
                gltf::scene::Transform::Matrix { matrix } => {
                    Local::Matrix(DMat4::from_cols_array_2d(&matrix.map(|c| c.map(|x| x as f64))))
                }
                gltf::scene::Transform::Decomposed { translation, rotation, scale } => {
                    Local::Trs(d3(translation), DQuat::from_vec4(d4(rotation)), d3(scale))
                }
            })
            .collect();
        if let Some(index) = clip {
            let anim = doc.animations().nth(index).expect("clip");
            for ch in anim.channels() {
                let r = ch.reader(get);
                let times: Vec<f32> = r.read_inputs().unwrap().collect();
                let interp = ch.sampler().interpolation();
                let node = ch.target().node().index();
                let Local::Trs(t, q, s) = &mut local[node] else { panic!("animated matrix node {node}") };
                let t_ = time as f64;
                match r.read_outputs().unwrap() {
                    ReadOutputs::Translations(it) => {
                        let v: Vec<DVec4> = it.map(|x| d3(x).extend(0.0)).collect();
                        *t = sample(&times, &v, interp, false, t_).truncate();
                    }
                    ReadOutputs::Scales(it) => {
                        let v: Vec<DVec4> = it.map(|x| d3(x).extend(0.0)).collect();
                        *s = sample(&times, &v, interp, false, t_).truncate();
                    }
                    ReadOutputs::Rotations(it) => {
                        let v: Vec<DVec4> = it.into_f32().map(d4).collect();
                        *q = DQuat::from_vec4(sample(&times, &v, interp, true, t_));
                    }
                    ReadOutputs::MorphTargetWeights(_) => {}
                }
            }
        }
        let matrix = |l: Local| match l {
            Local::Matrix(m) => m,
            Local::Trs(t, q, s) => DMat4::from_translation(t) * DMat4::from_quat(q) * DMat4::from_scale(s),
        };
        let scene = doc.default_scene().or_else(|| doc.scenes().next()).expect("a scene");
        let mut global = vec![None; doc.nodes().len()];
        let mut stack: Vec<(gltf::Node, DMat4)> = scene.nodes().map(|n| (n, DMat4::IDENTITY)).collect();
        while let Some((n, parent)) = stack.pop() {
            let g = parent * matrix(local[n.index()]);
            global[n.index()] = Some(g);
            stack.extend(n.children().map(|c| (c, g)));
        }
        // (mesh, node, primitive) → its posed vertices.
        type Posed = Vec<(DVec3, Option<DVec3>)>;
        let mut out: Vec<((usize, usize, usize), Posed)> = Vec::new();
        for node in doc.nodes() {
            let (Some(mesh), Some(g_mesh)) = (node.mesh(), global[node.index()]) else { continue };
            let joints: Option<Vec<DMat4>> = node.skin().map(|skin| {
                let ibm: Vec<DMat4> = match skin.reader(get).read_inverse_bind_matrices() {
                    Some(it) => it.map(|m| DMat4::from_cols_array_2d(&m.map(|c| c.map(|x| x as f64)))).collect(),
                    None => vec![DMat4::IDENTITY; skin.joints().count()],
                };
                let inv_mesh = g_mesh.inverse();
                skin.joints()
                    .zip(ibm)
                    .map(|(j, ibm)| inv_mesh * global[j.index()].expect("joint in scene") * ibm)
                    .collect()
            });
            for (pi, prim) in mesh.primitives().enumerate() {
                let r = prim.reader(get);
                let pos: Vec<DVec3> = r.read_positions().unwrap().map(d3).collect();
                let mut influences: Vec<Vec<(usize, f64)>> = vec![Vec::new(); pos.len()];
                for set in 0..2 {
                    if let (Some(j), Some(w)) = (r.read_joints(set), r.read_weights(set)) {
                        for ((inf, j), w) in influences.iter_mut().zip(j.into_u16()).zip(w.into_f32()) {
                            inf.extend((0..4).map(|c| (j[c] as usize, w[c] as f64)));
                        }
                    }
                }
                let normals: Option<Vec<DVec3>> = r.read_normals().map(|it| it.map(d3).collect());
                let (world, world_normals): (Vec<DVec3>, Vec<Option<DVec3>>) = pos
                    .iter()
                    .zip(&influences)
                    .enumerate()
                    .map(|(v, (&p, inf))| {
                        // LBS: M = Σ (w / Σw) J; the weights renormalized to sum 1 (what glTF
                        // requires of them, up to the file's rounding).
                        let total: f64 = inf.iter().map(|&(_, w)| w).sum();
                        let m = match &joints {
                            Some(jm) if total > 0.0 => inf.iter().map(|&(j, w)| jm[j] * (w / total)).sum(),
                            _ => DMat4::IDENTITY,
                        };
                        let world = g_mesh * m;
                        // Normals: the inverse transpose, which keeps them outside through mirrors.
                        let nm = glam::DMat3::from_mat4(world).inverse().transpose();
                        let n = normals.as_ref().map(|ns| (nm * ns[v]).normalize());
                        (world.transform_point3(p), n)
                    })
                    .unzip();
                out.push(((mesh.index(), node.index(), pi), world.into_iter().zip(world_normals).collect()));
            }
        }
        out.sort_by_key(|(k, _)| *k);
        out.into_iter().flat_map(|(_, v)| v).collect()
    }
}

/// Largest distance between `exported` and `want`, relative to `want`'s bounding-box diagonal.
fn relative_error(exported: &[Vec3], want: &[glam::DVec3]) -> f64 {
    assert_eq!(exported.len(), want.len(), "vertex count");
    let (mn, mx) = want
        .iter()
        .fold((glam::DVec3::splat(f64::MAX), glam::DVec3::splat(f64::MIN)), |(a, b), p| (a.min(*p), b.max(*p)));
    let diag = (mx - mn).length();
    exported.iter().zip(want).map(|(e, w)| (e.as_dvec3() - *w).length()).fold(0.0, f64::max) / diag
}

/// Exports `file` at each time of animation number `clip` and checks it against
/// [`reference::posed`]: positions within 1e-5 of the diagonal, normals within 1e-3.
fn check_against_reference(file: &std::path::Path, clip: usize, times: &[f32]) {
    let bytes = std::fs::read(file).unwrap();
    let dir = common::temp_dir("export-reference");
    let name = file.file_name().unwrap().to_string_lossy();
    for &t in times {
        let out = dir.join(format!("{name}-{clip}-{t}.ply"));
        let run = export(file, &out, &["--clip", &clip.to_string(), "--time", &t.to_string(), "--skinning", "lbs"]);
        assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
        let text = std::fs::read_to_string(&out).unwrap();
        let (pos, _) = read_ply(&text);
        let want = reference::posed(&bytes, Some(clip), t);
        let want_pos: Vec<glam::DVec3> = want.iter().map(|w| w.0).collect();
        let err = relative_error(&pos, &want_pos);
        // Normals: unit vectors, so the distance is about the angle in radians.
        let normal_err = ply_normals(&text)
            .iter()
            .zip(&want)
            .filter_map(|(n, w)| w.1.map(|wn| (n.as_dvec3() - wn).length()))
            .fold(0.0, f64::max);
        let with_normals = want.iter().filter(|w| w.1.is_some()).count();
        eprintln!(
            "{name} clip {clip} t={t}: {} vertices, max error {err:.2e} of the diagonal; {with_normals} normals, max error {normal_err:.2e}",
            pos.len()
        );
        assert!(err <= 1e-5, "{name} clip {clip} t={t}: export is {err:e} of the diagonal from the reference");
        assert!(normal_err <= 1e-3, "{name} clip {clip} t={t}: a normal is {normal_err:e} from the reference");
    }
}

#[test]
fn cesium_man_and_fox_exports_match_an_independent_gltf_evaluation() {
    let Some(dir) = common::samples() else { return };
    let gltf = dir.join("gltf");
    check_against_reference(&gltf.join("CesiumMan.glb"), 0, &[0.0, 0.37, 0.81, 1.25, 1.9]);
    // Fox: Survey, Walk, Run.
    for clip in 0..3 {
        check_against_reference(&gltf.join("Fox.glb"), clip, &[0.0, 0.29, 0.53, 0.77]);
    }
}

/// A three-joint limb whose clip uses every interpolation: CUBICSPLINE rotation and scale,
/// STEP translation, LINEAR rotation with keys given as q and −q (shortest arc), under a
/// mesh node that is itself moved (the joint matrices must take it out again).
fn every_interpolation_limb() -> Vec<u8> {
    use glam::{Mat4, Quat};
    use serde_json::json;
    let (positions, normals, indices) = sinew::assets::cylinder(0.2, 3.0, 31, 16);
    let joint_y = [0.0, 1.0, 2.0];
    let mut g = sinew::assets::GlbWriter::default();
    let (attributes, idx, ibm) = g.skinned_chain_mesh(&positions, &normals, &indices, &joint_y, 0.4);
    let times = g.times(&[0.0, 0.6, 1.5, 2.0]);
    // CUBICSPLINE rotation of joint 1: (in-tangent, value, out-tangent) per key.
    let q = |x: f32, z: f32| Quat::from_rotation_x(x) * Quat::from_rotation_z(z);
    let t = |x: f32, y: f32, z: f32, w: f32| Quat::from_xyzw(x, y, z, w);
    let cubic_rot = g.quats(&[
        t(0.0, 0.0, 0.0, 0.0),
        q(0.0, 0.0),
        t(0.3, 0.1, 0.2, -0.1),
        t(-0.2, 0.4, 0.1, 0.0),
        q(0.5, 0.9),
        t(0.1, -0.3, 0.2, 0.1),
        t(0.2, 0.2, -0.4, 0.1),
        q(-0.4, 1.6),
        t(0.0, 0.5, 0.1, -0.2),
        t(0.1, 0.0, 0.3, 0.0),
        q(0.2, -0.7),
        t(0.0, 0.0, 0.0, 0.0),
    ]);
    let cubic_scale = g.vec3(
        &[
            Vec3::ZERO,
            Vec3::ONE,
            Vec3::new(0.5, -0.2, 0.1),
            Vec3::new(0.3, 0.3, -0.6),
            Vec3::new(1.3, 0.8, 1.1),
            Vec3::new(-0.4, 0.2, 0.2),
            Vec3::new(0.1, 0.0, 0.5),
            Vec3::new(0.7, 1.2, 0.9),
            Vec3::new(0.2, -0.1, 0.0),
            Vec3::ZERO,
            Vec3::new(1.0, 1.5, 1.0),
            Vec3::ZERO,
        ],
        false,
        None,
    );
    let step_translation = g.vec3(
        &[Vec3::new(0.0, 1.0, 0.0), Vec3::new(0.3, 1.0, 0.0), Vec3::new(0.0, 1.2, -0.4), Vec3::new(-0.2, 0.8, 0.1)],
        false,
        None,
    );
    // LINEAR rotation of joint 0 with every other key negated: the same rotations.
    let lin: Vec<Quat> = [0.0f32, 0.8, 1.7, 2.6]
        .iter()
        .enumerate()
        .map(|(k, &a)| {
            let r = Quat::from_rotation_y(a) * Quat::from_rotation_z(0.3 * a);
            if k % 2 == 1 { -r } else { r }
        })
        .collect();
    let linear_rot = g.quats(&lin);
    let mesh_matrix = Mat4::from_rotation_translation(Quat::from_rotation_y(0.7), Vec3::new(2.0, 0.5, -1.0));
    let doc = json!({
        "scene": 0,
        "scenes": [{ "nodes": [0, 1] }],
        "nodes": [
            { "name": "limb", "mesh": 0, "skin": 0, "matrix": mesh_matrix.to_cols_array() },
            { "name": "j0", "children": [2], "translation": [0.5, 0.0, 0.0] },
            { "name": "j1", "children": [3], "translation": [0.0, 1.0, 0.0] },
            { "name": "j2", "translation": [0.0, 1.0, 0.0] },
        ],
        "meshes": [{ "primitives": [{ "attributes": attributes, "indices": idx }] }],
        "skins": [{ "joints": [1, 2, 3], "inverseBindMatrices": ibm }],
        "animations": [{ "name": "every interpolation",
            "samplers": [
                { "input": times, "output": cubic_rot, "interpolation": "CUBICSPLINE" },
                { "input": times, "output": cubic_scale, "interpolation": "CUBICSPLINE" },
                { "input": times, "output": step_translation, "interpolation": "STEP" },
                { "input": times, "output": linear_rot, "interpolation": "LINEAR" },
            ],
            "channels": [
                { "sampler": 0, "target": { "node": 2, "path": "rotation" } },
                { "sampler": 1, "target": { "node": 3, "path": "scale" } },
                { "sampler": 2, "target": { "node": 3, "path": "translation" } },
                { "sampler": 3, "target": { "node": 1, "path": "rotation" } },
            ] }],
    });
    g.finish(doc)
}

#[test]
fn step_linear_and_cubic_exports_match_an_independent_gltf_evaluation() {
    // Runs without ../shared: the generated file exercises what the samples may not.
    let file = common::temp_dir("export-interp").join("every-interpolation.glb");
    std::fs::write(&file, every_interpolation_limb()).unwrap();
    // Key times, just before and after them, and between.
    check_against_reference(&file, 0, &[0.0, 0.3, 0.5999, 0.6, 0.61, 1.0, 1.4999, 1.5, 1.77, 2.0]);
    // A mirrored rig (every joint det < 0): normals as the inverse transpose gives them.
    let mirrored = common::temp_dir("export-interp").join("mirrored-bend.glb");
    std::fs::write(&mirrored, sinew::assets::mirrored_bend()).unwrap();
    check_against_reference(&mirrored, 0, &[0.0, 0.9, 2.0]);
}

#[test]
fn export_header_names_the_model_then_the_skinning() {
    let file = common::asset(sinew::assets::TWIST_MODEL);
    let dir = common::temp_dir("export-header");
    for skinning in ["lbs", "dqs"] {
        let want = format!("sinew export of {} (skinning {skinning}, world space)", sinew::assets::TWIST_MODEL);
        let (ply, obj) = (dir.join(format!("{skinning}.ply")), dir.join(format!("{skinning}.obj")));
        for out in [&ply, &obj] {
            let run = export(&file, out, &["--skinning", skinning, "--time", "1"]);
            assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
        }
        let ply = std::fs::read_to_string(&ply).unwrap();
        let obj = std::fs::read_to_string(&obj).unwrap();
        assert_eq!(ply.lines().nth(2), Some(format!("comment {want}").as_str()), "PLY header");
        assert_eq!(obj.lines().next(), Some(format!("# {want}").as_str()), "OBJ header");
    }
}
