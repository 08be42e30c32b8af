//! `--rotation-blend` end to end: `sinew export` of a box on a joint whose two keys are 120°
//! apart, halfway between them. The lecture's flawed matrix lerp shrinks the box (volume ×
//! det((I + Rz(120°))/2) = cos²60° = ¼, worked out here by hand), the rotation blends keep it
//! rigid, and a bad method name is a usage error that lists the good ones.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

/// Degrees between the two keys of the test clip (about +Z), at t = 0 and t = 1.
const TURN_DEG: f64 = 120.0;
/// The child joint's rest position; the box hangs around it.
const PIVOT: [f64; 3] = [0.0, 1.0, 0.0];

/// The box's corners: x, z in ±0.25, y in 1.25..1.75 (all above the pivot, fully weighted to
/// the child joint). Corner `i` has bit 0 → x, bit 1 → y, bit 2 → z.
fn corners() -> Vec<[f64; 3]> {
    (0..8)
        .map(|i| {
            let pick = |bit: usize, lo: f64, hi: f64| if i >> bit & 1 == 1 { hi } else { lo };
            [pick(0, -0.25, 0.25), pick(1, 1.25, 1.75), pick(2, -0.25, 0.25)]
        })
        .collect()
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// Twelve triangles, each wound so its normal points out of the box.
fn triangles(c: &[[f64; 3]]) -> Vec<[u16; 3]> {
    let centre = [0.0, 1.5, 0.0];
    let mut out = Vec::new();
    for axis in 0..3 {
        for side in 0..2 {
            let face: Vec<u16> = (0..8u16).filter(|&i| (i as usize >> axis) & 1 == side).collect();
            // Corners of the face in order around it: 0, 1, 3, 2 of the four (by their other bits).
            let quad = [face[0], face[1], face[3], face[2]];
            for tri in [[quad[0], quad[1], quad[2]], [quad[0], quad[2], quad[3]]] {
                let (a, b, d) = (c[tri[0] as usize], c[tri[1] as usize], c[tri[2] as usize]);
                let n = cross(sub(b, a), sub(d, a));
                out.push(if dot(n, sub(a, centre)) < 0.0 { [tri[0], tri[2], tri[1]] } else { tri });
            }
        }
    }
    out
}

/// Volume of a closed, outward-wound triangle mesh: Σ a · (b × c) / 6.
fn volume(p: &[[f64; 3]], tris: &[[u32; 3]]) -> f64 {
    tris.iter().map(|t| dot(p[t[0] as usize], cross(p[t[1] as usize], p[t[2] as usize]))).sum::<f64>() / 6.0
}

/// A .gltf + .bin: mesh node 0 skinned to joints [1, 2] (root at the origin, child at
/// [`PIVOT`]), every vertex on joint 2, and one LINEAR rotation track on joint 2 from the
/// identity to [`TURN_DEG`] about +Z over one second. Each test has its own `tag` (folder).
fn write_box_model(tag: &str) -> PathBuf {
    let c = corners();
    let tris = triangles(&c);
    let mut bin: Vec<u8> = Vec::new();
    let mut put = |bytes: &[u8]| {
        let at = bin.len();
        bin.extend_from_slice(bytes);
        while !bin.len().is_multiple_of(4) {
            bin.push(0);
        }
        (at, bytes.len())
    };
    let f32s = |v: &[f64]| v.iter().flat_map(|x| (*x as f32).to_le_bytes()).collect::<Vec<u8>>();
    let positions: Vec<f64> = c.iter().flatten().copied().collect();
    let normals: Vec<f64> = c
        .iter()
        .flat_map(|p| {
            let d = sub(*p, [0.0, 1.5, 0.0]);
            let l = dot(d, d).sqrt();
            d.map(|x| x / l)
        })
        .collect();
    let pos = put(&f32s(&positions));
    let nrm = put(&f32s(&normals));
    let joints = put(&[1u8, 0, 0, 0].repeat(8));
    let weights = put(&f32s(&[1.0, 0.0, 0.0, 0.0].repeat(8)));
    let idx = put(&tris.iter().flatten().flat_map(|i| i.to_le_bytes()).collect::<Vec<u8>>());
    // Inverse bind matrices (column-major): the identity, and T(−pivot).
    let mut ibm = vec![1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0];
    ibm.extend([1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, -PIVOT[1], 0.0, 1.0]);
    let ibm = put(&f32s(&ibm));
    let times = put(&f32s(&[0.0, 1.0]));
    let half = (TURN_DEG.to_radians() / 2.0).sin_cos();
    let rot = put(&f32s(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, half.0, half.1]));
    let views: Vec<String> = [pos, nrm, joints, weights, idx, ibm, times, rot]
        .iter()
        .map(|(at, len)| format!(r#"{{"buffer":0,"byteOffset":{at},"byteLength":{len}}}"#))
        .collect();
    let gltf = format!(
        r#"{{"asset":{{"version":"2.0"}},"scene":0,"scenes":[{{"nodes":[0,1]}}],
"nodes":[{{"name":"box","mesh":0,"skin":0}},{{"name":"root","children":[2]}},{{"name":"upper","translation":[0,{py},0]}}],
"meshes":[{{"primitives":[{{"attributes":{{"POSITION":0,"NORMAL":1,"JOINTS_0":2,"WEIGHTS_0":3}},"indices":4}}]}}],
"skins":[{{"joints":[1,2],"inverseBindMatrices":5}}],
"animations":[{{"name":"turn","samplers":[{{"input":6,"output":7,"interpolation":"LINEAR"}}],"channels":[{{"sampler":0,"target":{{"node":2,"path":"rotation"}}}}]}}],
"accessors":[
{{"bufferView":0,"componentType":5126,"count":8,"type":"VEC3","min":[-0.25,1.25,-0.25],"max":[0.25,1.75,0.25]}},
{{"bufferView":1,"componentType":5126,"count":8,"type":"VEC3"}},
{{"bufferView":2,"componentType":5121,"count":8,"type":"VEC4"}},
{{"bufferView":3,"componentType":5126,"count":8,"type":"VEC4"}},
{{"bufferView":4,"componentType":5123,"count":36,"type":"SCALAR"}},
{{"bufferView":5,"componentType":5126,"count":2,"type":"MAT4"}},
{{"bufferView":6,"componentType":5126,"count":2,"type":"SCALAR","min":[0],"max":[1]}},
{{"bufferView":7,"componentType":5126,"count":2,"type":"VEC4"}}],
"bufferViews":[{views}],
"buffers":[{{"uri":"box.bin","byteLength":{len}}}]}}"#,
        py = PIVOT[1],
        views = views.join(","),
        len = bin.len()
    );
    common::write_model(&format!("rotation-blend-{tag}"), &[("box.gltf", gltf.as_bytes()), ("box.bin", &bin)])
}

