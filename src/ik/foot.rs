//! Feet on the ground: a walk's planted feet locked where they landed, on a plane, a slope
//! or the metaballs, after ozz-animation's foot-IK sample.
//!
//! [`plan`] reads the clip once from its start at a fixed step (so the pose at any time is
//! the same whatever ran before: headless and reproducible): the feet's contact phases
//! ([`super::contact`]) and, for each, where the foot landed (its ankle and its world
//! rotation at the phase's first sample). [`apply`] then corrects one frame:
//!
//! 1. Each foot's target: the clip's ankle moved up or down by the ground's height under it
//!    (the clip was made on the flat rest ground), blended toward the lock with a smoothstep
//!    weight that rises over `blend` seconds *before* the contact and falls over `blend`
//!    seconds after it (so inside a contact the foot does not move at all), then lifted so
//!    neither the ankle nor the toe is below the ground (each keeps its rest-pose height
//!    above the rest ground, the sole's thickness under it, or the clip's lowest where that is
//!    lower: a rest pose that is not a stance). The foot's world rotation
//!    blends the same way toward the landed one.
//! 2. The pelvis (the legs' lowest common ancestor) lowers by the most any target lies below
//!    the clip's foot, and further where a target is out of reach, so both feet reach.
//! 3. Two-bone IK on each leg (hip–knee–ankle), the knee's bend axis and pole from the
//!    clip's own knee, so the knee keeps bending the way the clip bends it.
//! 4. The foot joint takes the blended world rotation.
//!
//! Every step is a continuous function of time (targets, weights and the pelvis drop), so
//! the knee angle has no jumps from frame to frame. [`report`] measures sliding and ground
//! penetration over the clip before and after.

use glam::{Mat4, Quat, Vec3};

use super::IkError;
use super::contact::{self, ContactSettings, Phase};
use super::discover::{self, Role};
use super::ground::Ground;
use super::layer::{self, Limb};
use crate::anim::pose;
use crate::scene::{Scene, Transform};

/// One leg: its hip–knee–ankle limb, the toe below the ankle, and how high the ankle and the
/// toe sit above the ground in the rest pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Leg {
    pub limb: Limb,
    pub toe: Option<usize>,
    pub ankle_clearance: f32,
    pub toe_clearance: f32,
    /// The toe's position in the ankle joint's frame (rest pose).
    pub toe_offset: Vec3,
    /// Hip–knee plus knee–ankle, rest pose (world units).
    pub length: f32,
}

/// The legs and pelvis of a character, and the ground its clips were made on.
#[derive(Clone, Debug, PartialEq)]
pub struct FootRig {
    pub pelvis: usize,
    pub legs: Vec<Leg>,
    /// World height of the rest ground (the grid's plane: the rest-pose mesh's lowest point).
    pub rest_ground: f32,
}

/// The world height of the rest-pose mesh's lowest point (where the grid lies under a model
/// framed at rest), or of the lowest node for a scene without vertices.
pub fn rest_ground(scene: &Scene) -> f32 {
    let mut globals = Vec::new();
    pose::global_matrices(scene, &pose::rest_pose(scene), &mut globals);
    let posed = crate::skin::posed_world(scene, &globals);
    let lowest = posed.iter().flat_map(|p| p.positions.iter()).map(|p| p.y).fold(f32::INFINITY, f32::min);
    if lowest.is_finite() { lowest } else { globals.iter().map(|g| g.w_axis.y).fold(0.0, f32::min) }
}

/// The node that carries a foot's contact track, if the file has one: a node named
/// `contact.FOOT`, `FOOT.contact` or `FOOT_contact` (FOOT: the foot joint's name) whose local
/// translation's y the clip animates, at least 0.5 while the foot is planted (an empty's
/// channel, which every glTF exporter writes).
pub fn contact_track(scene: &Scene, foot: usize) -> Option<usize> {
    let f = &scene.nodes[foot].name;
    let names = [format!("contact.{f}"), format!("{f}.contact"), format!("{f}_contact")];
    scene.nodes.iter().position(|n| names.contains(&n.name))
}

