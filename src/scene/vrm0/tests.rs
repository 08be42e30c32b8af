use glam::Vec3;
use serde_json::json;

use super::*;

/// root 0 → a 1 → b 2 → { c 3 (a leaf), d 4 → e 5 (a leaf) }, and a mesh node 6 (mesh 0),
/// all in `order`.
fn scene() -> Scene {
    let t =
        [Vec3::ZERO, Vec3::Y, Vec3::new(0.0, 0.5, 0.0), Vec3::new(0.0, 0.0, 0.3), Vec3::X, Vec3::new(0.2, 0.0, 0.0)];
    let parents = [None, Some(0), Some(1), Some(2), Some(2), Some(4)];
    let mut nodes: Vec<Node> = (0..6)
        .map(|i| Node {
            name: format!("n{i}"),
            parent: parents[i],
            children: Vec::new(),
            rest: Transform { translation: t[i], ..Transform::IDENTITY },
            rest_matrix: None,
            mesh: None,
            skin: None,
        })
        .collect();
    nodes.push(Node { name: "face".into(), mesh: Some(0), ..nodes[0].clone() });
    for i in 1..6 {
        let p = nodes[i].parent.unwrap();
        nodes[p].children.push(i);
    }
    Scene { nodes, roots: vec![0, 6], order: (0..7).collect(), ..Default::default() }
}

fn file(vrm: Value) -> Value {
    json!({ "extensionsUsed": ["VRM"], "extensions": { "VRM": vrm } })
}

#[test]
fn bone_groups_become_chains_along_first_children_with_leaf_tails() {
    let root = file(json!({ "secondaryAnimation": {
        "colliderGroups": [{ "node": 1, "colliders": [{ "offset": { "x": 0.1, "y": 0.2, "z": 0.3 }, "radius": 0.05 }, {}] }],
        "boneGroups": [{ "stiffiness": 2.0, "gravityPower": 0.5, "gravityDir": { "x": 1, "y": 0, "z": 0 },
                         "dragForce": 0.7, "hitRadius": 0.03, "center": -1, "bones": [1], "colliderGroups": [0] },
                       { "bones": [] }]
    } }));
    let mut s = scene();
    apply(&root, &mut s);
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    // Two tails added: after c (3) and e (5), 0.07 m along each leaf's own translation.
    assert_eq!(s.nodes.len(), 9);
    assert_eq!((s.nodes[7].parent, s.nodes[8].parent), (Some(3), Some(5)));
    assert!(s.nodes[7].rest.translation.abs_diff_eq(Vec3::new(0.0, 0.0, 0.07), 1e-7));
    assert!(s.nodes[8].rest.translation.abs_diff_eq(Vec3::new(0.07, 0.0, 0.0), 1e-7));
    assert!(s.nodes[3].children.contains(&7) && s.order.ends_with(&[7, 8]));
    let chains: Vec<Vec<usize>> = s.springs.springs.iter().map(|c| c.joints.iter().map(|j| j.node).collect()).collect();
    assert_eq!(chains, vec![vec![1, 2, 3, 7], vec![4, 5, 8]]);
    let j = &s.springs.springs[1].joints[0];
    assert_eq!((j.stiffness, j.gravity_power, j.drag_force, j.hit_radius), (2.0, 0.5, 0.7, 0.03));
    assert_eq!(j.gravity_dir, Vec3::X);
    assert!(s.springs.springs.iter().all(|c| c.center.is_none() && c.collider_groups == [0]));
    // The offset's z flips; a collider with nothing given is a point at the node.
    assert_eq!(
        s.springs.colliders[0],
        Collider { node: 1, shape: ColliderShape::Sphere { offset: Vec3::new(0.1, 0.2, -0.3), radius: 0.05 } }
    );
    assert_eq!(s.springs.colliders[1].shape, ColliderShape::Sphere { offset: Vec3::ZERO, radius: 0.0 });
    assert_eq!(s.springs.collider_groups[0].colliders, vec![0, 1]);
}

#[test]
fn missing_settings_take_three_vrms_defaults_and_a_center_is_kept() {
    let root = file(json!({ "secondaryAnimation": { "boneGroups": [{ "bones": [4], "center": 0 }] } }));
    let mut s = scene();
    apply(&root, &mut s);
    let j = &s.springs.springs[0].joints[0];
    assert_eq!((j.stiffness, j.gravity_power, j.drag_force, j.hit_radius), (1.0, 0.0, 0.4, 0.0));
    assert_eq!(j.gravity_dir, Vec3::NEG_Y);
    assert_eq!(s.springs.springs[0].center, Some(0));
}

