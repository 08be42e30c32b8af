//! Many animated instances of one skinned model per frame (a crowd), and the benchmark
//! behind `sinew bench anim`.
//!
//! Each frame every instance advances its own clock, samples its own [`PackedContext`] and
//! produces its joint palette: sample → local TRS → globals → `inverse(global(mesh)) ·
//! global(joint) · inverseBind(joint)`, split over threads by contiguous chunks of instances.

use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::PathBuf;
use std::sync::Arc;
use std::sync::mpsc::{Receiver, Sender, TryRecvError, channel};
use std::thread::JoinHandle;
use std::time::{Duration, Instant};

use glam::{Mat4, Vec4};
use serde_json::json;

use super::blend;
use super::pose::{self, PoseScratch, SkinPlan, SoaTransform};
use super::sample::{self, PackedClip, PackedContext, RotationBlend, SampleContext};
use crate::scene::Scene;
use crate::skin::dqs::{self, GpuJointDq};

/// Golden-ratio spacing of the instances' start phases, so no two look alike.
const PHASE_STEP: f32 = 0.618_034;

/// One instance's playback state.
#[derive(Clone, Debug)]
struct Instance {
    /// Clip time in seconds.
    time: f32,
    ctx: PackedContext,
    /// Set on instances that crossfade into the second clip.
    fade: Option<FadeState>,
}

/// A crossfading instance's second layer.
#[derive(Clone, Debug)]
struct FadeState {
    /// Time in the incoming clip (seconds).
    time: f32,
    ctx: PackedContext,
    /// Seconds into the fade; wraps at the fade's length, so the fade never ends.
    elapsed: f32,
}

/// The clip that crossfading instances fade into, and the fade's length.
#[derive(Debug)]
struct FadeClip {
    clip: PackedClip,
    index: usize,
    seconds: f32,
}

/// What every instance shares.
#[derive(Debug)]
struct Shared {
    plan: SkinPlan,
    clip: PackedClip,
    fade: Option<FadeClip>,
}

/// A contiguous run of instances with their palettes and the buffers one thread needs to
/// update them. Shards move to worker threads and back, so no memory is shared mutably.
#[derive(Clone, Debug, Default)]
struct Shard {
    instances: Vec<Instance>,
    /// `instances × joints` matrices, instance-major.
    palettes: Vec<Mat4>,
    /// The same joints as DQS data, when the crowd builds them.
    dqs: Vec<GpuJointDq>,
    pose: Vec<SoaTransform>,
    /// The incoming clip's pose and the blend of both (crossfading instances).
    pose_b: Vec<SoaTransform>,
    pose_mix: Vec<SoaTransform>,
    scratch: PoseScratch,
}

impl Shard {
    fn new(plan: &SkinPlan, instances: Vec<Instance>, palettes: Vec<Mat4>) -> Self {
        Self {
            instances,
            palettes,
            dqs: Vec::new(),
            pose: plan.rest_pose().to_vec(),
            pose_b: plan.rest_pose().to_vec(),
            pose_mix: plan.rest_pose().to_vec(),
            scratch: plan.scratch(),
        }
    }
}

/// The crossfade of two slot poses with weight `w` on `b`: [`crate::anim::blend::blend_poses`]
/// with layers `(1 − w, a)` and `(w, b)`, four slots per instruction: translations and scales
/// weighted, `b`'s rotations flipped into `a`'s hemisphere, summed and normalized.
pub fn crossfade_soa(a: &[SoaTransform], b: &[SoaTransform], w: f32, out: &mut [SoaTransform]) {
    let (wa, wb) = (Vec4::splat(1.0 - w), Vec4::splat(w));
    for ((o, a), b) in out.iter_mut().zip(a).zip(b) {
        let [ax, ay, az, aw] = a.rotation;
        let [bx, by, bz, bw] = b.rotation;
        let dot = ax * bx + ay * by + az * bz + aw * bw;
        let sb = Vec4::select(dot.cmplt(Vec4::ZERO), -wb, wb);
        let q = [ax * wa + bx * sb, ay * wa + by * sb, az * wa + bz * sb, aw * wa + bw * sb];
        // Aligned unit quaternions with weights summing to 1 have length ≥ 1/√2: no zero here.
        let len = Vec4::from_array((q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]).to_array().map(f32::sqrt));
        o.rotation = q.map(|c| c / len);
        for k in 0..3 {
            o.translation[k] = a.translation[k] * wa + b.translation[k] * wb;
            o.scale[k] = a.scale[k] * wa + b.scale[k] * wb;
        }
    }
}

