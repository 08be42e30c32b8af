//! IK as a layer of the pose: goals on a scene's nodes, solved on the local pose that sampling
//! and blending produced, before the skin stage, so every user of the pose (LBS, DQS, split,
//! blend, morphs, export) sees the corrected one.
//!
//! A position goal names its end joint (a hand, a foot); the limb above it is found by
//! walking up past twist joints and zero-length offsets ([`find_limb`]): the first two joints
//! are the mid (elbow, knee) and the start (shoulder, hip). The bend direction comes from the
//! clip's own pose (the knee keeps bending the way the clip bends it). A look-at turns the
//! head, spread over up to three joints above it ([`aim_chain_of`]); the head looks along the
//! model's +Z (glTF's front) with +Y up.

use glam::{Mat4, Quat, Vec3, Vec3A};

use super::aim::AimChainJob;
use super::chain::{ChainJob, ChainScratch, ChainSolver};
use super::dls::{DlsGoal, DlsJob, DlsJoint, DlsScratch, DlsSettings};
use super::two_bone::TwoBoneJob;
use super::{IkError, check_finite, check_unit};
use crate::anim::pose;
use crate::scene::{Scene, Transform};

/// Which solver the position goals use.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Solver {
    #[default]
    TwoBone,
    Ccd,
    Fabrik,
    Dls,
}

impl std::str::FromStr for Solver {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "two-bone" => Ok(Self::TwoBone),
            "ccd" => Ok(Self::Ccd),
            "fabrik" => Ok(Self::Fabrik),
            "dls" => Ok(Self::Dls),
            _ => Err(format!("unknown IK solver {s:?} (two-bone, ccd, fabrik or dls)")),
        }
    }
}

/// One position goal: node `joint`'s origin at `target` (world space), blended by `weight`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Goal {
    pub joint: usize,
    pub target: Vec3,
    pub weight: f32,
}

/// What the layer should do to a pose.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct IkRequest {
    pub goals: Vec<Goal>,
    /// Look at this world point with the head (found by name), with a weight.
    pub look_at: Option<(Vec3, f32)>,
    pub solver: Solver,
}

/// The solvers' settings ([`apply_with`]; [`apply`] uses the defaults, which are what
/// `render --ik` and `export --ik` use).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSettings {
    /// Two-bone: softening starts at this share of the chain's length (1: none).
    pub soften: f32,
    /// Two-bone: an extra turn of the bend plane about the start→target line, radians (the
    /// pole taken from the clip's own bend, turned by this).
    pub twist: f32,
    /// CCD, FABRIK and DLS: the iteration cap.
    pub iterations: u32,
    /// CCD and FABRIK: stop within this share of the chain's length; DLS: within this many
    /// world units of every goal.
    pub tolerance: f32,
    /// DLS: the first Levenberg–Marquardt damping μ (it adapts from there).
    pub damping: f32,
}

impl Default for IkSettings {
    fn default() -> Self {
        Self { soften: 1.0, twist: 0.0, iterations: 64, tolerance: 1e-5, damping: 1e-3 }
    }
}

impl IkSettings {
    /// The DLS iteration cap the defaults mean: 100 (the whole-body solve needs more than a
    /// chain's 64), else what was set.
    fn dls_iterations(&self) -> u32 {
        if self.iterations == Self::default().iterations { 100 } else { self.iterations }
    }

    /// Checks the ranges: soften in (0, 1], a finite twist, at least one iteration, a
    /// positive tolerance and damping.
    pub fn validate(&self) -> Result<(), IkError> {
        if !(self.soften > 0.0 && self.soften <= 1.0) {
            return Err(IkError::OutOfRange { what: "the soften ratio".into(), value: self.soften, range: "(0, 1]" });
        }
        if !self.twist.is_finite() {
            return Err(IkError::NotFinite { what: "the pole twist".into(), value: self.twist.to_string() });
        }
        if self.iterations == 0 {
            return Err(IkError::OutOfRange { what: "the iterations".into(), value: 0.0, range: "1…" });
        }
        for (what, v) in [("the tolerance", self.tolerance), ("the damping", self.damping)] {
            if !(v > 0.0 && v.is_finite()) {
                return Err(IkError::OutOfRange { what: what.into(), value: v, range: "(0, ∞)" });
            }
        }
        Ok(())
    }
}