/// Positions and triangles of an ASCII PLY written by `sinew export`.
fn read_ply(path: &Path) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let text = std::fs::read_to_string(path).unwrap();
    let count = |key: &str| -> usize {
        text.lines().find_map(|l| l.strip_prefix(key)).unwrap_or_else(|| panic!("no {key}")).trim().parse().unwrap()
    };
    let (nv, nf) = (count("element vertex "), count("element face "));
    let mut body = text.lines().skip_while(|l| *l != "end_header").skip(1);
    let nums = |l: &str| l.split_whitespace().map(|x| x.parse::<f64>().unwrap()).collect::<Vec<_>>();
    let verts = body.by_ref().take(nv).map(nums).map(|v| [v[0], v[1], v[2]]).collect();
    let faces = body.take(nf).map(nums).map(|v| [v[1] as u32, v[2] as u32, v[3] as u32]).collect();
    (verts, faces)
}

fn export(model: &Path, out: &Path, extra: &[&str]) -> std::process::Output {
    Command::new(common::sinew_bin())
        .args(["export", model.to_str().unwrap(), "--out", out.to_str().unwrap()])
        .args(extra)
        .output()
        .unwrap()
}

/// The exported box at `time` under `blend`.
fn posed(model: &Path, blend: &str, time: &str) -> (Vec<[f64; 3]>, Vec<[u32; 3]>) {
    let out = model.with_file_name(format!("posed-{blend}-{time}.ply"));
    let run = export(model, &out, &["--time", time, "--rotation-blend", blend]);
    assert!(run.status.success(), "{blend}: {}", String::from_utf8_lossy(&run.stderr));
    read_ply(&out)
}

/// `pivot + L · (p − pivot)` for a 2×2 `l` acting on x, y (z unchanged).
fn about_pivot(p: [f64; 3], l: [[f64; 2]; 2]) -> [f64; 3] {
    let d = sub(p, PIVOT);
    [PIVOT[0] + l[0][0] * d[0] + l[0][1] * d[1], PIVOT[1] + l[1][0] * d[0] + l[1][1] * d[1], p[2]]
}

fn max_error(a: &[[f64; 3]], b: &[[f64; 3]]) -> f64 {
    a.iter().zip(b).map(|(p, q)| sub(*p, *q).iter().fold(0.0f64, |m, v| m.max(v.abs()))).fold(0.0, f64::max)
}