/// Nodes from `n` up to the root, `n` first.
fn ancestors(scene: &Scene, n: usize) -> Vec<usize> {
    let mut out = vec![n];
    let mut x = scene.nodes[n].parent;
    while let Some(p) = x {
        out.push(p);
        x = scene.nodes[p].parent;
    }
    out
}

/// The foot's toe: a child with a bone length, one named like a toe or ball first.
fn find_toe(scene: &Scene, foot: usize) -> Option<usize> {
    let children: Vec<usize> = (0..scene.nodes.len())
        .filter(|&c| scene.nodes[c].parent == Some(foot) && scene.nodes[c].rest.translation.length() > 1e-6)
        .collect();
    let named = |c: &usize| {
        let n = scene.nodes[*c].name.to_ascii_lowercase();
        n.contains("toe") || n.contains("ball")
    };
    children.iter().copied().find(named).or(children.first().copied())
}

impl FootRig {
    /// The left and right feet found by name ([`discover`]), their limbs, the toes under them
    /// and the pelvis above both; `rest_ground` is the world height of the ground in the rest
    /// pose.
    pub fn find(scene: &Scene, rest_ground: f32) -> Result<Self, IkError> {
        let found = discover::discover(scene);
        let foot = |role: Role| found.iter().find(|(r, _)| *r == role).map(|&(_, n)| n);
        let (Some(left), Some(right)) = (foot(Role::LeftFoot), foot(Role::RightFoot)) else {
            return Err(IkError::Mismatch(format!(
                "{} has no left and right foot joints (the foot lock finds them by name: foot.L/foot.R, \
                 LeftFoot/RightFoot, mixamorig:LeftFoot, Bip01 L Foot, …)",
                scene.name
            )));
        };
        let mut rest_globals = Vec::new();
        pose::global_matrices(scene, &pose::rest_pose(scene), &mut rest_globals);
        let at = |n: usize| rest_globals[n].w_axis.truncate();
        let mut legs = Vec::new();
        for end in [left, right] {
            let limb = layer::find_limb(scene, end)?;
            let toe = find_toe(scene, end);
            let toe_world = toe.map_or(at(end), at);
            legs.push(Leg {
                limb,
                toe,
                ankle_clearance: (at(end).y - rest_ground).max(0.0),
                toe_clearance: (toe_world.y - rest_ground).max(0.0),
                toe_offset: rest_globals[end].inverse().transform_point3(toe_world),
                length: (at(limb.mid) - at(limb.start)).length() + (at(end) - at(limb.mid)).length(),
            });
        }
        let above_left = ancestors(scene, legs[0].limb.start);
        let pelvis = ancestors(scene, legs[1].limb.start)
            .into_iter()
            .find(|n| above_left.contains(n))
            .ok_or_else(|| IkError::NotAChain("the two legs have no joint above both (no pelvis to lower)".into()))?;
        Ok(Self { pelvis, legs, rest_ground })
    }
}

/// A contact with its lock: where the ankle stays and how the foot is turned, and how long
/// the lock blends in before `phase.start` and out after `phase.end`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LockPhase {
    pub phase: Phase,
    pub blend_in: f32,
    pub blend_out: f32,
    pub ankle: Vec3,
    pub rotation: Quat,
}

impl LockPhase {
    /// The lock's weight at clip time `t`: smoothstep up to 1 over the blend-in, 1 during the
    /// contact, down to 0 over the blend-out.
    pub fn weight(&self, t: f32) -> f32 {
        let smooth = |x: f32| {
            let x = x.clamp(0.0, 1.0);
            x * x * (3.0 - 2.0 * x)
        };
        let (s, e) = (self.phase.start, self.phase.end);
        if t >= s && t <= e {
            1.0
        } else if t < s {
            if self.blend_in > 0.0 { smooth(1.0 - (s - t) / self.blend_in) } else { 0.0 }
        } else if self.blend_out > 0.0 {
            smooth(1.0 - (t - e) / self.blend_out)
        } else {
            0.0
        }
    }
}

