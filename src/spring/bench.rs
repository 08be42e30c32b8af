//! `sinew bench springs`: the spring bones' cost for a crowd, ms per frame for N characters of
//! `joints` spring joints (chains of 10 under one root) and `colliders` colliders each, on 1
//! and 2 threads, each root swaying at its own phase. A frame runs the steps of the fixed
//! 1/120 s step that fall in it at the frame rate asked ([`SpringClock`], as the viewer
//! does): two at 60 frames per second (the CLI's default, the viewer's rate), one at 120.
//! The crowd path ([`super::crowd`]) is timed with each character's root matrix made for
//! each step of the frame (its input), then the frame's steps in one pass; the exact job ([`SpringRig::step`]) on one thread beside it, with each
//! character's whole pose composed (it needs it).

use std::time::Instant;

use glam::{Mat4, Quat, Vec3};
use rayon::prelude::*;

use super::clock::SpringClock;
use super::crowd::{CrowdRig, LANES, Lane};
pub use super::fan::ColliderLayout;
use super::fan::{CHAIN, bench_scene, bench_springs};
use super::{DEFAULT_STEP, SpringRig, SpringState};
use crate::anim::pose;
use crate::scene::{Scene, Transform};

/// What `--json` prints.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SpringBenchReport {
    pub characters: usize,
    pub joints: usize,
    pub colliders: usize,
    /// Where the colliders sit (`near`: where no chain's bound rules one out).
    pub collider_layout: ColliderLayout,
    /// Frames per second, and the 1/120 s steps a frame ran on average at that rate.
    pub fps: f64,
    pub steps_per_frame: f64,
    /// The crowd path (packed lanes), ms per frame.
    pub ms_1_thread: f64,
    pub ms_2_threads: f64,
    /// The fastest frame of each (on a shared machine, the one least disturbed).
    pub ms_1_thread_min: f64,
    pub ms_2_threads_min: f64,
    /// The one thread's CPU time per frame (`CLOCK_THREAD_CPUTIME_ID`; null off Unix): the
    /// work without the time the thread waited for a core on a busy machine.
    pub cpu_ms_1_thread: Option<f64>,
    /// The lanes: e.g. `8 × f64`.
    pub lanes: String,
    /// The exact f64 job, one character at a time, on 1 thread (pose included; null where
    /// not asked for).
    pub exact_ms_1_thread: Option<f64>,
}

/// One character: its pose buffers and spring state.
struct Character {
    local: Vec<Transform>,
    globals: Vec<glam::Mat4>,
    state: SpringState,
    index: usize,
}

/// Character `i`'s root at time `t`.
fn sway(i: usize, t: f32) -> Transform {
    let s = t + i as f32 * 0.37;
    Transform {
        translation: Vec3::new(0.3 * (3.0 * s).sin(), 0.0, 0.2 * (2.0 * s).cos()),
        rotation: Quat::from_rotation_y(0.7 * (1.3 * s).sin()),
        ..Transform::IDENTITY
    }
}

fn frame(scene: &Scene, rig: &SpringRig, chars: &mut [Character], t: f32) {
    chars.par_iter_mut().for_each(|c| {
        c.local[0] = sway(c.index, t);
        pose::global_matrices(scene, &c.local, &mut c.globals);
        rig.step(scene, &mut c.state, &mut c.local, &mut c.globals, DEFAULT_STEP);
    });
}

/// The step times of frame `f` at `fps` frames per second (a frame at time f / fps).
fn steps_of(clock: &mut SpringClock, f: usize, fps: f64) -> Vec<f64> {
    let plan = clock.plan(None, f as f64 / fps);
    plan.reset_at.into_iter().chain(plan.steps).collect()
}

