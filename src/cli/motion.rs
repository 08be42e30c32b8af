//! `--trail` and `--ghosts` (on `render`): motion trails and onion-skin ghosts, posed the way
//! the picture's own pose is (clip, time, blend layers).

use sinew::headless::Ghosts;
use sinew::model::Model;
use sinew::motion::ghosts::{self, GhostSpec};
use sinew::motion::trail::{self, Trail, TrailSpec, VertexRef};
use sinew::render::SkinningMode;

use super::common::{Exit, Outcome, PoseArgs, fail};

/// Trails and ghosts are sampled at this many frames per second (glTF has no frame rate).
const FPS: f32 = 30.0;

#[derive(clap::Args, Clone, Debug)]
pub struct MotionArgs {
    /// Motion trails: the path of each joint (names or indices in skin 0, comma-separated)
    /// over the clip, a tick at every frame (1/30 s) and a diamond at every key.
    #[arg(long, value_delimiter = ',', value_name = "JOINT[,JOINT…]")]
    trail: Vec<String>,
    /// A vertex's motion trail, skinned as --skinning draws it: MESH:PRIMITIVE:INDEX (indices
    /// as the file's accessors count them, as `sinew export` writes the vertices).
    #[arg(long, value_name = "MESH:PRIM:INDEX", value_parser = parse_vertex)]
    trail_vertex: Option<VertexRef>,
    /// With --trail or --trail-vertex: only SECONDS before and after --time instead of the whole
    /// clip.
    #[arg(long, value_name = "SECONDS", value_parser = parse_window)]
    trail_window: Option<f32>,
    /// Onion skin: the character N frames before and after --time, translucent, fading with
    /// distance in time (blue before, orange after).
    #[arg(long, value_name = "N", value_parser = clap::value_parser!(u32).range(0..=32))]
    ghosts: Option<u32>,
    /// With --ghosts: frames (1/30 s) between ghosts.
    #[arg(long, value_name = "FRAMES", default_value_t = 2, value_parser = clap::value_parser!(u32).range(1..=300))]
    ghost_step: u32,
    /// A ghost at every key of the clip instead of --ghosts N around --time.
    #[arg(long)]
    ghost_keys: bool,
}

impl MotionArgs {
    /// The trails `--trail` asks for; exit 2 for an unknown joint.
    pub fn trails(&self, model: &Model, pose: &PoseArgs, skinning: (SkinningMode, f32, bool)) -> Outcome<Vec<Trail>> {
        let mut trails = self.joint_trails(model, pose)?;
        if let Some(v) = self.trail_vertex {
            trails.push(self.vertex_trail(model, pose, v, skinning)?);
        }
        Ok(trails)
    }

    /// `--trail-vertex`: exit 2 when the model has no such vertex.
    fn vertex_trail(
        &self,
        model: &Model,
        pose: &PoseArgs,
        v: VertexRef,
        skinning: (SkinningMode, f32, bool),
    ) -> Outcome<Trail> {
        let (clip, time) = pose.clip_and_time(model)?;
        let clip = clip.map(|c| &model.scene.clips[c]);
        let spec = TrailSpec { nodes: Vec::new(), window: self.trail_window, fps: FPS };
        let (start, end) = trail::span(&spec, time, clip.map_or(0.0, |c| c.duration));
        let mut scratch = model.instance();
        let mut error = None;
        let mut poser = |t: f32, out: &mut sinew::instance::Instance| match pose.posed_at(model, Some(t)) {
            Ok(i) => *out = i,
            Err(e) => error = Some(e),
        };
        let span = (start, end, FPS);
        let trail = trail::sample_vertex(&model.scene, clip, v, skinning, span, &mut poser, &mut scratch);
        if let Some(e) = error {
            return Err(e);
        }
        let exists = |v: VertexRef| {
            let prim = model.scene.meshes.get(v.mesh).and_then(|m| m.primitives.get(v.primitive));
            prim.is_some_and(|p| (v.index as usize) < p.positions.len())
        };
        match trail.filter(|_| exists(v)) {
            Some(t) => Ok(t),
            None => Err(fail(
                Exit::Usage,
                format!(
                    "--trail-vertex: no vertex {}:{}:{} drawn in {}",
                    v.mesh, v.primitive, v.index, model.scene.name
                ),
            )),
        }
    }

    fn joint_trails(&self, model: &Model, pose: &PoseArgs) -> Outcome<Vec<Trail>> {
        if self.trail.is_empty() {
            return Ok(Vec::new());
        }
        let mut nodes = Vec::new();
        for name in &self.trail {
            let Some((skin, joint)) = model.find_joint(name.trim()) else {
                let msg = format!("--trail: no joint {name:?} in {}", model.scene.name);
                return Err(fail(Exit::Usage, msg));
            };
            nodes.push(model.scene.skins[skin].joints[joint]);
        }
        let (clip, time) = pose.clip_and_time(model)?;
        let clip = clip.map(|c| &model.scene.clips[c]);
        let spec = TrailSpec { nodes, window: self.trail_window, fps: FPS };
        let span = trail::span(&spec, time, clip.map_or(0.0, |c| c.duration));
        let mut scratch = model.instance();
        let mut error = None;
        let mut poser = |t: f32, out: &mut sinew::instance::Instance| match pose.posed_at(model, Some(t)) {
            Ok(i) => *out = i,
            Err(e) => error = Some(e),
        };
        let trails = trail::sample(&model.scene, clip, &spec, span, &mut poser, &mut scratch);
        match error {
            Some(e) => Err(e),
            None => Ok(trails),
        }
    }

    /// The ghosts `--ghosts`/`--ghost-keys` ask for, posed.
    pub fn ghosts(&self, model: &Model, pose: &PoseArgs) -> Outcome<Ghosts> {
        let count = self.ghosts.unwrap_or(0) as usize;
        if count == 0 && !self.ghost_keys {
            return Ok(Ghosts::default());
        }
        let (clip, time) = pose.clip_and_time(model)?;
        let spec = GhostSpec { count, step_frames: self.ghost_step, fps: FPS, at_keys: self.ghost_keys };
        let clip = clip.map(|c| &model.scene.clips[c]);
        let mut out = Vec::new();
        for g in ghosts::ghosts(&spec, &model.scene, clip, time, false) {
            out.push((pose.posed_at(model, Some(g.time))?, g.tint));
        }
        Ok(Ghosts(out))
    }
}

/// `--trail-vertex MESH:PRIM:INDEX`.
fn parse_vertex(s: &str) -> Result<VertexRef, String> {
    let parts: Vec<&str> = s.split(':').collect();
    let n = |p: &str| p.trim().parse::<u32>().map_err(|_| format!("{s:?}: expected MESH:PRIMITIVE:INDEX (numbers)"));
    match parts.as_slice() {
        [m, p, i] => Ok(VertexRef { mesh: n(m)? as usize, primitive: n(p)? as usize, index: n(i)? }),
        _ => Err(format!("{s:?}: expected MESH:PRIMITIVE:INDEX, e.g. 0:0:1234")),
    }
}

/// `--trail-window SECONDS`: a positive finite number.
fn parse_window(s: &str) -> Result<f32, String> {
    match s.parse::<f32>() {
        Ok(w) if w.is_finite() && w > 0.0 => Ok(w),
        _ => Err(format!("{s:?}: the window is a positive number of seconds")),
    }
}
