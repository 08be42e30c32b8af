//! Lights and the key light's shadow.
//!
//! [`frame_lights`] places the file's `KHR_lights_punctual` lights at a pose (each node's
//! global matrix: position, and the −Z it shines along) as the GPU records [`PunctualLight`]
//! the mesh shader's lighting group reads; a file without lights gets [`default_key_light`].
//! The key light (the brightest directional one, [`key_light`]) casts the shadow: [`fit`]
//! places an orthographic view over the character's bounds and the ground its shadow falls
//! on, snapped to whole texels so the shadow does not shimmer as the character moves; the
//! [`ShadowPass`] draws the frame's opaque skinned items into a 2048² depth map with
//! shaders/shadow.wgsl (the same skinning functions as the picture), and draws the ground
//! receiver (shaders/ground.wgsl) that shows that shadow on the grid's plane.

use glam::{Mat4, Vec2, Vec3, Vec4};

use super::DEPTH_FORMAT;
use super::mesh::{MORPH_SKIN_WGSL, SKINNING_WGSL, uniform_entry};
use crate::scene::lights::LightKind;
use crate::scene::{Aabb, Scene};

/// The shadow map's largest side in texels.
pub const SHADOW_MAP_SIZE: u32 = 2048;
/// Its smallest side.
pub const SHADOW_MAP_MIN: u32 = 512;
/// Map texels per screen pixel the shadow's area spans: enough for the 3×3-texel tent to
/// stay under two pixels wide, without clearing and filling texels no pixel reads.
pub const TEXELS_PER_PIXEL: f32 = 1.5;
/// The shadow map's format: 16 bits span the fitted depth range in steps far below the
/// receiver's bias (1.5 texels), at half the memory a 32-bit map clears, writes and reads.
pub const SHADOW_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth16Unorm;
/// The default key light's direction *towards* the light (world, unit): from above the
/// character's front (+Z, where glTF characters face) and its left side (+X), 55° above the
/// ground, 35° round from the front: (cos 55° sin 35°, sin 55°, cos 55° cos 35°).
pub const DEFAULT_KEY_TOWARDS: Vec3 = Vec3::new(0.328_990_3, 0.819_152, 0.469_846_3);
/// The default key light's illuminance in lux: under PBR Neutral at 0 EV a mid-grey (0.5)
/// diffuse surface facing it reads a bright but unclipped 0.5 · 3 / π ≈ 0.48 before the
/// environment's share.
pub const DEFAULT_KEY_LUX: f32 = 3.0;
/// The default key light: white, [`DEFAULT_KEY_LUX`], travelling along −[`DEFAULT_KEY_TOWARDS`].
pub const DEFAULT_KEY_LIGHT: PunctualLight = PunctualLight {
    position: [0.0, 0.0, 0.0, LIGHT_DIRECTIONAL],
    direction: [-0.328_990_3, -0.819_152, -0.469_846_3, 0.0],
    color: [DEFAULT_KEY_LUX, DEFAULT_KEY_LUX, DEFAULT_KEY_LUX, 0.0],
    cone: [1.0, 1.0, 0.0, 0.0],
};
/// How dark the shadow is on the ground receiver (the opacity of black where no key light
/// reaches).
pub const GROUND_SHADOW_OPACITY: f32 = 0.6;

pub use super::lighting::{LIGHT_DIRECTIONAL, LIGHT_POINT, LIGHT_SPOT, PunctualLight};

impl PunctualLight {
    /// Whether this is a directional light.
    pub fn is_directional(&self) -> bool {
        self.position[3] == LIGHT_DIRECTIONAL
    }
    /// The way its light travels (unit).
    pub fn travel(&self) -> Vec3 {
        Vec3::from_slice(&self.direction[..3])
    }
}

/// The file's lights at the pose whose global matrices are `globals` (one per node), into
/// `out` (cleared first): every node that carries a light, in node order. A node whose matrix
/// has no usable −Z (scaled to nothing) places no light.
pub fn frame_lights(scene: &Scene, globals: &[Mat4], out: &mut Vec<PunctualLight>) {
    out.clear();
    for ln in &scene.lights.nodes {
        let (Some(light), Some(m)) = (scene.lights.lights.get(ln.light), globals.get(ln.node)) else { continue };
        let position = m.transform_point3(Vec3::ZERO);
        let Some(travel) = m.transform_vector3(Vec3::NEG_Z).try_normalize() else { continue };
        let (kind, cone) = match light.kind {
            LightKind::Directional => (LIGHT_DIRECTIONAL, [1.0, 1.0]),
            LightKind::Point => (LIGHT_POINT, [-1.0, -1.0]),
            LightKind::Spot { inner, outer } => (LIGHT_SPOT, [inner.cos(), outer.cos()]),
        };
        let c = light.color.map(|c| c * light.intensity);
        out.push(PunctualLight {
            position: position.extend(kind).to_array(),
            direction: travel.extend(light.range.unwrap_or(0.0)).to_array(),
            color: [c[0], c[1], c[2], 0.0],
            cone: [cone[0], cone[1], 0.0, 0.0],
        });
    }
}

/// The key light of a file without lights ([`DEFAULT_KEY_LIGHT`]).
pub fn default_key_light() -> PunctualLight {
    DEFAULT_KEY_LIGHT
}