/// What the caller keeps between frames: the whole-body solve's rotations per node (its warm
/// start).
#[derive(Clone, Debug, Default)]
pub struct IkState {
    pub dls_theta: Vec<Vec3>,
}

/// The remaining distance of every goal after the layer (world units), in request order.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct IkReport {
    pub goal_errors: Vec<f32>,
    /// The angle between the head's forward axis and the look-at target, radians.
    pub look_error: Option<f32>,
}

/// A two-bone limb: start → mid → end nodes (intermediate nodes allowed between them).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Limb {
    pub start: usize,
    pub mid: usize,
    pub end: usize,
}

/// Whether a node is skipped when walking up a limb: a twist or roll joint, or one that sits
/// on its parent (no bone length).
fn passive(scene: &Scene, child: usize, node: usize) -> bool {
    let name = scene.nodes[node].name.to_ascii_lowercase();
    name.contains("twist") || name.contains("roll") || scene.nodes[child].rest.translation.length() < 1e-6
}

/// The limb whose end is `end`: the first two non-passive ancestors are mid and start.
pub fn find_limb(scene: &Scene, end: usize) -> Result<Limb, IkError> {
    let mut found = Vec::with_capacity(2);
    let (mut child, mut n) = (end, scene.nodes.get(end).and_then(|x| x.parent));
    while let Some(p) = n {
        if !passive(scene, child, p) || scene.nodes[p].parent.is_none() {
            found.push(p);
            if found.len() == 2 {
                return Ok(Limb { start: found[1], mid: found[0], end });
            }
        }
        child = p;
        n = scene.nodes[p].parent;
    }
    Err(IkError::NotAChain(format!(
        "{:?} has fewer than two joints above it, so no limb ends there",
        scene.nodes.get(end).map_or("?", |x| x.name.as_str())
    )))
}

/// The nodes from `top` down to `bottom` (both included), or an error when `top` is not an
/// ancestor of `bottom`.
pub fn path(scene: &Scene, top: usize, bottom: usize) -> Result<Vec<usize>, IkError> {
    let mut out = vec![bottom];
    let mut n = bottom;
    while n != top {
        n = scene.nodes[n].parent.ok_or_else(|| {
            IkError::NotAChain(format!("{:?} is not above {:?}", scene.nodes[top].name, scene.nodes[bottom].name))
        })?;
        out.push(n);
    }
    out.reverse();
    Ok(out)
}

/// A node by exact name, or a clear error listing the joints.
pub fn find_node(scene: &Scene, name: &str) -> Result<usize, IkError> {
    scene.nodes.iter().position(|n| n.name == name).ok_or_else(|| {
        let joints: Vec<&str> =
            scene.skins.iter().flat_map(|s| s.joints.iter()).map(|&j| scene.nodes[j].name.as_str()).take(40).collect();
        IkError::UnknownJoint {
            name: name.to_string(),
            scene: scene.name.clone(),
            hint: if joints.is_empty() {
                " (it has no joints)".into()
            } else {
                format!(" (joints: {})", joints.join(", "))
            },
        }
    })
}

/// The aim chain for a head: the head and up to three ancestors below the root.
pub fn aim_chain_of(scene: &Scene, head: usize) -> Vec<usize> {
    let mut chain = vec![head];
    let mut n = scene.nodes[head].parent;
    while let Some(p) = n {
        if chain.len() == 4 || scene.nodes[p].parent.is_none() {
            break;
        }
        chain.push(p);
        n = scene.nodes[p].parent;
    }
    chain.reverse();
    chain
}

/// The head, found by name ([`super::discover`]: `head`, `Head`, `mixamorig:Head`, not an
/// end marker like `HeadTop_End`).
pub fn find_head(scene: &Scene) -> Option<usize> {
    super::discover::discover(scene).into_iter().find(|(r, _)| *r == super::discover::Role::Head).map(|(_, n)| n)
}

fn translation(m: &Mat4) -> Vec3A {
    Vec3A::from_vec4(m.w_axis)
}

