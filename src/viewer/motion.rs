//! The viewer's motion step: motion trails of the chosen joints and onion-skin ghosts,
//! posed the way the timeline poses the character (its clip, layers and crossfade, shifted
//! in time). Trails are sampled over the whole clip once per change of what they depend on;
//! a window around the current time is a slice of that.

use crate::anim::sample::RotationBlend;
use crate::instance::Instance;
use crate::motion::ghosts;
use crate::motion::trail::{self, Trail, TrailSpec};
use crate::playback::Playback;
use crate::scene::Scene;
use crate::ui::motion::MotionView;

/// What the trails were sampled for: the view's joints, the clip, the layers and the blend.
#[derive(Clone, Debug, PartialEq)]
struct TrailKey {
    nodes: Vec<usize>,
    clip: Option<usize>,
    layers: Vec<(usize, f32)>,
    blend: RotationBlend,
}

/// Trails and ghosts between frames.
#[derive(Default)]
pub struct MotionRun {
    key: Option<TrailKey>,
    /// The whole clip's trails, and this frame's (windowed) selection of them.
    whole: Vec<Trail>,
    pub trails: Vec<Trail>,
    /// This frame's ghosts: posed instances and their tints.
    pub ghosts: Vec<(Instance, [f32; 4])>,
    /// What the ghosts were posed for (the trails' key, the time, the spec).
    ghost_key: Option<(TrailKey, f32, crate::motion::ghosts::GhostSpec)>,
    scratch: Option<Instance>,
}

/// Trails and ghosts are sampled at this many frames per second (glTF has no frame rate).
pub const FPS: f32 = 30.0;

impl MotionRun {
    /// Brings the trails and ghosts up to date with the view and the timeline.
    pub fn step(&mut self, view: &MotionView, playback: &Playback, scene: &Scene) {
        let scratch = self.scratch.get_or_insert_with(|| Instance::new(scene));
        let key = key_of(view, playback);
        let clip = playback.clip.and_then(|c| scene.clips.get(c));
        if self.key.as_ref() != Some(&key) {
            let spec = TrailSpec { nodes: view.trail_nodes.clone(), window: None, fps: FPS };
            let span = (0.0, clip.map_or(0.0, |c| c.duration));
            let mut pose = |t: f32, i: &mut Instance| pose_shifted(scene, playback, t, i);
            self.whole = trail::sample(scene, clip, &spec, span, &mut pose, scratch);
            self.key = Some(key);
        }
        self.trails.clone_from(&self.whole);
        if view.trail_window > 0.0 {
            let (lo, hi) = (playback.time - view.trail_window, playback.time + view.trail_window);
            for t in &mut self.trails {
                trail::keep_within(t, lo, hi);
            }
        }
        let ghost_key = Some((key_of(view, playback), playback.time, view.ghosts));
        if self.ghost_key != ghost_key {
            self.pose_ghosts(view, playback, scene);
            self.ghost_key = ghost_key;
        }
    }

    fn pose_ghosts(&mut self, view: &MotionView, playback: &Playback, scene: &Scene) {
        let clip = playback.clip.and_then(|c| scene.clips.get(c));
        let wanted = ghosts::ghosts(&view.ghosts, scene, clip, playback.time, playback.looping);
        self.ghosts.truncate(wanted.len());
        while self.ghosts.len() < wanted.len() {
            self.ghosts.push((Instance::new(scene), [0.0; 4]));
        }
        for ((instance, tint), g) in self.ghosts.iter_mut().zip(&wanted) {
            pose_shifted(scene, playback, g.time, instance);
            *tint = g.tint;
        }
    }

    /// The model changed: every cache is stale.
    pub fn reset(&mut self) {
        *self = Self::default();
    }
}

fn key_of(view: &MotionView, playback: &Playback) -> TrailKey {
    TrailKey {
        nodes: view.trail_nodes.clone(),
        clip: playback.clip,
        layers: playback.layers.clone(),
        blend: playback.blend,
    }
}

/// Poses `instance` as the timeline would at clip time `t`: the current clip at `t`, a
/// crossfade's outgoing clip and the extra layers shifted by the same amount.
pub fn pose_shifted(scene: &Scene, playback: &Playback, t: f32, instance: &mut Instance) {
    if playback.crossfade.is_none() && playback.layers.is_empty() {
        instance.pose_at(scene, playback.clip, t, playback.blend);
        return;
    }
    let mut shifted = playback.clone();
    let dt = t - playback.time;
    shifted.time = t;
    if let Some(f) = &mut shifted.crossfade {
        f.from_time += dt;
    }
    let durations: Vec<f32> = scene.clips.iter().map(|c| c.duration).collect();
    instance.pose_layers(scene, &shifted.frame_layers(&durations), playback.blend);
}