/// Everything [`apply`] needs: the rig, the ground, and each leg's locks over the clip.
#[derive(Clone, Debug, PartialEq)]
pub struct FootPlan {
    pub rig: FootRig,
    pub ground: Ground,
    pub settings: ContactSettings,
    /// The clip's length, seconds.
    pub duration: f32,
    /// Per leg (the rig's order: left, right), its locks in time order.
    pub locks: Vec<Vec<LockPhase>>,
    /// Per leg, the node of the file's contact track the phases came from (None: found from
    /// the foot's speed).
    pub tracks: Vec<Option<usize>>,
}

/// A pose source: fills the clip's locals and globals at a clip time (the pose before the
/// foot lock).
pub type PoseFn<'a> = dyn FnMut(f32, &mut Vec<Transform>, &mut Vec<Mat4>) + 'a;

/// Sample times from 0 to `duration` every `step`, the last one `duration` itself.
pub fn sample_times(duration: f32, step: f32) -> Vec<f32> {
    let n = (duration / step).floor() as usize;
    let mut t: Vec<f32> = (0..=n).map(|i| i as f32 * step).filter(|&t| t < duration - 1e-6).collect();
    t.push(duration.max(0.0));
    t
}

/// The foot's world rotation and scale in `global`.
fn rotation_scale(global: &Mat4) -> (Quat, Vec3) {
    let (scale, rotation, _) = global.to_scale_rotation_translation();
    (rotation.normalize(), scale)
}

/// `ankle` moved up until neither the ankle nor the toe (placed by the foot's `rotation`)
/// is below the ground: each keeps its rest clearance.
fn lift(leg: &Leg, ground: &Ground, ankle: Vec3, rotation: Quat, scale: Vec3) -> Vec3 {
    let toe = ankle + rotation * (scale * leg.toe_offset);
    let need_ankle = ground.under(ankle) + leg.ankle_clearance - ankle.y;
    let need_toe = ground.under(toe) + leg.toe_clearance - toe.y;
    ankle + Vec3::Y * need_ankle.max(need_toe).max(0.0)
}

/// The clip's ankle on `ground`: moved by the ground's height under it above the rest ground.
fn on_ground(rig: &FootRig, ground: &Ground, ankle: Vec3) -> Vec3 {
    ankle + Vec3::Y * (ground.under(ankle) - rig.rest_ground)
}

