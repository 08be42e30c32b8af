//! The viewer's IK step: the IK panel's goals solved on the character each frame, after
//! sampling and blending and before the skin stage (so LBS, DQS, Split, Blend and the crowd
//! all show the corrected pose), the handles in the 3D view, and dragging them.
//!
//! A goal is *released* until it is dragged or pinned: its handle sits where the clip puts
//! the joint and the solve leaves the limb alone. Dragging a handle pins its goal where the
//! drag leaves it (the "release" button lets it follow the clip again). In a crowd each copy
//! gets its own solve of the same goals, moved with it to its grid cell.

use glam::{Vec2, Vec3};

use crate::camera::Camera;
use crate::ik::discover::{self, Role};
use crate::ik::layer::{self, Goal, IkRequest, IkState};
use crate::instance::Instance;
use crate::render::LineVertex;
use crate::scene::Scene;
use crate::ui::ik::IkPanel;

use super::handles::{self, Look};

/// What a handle moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum HandleId {
    /// The panel's goal at this index.
    Goal(usize),
    LookAt,
}

/// A handle this frame: where it is (world) and where it lands in each view (pixels).
#[derive(Clone, Debug, PartialEq)]
pub struct Handle {
    pub id: HandleId,
    pub world: Vec3,
    pub screen: Vec<Option<Vec2>>,
}

/// A drag in progress: what it moves, where and in which view it was grabbed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drag {
    pub id: HandleId,
    pub anchor: Vec3,
    pub anchor_mouse: Vec2,
    pub rect: [f32; 4],
    pub along_view: bool,
}

/// The IK step's state between frames (per model: a new model starts a new one).
#[derive(Default)]
pub struct IkRun {
    /// The goals were found for this model.
    discovered: bool,
    /// The whole-body solve's warm start.
    state: IkState,
    pub handles: Vec<Handle>,
    pub hovered: Option<HandleId>,
    pub drag: Option<Drag>,
    /// The crowd's copies, each posed and solved on its own (see [`crowd`]).
    copies: Vec<(Instance, IkState)>,
    markers: Vec<LineVertex>,
    /// What was last logged (SINEW_LOG_WIDGETS): handle lines and goal lines.
    logged_handles: Vec<String>,
    logged_goals: Vec<String>,
    logged_widgets: Vec<String>,
}

/// The largest crowd whose copies each get their own solve; a larger one plays its clip
/// without IK (the panel says so).
pub const CROWD_IK_MAX: usize = 64;

fn role_label(r: Role) -> &'static str {
    match r {
        Role::LeftHand => "left hand",
        Role::RightHand => "right hand",
        Role::LeftFoot => "left foot",
        Role::RightFoot => "right foot",
        Role::Head => "head",
    }
}

/// The goals found from joint names (hands, feet: those that end a limb), the head for the
/// look-at, and every joint that ends a limb as a candidate for "add goal…".
pub fn discover_goals(panel: &mut IkPanel, scene: &Scene) {
    panel.goals.clear();
    panel.look = Default::default();
    panel.note = None;
    for (role, node) in discover::discover(scene) {
        if role == Role::Head {
            panel.look.head = Some(node);
        } else if layer::find_limb(scene, node).is_ok() {
            panel.add_goal(node, &scene.nodes[node].name, role_label(role));
        }
    }
    let mut joints: Vec<usize> = scene.skins.iter().flat_map(|s| s.joints.iter().copied()).collect();
    joints.sort_unstable();
    joints.dedup();
    panel.candidates = joints
        .into_iter()
        .filter(|&j| layer::find_limb(scene, j).is_ok())
        .map(|j| (j, scene.nodes[j].name.clone()))
        .collect();
}

/// The request the panel asks for: every enabled, pinned goal, and the pinned look-at.
pub fn request(panel: &IkPanel) -> IkRequest {
    let goals = panel
        .goals
        .iter()
        .filter(|g| g.enabled && g.pinned && g.weight > 0.0)
        .map(|g| Goal { joint: g.node, target: g.target, weight: g.weight.clamp(0.0, 1.0) })
        .collect();
    let l = &panel.look;
    let look_at = (l.head.is_some() && l.enabled && l.pinned && l.weight > 0.0).then_some((l.target, l.weight));
    IkRequest { goals, look_at, solver: panel.solver }
}