/// The light that casts the shadow: the brightest directional light (by luminance), None
/// when there is none.
pub fn key_light(lights: &[PunctualLight]) -> Option<usize> {
    let luminance = |l: &PunctualLight| 0.2126 * l.color[0] + 0.7152 * l.color[1] + 0.0722 * l.color[2];
    (0..lights.len())
        .filter(|&i| lights[i].is_directional() && luminance(&lights[i]) > 0.0)
        .max_by(|&a, &b| luminance(&lights[a]).total_cmp(&luminance(&lights[b])))
}

/// Where the shadow map looks and the ground patch it darkens.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ShadowFit {
    /// World → the light's clip space (wgpu depth 0..1).
    pub view_proj: Mat4,
    /// One shadow-map texel, in world units across the light's view.
    pub texel: f32,
    /// World units from the map's depth 0 to depth 1.
    pub depth_range: f32,
    /// The ground's height and the patch of it the shadow can fall on.
    pub ground_y: f32,
    pub ground: GroundHull,
}

/// A `size`² shadow map's view.
fn map_view(device: &wgpu::Device, size: u32) -> wgpu::TextureView {
    device
        .create_texture(&wgpu::TextureDescriptor {
            label: Some("shadow map"),
            size: wgpu::Extent3d { width: size, height: size, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: SHADOW_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
            view_formats: &[],
        })
        .create_view(&wgpu::TextureViewDescriptor::default())
}

fn ground_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    buffer: &wgpu::Buffer,
    view: &wgpu::TextureView,
    sampler: &wgpu::Sampler,
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("ground group"),
        layout,
        entries: &[
            wgpu::BindGroupEntry { binding: 0, resource: buffer.as_entire_binding() },
            wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::TextureView(view) },
            wgpu::BindGroupEntry { binding: 2, resource: wgpu::BindingResource::Sampler(sampler) },
        ],
    })
}

/// The orthographic view of a directional light travelling along `travel` that holds `focus`
/// (the character's or crowd's bounds) and the ground at height `ground_y` where its shadow
/// falls (a grazing light's reach is capped at three diagonals), in a `size`² map. The view's
/// origin is the world's and its square extent changes in steps of 2^¼, so moving the focus
/// moves the window by whole texels: a still world point keeps its place in a texel, and the
/// shadow's edges do not shimmer. None: no direction or an empty focus.
pub fn fit(travel: Vec3, focus: &Aabb, ground_y: f32, size: u32) -> Option<ShadowFit> {
    let d = travel.try_normalize()?;
    if focus.is_empty() || !focus.min.is_finite() || !focus.max.is_finite() {
        return None;
    }
    let reach = 3.0 * focus.diagonal().max(1e-3);
    let mut points = Vec::with_capacity(24);
    // On the ground (x, z): each corner's foot and, capped at the reach, its shadow's tip.
    let mut ground = Vec::with_capacity(16);
    for c in focus.corners() {
        points.push(c);
        points.push(Vec3::new(c.x, ground_y, c.z));
        ground.push(Vec2::new(c.x, c.z));
        if d.y < -1e-4 {
            let t = ((c.y - ground_y) / -d.y).clamp(0.0, reach);
            points.push(c + d * t);
            ground.push(Vec2::new(c.x + d.x * t, c.z + d.z * t));
        }
    }
    let up = if d.y.abs() > 0.99 { Vec3::Z } else { Vec3::Y };
    let view = look_along(d, up);
    let (mut lo, mut hi) = (Vec3::splat(f32::INFINITY), Vec3::splat(f32::NEG_INFINITY));
    for p in &points {
        let q = view.transform_point3(*p);
        lo = lo.min(q);
        hi = hi.max(q);
    }
    let raw = (hi.x - lo.x).max(hi.y - lo.y).max(1e-3) * 1.05;
    let extent = 2f32.powf((raw.log2() * 4.0).ceil() / 4.0);
    let texel = extent / size.max(1) as f32;
    let snap = |v: f32| (v / texel).floor() * texel;
    let (cx, cy) = (snap((lo.x + hi.x) * 0.5), snap((lo.y + hi.y) * 0.5));
    let margin = 0.05 * focus.diagonal() + 2.0 * texel;
    // The view looks down −Z: what is in front has negative z.
    let (near, far) = (-hi.z - margin, -lo.z + margin);
    let half = extent * 0.5;
    let proj = orthographic(cx - half, cx + half, cy - half, cy + half, near, far);
    // Whatever casts is inside the focus, so its shadow on the ground is inside the hull of
    // the corners' ground points and shadow tips: the receiver covers that and no more.
    let ground = GroundHull::around(&ground, 3.0 * texel);
    Some(ShadowFit { view_proj: proj * view, texel, depth_range: far - near, ground_y, ground })
}

/// The most corners a [`GroundHull`] keeps (the hull of the focus's 8 ground points and 8
/// shadow tips has at most 16).
pub const GROUND_HULL_MAX: usize = 16;

/// A convex polygon on the ground, its corners (x, z) counter-clockwise in that plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GroundHull {
    pub corners: [Vec2; GROUND_HULL_MAX],
    pub count: usize,
}

