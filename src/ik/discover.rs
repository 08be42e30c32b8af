//! Goals found from joint names: hands, feet and the head, in the naming conventions riggers
//! use (the project's `hand.L`; Mixamo's `mixamorig:LeftHand`; `L_Hand`, `hand_l`, `Hand.R`,
//! `LeftFoot`, `Bip01 L Foot`). A name is split into lower-case words at separators and
//! camel-case humps; the side is a word `l`/`left` or `r`/`right`, the part a word `hand`
//! (`wrist`), `foot` (`ankle`) or `head`. Names with a word that marks a finger, a toe or an
//! end marker (`index`, `thumb`, `toe`, `end`, `top`, …) are not the joint itself.

use crate::scene::Scene;

/// What a found joint is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Role {
    LeftHand,
    RightHand,
    LeftFoot,
    RightFoot,
    Head,
}

impl Role {
    pub const ALL: [Role; 5] = [Role::LeftHand, Role::RightHand, Role::LeftFoot, Role::RightFoot, Role::Head];
}

/// A name as lower-case words: split at anything that is not a letter or digit, at a
/// lower → upper change (`LeftHand`), and at letter ↔ digit changes.
pub fn words(name: &str) -> Vec<String> {
    // A namespace (`mixamorig:`) says nothing about the joint.
    let name = name.rsplit(':').next().unwrap_or(name);
    let mut out: Vec<String> = Vec::new();
    let mut cur = String::new();
    let mut prev: Option<char> = None;
    for c in name.chars() {
        let split = match prev {
            _ if !c.is_alphanumeric() => {
                if !cur.is_empty() {
                    out.push(std::mem::take(&mut cur));
                }
                prev = None;
                continue;
            }
            Some(p) => (p.is_lowercase() && c.is_uppercase()) || (p.is_alphabetic() != c.is_alphabetic()),
            None => false,
        };
        if split && !cur.is_empty() {
            out.push(std::mem::take(&mut cur));
        }
        cur.extend(c.to_lowercase());
        prev = Some(c);
    }
    if !cur.is_empty() {
        out.push(cur);
    }
    out
}

const NOT_THE_JOINT: [&str; 14] = [
    "index", "thumb", "middle", "ring", "pinky", "finger", "toe", "end", "top", "nub", "twist", "ik", "target", "pole",
];

/// The role a joint name plays, if any.
pub fn role_of(name: &str) -> Option<Role> {
    let w = words(name);
    let has = |xs: &[&str]| w.iter().any(|x| xs.contains(&x.as_str()));
    if has(&NOT_THE_JOINT) {
        return None;
    }
    let (left, right) = (has(&["l", "left"]), has(&["r", "right"]));
    if has(&["head"]) {
        return (!left && !right).then_some(Role::Head);
    }
    let part = if has(&["hand", "wrist"]) {
        0
    } else if has(&["foot", "ankle"]) {
        1
    } else {
        return None;
    };
    match (left, right, part) {
        (true, false, 0) => Some(Role::LeftHand),
        (false, true, 0) => Some(Role::RightHand),
        (true, false, _) => Some(Role::LeftFoot),
        (false, true, _) => Some(Role::RightFoot),
        _ => None,
    }
}

/// The first node (parents first) of each role that `scene` has, skin joints preferred.
pub fn discover(scene: &Scene) -> Vec<(Role, usize)> {
    let mut is_joint = vec![false; scene.nodes.len()];
    scene.skins.iter().flat_map(|s| s.joints.iter()).for_each(|&j| is_joint[j] = true);
    let ordered: Vec<usize> =
        scene.order.iter().copied().filter(|&n| is_joint[n]).chain(scene.order.iter().copied()).collect();
    Role::ALL
        .iter()
        .filter_map(|&role| {
            ordered.iter().copied().find(|&n| role_of(&scene.nodes[n].name) == Some(role)).map(|n| (role, n))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conventions_name_the_same_roles() {
        use Role::*;
        let cases = [
            ("hand.L", Some(LeftHand)),
            ("hand.R", Some(RightHand)),
            ("foot.L", Some(LeftFoot)),
            ("mixamorig:LeftHand", Some(LeftHand)),
            ("mixamorig:RightFoot", Some(RightFoot)),
            ("mixamorig:Head", Some(Head)),
            ("mixamorig:HeadTop_End", None),
            ("mixamorig:LeftHandIndex1", None),
            ("mixamorig:LeftToeBase", None),
            ("L_Hand", Some(LeftHand)),
            ("r_foot", Some(RightFoot)),
            ("hand_l", Some(LeftHand)),
            ("Foot_R", Some(RightFoot)),
            ("LeftFoot", Some(LeftFoot)),
            ("leftWrist", Some(LeftHand)),
            ("Bip01 R Hand", Some(RightHand)),
            ("Bip01 L Foot", Some(LeftFoot)),
            ("ankle.r", Some(RightFoot)),
            ("head", Some(Head)),
            ("forearm_twist.L", None),
            ("Hips", None),
            ("handle", None),
            ("Shoulder.L", None),
        ];
        for (name, role) in cases {
            assert_eq!(role_of(name), role, "{name} ({:?})", words(name));
        }
    }

    #[test]
    fn the_projects_character_has_all_five() {
        let scene = crate::scene::import_slice(&crate::assets::character::character(), "sinew.glb", None).unwrap();
        let found = discover(&scene);
        let names: Vec<(Role, &str)> = found.iter().map(|&(r, n)| (r, scene.nodes[n].name.as_str())).collect();
        assert_eq!(
            names,
            [
                (Role::LeftHand, "hand.L"),
                (Role::RightHand, "hand.R"),
                (Role::LeftFoot, "foot.L"),
                (Role::RightFoot, "foot.R"),
                (Role::Head, "head")
            ]
        );
    }
}