#[test]
fn matrix_lerp_shrinks_the_exported_mesh_and_the_rotation_blends_do_not() {
    let model = write_box_model("shrink");
    let c = corners();
    let (rest, faces) = posed(&model, "slerp", "0");
    assert!(max_error(&rest, &c) < 1e-6, "t = 0 is the rest box");
    let rest_volume = volume(&rest, &faces);
    assert!((rest_volume - 0.125).abs() < 1e-6, "box of 0.5³: {rest_volume}");

    // Halfway: slerp turns the box rigidly by 60° about +Z around the pivot.
    let (s, co) = (TURN_DEG.to_radians() / 2.0).sin_cos();
    let (slerp, _) = posed(&model, "slerp", "0.5");
    let want: Vec<[f64; 3]> = c.iter().map(|p| about_pivot(*p, [[co, -s], [s, co]])).collect();
    assert!(max_error(&slerp, &want) < 1e-5, "slerp at ½ is Rz(60°) about the pivot");

    // Matrix lerp: ½·(I + Rz(120°)) on x, y; z unchanged. Its determinant, the volume ratio,
    // is ((1 + cos θ)/2)² + (sin θ / 2)² = cos²(θ/2) = ¼.
    let (s2, c2) = TURN_DEG.to_radians().sin_cos();
    let half = [[(1.0 + c2) / 2.0, -s2 / 2.0], [s2 / 2.0, (1.0 + c2) / 2.0]];
    let det = half[0][0] * half[1][1] - half[0][1] * half[1][0];
    let (matrix, _) = posed(&model, "matrix", "0.5");
    let want: Vec<[f64; 3]> = c.iter().map(|p| about_pivot(*p, half)).collect();
    assert!(max_error(&matrix, &want) < 1e-5, "matrix lerp at ½ is ½(I + Rz(120°)) about the pivot");
    let ratio = volume(&matrix, &faces) / rest_volume;
    assert!((ratio - det).abs() < 1e-5 && (det - 0.25).abs() < 1e-12, "matrix lerp volume ×{ratio}, expected ×{det}");
    // Its "bone" from the pivot to the box's far corner shrinks too.
    let far = |p: &[[f64; 3]]| dot(sub(p[7], PIVOT), sub(p[7], PIVOT)).sqrt();
    assert!(far(&matrix) < 0.8 * far(&rest), "{} vs {}", far(&matrix), far(&rest));

    // The rotation blends keep the volume; raw lerp shrinks it as well (|q| < 1).
    for blend in ["slerp", "nlerp", "squad", "euler-xyz", "euler-zyx", "euler-yxz"] {
        let (p, _) = posed(&model, blend, "0.5");
        let r = volume(&p, &faces) / rest_volume;
        assert!((r - 1.0).abs() < 1e-5, "{blend}: volume ×{r}");
        assert!(max_error(&p, &rest) > 0.1, "{blend}: the box moved");
    }
    let (lerp, _) = posed(&model, "lerp", "0.5");
    assert!(volume(&lerp, &faces) / rest_volume < 0.95, "raw lerp shrinks too");
}

#[test]
fn matrix_lerp_layers_blend_their_matrices_with_the_rest_pose() {
    // `--blend turn:0.5` without `--clip`: the clip at weight ½, the rest pose (the identity)
    // the other ½. With matrix lerp the box's linear part is ½·½(I + Rz(120°)) + ½·I on x, y.
    let model = write_box_model("layers");
    let (s2, c2) = TURN_DEG.to_radians().sin_cos();
    let l = [[0.75 + c2 / 4.0, -s2 / 4.0], [s2 / 4.0, 0.75 + c2 / 4.0]];
    let out = model.with_file_name("layered.ply");
    let run = export(&model, &out, &["--blend", "turn:0.5", "--time", "0.5", "--rotation-blend", "matrix"]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let (p, faces) = read_ply(&out);
    let want: Vec<[f64; 3]> = corners().iter().map(|c| about_pivot(*c, l)).collect();
    assert!(max_error(&p, &want) < 1e-5, "layered matrix lerp");
    let det = l[0][0] * l[1][1] - l[0][1] * l[1][0];
    let ratio = volume(&p, &faces) / 0.125;
    assert!((ratio - det).abs() < 1e-5 && det < 0.5, "volume ×{ratio}, expected ×{det}");
    // The same layers under slerp stay rigid (the blend of rotations is a rotation).
    let run = export(&model, &out, &["--blend", "turn:0.5", "--time", "0.5", "--rotation-blend", "slerp"]);
    assert!(run.status.success());
    let (p, faces) = read_ply(&out);
    assert!((volume(&p, &faces) / 0.125 - 1.0).abs() < 1e-5);
}

#[test]
fn an_unknown_rotation_blend_is_a_usage_error_naming_the_choices() {
    let model = write_box_model("usage");
    let out = model.with_file_name("never.ply");
    let run = export(&model, &out, &["--rotation-blend", "euler"]);
    assert_eq!(run.status.code(), Some(2));
    let err = String::from_utf8_lossy(&run.stderr);
    assert!(err.contains("--rotation-blend") && err.contains("euler-xyz") && err.contains("matrix"), "{err}");
    assert!(!out.exists());
}