/// One frame's work for one shard.
#[derive(Debug)]
struct Job {
    index: usize,
    shard: Shard,
    dt: f32,
    blend: RotationBlend,
    looping: bool,
    dqs: bool,
}

impl Job {
    fn run(&mut self, shared: &Shared) {
        let (plan, clip) = (&shared.plan, &shared.clip);
        let joints = plan.joint_count().max(1);
        let shard = &mut self.shard;
        for (inst, pal) in shard.instances.iter_mut().zip(shard.palettes.chunks_exact_mut(joints)) {
            inst.time = sample::clip_time(inst.time + self.dt, clip.duration, self.looping);
            clip.sample(inst.time, &mut inst.ctx, self.blend, &mut shard.pose);
            match (&mut inst.fade, &shared.fade) {
                (Some(f), Some(into)) => {
                    f.time = sample::clip_time(f.time + self.dt, into.clip.duration, self.looping);
                    f.elapsed = (f.elapsed + self.dt).rem_euclid(into.seconds);
                    into.clip.sample(f.time, &mut f.ctx, self.blend, &mut shard.pose_b);
                    crossfade_soa(&shard.pose, &shard.pose_b, f.elapsed / into.seconds, &mut shard.pose_mix);
                    plan.palette(&shard.pose_mix, &mut shard.scratch, pal);
                }
                _ => plan.palette(&shard.pose, &mut shard.scratch, pal),
            }
        }
        shard.dqs.clear();
        if self.dqs {
            shard.dqs.extend(shard.palettes.iter().map(|m| dqs::joint_dq(*m).to_gpu()));
        }
    }
}

/// How long an idle thread polls before blocking: frames come back to back in a benchmark,
/// and waking a blocked thread costs tens of microseconds.
const SPIN: Duration = Duration::from_micros(200);

/// `rx.recv()`, polling for [`SPIN`] first.
fn spin_recv<T>(rx: &Receiver<T>) -> Option<T> {
    let start = Instant::now();
    loop {
        for _ in 0..64 {
            match rx.try_recv() {
                Ok(v) => return Some(v),
                Err(TryRecvError::Empty) => std::hint::spin_loop(),
                Err(TryRecvError::Disconnected) => return None,
            }
        }
        if start.elapsed() > SPIN {
            return rx.recv().ok();
        }
    }
}

/// Persistent worker threads: each takes jobs from its own channel and hands them back.
struct Pool {
    senders: Vec<Sender<Job>>,
    results: Receiver<(Job, bool)>,
    handles: Vec<JoinHandle<()>>,
}

impl Pool {
    fn new(workers: usize, shared: &Arc<Shared>) -> Self {
        let (done, results) = channel();
        let mut senders = Vec::new();
        let mut handles = Vec::new();
        for _ in 0..workers {
            let (tx, rx) = channel::<Job>();
            let (done, shared) = (done.clone(), Arc::clone(shared));
            handles.push(std::thread::spawn(move || {
                while let Some(mut job) = spin_recv(&rx) {
                    // Hand the shard back even if it panicked, so the caller never waits forever.
                    let panicked = catch_unwind(AssertUnwindSafe(|| job.run(&shared))).is_err();
                    if done.send((job, panicked)).is_err() {
                        break;
                    }
                }
            }));
            senders.push(tx);
        }
        Self { senders, results, handles }
    }
}

impl Drop for Pool {
    fn drop(&mut self) {
        // Closing the channels ends the worker loops.
        self.senders.clear();
        for h in self.handles.drain(..) {
            let _ = h.join();
        }
    }
}

impl std::fmt::Debug for Pool {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Pool").field("workers", &self.handles.len()).finish()
    }
}

/// `instances` copies of one skinned mesh node playing one clip, each at its own phase.
#[derive(Debug)]
pub struct Crowd {
    shared: Arc<Shared>,
    /// How LINEAR rotation tracks blend.
    pub blend: RotationBlend,
    /// Wrap at the clip end (otherwise instances stop at the last key).
    pub looping: bool,
    /// Also build every instance's DQS joints ([`Self::dqs_chunks`]).
    pub dqs: bool,
    len: usize,
    /// Instances per shard (the last may have fewer).
    per_shard: usize,
    shards: Vec<Shard>,
    pool: Option<Pool>,
}