impl GroundHull {
    /// The convex hull of `points` (Andrew's monotone chain) grown outwards by `margin`; an
    /// empty hull (count 0) from fewer than three distinct points in general position.
    pub fn around(points: &[Vec2], margin: f32) -> Self {
        let mut p: Vec<Vec2> = points.iter().copied().filter(|v| v.is_finite()).collect();
        p.sort_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
        p.dedup();
        let cross = |o: Vec2, a: Vec2, b: Vec2| (a - o).perp_dot(b - o);
        let mut hull: Vec<Vec2> = Vec::with_capacity(2 * p.len());
        for pass in 0..2 {
            let start = hull.len();
            let iter: Box<dyn Iterator<Item = &Vec2>> =
                if pass == 0 { Box::new(p.iter()) } else { Box::new(p.iter().rev()) };
            for &v in iter {
                while hull.len() >= start + 2 && cross(hull[hull.len() - 2], hull[hull.len() - 1], v) <= 0.0 {
                    hull.pop();
                }
                hull.push(v);
            }
            hull.pop();
        }
        let mut out = GroundHull { corners: [Vec2::ZERO; GROUND_HULL_MAX], count: 0 };
        if hull.len() < 3 || hull.len() > GROUND_HULL_MAX {
            return out;
        }
        // Each corner moves out along its two edges' normals so both edges move by `margin`
        // (the bisector, 1/cos of half the turn; capped at sharp corners).
        let n = hull.len();
        let normal = |a: Vec2, b: Vec2| (b - a).perp().normalize_or_zero() * -1.0;
        for i in 0..n {
            let (prev, here, next) = (hull[(i + n - 1) % n], hull[i], hull[(i + 1) % n]);
            let (n1, n2) = (normal(prev, here), normal(here, next));
            let scale = margin / (1.0 + n1.dot(n2)).max(0.25);
            out.corners[i] = here + (n1 + n2) * scale;
        }
        out.count = n;
        out
    }

    /// Whether `p` is inside (or on) the polygon.
    pub fn contains(&self, p: Vec2) -> bool {
        let n = self.count;
        n >= 3 && (0..n).all(|i| (self.corners[(i + 1) % n] - self.corners[i]).perp_dot(p - self.corners[i]) >= 0.0)
    }
}

/// A right-handed view from the origin looking along unit `f` (`up` not parallel to it).
fn look_along(f: Vec3, up: Vec3) -> Mat4 {
    let s = f.cross(up).normalize();
    let u = s.cross(f);
    Mat4::from_cols(
        Vec4::new(s.x, u.x, -f.x, 0.0),
        Vec4::new(s.y, u.y, -f.y, 0.0),
        Vec4::new(s.z, u.z, -f.z, 0.0),
        Vec4::W,
    )
}

/// Right-handed orthographic projection, depth 0 at `near` and 1 at `far` (wgpu's clip space).
fn orthographic(l: f32, r: f32, b: f32, t: f32, near: f32, far: f32) -> Mat4 {
    Mat4::from_cols(
        Vec4::new(2.0 / (r - l), 0.0, 0.0, 0.0),
        Vec4::new(0.0, 2.0 / (t - b), 0.0, 0.0),
        Vec4::new(0.0, 0.0, 1.0 / (near - far), 0.0),
        Vec4::new(-(r + l) / (r - l), -(t + b) / (t - b), near / (near - far), 1.0),
    )
}

/// The shadow map of the frame's key light, as the lighting group binds it.
pub struct ShadowMap {
    /// The depth map (`SHADOW_FORMAT`, `size`²).
    pub view: wgpu::TextureView,
    /// A comparison sampler (LessEqual: 1 where the reference is at or before the stored
    /// depth, i.e. lit), linear, clamp to edge.
    pub sampler: wgpu::Sampler,
    /// World → the light's clip space (wgpu depth 0..1).
    pub view_proj: Mat4,
    /// The receiver's depth bias, in the map's depth units.
    pub depth_bias: f32,
    /// The receiver's offset along its normal before the look-up, in world units.
    pub normal_bias: f32,
    pub size: u32,
    /// Whether this frame drew it (a key light, something to cast, shadows on).
    pub enabled: bool,
}

impl ShadowMap {
    /// `LightsUniform.shadow`: enabled, depth bias, normal-offset bias, 1/size.
    pub fn params(&self) -> [f32; 4] {
        [self.enabled as u32 as f32, self.depth_bias, self.normal_bias, 1.0 / self.size as f32]
    }
}

/// The shadow pass uniform (shaders/shadow.wgsl's `ShadowLight`).
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct ShadowLightUniform {
    view_proj: [f32; 16],
}

/// shaders/ground.wgsl's `Ground`.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct GroundUniform {
    view_proj: [f32; 16],
    shadow_view_proj: [f32; 16],
    /// x: the ground's height, y: the hull's corner count.
    area: [f32; 4],
    params: [f32; 4],
    /// The hull's corners (x, z), two to an entry.
    hull: [[f32; 4]; GROUND_HULL_MAX / 2],
}