/// Step 2b, right after the character is posed: the goals solved on `instance` (its locals,
/// globals and palettes corrected), the errors written into the panel, and the handles placed.
/// `reach`: how far in front of the head the free look-at handle sits.
pub fn solve(panel: &mut IkPanel, run: &mut IkRun, scene: &Scene, instance: &mut Instance, reach: f32) {
    if !run.discovered {
        discover_goals(panel, scene);
        run.discovered = true;
    }
    // A goal removed in the panel mid-drag ends the drag (its index now names another).
    if run.drag.is_some_and(|d| matches!(d.id, HandleId::Goal(i) if i >= panel.goals.len())) || !panel.open {
        run.drag = None;
    }
    let req = request(panel);
    let active = !req.goals.is_empty() || req.look_at.is_some();
    let report = if active {
        match instance.apply_ik_with(scene, &req, &panel.settings, &mut run.state) {
            Ok(r) => {
                panel.note = None;
                Some(r)
            }
            Err(e) => {
                panel.note = Some(e.to_string());
                None
            }
        }
    } else {
        None
    };
    let mut errors = report.as_ref().map(|r| r.goal_errors.iter()).into_iter().flatten();
    for g in &mut panel.goals {
        let solved = g.enabled && g.pinned && g.weight > 0.0 && report.is_some();
        g.error = if solved { errors.next().copied() } else { None };
    }
    panel.look.error_deg = report.as_ref().and_then(|r| r.look_error).map(f32::to_degrees);
    place_handles(panel, run, instance, reach);
}

/// Where each handle is: a pinned goal at its target, a released one at its joint.
fn place_handles(panel: &IkPanel, run: &mut IkRun, instance: &Instance, reach: f32) {
    run.handles.clear();
    if !panel.open {
        return;
    }
    let at = |n: usize| instance.globals.get(n).map(|m| m.w_axis.truncate());
    for (i, g) in panel.goals.iter().enumerate() {
        let world = if g.pinned { Some(g.target) } else { at(g.node) };
        if let Some(world) = world {
            run.handles.push(Handle { id: HandleId::Goal(i), world, screen: Vec::new() });
        }
    }
    let l = &panel.look;
    if let Some(head) = l.head.and_then(at) {
        // Released: in front of the face, along the model's forward axis (+Z, glTF's front).
        let world = if l.pinned { l.target } else { head + Vec3::Z * reach };
        run.handles.push(Handle { id: HandleId::LookAt, world, screen: Vec::new() });
    }
}

/// After the camera is final for the frame: each handle's place in every view, and the one
/// under the mouse (the dragged one while dragging).
pub fn project(run: &mut IkRun, camera: &Camera, rects: &[[f32; 4]], mouse: Vec2) {
    for h in &mut run.handles {
        h.screen = rects.iter().map(|&r| handles::project(handles::view_projection(camera, r), r, h.world)).collect();
    }
    run.hovered = match run.drag {
        Some(d) => Some(d.id),
        None => handle_at(run, rects, mouse).map(|i| run.handles[i].id),
    };
}

/// The handle under `mouse`, in whichever view it is over.
fn handle_at(run: &IkRun, rects: &[[f32; 4]], mouse: Vec2) -> Option<usize> {
    let view = rects.iter().position(|&r| super::state::contains(r, mouse))?;
    let pts = run.handles.iter().map(|h| h.screen.get(view).copied().flatten().unwrap_or(Vec2::splat(f32::MAX)));
    handles::nearest(pts, mouse, handles::PICK_PX)
}

/// The handle markers for this frame (on top of everything), in `out`.
pub fn markers<'a>(run: &'a mut IkRun, panel: &IkPanel, camera: &Camera, view_height: f32) -> &'a [LineVertex] {
    let pts: Vec<(Vec3, Look)> = run
        .handles
        .iter()
        .map(|h| {
            let pinned = match h.id {
                HandleId::Goal(i) => panel.goals.get(i).is_some_and(|g| g.pinned),
                HandleId::LookAt => panel.look.pinned,
            };
            let look = if run.hovered == Some(h.id) {
                Look::Hot
            } else if pinned {
                Look::Pinned
            } else {
                Look::Free
            };
            (h.world, look)
        })
        .collect();
    handles::markers(&pts, camera, view_height, &mut run.markers);
    &run.markers
}