impl Crowd {
    /// A crowd of `mesh_node` (skinned by `skin`) playing clip `clip` of `scene`; instance `k`
    /// starts at `frac(k · 0.618034) · duration`, looping, with slerp. Palettes are computed
    /// once at creation.
    pub fn new(scene: &Scene, skin: usize, mesh_node: usize, clip: usize, instances: usize) -> Self {
        Self::build(scene, skin, mesh_node, clip, None, instances)
    }

    /// [`Self::new`], with every odd instance crossfading from `clip` into clip `into` over
    /// `seconds` (both clips keep playing; the fade restarts when it ends, so it is always
    /// under way). Instance `k`'s fade starts `frac(k · 0.618034) · seconds` in.
    pub fn with_crossfade(
        scene: &Scene,
        skin: usize,
        mesh_node: usize,
        (clip, into, seconds): (usize, usize, f32),
        instances: usize,
    ) -> Self {
        Self::build(scene, skin, mesh_node, clip, Some((into, seconds.max(1e-3))), instances)
    }

    fn build(
        scene: &Scene,
        skin: usize,
        mesh_node: usize,
        clip: usize,
        fade: Option<(usize, f32)>,
        instances: usize,
    ) -> Self {
        let plan = SkinPlan::new(scene, skin, mesh_node);
        let clip = PackedClip::new(&scene.clips[clip], &plan);
        let fade =
            fade.map(|(index, seconds)| FadeClip { clip: PackedClip::new(&scene.clips[index], &plan), index, seconds });
        let list = (0..instances)
            .map(|k| {
                let phase = (k as f32 * PHASE_STEP).fract();
                Instance {
                    time: phase * clip.duration,
                    ctx: clip.context(),
                    fade: fade.as_ref().filter(|_| k % 2 == 1).map(|f| FadeState {
                        time: phase * f.clip.duration,
                        ctx: f.clip.context(),
                        elapsed: phase * f.seconds,
                    }),
                }
            })
            .collect();
        let shard = Shard::new(&plan, list, vec![Mat4::IDENTITY; instances * plan.joint_count()]);
        let mut crowd = Self {
            shared: Arc::new(Shared { plan, clip, fade }),
            blend: RotationBlend::Slerp,
            looping: true,
            dqs: false,
            len: instances,
            per_shard: instances.max(1),
            shards: vec![shard],
            pool: None,
        };
        crowd.step(0.0, 1);
        crowd
    }

    /// Number of instances.
    pub fn len(&self) -> usize {
        self.len
    }

    /// True when the crowd has no instances.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Joints per instance.
    pub fn joint_count(&self) -> usize {
        self.shared.plan.joint_count()
    }

    /// The plan every instance shares.
    pub fn plan(&self) -> &SkinPlan {
        &self.shared.plan
    }

    /// The packed clip every instance plays.
    pub fn clip(&self) -> &PackedClip {
        &self.shared.clip
    }

    /// Clip time of instance `i` (seconds).
    pub fn time(&self, i: usize) -> f32 {
        self.shards[i / self.per_shard].instances[i % self.per_shard].time
    }

    /// Instance `i`'s crossfade, if it has one: (incoming clip, its time, the incoming
    /// weight), as of the last [`Self::step`].
    pub fn fade(&self, i: usize) -> Option<(usize, f32, f32)> {
        let f = self.shared.fade.as_ref()?;
        let s = self.shards[i / self.per_shard].instances[i % self.per_shard].fade.as_ref()?;
        Some((f.index, s.time, s.elapsed / f.seconds))
    }

    /// Every instance's joint palette in instance order, as contiguous runs (one per thread).
    pub fn lbs_chunks(&self) -> impl Iterator<Item = &[Mat4]> {
        self.shards.iter().map(|s| s.palettes.as_slice())
    }

    /// The same for the DQS joints (empty unless [`Self::dqs`] was set for the last step).
    pub fn dqs_chunks(&self) -> impl Iterator<Item = &[GpuJointDq]> {
        self.shards.iter().map(|s| s.dqs.as_slice())
    }