/// What the shadow of one frame needs from the renderer.
pub struct ShadowFrame<'a> {
    /// Shadows wanted (`--shadows`, the panel).
    pub enabled: bool,
    /// The frame's lights.
    pub lights: &'a [PunctualLight],
    /// No lights: the default key light (false: none at all).
    pub default_key: bool,
    /// What casts: the character's or crowd's bounds (None: nothing to fit to).
    pub focus: Option<Aabb>,
    /// The grid's height, when the grid is drawn (the ground receiver goes with it).
    pub ground_y: Option<f32>,
    /// The camera's world → clip (for the ground quad).
    pub camera_view_proj: Mat4,
    /// The first view's size in pixels (the map is sized to what it shows).
    pub viewport: (f32, f32),
}

/// The pixels `focus` spans on screen (the larger side of its projected corners' box) under
/// `view_proj` in a `viewport`-pixel view; None when a corner is behind the camera.
pub fn screen_span(focus: &Aabb, view_proj: Mat4, viewport: (f32, f32)) -> Option<f32> {
    let (mut lo, mut hi) = (glam::Vec2::splat(f32::INFINITY), glam::Vec2::splat(f32::NEG_INFINITY));
    for c in focus.corners() {
        let p = view_proj * c.extend(1.0);
        if p.w <= 1e-6 {
            return None;
        }
        let ndc = glam::Vec2::new(p.x, p.y) / p.w;
        lo = lo.min(ndc);
        hi = hi.max(ndc);
    }
    let span = (hi - lo) * 0.5 * glam::Vec2::new(viewport.0, viewport.1);
    Some(span.max_element()).filter(|s| s.is_finite())
}

/// The map side for a shadow whose fitted square of side `extent` holds `focus` (world
/// diagonal `diagonal`) spanning `span_px` pixels on screen ([`TEXELS_PER_PIXEL`] per pixel,
/// a power of two in [`SHADOW_MAP_MIN`]…[`SHADOW_MAP_SIZE`]; None = unknown: the largest).
/// It grows as soon as the need passes `current` and shrinks only once it falls under 40% of
/// it, so a view hovering near a boundary does not rebuild the map every frame.
pub fn map_size(extent: f32, diagonal: f32, span_px: Option<f32>, current: u32) -> u32 {
    let Some(span) = span_px.filter(|_| diagonal > 0.0 && extent.is_finite()) else { return SHADOW_MAP_SIZE };
    let need = (TEXELS_PER_PIXEL * span * extent / diagonal).min(SHADOW_MAP_SIZE as f32);
    let fit = (need.max(1.0).ceil() as u32).next_power_of_two().clamp(SHADOW_MAP_MIN, SHADOW_MAP_SIZE);
    if fit > current || need < 0.4 * current as f32 { fit } else { current.clamp(SHADOW_MAP_MIN, SHADOW_MAP_SIZE) }
}

/// The shadow pass and the ground receiver's pipeline, with the map they share.
pub struct ShadowPass {
    pub map: ShadowMap,
    /// The caster pipeline per `SKIN_MODE` (LBS, DQS, Blend, unskinned; see render/variant.rs):
    /// each skins a vertex one way only.
    casters: Casters,
    light_buffer: wgpu::Buffer,
    light_group: wgpu::BindGroup,
    ground_pipeline: wgpu::RenderPipeline,
    ground_buffer: wgpu::Buffer,
    ground_layout: wgpu::BindGroupLayout,
    ground_group: wgpu::BindGroup,
    /// This frame draws the ground receiver, over a hull of this many corners.
    ground: bool,
    ground_corners: u32,
    /// This frame's lights as the shader reads them and the key light's index.
    pub lights: Vec<PunctualLight>,
    pub key: Option<usize>,
}

/// The source of the shadow pass: the shared skinning functions plus its vertex stage, and
/// with `cache_writer` the skin cache's writer (render/skin_cache.rs).
pub fn shader_source(cache_writer: bool) -> String {
    let writer = if cache_writer { include_str!("../../shaders/shadow_cache.wgsl") } else { "" };
    format!("{SKINNING_WGSL}\n{MORPH_SKIN_WGSL}\n{}\n{writer}", include_str!("../../shaders/shadow.wgsl"))
}