/// Reads the clip from its start (every `settings.step` seconds up to `duration`) and plans
/// each leg's locks: contacts from the file's contact track where it has one
/// ([`contact_track`]), else from the foot's speed. The pose source gives the clip's pose at a
/// time.
pub fn plan(
    scene: &Scene,
    rig: FootRig,
    ground: Ground,
    settings: ContactSettings,
    duration: f32,
    pose: &mut PoseFn,
) -> Result<FootPlan, IkError> {
    settings.validate().map_err(IkError::Mismatch)?;
    if !(duration.is_finite() && duration >= 0.0) {
        return Err(IkError::NotFinite { what: "the clip's duration".into(), value: duration.to_string() });
    }
    let times = sample_times(duration, settings.step);
    let (mut locals, mut globals) = (Vec::new(), Vec::new());
    let legs = rig.legs.len();
    let (mut ankles, mut toes, mut frames) = (vec![Vec::new(); legs], vec![Vec::new(); legs], vec![Vec::new(); legs]);
    let tracks: Vec<Option<usize>> = rig.legs.iter().map(|l| contact_track(scene, l.limb.end)).collect();
    let mut flags = vec![Vec::new(); legs];
    for &t in &times {
        pose(t, &mut locals, &mut globals);
        for (l, track) in tracks.iter().enumerate() {
            if let Some(n) = *track {
                flags[l].push(locals.get(n).map_or(0.0, |x| x.translation.y));
            }
        }
        for (l, leg) in rig.legs.iter().enumerate() {
            let g = globals[leg.limb.end];
            ankles[l].push(g.w_axis.truncate());
            toes[l].push(leg.toe.map_or(g.w_axis.truncate(), |n| globals[n].w_axis.truncate()));
            frames[l].push(rotation_scale(&g));
        }
    }
    // The clip was made on the flat rest ground: where it takes a foot point lower than the
    // rest pose has it (a rest pose that is not the stance), its lowest is the sole.
    let mut rig = rig;
    for (l, leg) in rig.legs.iter_mut().enumerate() {
        let lowest = |path: &[Vec3]| path.iter().map(|p| p.y - rig.rest_ground).fold(f32::INFINITY, f32::min);
        leg.ankle_clearance = leg.ankle_clearance.min(lowest(&ankles[l])).max(0.0);
        leg.toe_clearance = leg.toe_clearance.min(lowest(&toes[l])).max(0.0);
    }
    let mut locks = Vec::new();
    for (l, leg) in rig.legs.iter().enumerate() {
        let phases = match tracks[l] {
            Some(_) => contact::from_track(&times, &flags[l], settings.min_phase),
            None => contact::detect(&times, &ankles[l], &toes[l], leg.length, &settings),
        };
        let mut out: Vec<LockPhase> = Vec::new();
        for (k, p) in phases.iter().enumerate() {
            let i = times.iter().position(|&t| t >= p.start).unwrap_or(0);
            let (rotation, scale) = frames[l][i];
            let ankle = lift(leg, &ground, on_ground(&rig, &ground, ankles[l][i]), rotation, scale);
            // Blends shortened so neighbours never overlap and the clip's ends are kept.
            let before = if k == 0 { p.start } else { 0.5 * (p.start - phases[k - 1].end) };
            let after = phases.get(k + 1).map_or(duration - p.end, |n| 0.5 * (n.start - p.end));
            let (blend_in, blend_out) = (settings.blend.min(before), settings.blend.min(after));
            out.push(LockPhase { phase: *p, blend_in, blend_out, ankle, rotation });
        }
        locks.push(out);
    }
    Ok(FootPlan { rig, ground, settings, duration, locks, tracks })
}

/// What [`apply`] did to one frame.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct FootFrame {
    /// How far the pelvis went down (world units).
    pub pelvis_drop: f32,
    /// Per leg: the lock's weight and the ankle's target.
    pub weights: Vec<f32>,
    pub targets: Vec<Vec3>,
}

/// The largest share of a leg's length the solve is asked to reach: the knee stays bent at
/// least 23°. Near straight the knee angle changes fastest for a given change of the
/// hip–ankle distance (as 1/sin(bend/2)): at 0.995 (an 11° bend) a foot riding over a bump
/// turned the knee at 960°/s, at 0.98 at 580°/s.
pub const REACH: f32 = 0.98;

/// How far the pelvis must go down so every target is within [`REACH`] of its hip.
fn pelvis_drop(plan: &FootPlan, globals: &[Mat4], targets: &[Vec3]) -> f32 {
    let mut drop = 0.0f32;
    for (leg, t) in plan.rig.legs.iter().zip(targets) {
        drop = drop.max(globals[leg.limb.end].w_axis.y - t.y);
    }
    let mut extra = 0.0f32;
    for (leg, t) in plan.rig.legs.iter().zip(targets) {
        let hip = globals[leg.limb.start].w_axis.truncate() - Vec3::Y * drop;
        let r = REACH * leg.length;
        let flat = (hip.x - t.x).powi(2) + (hip.z - t.z).powi(2);
        if flat < r * r {
            extra = extra.max(hip.y - t.y - (r * r - flat).sqrt());
        }
    }
    drop + extra.max(0.0)
}