/// The two-bone inputs for a limb in the pose `globals`: hinge axis and pole from the clip's
/// own bend (a straight limb bends about the mid joint's X axis).
pub fn two_bone_job(limb: Limb, globals: &[Mat4], target: Vec3, weight: f32) -> TwoBoneJob {
    let (gs, gm, ge) = (globals[limb.start], globals[limb.mid], globals[limb.end]);
    let (s, m, e) = (translation(&gs), translation(&gm), translation(&ge));
    let axis_world = (e - m).cross(s - m);
    let (mid_axis, pole) = match axis_world.try_normalize() {
        Some(n) => {
            let local = super::two_bone::to_frame(&gm, n).normalize().into();
            let line = (e - s).normalize_or_zero();
            let off = (m - s) - line * line.dot(m - s);
            (local, off.try_normalize().unwrap_or(Vec3A::Y).into())
        }
        None => {
            let n = Vec3A::from(gm.transform_vector3(Vec3::X)).normalize_or_zero();
            let pole = n.cross(Vec3A::from(target) - s).try_normalize().unwrap_or(Vec3A::Y);
            (Vec3::X, pole.into())
        }
    };
    TwoBoneJob { start: gs, mid: gm, end: ge, target, pole, mid_axis, twist: 0.0, soften: 1.0, weight }
}

/// Validates a request against `scene`: goal joints exist, targets are finite, weights in 0…1.
pub fn validate(scene: &Scene, request: &IkRequest) -> Result<(), IkError> {
    for (i, g) in request.goals.iter().enumerate() {
        if g.joint >= scene.nodes.len() {
            return Err(IkError::Mismatch(format!("goal {i} names node {} of {}", g.joint, scene.nodes.len())));
        }
        let name = &scene.nodes[g.joint].name;
        check_finite(&format!("the target of {name:?}"), g.target)?;
        check_unit(&format!("the weight of {name:?}"), g.weight)?;
        find_limb(scene, g.joint)?;
    }
    if let Some((t, w)) = request.look_at {
        check_finite("the look-at target", t)?;
        check_unit("the look-at weight", w)?;
        if find_head(scene).is_none() {
            return Err(IkError::UnknownJoint {
                name: "head".into(),
                scene: scene.name.clone(),
                hint: " (--look-at needs a joint named like head, Head or mixamorig:Head)".into(),
            });
        }
    }
    Ok(())
}

/// Runs the layer on `locals`, then recomputes `globals` (which must hold the pose of
/// `locals` on entry). Goals of weight 0 leave their joints bit for bit as they were.
pub fn apply(
    scene: &Scene,
    request: &IkRequest,
    state: &mut IkState,
    locals: &mut [Transform],
    globals: &mut Vec<Mat4>,
) -> Result<IkReport, IkError> {
    apply_with(scene, request, &IkSettings::default(), state, locals, globals)
}