fn make_buffer(device: &wgpu::Device, label: &str, size: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: size as u64,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

impl ShadowPass {
    /// The pass for items bound like the mesh pipeline's (`frame_layout`, `draw_layout`), and
    /// the ground receiver for `color_format` targets with `samples`× MSAA; `cache`: the skin
    /// cache's buffer where the adapter lets the casters write it.
    pub fn new(
        device: &wgpu::Device,
        [frame_layout, draw_layout]: [&wgpu::BindGroupLayout; 2],
        color_format: wgpu::TextureFormat,
        samples: u32,
        cache: Option<&wgpu::Buffer>,
    ) -> Self {
        // The smallest map until the first frame says what its view needs.
        let view = map_view(device, SHADOW_MAP_MIN);
        let sampler = device.create_sampler(&wgpu::SamplerDescriptor {
            label: Some("shadow comparison sampler"),
            mag_filter: wgpu::FilterMode::Linear,
            min_filter: wgpu::FilterMode::Linear,
            compare: Some(wgpu::CompareFunction::LessEqual),
            ..Default::default()
        });
        let light_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("shadow light"),
            entries: &[uniform_entry(0, wgpu::ShaderStages::VERTEX, false)],
        });
        let light_buffer = make_buffer(device, "shadow light uniform", std::mem::size_of::<ShadowLightUniform>());
        let light_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("shadow light group"),
            layout: &light_layout,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: light_buffer.as_entire_binding() }],
        });
        let casters = Casters::new(device, &[frame_layout, draw_layout, &light_layout], cache);
        let (ground_pipeline, ground_layout) = ground_pipeline(device, color_format, samples);
        let ground_buffer = make_buffer(device, "ground uniform", std::mem::size_of::<GroundUniform>());
        let ground_group = ground_group(device, &ground_layout, &ground_buffer, &view, &sampler);
        let map = ShadowMap {
            view,
            sampler,
            view_proj: Mat4::IDENTITY,
            depth_bias: 0.0,
            normal_bias: 0.0,
            size: SHADOW_MAP_MIN,
            enabled: false,
        };
        Self {
            map,
            casters,
            light_buffer,
            light_group,
            ground_pipeline,
            ground_buffer,
            ground_layout,
            ground_group,
            ground: false,
            ground_corners: 0,
            lights: vec![default_key_light()],
            key: Some(0),
        }
    }

    /// Chooses this frame's lights and key light, sizes and fits the map and writes the
    /// uniforms.
    pub fn prepare(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, f: &ShadowFrame) {
        self.lights.clear();
        self.lights.extend_from_slice(f.lights);
        if self.lights.is_empty() && f.default_key {
            self.lights.push(default_key_light());
        }
        self.key = key_light(&self.lights);
        let ground_y = f.ground_y.unwrap_or_else(|| f.focus.map_or(0.0, |b| b.min.y));
        let fitted = match (f.enabled, self.key, &f.focus) {
            (true, Some(k), Some(focus)) => {
                let travel = self.lights[k].travel();
                fit(travel, focus, ground_y, self.map.size).and_then(|first| {
                    let span = screen_span(focus, f.camera_view_proj, f.viewport);
                    let size = map_size(first.texel * self.map.size as f32, focus.diagonal(), span, self.map.size);
                    if size == self.map.size {
                        return Some(first);
                    }
                    self.resize_map(device, size);
                    fit(travel, focus, ground_y, size)
                })
            }
            _ => None,
        };
        self.map.enabled = fitted.is_some();
        self.ground = fitted.is_some_and(|f| f.ground.count >= 3) && f.ground_y.is_some();
        let Some(fit) = fitted else { return };
        self.ground_corners = fit.ground.count as u32;
        self.map.view_proj = fit.view_proj;
        // A texel and a half: a surface's own depth, sampled a texel away on a slope, stays lit.
        self.map.depth_bias = 1.5 * fit.texel / fit.depth_range.max(1e-6);
        self.map.normal_bias = 1.5 * fit.texel;
        let light = ShadowLightUniform { view_proj: fit.view_proj.to_cols_array() };
        queue.write_buffer(&self.light_buffer, 0, bytemuck::bytes_of(&light));
        let ground = GroundUniform {
            view_proj: f.camera_view_proj.to_cols_array(),
            shadow_view_proj: fit.view_proj.to_cols_array(),
            area: [fit.ground_y, fit.ground.count as f32, 0.0, 0.0],
            hull: std::array::from_fn(|k| {
                let (a, b) = (fit.ground.corners[2 * k], fit.ground.corners[2 * k + 1]);
                [a.x, a.y, b.x, b.y]
            }),
            // The ground is not in the map, so half a texel of bias keeps contact shadows.
            params: [GROUND_SHADOW_OPACITY, 0.5 * self.map.depth_bias, 1.0 / self.map.size as f32, 0.0],
        };
        queue.write_buffer(&self.ground_buffer, 0, bytemuck::bytes_of(&ground));
    }

    /// A new map of `size`² (the old one's bind groups are rebuilt: the ground's here, the
    /// lighting group's when it sees the new view).
    fn resize_map(&mut self, device: &wgpu::Device, size: u32) {
        self.map.view = map_view(device, size);
        self.map.size = size;
        self.ground_group =
            ground_group(device, &self.ground_layout, &self.ground_buffer, &self.map.view, &self.map.sampler);
    }

    /// Whether this frame draws the shadow pass.
    pub fn active(&self) -> bool {
        self.map.enabled
    }

    /// Begins the depth pass into the map (cleared) with the caster pipeline and the light
    /// bound at group 2; the caller binds groups 0 and 1 and draws the casters.
    pub fn begin<'e>(
        &self,
        encoder: &'e mut wgpu::CommandEncoder,
        timestamp_writes: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) -> wgpu::RenderPass<'e> {
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("shadow pass"),
            color_attachments: &[],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &self.map.view,
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
                stencil_ops: None,
            }),
            timestamp_writes,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_bind_group(2, &self.light_group, &[]);
        pass
    }

    /// The caster pipeline for a draw skinned in `skin` (a `SKIN_MODE` value; anything but
    /// the three modes: unskinned).
    pub fn caster(&self, key: CasterKey) -> Option<&wgpu::RenderPipeline> {
        self.casters.pipelines.get(&CasterKey { write_cache: false, ..key.normalized() })
    }

    /// The caster pipeline that also writes the skin cache, and the cache's group (group 3);
    /// None without the adapter's support.
    pub fn cache_writer(&self, key: CasterKey) -> Option<(&wgpu::RenderPipeline, &wgpu::BindGroup)> {
        let w = self.casters.writer.as_ref()?;
        Some((self.casters.pipelines.get(&CasterKey { write_cache: true, ..key.normalized() })?, &w.group))
    }

    /// Builds the caster pipeline for `key` the first time a frame needs it.
    pub fn prepare_caster(&mut self, device: &wgpu::Device, key: CasterKey) {
        self.casters.prepare(device, key);
    }

    /// Binds the skin cache's new buffer to the writers.
    pub fn set_cache(&mut self, device: &wgpu::Device, buffer: &wgpu::Buffer) {
        if let Some(w) = self.casters.writer.as_mut() {
            w.group = cache_group(device, &w.group_layout, buffer);
        }
    }
    /// Draws the ground receiver into the scene pass (its viewport already set); nothing when
    /// this frame has no shadow or no grid.
    pub fn draw_ground(&self, pass: &mut wgpu::RenderPass<'_>) -> u32 {
        if !self.ground {
            return 0;
        }
        pass.set_pipeline(&self.ground_pipeline);
        pass.set_bind_group(0, &self.ground_group, &[]);
        // A fan over the hull's corners, as a list (ground.wgsl's vs_ground).
        pass.draw(0..3 * (self.ground_corners - 2), 0..1);
        1
    }
}

