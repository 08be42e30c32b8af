//! Where a frame's time goes: CPU stage timings (medians over a window of frames) and GPU pass
//! timings from timestamp queries, read back without stalling the frame. The window logs them
//! (`SINEW_LOG_FRAMES=1` or `SINEW_LOG_WIDGETS=1`) and `sinew bench skin` measures the same
//! stages headless, so the two can be put side by side.

use std::sync::Arc;
use std::sync::atomic::{AtomicU8, AtomicU32, Ordering};
use std::time::Instant;

use super::Gpu;

/// The median of `v` (sorted in place); 0 for an empty slice.
pub fn median(v: &mut [f64]) -> f64 {
    if v.is_empty() {
        return 0.0;
    }
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Per-stage samples in milliseconds, in the order the stages were first named. A default
/// `Stages` records nothing (so an unlogged window pays nothing); [`Stages::recording`] does.
#[derive(Default, Debug, Clone)]
pub struct Stages {
    on: bool,
    names: Vec<&'static str>,
    samples: Vec<Vec<f64>>,
}

impl Stages {
    /// Stages that record.
    pub fn recording() -> Self {
        Self { on: true, ..Self::default() }
    }

    /// Adds one sample of `ms` to `stage`.
    pub fn add(&mut self, stage: &'static str, ms: f64) {
        if !self.on {
            return;
        }
        let i = match self.names.iter().position(|n| *n == stage) {
            Some(i) => i,
            None => {
                self.names.push(stage);
                self.samples.push(Vec::new());
                self.names.len() - 1
            }
        };
        self.samples[i].push(ms);
    }

    /// Adds the time since `*since` to `stage` and restarts the clock.
    pub fn lap(&mut self, stage: &'static str, since: &mut Instant) {
        let now = Instant::now();
        self.add(stage, (now - *since).as_secs_f64() * 1000.0);
        *since = now;
    }

    /// Frames recorded for the first stage.
    pub fn len(&self) -> usize {
        self.samples.first().map_or(0, Vec::len)
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// (stage, median ms) for every stage.
    pub fn medians(&self) -> Vec<(String, f64)> {
        self.names.iter().zip(&self.samples).map(|(n, s)| (n.to_string(), median(&mut s.clone()))).collect()
    }

    /// "stage=ms …" with the medians, for a log line.
    pub fn line(&self) -> String {
        self.medians().iter().map(|(n, m)| format!("{n}={m:.2}")).collect::<Vec<_>>().join(" ")
    }

    pub fn clear(&mut self) {
        self.samples.iter_mut().for_each(Vec::clear);
    }
}

/// The [`GpuTimer`] pass index of the scene pass (with its MSAA resolve).
pub const SCENE_PASS: u32 = 0;
/// The [`GpuTimer`] pass index of the panels (egui).
pub const EGUI_PASS: u32 = 1;
/// The [`GpuTimer`] pass index of the shadow map's depth pass.
pub const SHADOW_PASS: u32 = 2;
/// Passes a frame's timer covers.
pub const FRAME_PASSES: u32 = 3;

/// Readback slot states.
const FREE: u8 = 0;
const MAPPING: u8 = 1;
const MAPPED: u8 = 2;

/// The resolve buffer's bytes per pass: wgpu resolves queries to 256-byte aligned offsets.
const RESOLVE_STRIDE: u64 = wgpu::QUERY_RESOLVE_BUFFER_ALIGNMENT;

/// GPU timestamps around up to `passes` render passes: pass `k` writes its start and end.
/// Only the passes a frame asked writes for are resolved (a query never written has no
/// defined value). Results come back a frame or two later through a small ring of readback
/// buffers, so recording them never waits on the GPU.
pub struct GpuTimer {
    set: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    /// Readback buffer, its state, and the passes its frame wrote (a bit per pass).
    ring: Vec<(wgpu::Buffer, Arc<AtomicU8>, AtomicU32)>,
    /// The slot written by the frame being recorded (None: every slot busy, no timing).
    current: Option<usize>,
    /// The passes this frame asked writes for.
    written: AtomicU32,
    passes: u32,
    period_ns: f64,
}

impl GpuTimer {
    /// None when the device has no timestamp queries.
    pub fn new(gpu: &Gpu, passes: u32) -> Option<Self> {
        if !gpu.device.features().contains(wgpu::Features::TIMESTAMP_QUERY) {
            return None;
        }
        let set = gpu.device.create_query_set(&wgpu::QuerySetDescriptor {
            label: Some("pass timestamps"),
            ty: wgpu::QueryType::Timestamp,
            count: passes * 2,
        });
        let bytes = passes as u64 * RESOLVE_STRIDE;
        let resolve = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("timestamp resolve"),
            size: bytes,
            usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
            mapped_at_creation: false,
        });
        let ring = (0..3)
            .map(|_| {
                let b = gpu.device.create_buffer(&wgpu::BufferDescriptor {
                    label: Some("timestamp readback"),
                    size: bytes,
                    usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                    mapped_at_creation: false,
                });
                (b, Arc::new(AtomicU8::new(FREE)), AtomicU32::new(0))
            })
            .collect();
        let period_ns = gpu.queue.get_timestamp_period() as f64;
        Some(Self { set, resolve, ring, current: None, written: AtomicU32::new(0), passes, period_ns })
    }

    /// Starts a frame: picks a free readback slot (None: all busy, this frame is not timed).
    pub fn begin(&mut self) -> bool {
        self.current = self.ring.iter().position(|(_, s, _)| s.load(Ordering::Acquire) == FREE);
        self.written.store(0, Ordering::Relaxed);
        self.current.is_some()
    }

    /// The timestamp writes for pass `k` of this frame (None when the frame is not timed);
    /// the caller must hand them to a pass it records.
    pub fn writes(&self, k: u32) -> Option<wgpu::RenderPassTimestampWrites<'_>> {
        self.current.filter(|_| k < self.passes).map(|_| {
            self.written.fetch_or(1 << k, Ordering::Relaxed);
            wgpu::RenderPassTimestampWrites {
                query_set: &self.set,
                beginning_of_pass_write_index: Some(2 * k),
                end_of_pass_write_index: Some(2 * k + 1),
            }
        })
    }

    /// Records the copy of this frame's timestamps (the passes it wrote) into its readback slot.
    pub fn resolve(&self, encoder: &mut wgpu::CommandEncoder) {
        let Some(slot) = self.current else { return };
        let written = self.written.load(Ordering::Relaxed);
        for k in (0..self.passes).filter(|k| written & (1 << k) != 0) {
            let at = k as u64 * RESOLVE_STRIDE;
            encoder.resolve_query_set(&self.set, 2 * k..2 * k + 2, &self.resolve, at);
            encoder.copy_buffer_to_buffer(&self.resolve, at, &self.ring[slot].0, at, 16);
        }
        self.ring[slot].2.store(written, Ordering::Relaxed);
    }

    /// After the frame's submit: asks for its slot to be mapped.
    pub fn after_submit(&mut self) {
        let Some(slot) = self.current.take() else { return };
        let state = self.ring[slot].1.clone();
        state.store(MAPPING, Ordering::Release);
        self.ring[slot].0.slice(..).map_async(wgpu::MapMode::Read, move |r| {
            state.store(if r.is_ok() { MAPPED } else { FREE }, Ordering::Release);
        });
    }

    /// The milliseconds of each pass (None: the frame did not time it) of every frame whose
    /// timestamps have arrived (polls the device without waiting).
    pub fn collect(&mut self, gpu: &Gpu) -> Vec<Vec<Option<f64>>> {
        let _ = gpu.device.poll(wgpu::PollType::Poll);
        let mut out = Vec::new();
        for (buffer, state, written) in &self.ring {
            if state.load(Ordering::Acquire) != MAPPED {
                continue;
            }
            {
                let data = buffer.slice(..).get_mapped_range().expect("mapped timestamps");
                let ticks: &[u64] = bytemuck::cast_slice(&data);
                let at = |k: usize| k * RESOLVE_STRIDE as usize / 8;
                out.push(
                    (0..self.passes as usize)
                        .map(|k| {
                            (written.load(Ordering::Relaxed) & (1 << k) != 0)
                                .then(|| ticks[at(k) + 1].saturating_sub(ticks[at(k)]) as f64 * self.period_ns / 1e6)
                        })
                        .collect(),
                );
            }
            buffer.unmap();
            state.store(FREE, Ordering::Release);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn stage_medians_keep_their_order() {
        let mut s = Stages::recording();
        for k in 0..5 {
            s.add("b", k as f64);
            s.add("a", 10.0 - k as f64);
        }
        assert_eq!(s.len(), 5);
        assert_eq!(s.medians(), vec![("b".to_string(), 2.0), ("a".to_string(), 8.0)]);
        assert_eq!(s.line(), "b=2.00 a=8.00");
        s.clear();
        assert!(s.is_empty());
        assert_eq!(median(&mut []), 0.0);
        let mut off = Stages::default();
        off.add("a", 1.0);
        assert!(off.is_empty(), "a default Stages records nothing");
    }
}
