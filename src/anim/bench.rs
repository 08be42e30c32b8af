//! Many animated instances of one skinned model per frame (a crowd), and the benchmark
//! behind `sinew bench anim`.
//!
//! Each frame every instance advances its own clock, samples its own [`PackedContext`] and
//! produces its joint palette: sample → local TRS → globals → `inverse(global(mesh)) ·
//! global(joint) · inverseBind(joint)`, split over threads by contiguous chunks of instances.

use std::path::PathBuf;
use std::time::Instant;

use glam::Mat4;
use serde_json::json;

use super::pose::{self, PoseScratch, SkinPlan, SoaTransform};
use super::sample::{self, PackedClip, PackedContext, RotationBlend, SampleContext};
use crate::scene::Scene;

/// Golden-ratio spacing of the instances' start phases, so no two look alike.
const PHASE_STEP: f32 = 0.618_034;

/// One instance's playback state.
#[derive(Clone, Debug)]
struct Instance {
    /// Clip time in seconds.
    time: f32,
    ctx: PackedContext,
}

/// Per-thread working buffers.
#[derive(Clone, Debug)]
struct Worker {
    pose: Vec<SoaTransform>,
    scratch: PoseScratch,
}

/// `instances` copies of one skinned mesh node playing one clip, each at its own phase.
#[derive(Clone, Debug)]
pub struct Crowd {
    plan: SkinPlan,
    clip: PackedClip,
    /// How LINEAR rotation tracks blend.
    pub blend: RotationBlend,
    /// Wrap at the clip end (otherwise instances stop at the last key).
    pub looping: bool,
    instances: Vec<Instance>,
    /// `instances × joints` matrices, instance-major.
    palettes: Vec<Mat4>,
    workers: Vec<Worker>,
}

impl Crowd {
    /// A crowd of `mesh_node` (skinned by `skin`) playing clip `clip` of `scene`; instance `k`
    /// starts at `frac(k · 0.618034) · duration`, looping, with slerp.
    pub fn new(scene: &Scene, skin: usize, mesh_node: usize, clip: usize, instances: usize) -> Self {
        let plan = SkinPlan::new(scene, skin, mesh_node);
        let clip = PackedClip::new(&scene.clips[clip], &plan);
        let instances = (0..instances)
            .map(|k| Instance { time: (k as f32 * PHASE_STEP).fract() * clip.duration, ctx: clip.context() })
            .collect::<Vec<_>>();
        let palettes = vec![Mat4::IDENTITY; instances.len() * plan.joint_count()];
        let mut crowd = Self {
            plan,
            clip,
            blend: RotationBlend::Slerp,
            looping: true,
            instances,
            palettes,
            workers: Vec::new(),
        };
        crowd.step(0.0, 1);
        crowd
    }

    /// Number of instances.
    pub fn len(&self) -> usize {
        self.instances.len()
    }

    /// True when the crowd has no instances.
    pub fn is_empty(&self) -> bool {
        self.instances.is_empty()
    }

    /// Joints per instance.
    pub fn joint_count(&self) -> usize {
        self.plan.joint_count()
    }

    /// The plan every instance shares.
    pub fn plan(&self) -> &SkinPlan {
        &self.plan
    }

    /// The packed clip every instance plays.
    pub fn clip(&self) -> &PackedClip {
        &self.clip
    }

    /// Clip time of instance `i` (seconds).
    pub fn time(&self, i: usize) -> f32 {
        self.instances[i].time
    }

    /// Joint palette of instance `i` as of the last [`Self::step`].
    pub fn palette(&self, i: usize) -> &[Mat4] {
        let j = self.plan.joint_count();
        &self.palettes[i * j..(i + 1) * j]
    }

    /// All palettes, instance-major (ready to upload as one buffer).
    pub fn palettes(&self) -> &[Mat4] {
        &self.palettes
    }

    /// Advances every instance by `dt` seconds (negative plays backwards) and recomputes
    /// its palette, using up to `threads` threads (the calling one included).
    pub fn step(&mut self, dt: f32, threads: usize) {
        let n = self.instances.len();
        let joints = self.plan.joint_count();
        let threads = threads.clamp(1, n.max(1));
        while self.workers.len() < threads {
            self.workers.push(Worker { pose: self.plan.rest_pose().to_vec(), scratch: self.plan.scratch() });
        }
        if n == 0 || joints == 0 {
            return;
        }
        let per = n.div_ceil(threads);
        let (plan, clip, blend, looping) = (&self.plan, &self.clip, self.blend, self.looping);
        let work = move |insts: &mut [Instance], pals: &mut [Mat4], w: &mut Worker| {
            for (inst, pal) in insts.iter_mut().zip(pals.chunks_exact_mut(joints)) {
                inst.time = sample::clip_time(inst.time + dt, clip.duration, looping);
                clip.sample(inst.time, &mut inst.ctx, blend, &mut w.pose);
                plan.palette(&w.pose, &mut w.scratch, pal);
            }
        };
        let mut chunks = self
            .instances
            .chunks_mut(per)
            .zip(self.palettes.chunks_mut(per * joints))
            .zip(self.workers.iter_mut());
        let Some(((insts, pals), w)) = chunks.next() else { return };
        if threads == 1 {
            work(insts, pals, w);
            return;
        }
        std::thread::scope(|s| {
            for ((i, p), w) in chunks {
                s.spawn(move || work(i, p, w));
            }
            work(insts, pals, w);
        });
    }