/// Which caster pipeline a draw needs.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct CasterKey {
    /// The draw's `SKIN_MODE` (see [`super::variant::skin_slot`]).
    pub skin: u32,
    /// The mesh has a second set of four influences (`EIGHT_INFLUENCES`).
    pub eight_influences: bool,
    /// Also fill the skin cache (render/skin_cache.rs).
    pub write_cache: bool,
}

impl CasterKey {
    /// The same pipeline's key with the skinning mode as its slot names it (every mode but
    /// the three is unskinned).
    fn normalized(self) -> Self {
        CasterKey { skin: super::variant::SKIN_SLOTS[super::variant::skin_slot(self.skin)], ..self }
    }
}

/// The casters' layouts and shader, and their pipelines (plain, and the skin cache's
/// writers where the adapter has them), each built on first use.
struct Casters {
    layout: wgpu::PipelineLayout,
    module: wgpu::ShaderModule,
    /// By key, its skinning mode taken by [`super::variant::skin_slot`].
    pipelines: std::collections::HashMap<CasterKey, wgpu::RenderPipeline>,
    /// The writers' layout (group 3: the cache, writable) and the cache's group; None
    /// without `VERTEX_WRITABLE_STORAGE`.
    writer: Option<CacheWriter>,
}

struct CacheWriter {
    layout: wgpu::PipelineLayout,
    group_layout: wgpu::BindGroupLayout,
    group: wgpu::BindGroup,
}

impl Casters {
    fn new(device: &wgpu::Device, layouts: &[&wgpu::BindGroupLayout; 3], cache: Option<&wgpu::Buffer>) -> Self {
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("shadow pipeline layout"),
            bind_group_layouts: &[Some(layouts[0]), Some(layouts[1]), Some(layouts[2])],
            immediate_size: 0,
        });
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("shadow.wgsl"),
            source: wgpu::ShaderSource::Wgsl(shader_source(cache.is_some()).into()),
        });
        let writer = cache.map(|buffer| {
            let group_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("skin cache (writable)"),
                entries: &[wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::VERTEX,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Storage { read_only: false },
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                }],
            });
            let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("shadow + skin cache pipeline layout"),
                bind_group_layouts: &[Some(layouts[0]), Some(layouts[1]), Some(layouts[2]), Some(&group_layout)],
                immediate_size: 0,
            });
            let group = cache_group(device, &group_layout, buffer);
            CacheWriter { layout, group_layout, group }
        });
        Self { layout, module, pipelines: Default::default(), writer }
    }

    fn prepare(&mut self, device: &wgpu::Device, key: CasterKey) {
        let key = key.normalized();
        if (!key.write_cache || self.writer.is_some()) && !self.pipelines.contains_key(&key) {
            let p = self.pipeline(device, key);
            self.pipelines.insert(key, p);
        }
    }

    /// The depth-only pipeline of the casters (no fragment stage; drawn from both sides like
    /// the picture; a slope-scaled bias against acne on surfaces the light grazes); with
    /// `write_cache`, the one that also fills the skin cache.
    fn pipeline(&self, device: &wgpu::Device, key: CasterKey) -> wgpu::RenderPipeline {
        let (layout, entry) = match (&self.writer, key.write_cache) {
            (Some(w), true) => (&w.layout, "vs_shadow_cache"),
            _ => (&self.layout, "vs_shadow"),
        };
        device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(entry),
            layout: Some(layout),
            vertex: wgpu::VertexState {
                module: &self.module,
                entry_point: Some(entry),
                compilation_options: wgpu::PipelineCompilationOptions {
                    constants: &[
                        ("SKIN_MODE", key.skin as f64),
                        ("EIGHT_INFLUENCES", key.eight_influences as u32 as f64),
                    ],
                    ..Default::default()
                },
                buffers: &[Some(super::GpuVertex::layout())],
            },
            primitive: wgpu::PrimitiveState { topology: wgpu::PrimitiveTopology::TriangleList, ..Default::default() },
            depth_stencil: Some(wgpu::DepthStencilState {
                format: SHADOW_FORMAT,
                depth_write_enabled: Some(true),
                depth_compare: Some(wgpu::CompareFunction::Less),
                stencil: Default::default(),
                bias: wgpu::DepthBiasState { constant: 0, slope_scale: 1.5, clamp: 0.0 },
            }),
            multisample: wgpu::MultisampleState::default(),
            fragment: None,
            multiview_mask: None,
            cache: None,
        })
    }
}