    /// Joint palette of instance `i` as of the last [`Self::step`].
    pub fn palette(&self, i: usize) -> &[Mat4] {
        let j = self.joint_count();
        let k = i % self.per_shard;
        &self.shards[i / self.per_shard].palettes[k * j..(k + 1) * j]
    }

    /// Advances every instance by `dt` seconds (negative plays backwards) and recomputes its
    /// palette, on `threads` threads (the calling one included; extra threads are started on
    /// the first call with that count and then kept).
    pub fn step(&mut self, dt: f32, threads: usize) {
        let threads = threads.clamp(1, self.len.max(1));
        if self.shards.len() != threads {
            self.reshard(threads);
        }
        let (blend, looping, dqs) = (self.blend, self.looping, self.dqs);
        let job = |index, shard| Job { index, shard, dt, blend, looping, dqs };
        if threads == 1 {
            let mut j = job(0, std::mem::take(&mut self.shards[0]));
            j.run(&self.shared);
            self.shards[0] = j.shard;
            return;
        }
        let pool = self.pool.get_or_insert_with(|| Pool::new(threads - 1, &self.shared));
        for (i, tx) in pool.senders.iter().enumerate() {
            tx.send(job(i + 1, std::mem::take(&mut self.shards[i + 1]))).expect("animation worker exited");
        }
        let mut own = job(0, std::mem::take(&mut self.shards[0]));
        own.run(&self.shared);
        self.shards[0] = own.shard;
        let mut panicked = false;
        for _ in 1..threads {
            let (j, p) = spin_recv(&pool.results).expect("animation worker exited");
            panicked |= p;
            self.shards[j.index] = j.shard;
        }
        assert!(!panicked, "animation worker panicked");
    }

    /// Regroups the instances into `threads` shards and restarts the pool to match.
    fn reshard(&mut self, threads: usize) {
        self.pool = None;
        let joints = self.joint_count();
        let (mut instances, mut palettes) = (Vec::with_capacity(self.len), Vec::with_capacity(self.len * joints));
        for s in self.shards.drain(..) {
            instances.extend(s.instances);
            palettes.extend(s.palettes);
        }
        self.per_shard = self.len.div_ceil(threads).max(1);
        let plan = &self.shared.plan;
        let mut pals = palettes.chunks(self.per_shard * joints.max(1));
        self.shards = instances
            .chunks(self.per_shard)
            .map(|c| Shard::new(plan, c.to_vec(), pals.next().map(<[Mat4]>::to_vec).unwrap_or_default()))
            .collect();
        if self.shards.is_empty() {
            self.shards.push(Shard::new(plan, Vec::new(), Vec::new()));
        }
    }

    /// Largest absolute difference between instance `i`'s palette and the reference path
    /// ([`sample::sample_clip`] → [`blend::blend_poses`] for a crossfading instance →
    /// [`pose::global_matrices`] → [`pose::joint_palette`]).
    pub fn reference_error(&self, scene: &Scene, skin: usize, mesh_node: usize, clip: usize, i: usize) -> f32 {
        let c = &scene.clips[clip];
        let rest = pose::rest_pose(scene);
        let mut local = rest.clone();
        sample::sample_clip(c, self.time(i), &mut SampleContext::new(c), self.blend, &mut local);
        if let Some((into, time, w)) = self.fade(i) {
            let c = &scene.clips[into];
            let mut b = rest.clone();
            sample::sample_clip(c, time, &mut SampleContext::new(c), self.blend, &mut b);
            let a = std::mem::take(&mut local);
            blend::blend_poses(&[(1.0 - w, &a), (w, &b)], &rest, &mut local);
        }
        let (mut globals, mut palette) = (Vec::new(), Vec::new());
        pose::global_matrices(scene, &local, &mut globals);
        pose::joint_palette(scene, skin, mesh_node, &globals, &mut palette);
        palette
            .iter()
            .zip(self.palette(i))
            .map(|(a, b)| (*a - *b).to_cols_array().iter().fold(0.0f32, |m, v| m.max(v.abs())))
            .fold(0.0, f32::max)
    }
}

/// What `sinew bench anim` runs.
#[derive(Clone, Debug, PartialEq)]
pub struct AnimBenchOptions {
    /// A glTF file with a skinned mesh and at least one clip.
    pub model: PathBuf,
    /// Clip name; `None` takes the first clip.
    pub clip: Option<String>,
    pub instances: usize,
    /// Threads including the calling one (1 = single-threaded).
    pub threads: usize,
    /// Timed frames (after a warm-up of a tenth as many, at least 10).
    pub frames: usize,
}