#[test]
fn vrm_1_springs_win_and_overlapping_roots_are_used_once() {
    let sa = json!({ "secondaryAnimation": { "boneGroups": [{ "bones": [1] }, { "bones": [4] }] } });
    let mut both = file(sa.clone());
    both["extensionsUsed"] = json!(["VRM", "VRMC_springBone"]);
    let mut s = scene();
    apply(&both, &mut s);
    assert!(s.springs.is_empty() && s.nodes.len() == 7);
    let mut s = scene();
    apply(&file(sa), &mut s);
    assert_eq!(s.springs.springs.len(), 2, "{:?}", s.springs.springs);
    assert!(s.warnings.len() == 1 && s.warnings[0].contains("/boneGroups/1/bones/0: node 4"), "{:?}", s.warnings);
}

#[test]
fn broken_parts_are_warnings_naming_the_pointer() {
    let cases = [
        (
            json!({ "secondaryAnimation": { "boneGroups": [{ "bones": [9] }] } }),
            "/secondaryAnimation/boneGroups/0/bones/0",
        ),
        (
            json!({ "secondaryAnimation": { "boneGroups": [{ "bones": [1], "colliderGroups": [2] }] } }),
            "/boneGroups/0/colliderGroups/0: collider group 2",
        ),
        (json!({ "secondaryAnimation": { "colliderGroups": [{ "node": "x" }] } }), "/colliderGroups/0/node"),
        (
            json!({ "secondaryAnimation": { "colliderGroups": [{ "node": 0, "colliders": [{ "offset": [0, 0, 0] }] }] } }),
            "/colliderGroups/0/colliders/0/offset",
        ),
        (json!({ "secondaryAnimation": { "boneGroups": [{ "bones": [1], "stiffiness": "x" }] } }), "/stiffiness"),
    ];
    for (ext, pointer) in cases {
        let mut s = scene();
        apply(&file(ext.clone()), &mut s);
        assert!(s.springs.is_empty() && s.nodes.len() == 7, "{ext}");
        assert!(s.warnings.iter().any(|w| w.contains(pointer) && w.contains("ignored")), "{ext}: {:?}", s.warnings);
    }
    // Out-of-range values are kept for the job to refuse (tests/springs.rs), with a warning naming the key.
    let mut s = scene();
    apply(&file(json!({ "secondaryAnimation": { "boneGroups": [{ "bones": [4], "dragForce": 1.5 }] } })), &mut s);
    assert!(
        s.warnings[0].starts_with("/extensions/VRM/secondaryAnimation/boneGroups/0/dragForce: 1.5"),
        "{:?}",
        s.warnings
    );
}

#[test]
fn blend_shape_groups_become_expressions_and_humanoid_a_bone_map() {
    let root = file(json!({
        "meta": { "title": "old" },
        "humanoid": { "humanBones": [{ "bone": "hips", "node": 1 }, { "bone": "head", "node": 2 }] },
        "blendShapeMaster": { "blendShapeGroups": [
            { "name": "Joy", "presetName": "joy", "binds": [{ "mesh": 0, "index": 1, "weight": 50 }] },
            { "name": "A", "presetName": "a", "binds": [{ "mesh": 0, "index": 0 }] },
            { "name": "Wink", "presetName": "unknown", "isBinary": true, "binds": [{ "mesh": 3, "index": 0, "weight": 100 }] },
            { "name": "Again", "presetName": "joy" },
            { "presetName": "unknown" }
        ] }
    }));
    let mut s = scene();
    apply(&root, &mut s);
    assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    let v = s.vrm.unwrap();
    assert_eq!((v.name.as_str(), v.bone("hips"), v.bone("head")), ("old", Some(1), Some(2)));
    type Row<'a> = (&'a str, bool, bool, Vec<(usize, usize, f32)>);
    let e: Vec<Row> =
        v.expressions.iter().map(|e| (e.name.as_str(), e.preset, e.is_binary, e.morph_binds.clone())).collect();
    // Node 6 carries mesh 0; mesh 3 is on no node; a second `joy` and a nameless group drop.
    assert_eq!(
        e,
        vec![
            ("happy", true, false, vec![(6, 1, 0.5)]),
            ("aa", true, false, vec![(6, 0, 1.0)]),
            ("Wink", false, true, vec![])
        ]
    );
    let mut s = scene();
    apply(&file(json!({ "humanoid": { "humanBones": [{ "bone": "head", "node": 70 }] } })), &mut s);
    assert!(
        s.vrm.is_none() && s.warnings[0].contains("/extensions/VRM/humanoid/humanBones/0/node"),
        "{:?}",
        s.warnings
    );
}