fn cache_group(device: &wgpu::Device, layout: &wgpu::BindGroupLayout, buffer: &wgpu::Buffer) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("skin cache group (writable)"),
        layout,
        entries: &[wgpu::BindGroupEntry { binding: 0, resource: buffer.as_entire_binding() }],
    })
}

/// The ground receiver's pipeline and bind group layout: blended over what is there,
/// depth-tested against the scene, writing no depth (the grid and the character go on it).
fn ground_pipeline(
    device: &wgpu::Device,
    color_format: wgpu::TextureFormat,
    samples: u32,
) -> (wgpu::RenderPipeline, wgpu::BindGroupLayout) {
    let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
        label: Some("ground: uniform + shadow map"),
        entries: &[
            uniform_entry(0, wgpu::ShaderStages::VERTEX_FRAGMENT, false),
            wgpu::BindGroupLayoutEntry {
                binding: 1,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Depth,
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            },
            wgpu::BindGroupLayoutEntry {
                binding: 2,
                visibility: wgpu::ShaderStages::FRAGMENT,
                ty: wgpu::BindingType::Sampler(wgpu::SamplerBindingType::Comparison),
                count: None,
            },
        ],
    });
    let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
        label: Some("ground pipeline layout"),
        bind_group_layouts: &[Some(&layout)],
        immediate_size: 0,
    });
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("ground.wgsl"),
        source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/ground.wgsl").into()),
    });
    let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("ground receiver"),
        layout: Some(&pipeline_layout),
        vertex: wgpu::VertexState {
            module: &module,
            entry_point: Some("vs_ground"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        primitive: wgpu::PrimitiveState { topology: wgpu::PrimitiveTopology::TriangleList, ..Default::default() },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(false),
            depth_compare: Some(wgpu::CompareFunction::LessEqual),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: wgpu::MultisampleState { count: samples, ..Default::default() },
        fragment: Some(wgpu::FragmentState {
            module: &module,
            entry_point: Some("fs_ground"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format: color_format,
                blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    });
    (pipeline, layout)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec4Swizzles;

    fn frac(v: f32) -> f32 {
        v - v.floor()
    }

    #[test]
    fn the_ground_hull_holds_its_points_with_the_margin() {
        // A unit square's corners with points inside and on its edges: the hull is the square
        // grown by the margin, each corner moved out along its diagonal by margin·√2.
        let mut pts = vec![Vec2::ZERO, Vec2::X, Vec2::ONE, Vec2::Y];
        pts.extend([Vec2::splat(0.5), Vec2::new(0.5, 0.0), Vec2::new(0.2, 0.7), Vec2::ONE]);
        let h = GroundHull::around(&pts, 0.1);
        assert_eq!(h.count, 4, "{h:?}");
        for c in &h.corners[..4] {
            assert!((c.x.abs().min((c.x - 1.0).abs()) - 0.1).abs() < 1e-5, "{c}");
            assert!((c.y.abs().min((c.y - 1.0).abs()) - 0.1).abs() < 1e-5, "{c}");
        }
        for p in &pts {
            assert!(h.contains(*p));
        }
        assert!(h.contains(Vec2::new(-0.09, 0.5)) && !h.contains(Vec2::new(-0.11, 0.5)));
        // Random clouds: every point inside the hull of them all.
        let mut seed = 12345u32;
        let mut rnd = || {
            seed = seed.wrapping_mul(1664525).wrapping_add(1013904223);
            (seed >> 8) as f32 / (1 << 24) as f32
        };
        for _ in 0..200 {
            let cloud: Vec<Vec2> = (0..16).map(|_| Vec2::new(rnd() * 3.0 - 1.0, rnd() * 2.0)).collect();
            let h = GroundHull::around(&cloud, 1e-4);
            assert!(h.count >= 3);
            for p in &cloud {
                assert!(h.contains(*p), "{p} outside {:?}", &h.corners[..h.count]);
            }
        }
        // Degenerate input: no polygon.
        assert_eq!(GroundHull::around(&[Vec2::ZERO, Vec2::X, Vec2::new(2.0, 0.0)], 0.1).count, 0);
        assert_eq!(GroundHull::around(&[Vec2::NAN, Vec2::ZERO], 0.1).count, 0);
    }

    #[test]
    fn the_ground_hull_holds_the_shadow_of_everything_in_the_focus() {
        // Points all through the focus box, cast along the light onto the ground (or as far
        // as the map reaches), land inside the receiver's hull, for a steep, a low and an
        // overhead light.
        let focus = Aabb { min: Vec3::new(-0.4, 0.0, -0.3), max: Vec3::new(0.4, 1.8, 0.3) };
        for travel in [-DEFAULT_KEY_TOWARDS, Vec3::new(0.9, -0.25, 0.3), Vec3::new(0.01, -1.0, 0.0)] {
            let f = fit(travel, &focus, 0.0, 1024).unwrap();
            assert!(f.ground.count >= 3);
            let d = travel.normalize();
            for i in 0..1000 {
                let u = Vec3::new((i % 10) as f32, ((i / 10) % 10) as f32, (i / 100) as f32) / 9.0;
                let p = focus.min + (focus.max - focus.min) * u;
                // Capped, as the map is, at three of the focus's diagonals.
                let on_ground = p + d * (p.y / -d.y).min(3.0 * focus.diagonal());
                let xz = Vec2::new(on_ground.x, on_ground.z);
                assert!(f.ground.contains(xz), "{travel}: the shadow of {p} at {xz} is outside the hull");
            }
        }
    }

    #[test]
    fn the_map_is_sized_to_the_pixels_its_area_spans() {
        // 1.5 texels per pixel over the fitted square: an area spanning 400 px whose square is
        // 1.1× its diagonal needs 660 texels: 1024.
        assert_eq!(map_size(2.2, 2.0, Some(400.0), SHADOW_MAP_MIN), 1024);
        // A close-up needs more than the largest map: the largest.
        assert_eq!(map_size(2.2, 2.0, Some(5000.0), 1024), SHADOW_MAP_SIZE);
        // A far view: the smallest.
        assert_eq!(map_size(2.2, 2.0, Some(20.0), 1024), SHADOW_MAP_MIN);
        // Unknown span (a corner behind the camera): the largest.
        assert_eq!(map_size(2.2, 2.0, None, 512), SHADOW_MAP_SIZE);
        // Hysteresis: at 2048 a need of 900 texels (44%) keeps it, 780 (38%) halves it.
        assert_eq!(map_size(1.0, 1.0, Some(600.0), 2048), 2048);
        assert_eq!(map_size(1.0, 1.0, Some(520.0), 2048), 1024);
        // Growing is immediate: 1100 texels at 1024 → 2048.
        assert_eq!(map_size(1.0, 1.0, Some(733.4), 1024), 2048);
    }

    #[test]
    fn the_screen_span_is_the_projected_boxs_larger_side() {
        // A 2×1×0 box 10 units in front of a 90° camera looking down −Z: the box spans
        // 2/(2·10·tan45°) of an 800 px wide view = 80 px across, 40 px up.
        // A 90° perspective: clip = (x, y, ·, −z).
        let proj = Mat4::from_cols(Vec4::X, Vec4::Y, Vec4::new(0.0, 0.0, 0.0, -1.0), Vec4::Z);
        let b = Aabb { min: Vec3::new(-1.0, -0.5, -10.0), max: Vec3::new(1.0, 0.5, -10.0) };
        let span = screen_span(&b, proj, (800.0, 800.0)).unwrap();
        assert!((span - 80.0).abs() < 1e-3, "{span}");
        let behind = Aabb { min: Vec3::new(-1.0, -1.0, -1.0), max: Vec3::new(1.0, 1.0, 1.0) };
        assert_eq!(screen_span(&behind, proj, (800.0, 800.0)), None, "a corner behind the eye");
    }

    #[test]
    fn the_fit_moves_by_whole_texels() {
        let travel = -DEFAULT_KEY_TOWARDS;
        let a = Aabb { min: Vec3::new(-0.4, 0.0, -0.3), max: Vec3::new(0.4, 1.8, 0.3) };
        let fa = fit(travel, &a, 0.0, SHADOW_MAP_SIZE).unwrap();
        let p = Vec3::new(0.123, 0.456, -0.0789);
        let texel_of = |f: &ShadowFit| {
            let c = f.view_proj * p.extend(1.0);
            (c.xy() / c.w * 0.5 + 0.5) * SHADOW_MAP_SIZE as f32
        };
        let ta = texel_of(&fa);
        for shift in [Vec3::new(0.0137, 0.0, 0.0021), Vec3::new(-0.31, 0.02, 0.77), Vec3::new(2.5, 0.0, -1.3)] {
            let b = Aabb { min: a.min + shift, max: a.max + shift };
            let fb = fit(travel, &b, shift.y, SHADOW_MAP_SIZE).unwrap();
            assert_eq!(fa.texel, fb.texel, "same size, same texel");
            let tb = texel_of(&fb);
            for k in 0..2 {
                let d = (frac(ta[k]) - frac(tb[k])).abs();
                assert!(d.min(1.0 - d) < 2e-2, "texel fraction moved: {ta} {tb} (shift {shift})");
            }
        }
        // Every corner of the focus and its shadow on the ground are inside the map.
        for c in a.corners() {
            let q = fa.view_proj * c.extend(1.0);
            assert!(q.x.abs() <= 1.0 && q.y.abs() <= 1.0 && (0.0..=1.0).contains(&q.z), "{c} → {q}");
        }
    }

    #[test]
    fn the_key_is_the_brightest_directional_light() {
        let mut dim = default_key_light();
        dim.color = [0.5, 0.5, 0.5, 0.0];
        let point = PunctualLight { position: [0.0, 1.0, 0.0, LIGHT_POINT], color: [99.0; 4], ..dim };
        assert_eq!(key_light(&[point, dim, default_key_light(), dim]), Some(2));
        assert_eq!(key_light(&[point]), None);
    }
}