/// A left press at `mouse`: on a handle it starts dragging that goal (and the caller must
/// not turn the camera); in "pick in view" mode, near a joint it adds that joint as a goal.
/// True when the press was the IK's.
pub fn press(panel: &mut IkPanel, run: &mut IkRun, scene: &Scene, instance: &Instance, view: ViewInput) -> bool {
    if !panel.open {
        return false;
    }
    if panel.picking {
        return pick_joint(panel, scene, instance, view);
    }
    let Some(i) = handle_at(run, view.rects, view.mouse) else { return false };
    let h = &run.handles[i];
    let Some(rect) = view.rects.iter().copied().find(|&r| super::state::contains(r, view.mouse)) else { return false };
    run.drag = Some(Drag { id: h.id, anchor: h.world, anchor_mouse: view.mouse, rect, along_view: view.shift });
    set_target(panel, h.id, h.world);
    true
}

/// The camera, the view rectangles and the pointer, as a press or a drag reads them.
#[derive(Clone, Copy)]
pub struct ViewInput<'a> {
    pub camera: &'a Camera,
    pub rects: &'a [[f32; 4]],
    pub mouse: Vec2,
    pub shift: bool,
}

/// "pick in view": the skin joint nearest the click (that ends a limb) becomes a goal.
fn pick_joint(panel: &mut IkPanel, scene: &Scene, instance: &Instance, view: ViewInput) -> bool {
    let Some(rect) = view.rects.iter().copied().find(|&r| super::state::contains(r, view.mouse)) else { return false };
    let vp = handles::view_projection(view.camera, rect);
    let joints: Vec<usize> = scene.skins.iter().flat_map(|s| s.joints.iter().copied()).collect();
    let pts = joints.iter().map(|&j| {
        let p = instance.globals.get(j).map_or(Vec3::splat(f32::NAN), |m| m.w_axis.truncate());
        handles::project(vp, rect, p).unwrap_or(Vec2::splat(f32::MAX))
    });
    let Some(k) = handles::nearest(pts, view.mouse, handles::PICK_PX) else { return false };
    let node = joints[k];
    let name = scene.nodes[node].name.clone();
    panel.picking = false;
    match layer::find_limb(scene, node) {
        Ok(_) => {
            panel.add_goal(node, &name, "picked");
            panel.note = None;
        }
        Err(e) => panel.note = Some(format!("{name}: {e}")),
    }
    true
}

/// The goal being dragged follows the cursor (Shift: along the view). A change of Shift
/// mid-drag starts again from where the goal is.
pub fn drag_to(panel: &mut IkPanel, run: &mut IkRun, view: ViewInput) {
    let Some(d) = &mut run.drag else { return };
    if d.along_view != view.shift {
        d.anchor = handles::dragged(view.camera, d.rect, d.anchor, d.anchor_mouse, view.mouse, d.along_view);
        d.anchor_mouse = view.mouse;
        d.along_view = view.shift;
    }
    let p = handles::dragged(view.camera, d.rect, d.anchor, d.anchor_mouse, view.mouse, d.along_view);
    let id = d.id;
    set_target(panel, id, p);
}

/// The mouse button went up: the drag ends (the goal stays pinned where it was put). Returns
/// what was dragged.
pub fn release(run: &mut IkRun) -> Option<HandleId> {
    run.drag.take().map(|d| d.id)
}

fn set_target(panel: &mut IkPanel, id: HandleId, p: Vec3) {
    match id {
        HandleId::Goal(i) => {
            if let Some(g) = panel.goals.get_mut(i) {
                (g.target, g.pinned) = (p, true);
            }
        }
        HandleId::LookAt => (panel.look.target, panel.look.pinned) = (p, true),
    }
}

/// The crowd with IK: each copy `k` posed at `times[k]` of `clip` and solved for the goals
/// on its own (the caller draws copy k at its placement, so its goals move with it). None when
/// nothing is pinned or the crowd is larger than [`CROWD_IK_MAX`] (it then plays without IK).
pub fn crowd<'a>(
    panel: &IkPanel,
    run: &'a mut IkRun,
    scene: &Scene,
    clip: usize,
    times: &[f32],
    blend: crate::anim::sample::RotationBlend,
) -> Option<&'a [(Instance, IkState)]> {
    if !panel.any_active() || times.len() > CROWD_IK_MAX {
        return None;
    }
    // Solved in the copy's own frame (it is drawn moved by its placement), the goals are the
    // character's: each copy reaches for the same points relative to itself.
    let req = request(panel);
    run.copies.resize_with(times.len(), || (Instance::new(scene), IkState::default()));
    run.copies.truncate(times.len());
    for ((copy, state), &t) in run.copies.iter_mut().zip(times) {
        copy.pose_at(scene, Some(clip), t, blend);
        let _ = copy.apply_ik_with(scene, &req, &panel.settings, state);
    }
    Some(&run.copies)
}