/// The foot lock on the pose of clip time `t` (`locals` and its `globals`, as the pose source
/// made them); `globals` are recomputed.
pub fn apply(
    scene: &Scene,
    plan: &FootPlan,
    t: f32,
    locals: &mut [Transform],
    globals: &mut Vec<Mat4>,
) -> Result<FootFrame, IkError> {
    let rig = &plan.rig;
    let mut frame = FootFrame::default();
    let mut rotations = Vec::new();
    for (l, leg) in rig.legs.iter().enumerate() {
        let g = globals[leg.limb.end];
        let (rotation, scale) = rotation_scale(&g);
        let mut target = on_ground(rig, &plan.ground, g.w_axis.truncate());
        let mut turn = rotation;
        let (mut w, lock) = plan.locks[l]
            .iter()
            .map(|p| (p.weight(t), Some(p)))
            .fold((0.0, None), |a, b| if b.0 > a.0 { b } else { a });
        if let Some(p) = lock {
            target = target.lerp(p.ankle, w);
            turn = rotation.slerp(p.rotation, w).normalize();
        } else {
            w = 0.0;
        }
        frame.targets.push(lift(leg, &plan.ground, target, turn, scale));
        frame.weights.push(w);
        rotations.push(turn);
    }
    let drop = pelvis_drop(plan, globals, &frame.targets);
    frame.pelvis_drop = drop;
    if drop > 0.0 {
        let down = match scene.nodes[rig.pelvis].parent {
            Some(p) => globals[p].inverse().transform_vector3(-Vec3::Y * drop),
            None => -Vec3::Y * drop,
        };
        locals[rig.pelvis].translation += down;
        pose::global_matrices(scene, locals, globals);
    }
    for (leg, &target) in rig.legs.iter().zip(&frame.targets) {
        let out = layer::two_bone_job(leg.limb, globals, target, 1.0).run()?;
        let limb = leg.limb;
        locals[limb.start].rotation = (locals[limb.start].rotation * out.start_correction).normalize();
        locals[limb.mid].rotation = (locals[limb.mid].rotation * out.mid_correction).normalize();
    }
    pose::global_matrices(scene, locals, globals);
    for (leg, turn) in rig.legs.iter().zip(&rotations) {
        let ankle = leg.limb.end;
        let parent = scene.nodes[ankle].parent.map_or(Quat::IDENTITY, |p| rotation_scale(&globals[p]).0);
        locals[ankle].rotation = (parent.inverse() * *turn).normalize();
    }
    pose::global_matrices(scene, locals, globals);
    Ok(frame)
}

/// Sliding and penetration over a clip, in millimetres of the scene's metres.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct FootMetrics {
    /// The farthest an ankle or toe moves from where it was at its contact's start, in the
    /// worst contact phase and on average over them.
    pub slide_max_mm: f64,
    pub slide_mean_mm: f64,
    /// The deepest an ankle or toe goes below the ground (its rest clearance under it).
    pub penetration_max_mm: f64,
    /// The share of frames (0…1) where some foot point is more than 0.1 mm below it.
    pub penetration_share: f64,
}

/// Before (the clip on the ground as it is) and after the lock.
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize)]
pub struct FootReport {
    pub ground: String,
    /// Where the contacts came from: `foot speed`, `contact track` or both (per leg).
    pub contacts_from: String,
    /// Contact phases, all legs.
    pub contact_phases: usize,
    pub frames: usize,
    pub step_s: f32,
    pub before: FootMetrics,
    pub after: FootMetrics,
    pub pelvis_drop_max_mm: f64,
}

impl FootReport {
    /// The report as `sinew:` lines for stderr.
    pub fn lines(&self) -> Vec<String> {
        let m = |name: &str, m: &FootMetrics| {
            format!(
                "sinew: foot lock {name}: slide {:.3} mm max, {:.3} mm mean per contact phase; \
                 penetration {:.3} mm max, {:.1}% of frames",
                m.slide_max_mm,
                m.slide_mean_mm,
                m.penetration_max_mm,
                100.0 * m.penetration_share
            )
        };
        vec![
            format!(
                "sinew: foot lock on {}: {} contact phases (from {}), {} frames every {:.2} ms",
                self.ground,
                self.contact_phases,
                self.contacts_from,
                self.frames,
                1e3 * self.step_s
            ),
            m("before", &self.before),
            m("after", &self.after),
            format!("sinew: foot lock pelvis lowered up to {:.3} mm", self.pelvis_drop_max_mm),
        ]
    }
}

