//! A crowd: many instances of one character, each at its own time, on a grid. The asset
//! (scene, GPU meshes) is shared; per instance there is only clip state, a palette and a
//! placement. Sampling and palettes run on the CPU in the packed path
//! ([`crate::anim::bench::Crowd`]); the renderer draws every instance of a primitive in one
//! instanced draw ([`crate::render::Renderer::push_instanced`]).

pub mod bench;

use glam::{Mat4, Vec3};

use crate::anim::bench::Crowd as Sampler;
use crate::render::{FrameItems, InstancedNode, Renderer};
use crate::scene::{Aabb, Scene};

/// The most instances the viewer's slider offers.
pub const MAX_INSTANCES: usize = 1000;

/// Fewer instances than this per thread are not worth a thread: handing a shard to a worker
/// and back costs tens of microseconds on a busy machine, a Fox instance about 0.35 µs.
pub const MIN_INSTANCES_PER_THREAD: usize = 256;

/// Where instance `i` of `count` stands: a square grid `spacing` apart, centred on x, rows
/// going back along −z from the origin (the layout `sinew bench skin` always used).
pub fn grid_offset(i: usize, count: usize, spacing: f32) -> Vec3 {
    let cols = ((count.max(1) as f32).sqrt().ceil() as usize).max(1);
    Vec3::new((i % cols) as f32 - (cols - 1) as f32 * 0.5, 0.0, -((i / cols) as f32)) * spacing
}

/// The placements of `count` instances on the grid of [`grid_offset`].
pub fn grid_placements(count: usize, spacing: f32) -> impl Iterator<Item = Mat4> {
    (0..count).map(move |i| Mat4::from_translation(grid_offset(i, count, spacing)))
}

/// Grid spacing for a character of these bounds: its larger ground extent and a margin.
pub fn spacing(bounds: &Aabb) -> f32 {
    if bounds.is_empty() {
        return 1.0;
    }
    let size = bounds.max - bounds.min;
    (size.x.max(size.z) * 1.2).max(bounds.diagonal() * 0.3).max(1e-3)
}

/// The bounds of `count` copies of `bounds` on the grid (what a camera frames).
pub fn grid_bounds(bounds: &Aabb, count: usize, spacing: f32) -> Aabb {
    let mut b = Aabb::EMPTY;
    if bounds.is_empty() {
        return b;
    }
    let cols = ((count.max(1) as f32).sqrt().ceil() as usize).max(1);
    // The grid's corners: first and last column, first and last row.
    let rows = count.max(1).div_ceil(cols);
    for i in [0, cols - 1, (rows - 1) * cols, (rows - 1) * cols + cols - 1] {
        let o = grid_offset(i, count, spacing);
        b.extend(bounds.min + o);
        b.extend(bounds.max + o);
    }
    b
}

/// The first skinned mesh node of `scene` and its skin.
pub fn skinned_node(scene: &Scene) -> Option<(usize, usize)> {
    scene.mesh_nodes().find_map(|n| scene.nodes[n].skin.map(|s| (n, s)))
}

/// A crowd of one skinned mesh node of a scene: clip state and palettes per instance
/// (the packed sampler) and a placement per instance.
#[derive(Debug)]
pub struct Crowd {
    pub sampler: Sampler,
    pub mesh_node: usize,
    pub skin: usize,
    pub clip: usize,
    pub placements: Vec<Mat4>,
}

impl Crowd {
    /// `count` instances of the first skinned mesh node playing `clip` (instance `k` starts
    /// at its own phase, see [`Sampler::new`]), `spacing` apart; with `crossfade`
    /// `(clip, seconds)`, every odd instance fades into that clip. Fails without a skinned
    /// mesh node or without the clip.
    pub fn new(
        scene: &Scene,
        clip: usize,
        count: usize,
        spacing: f32,
        crossfade: Option<(usize, f32)>,
    ) -> Result<Self, String> {
        let (mesh_node, skin) = skinned_node(scene).ok_or("no skinned mesh node")?;
        let bad = |c: usize| c >= scene.clips.len();
        if bad(clip) || crossfade.is_some_and(|(c, _)| bad(c)) {
            return Err(format!("no clip {clip} (the model has {})", scene.clips.len()));
        }
        let sampler = match crossfade {
            Some((into, secs)) => Sampler::with_crossfade(scene, skin, mesh_node, (clip, into, secs), count),
            None => Sampler::new(scene, skin, mesh_node, clip, count),
        };
        let placements = grid_placements(count, spacing).collect();
        Ok(Self { sampler, mesh_node, skin, clip, placements })
    }

    pub fn len(&self) -> usize {
        self.placements.len()
    }

    pub fn is_empty(&self) -> bool {
        self.placements.is_empty()
    }

    /// The threads [`Crowd::step`] uses when asked for `threads`: at most one per
    /// [`MIN_INSTANCES_PER_THREAD`] instances.
    pub fn threads_used(&self, threads: usize) -> usize {
        threads.min(self.len().div_ceil(MIN_INSTANCES_PER_THREAD)).max(1)
    }

    /// Advances every instance by `dt` and rebuilds the palettes (and the DQS joints when
    /// `dqs`) on up to `threads` threads ([`Crowd::threads_used`]).
    pub fn step(&mut self, dt: f32, threads: usize, dqs: bool) {
        self.sampler.dqs = dqs;
        self.sampler.step(dt, self.threads_used(threads));
    }

    /// Adds the palettes of the last [`Crowd::step`] and one instanced item per primitive.
    /// `transform` is the mesh node's global matrix (times any model transform).
    pub fn push(
        &self,
        renderer: &Renderer,
        frame: &mut FrameItems,
        scene: &Scene,
        transform: Mat4,
        weight_joint: Option<(usize, usize)>,
    ) {
        let skin = frame.palettes.push_instances(self.sampler.lbs_chunks(), self.sampler.dqs_chunks());
        let node = InstancedNode {
            node: self.mesh_node,
            skin,
            joints: self.sampler.joint_count() as u32,
            transform,
            placements: &self.placements,
            weight_joint,
        };
        renderer.push_instanced(frame, scene, &node);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn grid_is_square_centred_on_x_and_its_bounds_hold_every_instance() {
        let b = Aabb { min: Vec3::new(-1.0, 0.0, -2.0), max: Vec3::new(1.0, 3.0, 2.0) };
        let gap = spacing(&b);
        assert!(gap >= 4.0, "copies must not overlap: {gap}");
        for n in [1, 2, 10, 37, 1000] {
            let cols = (n as f32).sqrt().ceil() as usize;
            let offsets: Vec<Vec3> = (0..n).map(|i| grid_offset(i, n, gap)).collect();
            // The first row is centred on x, and rows go back along −z.
            let row: Vec<f32> = offsets.iter().take(cols.min(n)).map(|o| o.x).collect();
            if n >= cols {
                assert!((row[0] + row[cols - 1]).abs() < 1e-3, "n {n}: {row:?}");
            }
            assert!(offsets.iter().all(|o| o.z <= 0.0 && o.y == 0.0));
            let all = grid_bounds(&b, n, gap);
            for o in &offsets {
                assert!(all.min.cmple(b.min + *o).all() && all.max.cmpge(b.max + *o).all(), "n {n}: {o}");
            }
            // Distinct cells.
            for (i, a) in offsets.iter().enumerate() {
                assert!(offsets[i + 1..].iter().all(|c| a.distance(*c) >= gap * 0.999), "n {n}");
            }
            assert_eq!(grid_placements(n, gap).count(), n);
        }
    }
}