/// The exact job: ms per frame over `frames` frames (after as many warm-up frames).
fn time_exact(scene: &Scene, rig: &SpringRig, characters: usize, frames: usize, fps: f64) -> Result<f64, String> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(1).build().map_err(|e| e.to_string())?;
    let mut chars: Vec<Character> = (0..characters)
        .map(|i| Character { local: pose::rest_pose(scene), globals: Vec::new(), state: rig.state(), index: i })
        .collect();
    let mut clock = SpringClock::new(DEFAULT_STEP);
    let mut run =
        |f: usize| steps_of(&mut clock, f, fps).into_iter().for_each(|t| frame(scene, rig, &mut chars, t as f32));
    pool.install(|| (0..frames).for_each(&mut run));
    let start = Instant::now();
    pool.install(|| (frames..2 * frames).for_each(&mut run));
    Ok(start.elapsed().as_secs_f64() * 1e3 / frames as f64)
}

/// The calling thread's CPU time so far in ns (`CLOCK_THREAD_CPUTIME_ID`; None off Unix).
fn thread_cpu_ns() -> Option<u64> {
    #[cfg(unix)]
    return cpu_clock_ns(libc::CLOCK_THREAD_CPUTIME_ID);
    #[cfg(not(unix))]
    None
}

/// The CPU time every thread of this process has run so far in ns
/// (`CLOCK_PROCESS_CPUTIME_ID`; None off Unix): `bench skin`'s `cpu` stage.
pub fn process_cpu_ns() -> Option<u64> {
    #[cfg(unix)]
    return cpu_clock_ns(libc::CLOCK_PROCESS_CPUTIME_ID);
    #[cfg(not(unix))]
    None
}

#[cfg(unix)]
fn cpu_clock_ns(clock: libc::clockid_t) -> Option<u64> {
    let mut t = libc::timespec { tv_sec: 0, tv_nsec: 0 };
    // SAFETY: `t` is a valid, writable timespec for the call.
    let ok = unsafe { libc::clock_gettime(clock, &mut t) } == 0;
    ok.then(|| t.tv_sec as u64 * 1_000_000_000 + t.tv_nsec as u64)
}

/// What [`time_crowd`] measured, in ms per frame.
struct CrowdTimes {
    mean: f64,
    fastest: f64,
    /// The pool's one thread's CPU time (1 thread only).
    cpu: Option<f64>,
    steps_per_frame: f64,
}

/// The crowd path on `threads` threads: each step of a frame, every character's root matrix
/// at the step's time (the crowd's only input here), then the frame's steps in one pass.
fn time_crowd(
    rig: &CrowdRig,
    characters: usize,
    frames: usize,
    threads: usize,
    fps: f64,
) -> Result<CrowdTimes, String> {
    let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().map_err(|e| e.to_string())?;
    if rig.inputs != [0] {
        return Err(format!("the bench rig's inputs are nodes {:?}, not the root alone", rig.inputs));
    }
    let mut crowd = rig.crowd(characters);
    let mut inputs = Vec::new();
    let mut clock = SpringClock::new(DEFAULT_STEP);
    let mut steps = 0;
    // A frame: every character's root at each of the frame's step times, then the steps in
    // one pass ([`super::crowd::Crowd::steps`]).
    let mut frame = |f: usize| {
        let times = steps_of(&mut clock, f, fps);
        inputs.resize(times.len() * characters, Mat4::IDENTITY);
        inputs
            .par_iter_mut()
            .enumerate()
            .for_each(|(j, m)| *m = sway(j % characters, times[j / characters] as f32).to_mat4());
        crowd.steps(rig, &inputs, times.len(), DEFAULT_STEP)?;
        steps += if f >= frames { times.len() } else { 0 };
        Ok::<(), String>(())
    };
    pool.install(|| (0..frames).try_for_each(&mut frame))?;
    let mut fastest = f64::INFINITY;
    let start = Instant::now();
    let cpu = pool.install(|| {
        let cpu = thread_cpu_ns();
        (frames..2 * frames).try_for_each(|f| {
            let t = Instant::now();
            frame(f)?;
            fastest = fastest.min(t.elapsed().as_secs_f64() * 1e3);
            Ok::<(), String>(())
        })?;
        let ns = cpu.zip(thread_cpu_ns()).map(|(a, b)| b.saturating_sub(a));
        Ok::<_, String>(ns.filter(|_| threads == 1).map(|ns| ns as f64 * 1e-6 / frames as f64))
    })?;
    let mean = start.elapsed().as_secs_f64() * 1e3 / frames as f64;
    Ok(CrowdTimes { mean, fastest, cpu, steps_per_frame: steps as f64 / frames as f64 })
}