/// [`apply`] with the solvers' settings (the viewer's IK panel chooses them).
pub fn apply_with(
    scene: &Scene,
    request: &IkRequest,
    settings: &IkSettings,
    state: &mut IkState,
    locals: &mut [Transform],
    globals: &mut Vec<Mat4>,
) -> Result<IkReport, IkError> {
    validate(scene, request)?;
    settings.validate()?;
    // The head's axes as the clip poses it, kept through the solve.
    let look = request.look_at.filter(|l| l.1 > 0.0).map(|(target, weight)| {
        let head = find_head(scene).expect("validated");
        (target, weight, head, head_axes(globals, head))
    });
    // The look-at first: turning the spine moves the arms, which the limb goals then fix.
    if let Some((target, weight, head, (forward, up))) = look
        && request.solver != Solver::Dls
    {
        let nodes = aim_chain_of(scene, head);
        let base = scene.nodes[nodes[0]].parent.map_or(Mat4::IDENTITY, |p| globals[p]);
        let chain: Vec<Transform> = nodes.iter().map(|&n| locals[n]).collect();
        let mut out = chain.clone();
        AimChainJob { base, locals: &chain, target, forward, up, pole: Vec3::Y, offset: Vec3::ZERO, weight }
            .run(&mut out)?;
        for (&n, o) in nodes.iter().zip(&out) {
            locals[n] = *o;
        }
        pose::global_matrices(scene, locals, globals);
    }
    if request.solver == Solver::Dls {
        apply_dls(scene, request, settings, state, locals, globals)?;
    } else {
        for g in request.goals.iter().filter(|g| g.weight > 0.0) {
            let limb = find_limb(scene, g.joint)?;
            match request.solver {
                Solver::TwoBone => {
                    let mut job = two_bone_job(limb, globals, g.target, g.weight);
                    (job.soften, job.twist) = (settings.soften, settings.twist);
                    let out = job.run()?;
                    locals[limb.start].rotation = (locals[limb.start].rotation * out.start_correction).normalize();
                    locals[limb.mid].rotation = (locals[limb.mid].rotation * out.mid_correction).normalize();
                }
                Solver::Ccd | Solver::Fabrik => {
                    let nodes = path(scene, limb.start, limb.end)?;
                    let base = scene.nodes[limb.start].parent.map_or(Mat4::IDENTITY, |p| globals[p]);
                    let chain: Vec<Transform> = nodes.iter().map(|&n| locals[n]).collect();
                    let mut out = chain.clone();
                    let tol = settings.tolerance * chain.iter().map(|t| t.translation.length()).sum::<f32>();
                    let job = ChainJob {
                        base,
                        locals: &chain,
                        limits: &[],
                        effector: Vec3::ZERO,
                        target: g.target,
                        tolerance: tol,
                        max_iterations: settings.iterations,
                    };
                    let solver = if request.solver == Solver::Ccd { ChainSolver::Ccd } else { ChainSolver::Fabrik };
                    job.run(solver, &mut ChainScratch::default(), &mut out)?;
                    for ((&n, o), c) in nodes.iter().zip(&out).zip(&chain) {
                        locals[n].rotation = c.rotation.slerp(o.rotation, g.weight);
                    }
                }
                Solver::Dls => unreachable!("handled above"),
            }
            pose::global_matrices(scene, locals, globals);
        }
    }
    let look_error = look.map(|(target, _, head, (forward, _))| {
        let g = globals[head];
        let fwd = g.transform_vector3(forward).normalize_or_zero();
        let to = (target - g.w_axis.truncate()).normalize_or_zero();
        fwd.dot(to).clamp(-1.0, 1.0).acos()
    });
    let goal_errors = request.goals.iter().map(|g| (globals[g.joint].w_axis.truncate() - g.target).length()).collect();
    Ok(IkReport { goal_errors, look_error })
}

/// The head's forward and up axes in its own frame: the model's +Z and +Y as the pose has it.
/// (Read from the rest pose's globals would be steadier; the current pose is what a viewer
/// shows, so a looking head keeps looking the same way frame to frame.)
fn head_axes(globals: &[Mat4], head: usize) -> (Vec3, Vec3) {
    let inv = globals[head].inverse();
    (inv.transform_vector3(Vec3::Z).normalize_or(Vec3::Z), inv.transform_vector3(Vec3::Y).normalize_or(Vec3::Y))
}

/// Default stiffness of the whole-body solve, and the penalty weight of a goal of weight 1:
/// the goal is met to about stiffness·angle/(weight·lever arm), well under a tenth of a
/// millimetre for a limb, while joints no goal needs keep the clip's rotations.
pub const DLS_STIFFNESS: f32 = 1e-4;
pub const DLS_GOAL_WEIGHT: f32 = 100.0;