    /// Largest absolute difference between instance `i`'s palette and the reference path
    /// ([`sample::sample_clip`] → [`pose::global_matrices`] → [`pose::joint_palette`]).
    pub fn reference_error(&self, scene: &Scene, skin: usize, mesh_node: usize, clip: usize, i: usize) -> f32 {
        let c = &scene.clips[clip];
        let mut local = pose::rest_pose(scene);
        sample::sample_clip(c, self.time(i), &mut SampleContext::new(c), self.blend, &mut local);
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
    /// Largest palette difference to the reference path over a few instances at the end.
    pub max_error: f32,
}

impl AnimBenchReport {
    /// The report as JSON (every field, by name).
    pub fn to_json(&self) -> serde_json::Value {
        serde_json::to_value(self).unwrap_or_else(|e| json!({ "error": e.to_string() }))
    }

    /// One human-readable line.
    pub fn summary(&self) -> String {
        format!(
            "{} '{}': {} instances × {} joints, {} thread(s): median {:.3} ms/frame (p10 {:.3}, p90 {:.3}), {:.1} M joints/s, max error {:.1e}",
            self.model,
            self.clip,
            self.instances,
            self.joints,
            self.threads,
            self.ms_median,
            self.ms_p10,
            self.ms_p90,
            self.joints_per_second / 1e6,
            self.max_error
        )
    }
}

/// Loads the model and times [`Crowd::step`] at 1/60 s per frame.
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
    let max_error = (0..checked)
        .map(|i| crowd.reference_error(&scene, skin, mesh_node, clip, i * opts.instances / checked))
        .fold(0.0, f32::max);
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
        max_error,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample_path(name: &str) -> Option<PathBuf> {
        let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/samples/gltf").join(name);
        if p.exists() {
            Some(p)
        } else {
            eprintln!("note: {} missing; skipped", p.display());
            None
        }
    }

    #[test]
    #[ignore]
    fn bench_anim_report() {
        for model in ["Fox.glb", "CesiumMan.glb"] {
            let Some(path) = sample_path(model) else { return };
            for (instances, threads) in [(1000, 1), (1000, 2), (100, 1)] {
                let opts = AnimBenchOptions { instances, threads, ..AnimBenchOptions::new(&path) };
                let r = run_anim_bench(&opts).unwrap();
                println!("{}", r.summary());
            }
        }
    }
}
#[cfg(test)]
mod probe {
    use super::*;
    #[test]
    #[ignore]
    fn probe_err() {
        for m in ["Fox.glb", "CesiumMan.glb"] {
        let p = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../shared/samples/gltf").join(m);
        let scene = crate::scene::import_file(&p).unwrap();
        let (mesh, skin) = scene.mesh_nodes().find_map(|n| scene.nodes[n].skin.map(|s| (n, s))).unwrap();
        for blend in [RotationBlend::Slerp, RotationBlend::Nlerp] {
        let mut crowd = Crowd::new(&scene, skin, mesh, 0, 50);
        crowd.blend = blend;
        crowd.step(0.01, 1);
        let mut worst = (0.0f32, 0.0f32, 0.0f32);
        for i in 0..50 {
            let c = &scene.clips[0];
            let mut local = pose::rest_pose(&scene);
            sample::sample_clip(c, crowd.time(i), &mut SampleContext::new(c), blend, &mut local);
            let (mut g, mut pal) = (Vec::new(), Vec::new());
            pose::global_matrices(&scene, &local, &mut g);
            pose::joint_palette(&scene, skin, mesh, &g, &mut pal);
            // f64 truth from the same locals
            let mut gd = vec![glam::DMat4::IDENTITY; scene.nodes.len()];
            for &n in &scene.order { let l = local[n].to_mat4().as_dmat4(); gd[n] = match scene.nodes[n].parent { Some(pp) => gd[pp] * l, None => l }; }
            let inv = gd[mesh].inverse();
            for (k, (&j, ibm)) in scene.skins[skin].joints.iter().zip(&scene.skins[skin].inverse_bind).enumerate() {
                let t = inv * gd[j] * ibm.as_dmat4();
                let e = |m: Mat4| (m.as_dmat4() - t).w_axis.abs().max_element();
                let plan = crowd.plan();
                let mut soa = plan.rest_pose().to_vec();
                for (sl, &nd) in plan.slot_nodes().iter().enumerate() { soa[sl/4].set_lane(sl%4, &local[nd]); }
                let mut sc = plan.scratch(); let mut out = vec![Mat4::IDENTITY; plan.joint_count()];
                plan.palette(&soa, &mut sc, &mut out);
                if i < 3 && k < 24 && (e(pal[k]) > 1e-5 || e(crowd.palette(i)[k]) > 1e-5) { println!("  pose-stage-only err {:.2e}", e(out[k])); }
                if i < 3 && k < 24 && (e(pal[k]) > 1e-5 || e(crowd.palette(i)[k]) > 1e-5) { println!("  inst {i} joint {k}: ref err {:.2e} fast err {:.2e}", e(pal[k]), e(crowd.palette(i)[k])); }
            }
            for (a, b) in pal.iter().zip(crowd.palette(i)) {
                let d = *a - *b;
                let rot = d.x_axis.abs().max_element().max(d.y_axis.abs().max_element()).max(d.z_axis.abs().max_element());
                let tr = d.w_axis.abs().max_element();
                let mag = a.w_axis.abs().max_element();
                if rot > worst.0 { worst.0 = rot; }
                if tr > worst.1 { worst.1 = tr; worst.2 = mag; }
            }
        }
        println!("{m} {blend:?}: rot err {:.2e} trans err {:.2e} at |t| {}", worst.0, worst.1, worst.2);
        }
        let ibm_mag = scene.skins[skin].inverse_bind.iter().map(|m| m.w_axis.abs().max_element()).fold(0.0f32, f32::max);
        println!("  max ibm translation {ibm_mag}");
        }
    }
}