/// What the IK step tells a window test (SINEW_LOG_WIDGETS=1), each time it changes:
/// `sinew: ik handle NAME X Y` (window pixels, first view) for every handle, and
/// `sinew: ik goal NAME pinned|clip x y z error E` for every goal.
/// Also the panel's widgets (`sinew: widget ik-open X Y W H`, pixels) when they move.
pub fn log(run: &mut IkRun, panel: &IkPanel, pixels_per_point: f32) {
    let widgets: Vec<String> = panel
        .widget_rects
        .iter()
        .map(|(n, r)| {
            let [x, y, w, h] = super::state::rect_px(*r, pixels_per_point);
            format!("sinew: widget {n} {x:.0} {y:.0} {w:.0} {h:.0}")
        })
        .collect();
    if widgets != run.logged_widgets {
        widgets.iter().for_each(|l| eprintln!("{l}"));
        run.logged_widgets = widgets;
    }
    let name = |id: HandleId| match id {
        HandleId::Goal(i) => panel.goals.get(i).map_or("?".to_string(), |g| g.name.clone()),
        HandleId::LookAt => "look-at".into(),
    };
    let lines: Vec<String> = run
        .handles
        .iter()
        .filter_map(|h| h.screen.first().copied().flatten().map(|s| (h.id, s)))
        .map(|(id, s)| format!("sinew: ik handle {} {:.1} {:.1}", name(id), s.x, s.y))
        .collect();
    if lines != run.logged_handles {
        lines.iter().for_each(|l| eprintln!("{l}"));
        run.logged_handles = lines;
    }
    let goals: Vec<String> = panel
        .goals
        .iter()
        .map(|g| {
            let (x, y, z) = (g.target.x, g.target.y, g.target.z);
            let e = g.error.map_or("-".into(), |e| format!("{e:e}"));
            let how = if g.pinned { "pinned" } else { "clip" };
            format!("sinew: ik goal {} {how} {x:?} {y:?} {z:?} error {e}", g.name)
        })
        .collect();
    for (k, l) in goals.iter().enumerate() {
        if run.logged_goals.get(k) != Some(l) {
            eprintln!("{l}");
        }
    }
    run.logged_goals = goals;
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Mat4;

    fn character() -> Scene {
        crate::scene::import_slice(&crate::assets::character::character(), "sinew.glb", None).unwrap()
    }

    /// Motion trails and ghosts follow the IK as the character does: with the right hand
    /// pinned, its trail over the whole walk and every ghost's hand sit at the goal, while
    /// without the pin the hand sweeps more than 5 cm.
    #[test]
    fn trails_and_ghosts_follow_a_pinned_goal() {
        use crate::ui::motion::MotionView;
        let scene = character();
        let mut panel = IkPanel { open: true, ..Default::default() };
        let mut run = IkRun::default();
        let mut inst = Instance::new(&scene);
        inst.pose_at(&scene, Some(0), 0.4, Default::default());
        solve(&mut panel, &mut run, &scene, &mut inst, 0.5);
        let hand = panel.goals[1].node;
        let target = inst.globals[hand].w_axis.truncate() + Vec3::new(0.0, 0.03, 0.03);
        let mut view = MotionView { trail_nodes: vec![hand], ..Default::default() };
        view.ghosts.count = 2;
        let playback = crate::playback::Playback { clip: Some(0), time: 0.4, ..Default::default() };
        let skin = (crate::view::SkinningMode::Lbs, 0.0, false);
        let spread = |motion: &crate::viewer::motion::MotionRun| {
            let t = &motion.trails()[0];
            t.points.iter().map(|p| p.distance(target)).fold(0.0f32, f32::max)
        };
        let mut free = crate::viewer::motion::MotionRun::default();
        free.step(&view, &panel, &playback, &scene, skin, (&Default::default(), None));
        assert!(spread(&free) > 0.05, "the clip's hand sweeps: {}", spread(&free));
        set_target(&mut panel, HandleId::Goal(1), target);
        let mut pinned = crate::viewer::motion::MotionRun::default();
        pinned.step(&view, &panel, &playback, &scene, skin, (&Default::default(), None));
        let trail = &pinned.trails()[0];
        assert!(trail.points.len() > 10);
        assert!(spread(&pinned) < 1e-3, "pinned: the trail stays at the goal, {}", spread(&pinned));
        assert!(!pinned.ghosts.is_empty());
        for (ghost, _) in &pinned.ghosts {
            let at = ghost.globals[hand].w_axis.truncate();
            assert!(at.distance(target) < 1e-3, "a ghost's hand at {at}, goal {target}");
        }
    }

    /// The project's character: four limb goals and the head; nothing is solved until a goal
    /// is pinned; a pinned goal is met (its joint ends at the target, measured from the
    /// globals) and the released ones keep the clip's pose.
    #[test]
    fn a_pinned_goal_is_met_and_released_ones_follow_the_clip() {
        let scene = character();
        let mut panel = IkPanel { open: true, ..Default::default() };
        let mut run = IkRun::default();
        let mut inst = Instance::new(&scene);
        inst.pose_at(&scene, Some(0), 0.4, Default::default());
        let clip_pose = inst.globals.clone();
        solve(&mut panel, &mut run, &scene, &mut inst, 0.5);
        let names: Vec<&str> = panel.goals.iter().map(|g| g.name.as_str()).collect();
        assert_eq!(names, ["hand.L", "hand.R", "foot.L", "foot.R"]);
        assert!(panel.look.head.is_some());
        assert_eq!(inst.globals, clip_pose, "nothing pinned: the clip's pose bit for bit");
        assert_eq!(run.handles.len(), 5);
        let hand = panel.goals[1].node;
        assert_eq!(run.handles[1].world, clip_pose[hand].w_axis.truncate(), "a released handle sits on its joint");
        // Pin the right hand 5 cm out and up.
        let target = clip_pose[hand].w_axis.truncate() + Vec3::new(0.05, 0.05, 0.02);
        set_target(&mut panel, HandleId::Goal(1), target);
        inst.pose_at(&scene, Some(0), 0.4, Default::default());
        solve(&mut panel, &mut run, &scene, &mut inst, 0.5);
        let reached = inst.globals[hand].w_axis.truncate();
        assert!(reached.distance(target) < 1e-4, "{reached} vs {target}");
        assert!(panel.goals[1].error.unwrap() < 1e-4);
        assert!(panel.goals[0].error.is_none());
        let left = panel.goals[0].node;
        assert_eq!(inst.globals[left], clip_pose[left], "the left hand keeps the clip's pose");
        assert_eq!(run.handles[1].world, target, "a pinned handle sits on its target");
        // Released, it follows the clip again.
        panel.goals[1].pinned = false;
        inst.pose_at(&scene, Some(0), 0.4, Default::default());
        solve(&mut panel, &mut run, &scene, &mut inst, 0.5);
        assert_eq!(inst.globals, clip_pose, "released: the clip's pose bit for bit");
        assert_eq!(run.handles[1].world, clip_pose[hand].w_axis.truncate());
    }

    /// A press on a handle grabs it and a drag moves it (the handle math is tested in
    /// `handles`); a press away from every handle is not the IK's, so the camera turns.
    #[test]
    fn a_press_on_a_handle_grabs_it_and_elsewhere_does_not() {
        let scene = character();
        let mut panel = IkPanel { open: true, ..Default::default() };
        let mut run = IkRun::default();
        let mut inst = Instance::new(&scene);
        inst.pose_at(&scene, Some(0), 0.4, Default::default());
        solve(&mut panel, &mut run, &scene, &mut inst, 0.5);
        let b = crate::scene::Aabb { min: Vec3::new(-0.5, 0.0, -0.3), max: Vec3::new(0.5, 1.8, 0.3) };
        let camera = Camera::framing(&b, 1.0, 30.0, 15.0);
        let rects = [[100.0, 0.0, 600.0, 600.0]];
        project(&mut run, &camera, &rects, Vec2::ZERO);
        let at = run.handles[1].screen[0].unwrap();
        let view = |mouse, shift| ViewInput { camera: &camera, rects: &rects, mouse, shift };
        assert!(!press(&mut panel, &mut run, &scene, &inst, view(Vec2::new(105.0, 5.0), false)));
        assert!(run.drag.is_none() && !panel.goals[1].pinned);
        assert!(press(&mut panel, &mut run, &scene, &inst, view(at, false)));
        assert_eq!(run.drag.map(|d| d.id), Some(HandleId::Goal(1)));
        drag_to(&mut panel, &mut run, view(at + Vec2::new(30.0, 0.0), false));
        assert!(panel.goals[1].pinned);
        let moved = handles::project(handles::view_projection(&camera, rects[0]), rects[0], panel.goals[1].target);
        assert!((moved.unwrap() - (at + Vec2::new(30.0, 0.0))).length() < 0.05);
        assert_eq!(release(&mut run), Some(HandleId::Goal(1)));
        assert!(panel.goals[1].pinned, "released, the goal stays where it was put");
        panel.open = false;
        assert!(!press(&mut panel, &mut run, &scene, &inst, view(at, false)), "a closed panel grabs nothing");
    }

    /// The panel's settings reach the solver: CCD capped at one iteration leaves the goal
    /// farther than at 64; a soften ratio of 0 is refused by name (the panel's note says so,
    /// and the pose stays the clip's).
    #[test]
    fn settings_reach_the_solver_and_bad_ones_are_refused() {
        let scene = character();
        let mut panel = IkPanel { open: true, solver: layer::Solver::Ccd, ..Default::default() };
        let mut run = IkRun::default();
        let mut inst = Instance::new(&scene);
        let solve_at = |panel: &mut IkPanel, run: &mut IkRun, inst: &mut Instance| {
            inst.pose_at(&scene, Some(0), 0.4, Default::default());
            solve(panel, run, &scene, inst, 0.5);
        };
        solve_at(&mut panel, &mut run, &mut inst);
        let hand = panel.goals[1].node;
        let target = inst.globals[hand].w_axis.truncate() + Vec3::new(0.08, 0.1, 0.05);
        set_target(&mut panel, HandleId::Goal(1), target);
        let mut error_at = |iterations: u32, panel: &mut IkPanel, run: &mut IkRun| {
            panel.settings.iterations = iterations;
            solve_at(panel, run, &mut inst);
            inst.globals[hand].w_axis.truncate().distance(target)
        };
        let (one, many) = (error_at(1, &mut panel, &mut run), error_at(64, &mut panel, &mut run));
        assert!(many < 1e-3 && one > 2.0 * many, "1 iteration: {one}, 64: {many}");
        panel.settings.soften = 0.0;
        inst.pose_at(&scene, Some(0), 0.4, Default::default());
        let clip_pose = inst.globals.clone();
        solve(&mut panel, &mut run, &scene, &mut inst, 0.5);
        assert!(panel.note.as_deref().is_some_and(|n| n.contains("soften")), "{:?}", panel.note);
        assert_eq!(inst.globals, clip_pose);
    }

    /// A pinned look-at turns the head toward its target: the angle between the head's
    /// forward axis (the model's +Z in the clip's pose) and the target, measured here, falls.
    #[test]
    fn a_pinned_look_at_turns_the_head() {
        let scene = character();
        let mut panel = IkPanel { open: true, ..Default::default() };
        let mut run = IkRun::default();
        let mut inst = Instance::new(&scene);
        inst.pose_at(&scene, Some(0), 0.4, Default::default());
        let before = inst.globals.clone();
        solve(&mut panel, &mut run, &scene, &mut inst, 0.5);
        let head = panel.look.head.unwrap();
        let h = before[head].w_axis.truncate();
        let target = h + Vec3::new(0.6, 0.25, 0.6);
        set_target(&mut panel, HandleId::LookAt, target);
        inst.pose_at(&scene, Some(0), 0.4, Default::default());
        solve(&mut panel, &mut run, &scene, &mut inst, 0.5);
        // The head's forward axis in its own frame is the clip pose's world +Z.
        let fwd_local = before[head].inverse().transform_vector3(Vec3::Z);
        let angle = |g: &Mat4| {
            let f = g.transform_vector3(fwd_local).normalize();
            f.angle_between((target - g.w_axis.truncate()).normalize()).to_degrees()
        };
        let (was, now) = (angle(&before[head]), angle(&inst.globals[head]));
        assert!(was > 30.0 && now < 0.5 * was, "the head looked {was:.1}° off, now {now:.1}°");
        assert!((panel.look.error_deg.unwrap() - now).abs() < 0.5, "{:?} vs {now}", panel.look.error_deg);
        assert_eq!(run.handles.last().map(|h| (h.id, h.world)), Some((HandleId::LookAt, target)));
    }

    /// In a crowd each copy is solved on its own: copy k at its own time reaches the goal in
    /// its own frame (it is drawn moved by its placement), and nothing is solved when nothing
    /// is pinned or the crowd is too large.
    #[test]
    fn each_crowd_copy_reaches_the_goal_relative_to_itself() {
        let scene = character();
        let mut panel = IkPanel { open: true, ..Default::default() };
        let mut run = IkRun::default();
        let mut inst = Instance::new(&scene);
        inst.pose_at(&scene, Some(0), 0.4, Default::default());
        solve(&mut panel, &mut run, &scene, &mut inst, 0.5);
        let times = [0.1, 0.5, 0.9];
        let blend = Default::default();
        assert!(crowd(&panel, &mut run, &scene, 0, &times, blend).is_none(), "nothing pinned");
        let hand = panel.goals[0].node;
        let target = inst.globals[hand].w_axis.truncate() + Vec3::new(-0.05, 0.06, 0.03);
        set_target(&mut panel, HandleId::Goal(0), target);
        let copies = crowd(&panel, &mut run, &scene, 0, &times, blend).unwrap();
        assert_eq!(copies.len(), 3);
        for ((copy, _), &t) in copies.iter().zip(&times) {
            let at = copy.globals[hand].w_axis.truncate();
            assert!(at.distance(target) < 1e-4, "copy at t = {t}: {at} vs {target}");
            let mut clip = Instance::new(&scene);
            clip.pose_at(&scene, Some(0), t, blend);
            let other = panel.goals[2].node;
            assert_eq!(copy.globals[other], clip.globals[other], "the copy's feet keep its own clip pose");
        }
        let many = vec![0.0; CROWD_IK_MAX + 1];
        assert!(crowd(&panel, &mut run, &scene, 0, &many, blend).is_none());
    }

    /// "pick in view": a click on a joint's projection adds it as a goal (a released one)
    /// and ends the picking; a click on a joint that ends no limb says why and adds nothing.
    #[test]
    fn pick_in_view_adds_the_clicked_joint() {
        let scene = character();
        let mut panel = IkPanel { open: true, ..Default::default() };
        let mut run = IkRun::default();
        let mut inst = Instance::new(&scene);
        inst.pose_at(&scene, Some(0), 0.4, Default::default());
        solve(&mut panel, &mut run, &scene, &mut inst, 0.5);
        let b = crate::scene::Aabb { min: Vec3::new(-0.5, 0.0, -0.3), max: Vec3::new(0.5, 1.8, 0.3) };
        let camera = Camera::framing(&b, 1.0, 30.0, 15.0);
        let rects = [[100.0, 0.0, 600.0, 600.0]];
        let screen = |name: &str| {
            let n = layer::find_node(&scene, name).unwrap();
            let vp = handles::view_projection(&camera, rects[0]);
            (n, handles::project(vp, rects[0], inst.globals[n].w_axis.truncate()).unwrap())
        };
        let (forearm, at) = screen("forearm.R");
        assert!(!panel.goals.iter().any(|g| g.node == forearm));
        panel.picking = true;
        let view = ViewInput { camera: &camera, rects: &rects, mouse: at + Vec2::new(2.0, -1.0), shift: false };
        assert!(press(&mut panel, &mut run, &scene, &inst, view));
        let g = panel.goals.last().unwrap();
        assert_eq!((g.node, g.role.as_str(), g.pinned, panel.picking), (forearm, "picked", false, false));
        let root = scene.skins[0].joints[0];
        let vp = handles::view_projection(&camera, rects[0]);
        let at = handles::project(vp, rects[0], inst.globals[root].w_axis.truncate()).unwrap();
        let count = panel.goals.len();
        panel.picking = true;
        let view = ViewInput { mouse: at, ..view };
        assert!(press(&mut panel, &mut run, &scene, &inst, view));
        assert_eq!(panel.goals.len(), count, "{:?}", panel.note);
        assert!(panel.note.as_deref().is_some_and(|n| n.contains("no limb ends there")), "{:?}", panel.note);
    }
}
