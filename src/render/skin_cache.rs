//! The skin cache: the shadow pass's vertex stage skins the casters and leaves each vertex's
//! result here, so the picture's vertex stage reads it instead of skinning the same vertex a
//! second time.
//!
//! Why: lavapipe runs the vertex stage on one thread, and skinning (eight joint matrices read
//! per vertex, scalarised) is most of it; with the shadow on, every opaque skinned vertex was
//! skinned twice a frame, once for the map and once for the picture. The cache keeps the
//! skinning in a vertex shader and does it once. It needs `VERTEX_WRITABLE_STORAGE`; without
//! it (or beyond [`MAX_BYTES`]) the picture skins as before.
//!
//! Layout: per vertex three `vec4<f32>`: (position, sign(det)), (normal, 0), (tangent, 0), the
//! morphed and skinned object-space values `vs_main` would compute. A draw's region holds its
//! instances one after another (`DrawUniform::cache`).

/// Bytes per cached vertex.
pub const ENTRY_BYTES: u64 = 48;
/// The most the cache grows to (a large crowd beyond it skins in the picture as before).
pub const MAX_BYTES: u64 = 64 << 20;

/// This frame's regions: entries handed out one after another, up to a limit.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Regions {
    pub used: u64,
    pub limit: u64,
}

impl Regions {
    /// The first entry of a region for `instances` × `vertices` vertices; None when it
    /// would pass the limit (or is empty).
    pub fn assign(&mut self, vertices: u64, instances: u64) -> Option<u32> {
        let n = vertices.checked_mul(instances).filter(|&n| n > 0)?;
        let end = self.used.checked_add(n).filter(|&e| e <= self.limit && e <= u32::MAX as u64)?;
        let first = self.used as u32;
        self.used = end;
        Some(first)
    }
}

/// The cache buffer and this frame's allocation in it.
pub struct SkinCache {
    /// The adapter lets a vertex stage write storage buffers.
    pub supported: bool,
    buffer: wgpu::Buffer,
    /// What the shadow pass's frame group binds where the picture's binds the cache: a pass
    /// may not read a buffer through one binding and write it through another.
    placeholder: wgpu::Buffer,
    /// Its size in entries.
    capacity: u64,
    regions: Regions,
}

impl SkinCache {
    pub fn new(device: &wgpu::Device) -> Self {
        let supported = device.features().contains(wgpu::Features::VERTEX_WRITABLE_STORAGE);
        let limit = MAX_BYTES.min(device.limits().max_storage_buffer_binding_size) / ENTRY_BYTES;
        Self {
            supported,
            buffer: make(device, 1),
            placeholder: make(device, 1),
            capacity: 1,
            regions: Regions { used: 0, limit },
        }
    }

    /// Starts a frame's allocation.
    pub fn begin(&mut self) {
        self.regions.used = 0;
    }

    /// The first entry of a region for `instances` × `vertices` vertices, None when the cache
    /// is unsupported or would pass its limit.
    pub fn assign(&mut self, vertices: u64, instances: u64) -> Option<u32> {
        if !self.supported {
            return None;
        }
        self.regions.assign(vertices, instances)
    }

    /// Grows the buffer to this frame's allocation; true when it was replaced (the bind
    /// groups that hold it must be rebuilt).
    pub fn finish(&mut self, device: &wgpu::Device) -> bool {
        if self.regions.used <= self.capacity {
            return false;
        }
        self.capacity = self.regions.used.next_power_of_two().min(self.regions.limit);
        self.buffer = make(device, self.capacity);
        true
    }

    pub fn buffer(&self) -> &wgpu::Buffer {
        &self.buffer
    }

    /// A one-entry buffer in its place, for the frame group of the pass that writes it.
    pub fn placeholder(&self) -> &wgpu::Buffer {
        &self.placeholder
    }
}

fn make(device: &wgpu::Device, entries: u64) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("skin cache"),
        size: entries.max(1) * ENTRY_BYTES,
        usage: wgpu::BufferUsages::STORAGE,
        mapped_at_creation: false,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn regions_follow_one_another_and_stop_at_the_limit() {
        let mut r = Regions { used: 0, limit: 100 };
        assert_eq!(r.assign(10, 3), Some(0));
        assert_eq!(r.assign(7, 1), Some(30));
        assert_eq!(r.assign(0, 5), None, "an empty region");
        assert_eq!(r.assign(64, 1), None, "37 + 64 passes 100");
        assert_eq!(r.assign(63, 1), Some(37), "a refused region takes nothing");
        assert_eq!(r.used, 100);
        assert_eq!(r.assign(1, 1), None);
        let mut huge = Regions { used: 0, limit: u64::MAX };
        assert_eq!(huge.assign(u64::MAX, 2), None, "the product overflows");
        assert_eq!(huge.assign(1 << 33, 1), None, "entries past u32 cannot be addressed");
    }
}