/// Foot points (ankle, toe) per leg in `globals`, with their rest clearances.
fn foot_points(rig: &FootRig, globals: &[Mat4]) -> Vec<(Vec3, Vec3)> {
    rig.legs
        .iter()
        .map(|l| {
            let a = globals[l.limb.end].w_axis.truncate();
            (a, l.toe.map_or(a, |n| globals[n].w_axis.truncate()))
        })
        .collect()
}

/// Sliding and penetration of per-frame foot points (frame → leg → (ankle, toe)).
fn metrics(plan: &FootPlan, times: &[f32], points: &[Vec<(Vec3, Vec3)>]) -> FootMetrics {
    let mut slides = Vec::new();
    for (l, locks) in plan.locks.iter().enumerate() {
        for p in locks {
            let inside: Vec<usize> = (0..times.len())
                .filter(|&i| times[i] >= p.phase.start - 1e-6 && times[i] <= p.phase.end + 1e-6)
                .collect();
            let Some(&first) = inside.first() else { continue };
            let (a0, t0) = points[first][l];
            let slide = inside.iter().map(|&i| (points[i][l].0 - a0).length().max((points[i][l].1 - t0).length()));
            slides.push(slide.fold(0.0f32, f32::max) as f64 * 1e3);
        }
    }
    let (mut deepest, mut below) = (0.0f64, 0usize);
    for frame in points {
        let mut d = 0.0f32;
        for (leg, (a, t)) in plan.rig.legs.iter().zip(frame) {
            d = d.max(plan.ground.under(*a) + leg.ankle_clearance - a.y);
            d = d.max(plan.ground.under(*t) + leg.toe_clearance - t.y);
        }
        deepest = deepest.max(d as f64 * 1e3);
        below += (d > 1e-4) as usize;
    }
    FootMetrics {
        slide_max_mm: slides.iter().copied().fold(0.0, f64::max),
        slide_mean_mm: if slides.is_empty() { 0.0 } else { slides.iter().sum::<f64>() / slides.len() as f64 },
        penetration_max_mm: deepest,
        penetration_share: if points.is_empty() { 0.0 } else { below as f64 / points.len() as f64 },
    }
}

/// Plays the clip from its start at the plan's step, with and without the lock, and
/// measures both.
pub fn report(scene: &Scene, plan: &FootPlan, pose: &mut PoseFn) -> Result<FootReport, IkError> {
    let times = sample_times(plan.duration, plan.settings.step);
    let (mut locals, mut globals) = (Vec::new(), Vec::new());
    let (mut before, mut after) = (Vec::new(), Vec::new());
    let mut drop = 0.0f32;
    for &t in &times {
        pose(t, &mut locals, &mut globals);
        before.push(foot_points(&plan.rig, &globals));
        drop = drop.max(apply(scene, plan, t, &mut locals, &mut globals)?.pelvis_drop);
        after.push(foot_points(&plan.rig, &globals));
    }
    Ok(FootReport {
        ground: plan.ground.describe(),
        contacts_from: match (plan.tracks.iter().all(Option::is_some), plan.tracks.iter().any(Option::is_some)) {
            (true, _) => "the clip's contact tracks",
            (false, true) => "contact tracks and foot speed",
            _ => "foot speed",
        }
        .into(),
        contact_phases: plan.locks.iter().map(Vec::len).sum(),
        frames: times.len(),
        step_s: plan.settings.step,
        before: metrics(plan, &times, &before),
        after: metrics(plan, &times, &after),
        pelvis_drop_max_mm: drop as f64 * 1e3,
    })
}