/// All goals (and the look-at) in one whole-body solve over the union of their limbs and
/// the aim chain, the joints above them fixed.
fn apply_dls(
    scene: &Scene,
    request: &IkRequest,
    settings: &IkSettings,
    state: &mut IkState,
    locals: &mut [Transform],
    globals: &mut Vec<Mat4>,
) -> Result<(), IkError> {
    let n = scene.nodes.len();
    let mut free = vec![false; n];
    let mut needed = vec![false; n];
    let mark_up = |needed: &mut Vec<bool>, mut x: Option<usize>| {
        while let Some(i) = x {
            if needed[i] {
                break;
            }
            needed[i] = true;
            x = scene.nodes[i].parent;
        }
    };
    for g in request.goals.iter().filter(|g| g.weight > 0.0) {
        let limb = find_limb(scene, g.joint)?;
        for &p in &path(scene, limb.start, limb.end)?[..] {
            free[p] = p != limb.end;
        }
        mark_up(&mut needed, Some(g.joint));
    }
    let look = request.look_at.filter(|l| l.1 > 0.0).map(|l| (l, find_head(scene).expect("validated")));
    if let Some((_, head)) = look {
        for &p in &aim_chain_of(scene, head) {
            free[p] = true;
        }
        mark_up(&mut needed, Some(head));
    }
    let slots: Vec<usize> = scene.order.iter().copied().filter(|&i| needed[i]).collect();
    if slots.is_empty() {
        return Ok(());
    }
    let mut slot_of = vec![usize::MAX; n];
    slots.iter().enumerate().for_each(|(s, &i)| slot_of[i] = s);
    let parents: Vec<Option<usize>> = slots.iter().map(|&i| scene.nodes[i].parent.map(|p| slot_of[p])).collect();
    let sub: Vec<Transform> = slots.iter().map(|&i| locals[i]).collect();
    let joints: Vec<DlsJoint> =
        slots.iter().map(|&i| if free[i] { DlsJoint::free(DLS_STIFFNESS) } else { DlsJoint::FIXED }).collect();
    let mut goals: Vec<DlsGoal> = request
        .goals
        .iter()
        .filter(|g| g.weight > 0.0)
        .map(|g| DlsGoal {
            joint: slot_of[g.joint],
            offset: Vec3::ZERO,
            target: g.target,
            weight: g.weight * DLS_GOAL_WEIGHT,
        })
        .collect();
    if let Some(((target, weight), head)) = look {
        let (forward, _) = head_axes(globals, head);
        let dist = (target - globals[head].w_axis.truncate()).length();
        let scale = globals[head].transform_vector3(forward).length().max(1e-12);
        goals.push(DlsGoal {
            joint: slot_of[head],
            offset: forward * (dist / scale),
            target,
            weight: weight * DLS_GOAL_WEIGHT,
        });
    }
    state.dls_theta.resize(n, Vec3::ZERO);
    let warm: Vec<Vec3> = slots.iter().map(|&i| state.dls_theta[i]).collect();
    let job = DlsJob {
        base: Mat4::IDENTITY,
        parents: &parents,
        locals: &sub,
        joints: &joints,
        goals: &goals,
        warm_start: Some(&warm),
        settings: DlsSettings {
            max_iterations: settings.dls_iterations(),
            tolerance: settings.tolerance,
            damping: settings.damping,
        },
    };
    let mut out = sub.clone();
    let mut theta = warm.clone();
    job.run(&mut DlsScratch::default(), &mut out, &mut theta)?;
    for (s, &i) in slots.iter().enumerate() {
        locals[i] = out[s];
        state.dls_theta[i] = theta[s];
    }
    pose::global_matrices(scene, locals, globals);
    Ok(())
}

/// A world rotation about `pivot` as an affine matrix (for refreshing a subtree's globals
/// after a correction without rebuilding them from locals).
pub fn rotation_about(pivot: Vec3, q: Quat) -> Mat4 {
    Mat4::from_translation(pivot) * Mat4::from_quat(q) * Mat4::from_translation(-pivot)
}

/// `x,y,z`: a finite point.
pub fn parse_point(s: &str) -> Result<Vec3, String> {
    let v: Vec<f32> = s
        .split(',')
        .map(|x| x.trim().parse::<f32>().map_err(|_| format!("{x:?} in {s:?} is not a number")))
        .collect::<Result<_, _>>()?;
    match v[..] {
        [x, y, z] if v.iter().all(|c| c.is_finite()) => Ok(Vec3::new(x, y, z)),
        [_, _, _] => Err(format!("{s:?} is not a finite point")),
        _ => Err(format!("expected x,y,z, got {s:?}")),
    }
}

/// `JOINT=x,y,z[,weight]` (the `--ik` flag): a joint name, a finite world point, and a weight
/// in 0…1 (default 1). The name may itself contain `=`; the last one splits.
pub fn parse_goal_arg(s: &str) -> Result<(String, Vec3, f32), String> {
    let (name, rest) = s.rsplit_once('=').ok_or_else(|| format!("expected JOINT=x,y,z[,weight], got {s:?}"))?;
    if name.is_empty() {
        return Err(format!("no joint name in {s:?}"));
    }
    let parts: Vec<&str> = rest.split(',').collect();
    let (point, weight) = match parts.len() {
        3 => (rest.to_string(), 1.0),
        4 => {
            let w: f32 =
                parts[3].trim().parse().map_err(|_| format!("weight {:?} in {s:?} is not a number", parts[3]))?;
            if !(0.0..=1.0).contains(&w) {
                return Err(format!("weight {w} in {s:?} is outside 0…1"));
            }
            (parts[..3].join(","), w)
        }
        _ => return Err(format!("expected JOINT=x,y,z[,weight], got {s:?}")),
    };
    Ok((name.to_string(), parse_point(&point)?, weight))
}