impl AnimBenchOptions {
    /// 1000 instances, 1 thread, 300 frames, the first clip.
    pub fn new(model: impl Into<PathBuf>) -> Self {
        Self { model: model.into(), clip: None, instances: 1000, threads: 1, frames: 300 }
    }
}

/// Timings of one [`run_anim_bench`].
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct AnimBenchReport {
    pub model: String,
    pub clip: String,
    pub instances: usize,
    pub threads: usize,
    pub frames: usize,
    /// Joints of the skin, per instance.
    pub joints: usize,
    /// Milliseconds per frame for all instances.
    pub ms_median: f64,
    pub ms_p10: f64,
    pub ms_p90: f64,
    pub ms_mean: f64,
    /// `instances × joints` palettes matrices per second at the median frame time.
    pub joints_per_second: f64,
    /// Largest palette difference to the reference path over a few instances at the end,
    /// divided by the model's size (the longest inverse-bind translation, at least 1): both
    /// paths round in f32, and palette translations are differences of values that large.
    pub max_rel_error: f32,
}

impl AnimBenchReport {
    /// The report as JSON (every field, by name).
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::to_value(self).unwrap_or_else(|e| json!({ "error": e.to_string() }))
    }

    /// One human-readable line.
    pub fn summary(&self) -> String {
        format!(
            "{} '{}': {} instances × {} joints, {} thread(s): median {:.3} ms/frame (p10 {:.3}, p90 {:.3}), {:.1} M joints/s, max rel. error vs reference {:.1e}",
            self.model,
            self.clip,
            self.instances,
            self.joints,
            self.threads,
            self.ms_median,
            self.ms_p10,
            self.ms_p90,
            self.joints_per_second / 1e6,
            self.max_rel_error
        )
    }
}

/// The most [`AnimBenchReport::max_rel_error`] may be: both paths round in f32 (about 6e-8
/// per operation), and a joint chain of a few dozen products stays well below this; a wrong
/// fast path (a key off by one, a lost sign) is off by far more.
pub const MAX_REL_ERROR: f32 = 1e-5;

/// Fails when the fast path strays from the reference by more than [`MAX_REL_ERROR`] (or
/// gives NaN): a timing of wrong palettes is worth nothing.
pub fn check_rel_error(max_rel_error: f32) -> Result<(), String> {
    if max_rel_error <= MAX_REL_ERROR {
        Ok(())
    } else {
        Err(format!(
            "packed palettes differ from the reference path by {max_rel_error:e} of the model size (bound {MAX_REL_ERROR:e})"
        ))
    }
}