/// What to run: `characters` × `joints` (rounded up to chains of 10) × `colliders` placed as
/// `layout` says, timed over `frames` frames at `fps` frames per second.
#[derive(Clone, Copy, Debug)]
pub struct SpringBench {
    pub characters: usize,
    pub joints: usize,
    pub colliders: usize,
    pub layout: ColliderLayout,
    pub frames: usize,
    pub fps: f64,
    /// Whether to time the exact job too (it takes most of the run).
    pub exact: bool,
}

/// Runs the bench (after as many warm-up frames as timed ones): the crowd path on 1 and 2
/// threads and the exact job on 1.
pub fn run(b: SpringBench) -> Result<SpringBenchReport, String> {
    let SpringBench { characters, joints, colliders, layout, frames, fps, exact } = b;
    if !(fps.is_finite() && fps > 0.0) {
        return Err(format!("--fps {fps}: frames per second must be above 0"));
    }
    let chains = joints.div_ceil(CHAIN).max(1);
    let frames = frames.max(1);
    let scene = bench_scene(chains);
    let rig = SpringRig::with(&scene, &bench_springs(chains, colliders, layout)).map_err(|e| e.to_string())?;
    let crowd = CrowdRig::new(&scene, &rig)?;
    let one = time_crowd(&crowd, characters, frames, 1, fps)?;
    let two = time_crowd(&crowd, characters, frames, 2, fps)?;
    Ok(SpringBenchReport {
        characters,
        joints: chains * CHAIN,
        colliders,
        collider_layout: layout,
        fps,
        steps_per_frame: one.steps_per_frame,
        ms_1_thread: one.mean,
        ms_2_threads: two.mean,
        ms_1_thread_min: one.fastest,
        ms_2_threads_min: two.fastest,
        cpu_ms_1_thread: one.cpu,
        lanes: format!("{LANES} × {}", std::any::type_name::<Lane>()),
        exact_ms_1_thread: if exact { Some(time_exact(&scene, &rig, characters, frames, fps)?) } else { None },
    })
}

#[cfg(test)]
mod tests {
    use super::{ColliderLayout, SpringBench};

    fn bench(characters: usize, joints: usize, colliders: usize, frames: usize, fps: f64) -> SpringBench {
        SpringBench { characters, joints, colliders, layout: ColliderLayout::Body, frames, fps, exact: true }
    }

    #[test]
    fn the_bench_rig_has_the_joints_and_colliders_asked() {
        let r = super::run(bench(3, 40, 10, 2, 120.0)).unwrap();
        assert_eq!((r.characters, r.joints, r.colliders), (3, 40, 10));
        assert!(r.ms_1_thread > 0.0 && r.ms_2_threads > 0.0 && r.exact_ms_1_thread > Some(0.0));
        // The thread's CPU time where Unix gives it: above 0 and at most the frames' wall
        // time (plus the clocks' rounding).
        if cfg!(unix) {
            let cpu = r.cpu_ms_1_thread.expect("the thread's CPU clock is read on Unix");
            assert!(cpu > 0.0 && cpu <= r.ms_1_thread * 1.01 + 1e-3, "{cpu} ms CPU against {} ms", r.ms_1_thread);
        }
        let quick = super::run(SpringBench { exact: false, ..bench(3, 40, 10, 2, 60.0) }).unwrap();
        assert_eq!((quick.exact_ms_1_thread, quick.steps_per_frame), (None, 2.0));
    }

    #[test]
    fn a_frame_runs_the_steps_that_fall_in_it() {
        // 120 Hz: one 1/120 s step a frame; 60 Hz: two; 48 Hz: 2.5 on average.
        for (fps, want) in [(120.0, 1.0), (60.0, 2.0), (48.0, 2.5)] {
            let r = super::run(bench(2, 10, 1, 4, fps)).unwrap();
            assert_eq!(r.steps_per_frame, want, "{fps} FPS");
        }
        let e = super::run(bench(2, 10, 1, 4, 0.0)).unwrap_err();
        assert!(e.contains("--fps 0"), "{e}");
    }
}