/// Loads the model and times [`Crowd::step`] at 1/60 s per frame. Fails when the palettes
/// it timed differ from the reference path by more than [`MAX_REL_ERROR`].
pub fn run_anim_bench(opts: &AnimBenchOptions) -> Result<AnimBenchReport, String> {
    let scene = crate::scene::import_file(&opts.model).map_err(|e| format!("{}: {e}", opts.model.display()))?;
    let (mesh_node, skin) = scene
        .mesh_nodes()
        .find_map(|n| scene.nodes[n].skin.map(|s| (n, s)))
        .ok_or_else(|| format!("{}: no skinned mesh node", opts.model.display()))?;
    let clip = match &opts.clip {
        None if scene.clips.is_empty() => return Err(format!("{}: no animation clips", opts.model.display())),
        None => 0,
        Some(name) => scene.clips.iter().position(|c| &c.name == name).ok_or_else(|| {
            let names: Vec<&str> = scene.clips.iter().map(|c| c.name.as_str()).collect();
            format!("{}: no clip named '{name}' (clips: {})", opts.model.display(), names.join(", "))
        })?,
    };
    if opts.instances == 0 || opts.frames == 0 {
        return Err("instances and frames must be at least 1".into());
    }
    let threads = opts.threads.max(1);
    let mut crowd = Crowd::new(&scene, skin, mesh_node, clip, opts.instances);
    let dt = 1.0 / 60.0;
    for _ in 0..(opts.frames / 10).max(10) {
        crowd.step(dt, threads);
    }
    let mut ms: Vec<f64> = (0..opts.frames)
        .map(|_| {
            let t0 = Instant::now();
            crowd.step(dt, threads);
            t0.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    ms.sort_by(f64::total_cmp);
    let pick = |p: f64| ms[((ms.len() - 1) as f64 * p).round() as usize];
    let ms_median = pick(0.5);
    let joints = crowd.joint_count();
    let checked = opts.instances.min(8);
    let size = scene.skins[skin].inverse_bind.iter().map(|m| m.w_axis.truncate().length()).fold(1.0, f32::max);
    let max_rel_error = (0..checked)
        .map(|i| crowd.reference_error(&scene, skin, mesh_node, clip, i * opts.instances / checked))
        .fold(0.0, f32::max)
        / size;
    check_rel_error(max_rel_error)?;
    Ok(AnimBenchReport {
        model: opts.model.file_name().map(|f| f.to_string_lossy().into_owned()).unwrap_or_default(),
        clip: scene.clips[clip].name.clone(),
        instances: opts.instances,
        threads,
        frames: opts.frames,
        joints,
        ms_median,
        ms_p10: pick(0.1),
        ms_p90: pick(0.9),
        ms_mean: ms.iter().sum::<f64>() / ms.len() as f64,
        joints_per_second: (opts.instances * joints) as f64 / (ms_median / 1e3),
        max_rel_error,
    })
}

#[cfg(test)]
mod crowd_tests {
    use super::*;

    /// On CI a missing model fails the test (see [`crate::anim::shared_sample`]).
    fn fox(skipped: &str) -> Option<Scene> {
        let p = crate::anim::shared_sample("Fox.glb", skipped)?;
        Some(crate::scene::import_file(&p).unwrap())
    }

    #[test]
    fn threads_give_the_same_palettes_as_one_thread() {
        let Some(scene) = fox("the threads-vs-one-thread test") else { return };
        let (mesh, skin) = scene.mesh_nodes().find_map(|n| scene.nodes[n].skin.map(|s| (n, s))).unwrap();
        let mut one = Crowd::new(&scene, skin, mesh, 1, 37);
        let mut many = Crowd::new(&scene, skin, mesh, 1, 37);
        for (frame, threads) in [1, 2, 3, 2, 5, 1, 4].into_iter().cycle().take(40).enumerate() {
            let dt = if frame % 9 == 8 { -0.3 } else { 1.0 / 60.0 };
            one.step(dt, 1);
            many.step(dt, threads);
            for i in 0..one.len() {
                assert_eq!(one.time(i), many.time(i));
                assert_eq!(one.palette(i), many.palette(i), "frame {frame}, {threads} threads, instance {i}");
            }
        }
        let scale = scene.skins[skin].inverse_bind.iter().map(|m| m.w_axis.truncate().length()).fold(1.0, f32::max);
        for i in 0..many.len() {
            let err = many.reference_error(&scene, skin, mesh, 1, i);
            assert!(err < 1e-5 * scale, "instance {i}: {err}");
        }
    }

    #[test]
    fn soa_crossfade_is_the_blend_of_two_layers() {
        use crate::scene::Transform;
        use glam::{Quat, Vec3};
        // Lane 1's second rotation is the first one's antipode turned a little: it must be
        // flipped before summing (the sign rule), not cancel.
        let t = |i: f32, flip: f32| Transform {
            translation: Vec3::new(i, 2.0 - i, 0.5 * i),
            rotation: Quat::from_rotation_y(0.3 + i) * Quat::from_rotation_x(i * 0.7) * flip,
            scale: Vec3::new(1.0 + 0.1 * i, 1.0, 0.9),
        };
        let (mut a, mut b) = ([SoaTransform::IDENTITY; 2], [SoaTransform::IDENTITY; 2]);
        let (mut la, mut lb) = (Vec::new(), Vec::new());
        for s in 0..8 {
            let (x, y) = (t(s as f32 * 0.4, 1.0), t(s as f32 * 0.4 + 0.25, if s == 1 { -1.0 } else { 1.0 }));
            a[s / 4].set_lane(s % 4, &x);
            b[s / 4].set_lane(s % 4, &y);
            la.push(x);
            lb.push(y);
        }
        for w in [0.0, 0.3, 0.5, 0.9] {
            let mut out = [SoaTransform::IDENTITY; 2];
            crossfade_soa(&a, &b, w, &mut out);
            let mut expected = Vec::new();
            blend::blend_poses(&[(1.0 - w, &la), (w, &lb)], &la, &mut expected);
            for (s, e) in expected.iter().enumerate() {
                let got = out[s / 4].lane(s % 4);
                assert!(got.translation.abs_diff_eq(e.translation, 1e-6), "w {w} slot {s}");
                assert!(got.scale.abs_diff_eq(e.scale, 1e-6), "w {w} slot {s}");
                assert!(Vec4::from(got.rotation).abs_diff_eq(Vec4::from(e.rotation), 1e-6), "w {w} slot {s}");
                assert!((got.rotation.length() - 1.0).abs() < 1e-6);
            }
        }
    }

    #[test]
    fn crossfading_instances_match_the_reference_blend() {
        let Some(scene) = fox("the crowd crossfade test") else { return };
        let (mesh, skin) = scene.mesh_nodes().find_map(|n| scene.nodes[n].skin.map(|s| (n, s))).unwrap();
        // Walk into Run on odd instances, over 0.8 s.
        let mut fading = Crowd::with_crossfade(&scene, skin, mesh, (1, 2, 0.8), 9);
        let mut plain = Crowd::new(&scene, skin, mesh, 1, 9);
        let scale = scene.skins[skin].inverse_bind.iter().map(|m| m.w_axis.truncate().length()).fold(1.0, f32::max);
        for frame in 0..30 {
            fading.step(1.0 / 30.0, 1 + frame % 3);
            plain.step(1.0 / 30.0, 1);
            for i in 0..fading.len() {
                let err = fading.reference_error(&scene, skin, mesh, 1, i);
                assert!(err < 1e-5 * scale, "frame {frame} instance {i}: {err}");
                match fading.fade(i) {
                    None => {
                        assert!(i % 2 == 0);
                        assert_eq!(fading.palette(i), plain.palette(i), "instance {i} does not fade");
                    }
                    Some((into, _, w)) => {
                        assert!(i % 2 == 1 && into == 2 && (0.0..1.0).contains(&w), "instance {i}: {w}");
                        if w > 0.05 {
                            assert_ne!(fading.palette(i), plain.palette(i), "instance {i} fades with weight {w}");
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn bench_reports_every_field() {
        let Some(p) = crate::anim::shared_sample("CesiumMan.glb", "the bench report test") else { return };
        let opts = AnimBenchOptions { instances: 10, frames: 5, threads: 2, ..AnimBenchOptions::new(&p) };
        let r = run_anim_bench(&opts).unwrap();
        let j = r.to_json();
        for key in
            ["ms_median", "ms_p10", "ms_p90", "joints_per_second", "instances", "threads", "model", "clip", "joints"]
        {
            assert!(j.get(key).is_some(), "missing {key}");
        }
        assert_eq!((r.joints, r.instances, r.threads), (19, 10, 2));
        assert!(r.ms_p10 <= r.ms_median && r.ms_median <= r.ms_p90);
        assert!(r.max_rel_error <= MAX_REL_ERROR, "fast path off by {} of the model size", r.max_rel_error);
        let bad = AnimBenchOptions { clip: Some("nope".into()), ..opts };
        assert!(run_anim_bench(&bad).unwrap_err().contains("Anim_0"));
    }

    #[test]
    fn bench_refuses_palettes_off_the_reference() {
        assert!(check_rel_error(0.0).is_ok() && check_rel_error(MAX_REL_ERROR).is_ok());
        assert!(check_rel_error(2.0 * MAX_REL_ERROR).unwrap_err().contains("bound"));
        assert!(check_rel_error(f32::NAN).is_err(), "NaN must not pass");
    }

    #[test]
    fn bench_on_the_project_model_is_within_the_bound() {
        // Runs without ../shared: the error bound is checked on every machine.
        let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("assets").join(crate::assets::TENTACLE_MODEL);
        let opts = AnimBenchOptions { instances: 16, frames: 20, threads: 2, ..AnimBenchOptions::new(&p) };
        let r = run_anim_bench(&opts).unwrap();
        eprintln!("{}", r.summary());
        assert!(r.max_rel_error <= MAX_REL_ERROR, "{}", r.max_rel_error);
    }
}
