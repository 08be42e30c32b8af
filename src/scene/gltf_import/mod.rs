//! glTF 2.0 import: the only module that touches the `gltf` crate.
//!
//! The steps, each in its own file: `glb` splits a GLB container; `document` checks and
//! repairs the JSON and hands it to the `gltf` crate, whose validation runs next; `sources`
//! reads buffer and image URIs (data URIs, regular files inside the model's folder, never past
//! a stated length); `checks` turns what the glTF-Validator counts as errors but a viewer can
//! still show into warnings; this file builds the [`Scene`], reading accessors with explicit
//! bounds checks. A broken file gives an [`ImportError`] or a warning that names the object
//! (as the validator's JSON pointer does) and the problem, never a panic, and the bytes decoded
//! per file are capped by [`MAX_DECODED_BYTES`].

mod checks;
mod document;
mod formats;
mod glb;
mod material;
mod rules;
mod sources;

use std::borrow::Cow;
use std::cell::Cell;
use std::collections::{BTreeMap, HashMap, HashSet};
use std::path::Path;
use std::time::Instant;

use glam::{Mat4, Quat, Vec3};
use gltf::accessor::{DataType, Dimensions};
use rayon::prelude::*;

use super::clip::{Clip, Interpolation, Keys, Property, Track};
pub use super::limits::MAX_DECODED_BYTES;
use super::{
    DQS_BLEND_ATTRIBUTE, Mesh, MorphTarget, Node, Primitive, Scene, Skin, Summary, Texture, Transform, draco, ext,
    node_constraint, vrm,
};
pub use sources::{ImportOptions, MAX_IMAGE_FILE_BYTES};
use sources::{Limit, Sources, Unread};

/// Why a file was refused. The message always names the object (and JSON pointer where known).
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    #[error("cannot read {path}: {source}")]
    Io { path: String, source: std::io::Error },
    #[error("not a valid glTF file: {0}")]
    Parse(String),
    #[error("{0}")]
    Invalid(String),
    /// Data that live in a buffer that was not fetched: what needs it is skipped, not the file.
    #[error("{0}")]
    Unavailable(String),
}

type Result<T> = std::result::Result<T, ImportError>;

fn invalid<T>(msg: impl Into<String>) -> Result<T> {
    Err(ImportError::Invalid(msg.into()))
}

/// Largest component count (elements × components) accepted for an accessor that has no
/// buffer view: its zeros are made from nothing, so the file's size cannot bound them.
const MAX_VIEWLESS_COMPONENTS: usize = 1 << 24;
/// Largest decoded texture side; bigger images are skipped with a warning.
const MAX_TEXTURE_SIDE: u32 = 8192;
/// Largest model file read (`.gltf` or `.glb`); its buffers and images are counted apart.
const MAX_MODEL_FILE_BYTES: u64 = 2 << 30;

/// Imports a `.gltf` (external or data-URI buffers) or `.glb` file with default options.
pub fn import_file(path: &Path) -> Result<Scene> {
    import_file_with(path, ImportOptions::default())
}

/// Imports a `.gltf` or `.glb` file; `options` say what else it may read.
pub fn import_file_with(path: &Path, options: ImportOptions) -> Result<Scene> {
    import_file_timed(path, options).map(|(scene, _)| scene)
}

/// [`import_file_with`], and where its time went (`sinew bench load`).
pub fn import_file_timed(path: &Path, options: ImportOptions) -> Result<(Scene, ImportTimings)> {
    import_file_as(path, options, Purpose::Scene)
}

/// The [`Summary`] of a `.gltf` or `.glb` file (`sinew info`): the same file checked the same
/// way, with the same counts and warnings as `import_file_with(..).summary()` and the same
/// refusals, but the per-vertex arrays that only drawing needs (8-wide joints and weights) are
/// not built.
pub fn import_file_summary(path: &Path, options: ImportOptions) -> Result<Summary> {
    import_file_as(path, options, Purpose::Summary).map(|(scene, _)| scene.summary())
}

/// What an import is for.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Purpose {
    /// A complete scene.
    Scene,
    /// Its summary only: everything is read and checked, the drawing-only arrays are skipped.
    Summary,
}

fn import_file_as(path: &Path, options: ImportOptions, purpose: Purpose) -> Result<(Scene, ImportTimings)> {
    let start = Instant::now();
    let what = path.display().to_string();
    let bytes = sources::read_regular_file(path, MAX_MODEL_FILE_BYTES, "model file").map_err(|e| ImportError::Io {
        path: what,
        source: std::io::Error::other(e.trim_start_matches("model file: ").to_string()),
    })?;
    let read_ms = ms_since(start);
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| path.display().to_string());
    let (scene, mut timings) = import_guarded(&bytes, &name, path.parent(), options, purpose)?;
    timings.read_ms = read_ms;
    timings.total_ms = ms_since(start);
    Ok((scene, timings))
}

/// Imports from memory; `base_dir` resolves relative URIs (None: external files are refused).
pub fn import_slice(bytes: &[u8], name: &str, base_dir: Option<&Path>) -> Result<Scene> {
    import_slice_with(bytes, name, base_dir, ImportOptions::default())
}

/// [`import_slice`] with explicit options.
pub fn import_slice_with(bytes: &[u8], name: &str, base_dir: Option<&Path>, options: ImportOptions) -> Result<Scene> {
    import_guarded(bytes, name, base_dir, options, Purpose::Scene).map(|(scene, _)| scene)
}

/// Where one import's time went, in milliseconds. The stages do not overlap, so they sum to
/// at most `total_ms` (the rest is glue between them).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct ImportTimings {
    /// Reading the model file into memory.
    pub read_ms: f64,
    /// Splitting the GLB; reading, checking and repairing the JSON; the `gltf` crate's parse.
    pub parse_ms: f64,
    /// The `gltf` crate's validation, the decode cap, the glTF-Validator's checks (views,
    /// accessor bounds, min/max, finite floats, weights) and the checks of the values read
    /// (indices in range, joints inside the skin, finite positions, key times).
    pub validate_ms: f64,
    /// Buffers: the GLB binary chunk (borrowed, not copied), data URIs, external files.
    pub buffers_ms: f64,
    /// Extensions: the raw JSON for EXT_meshopt_compression and KHR_texture_transform,
    /// meshopt decoding.
    pub extensions_ms: f64,
    /// Accessor decoding into the scene's types (positions, indices, joints, weights, UVs,
    /// matrices, keys).
    pub decode_ms: f64,
    /// Normals: the file's checked for unit length and normalized, or flat normals made.
    pub normals_ms: f64,
    /// Images decoded into textures.
    pub images_ms: f64,
    /// The rest of building the scene: nodes and hierarchy, materials, skins, weight
    /// renormalization, clips.
    pub scene_ms: f64,
    /// The whole import, file read included.
    pub total_ms: f64,
}

impl ImportTimings {
    /// The stages by name, in the order they run (`total_ms` not included).
    pub fn stages(&self) -> [(&'static str, f64); 9] {
        [
            ("read", self.read_ms),
            ("parse", self.parse_ms),
            ("validate", self.validate_ms),
            ("buffers", self.buffers_ms),
            ("extensions", self.extensions_ms),
            ("decode", self.decode_ms),
            ("normals", self.normals_ms),
            ("images", self.images_ms),
            ("scene", self.scene_ms),
        ]
    }
}

fn ms_since(t: Instant) -> f64 {
    t.elapsed().as_secs_f64() * 1e3
}

/// Where the time of one import is being counted.
#[derive(Clone, Copy)]
enum Stage {
    Validate,
    Decode,
    Normals,
    Images,
    /// The share of the checks' accessor pass that decoded data for the build (the pass
    /// decodes and checks in one go; its time is split by what each part took).
    CheckDecode,
}

/// Milliseconds per [`Stage`], added up as the build runs (the build's other time is `scene_ms`).
#[derive(Default)]
struct Clock {
    spent: Cell<[f64; 5]>,
}

impl Clock {
    /// Runs `f`, counting its time to `stage`. Timed calls never nest.
    fn time<T>(&self, stage: Stage, f: impl FnOnce() -> T) -> T {
        let t = Instant::now();
        let out = f();
        let mut spent = self.spent.get();
        spent[stage as usize] += ms_since(t);
        self.spent.set(spent);
        out
    }

    fn add(&self, stage: Stage, ms: f64) {
        let mut spent = self.spent.get();
        spent[stage as usize] += ms;
        self.spent.set(spent);
    }

    fn get(&self, stage: Stage) -> f64 {
        self.spent.get()[stage as usize]
    }
}

fn import_guarded(
    bytes: &[u8],
    name: &str,
    base_dir: Option<&Path>,
    options: ImportOptions,
    purpose: Purpose,
) -> Result<(Scene, ImportTimings)> {
    // The gltf crate unwraps in places its validation does not cover; a panic there must
    // still end as a refusal, never as a crash of the viewer.
    std::panic::catch_unwind(|| import_unguarded(bytes, name, Sources::new(base_dir, options), purpose)).unwrap_or_else(
        |p| {
            let what = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            Err(ImportError::Invalid(format!(
                "internal error while reading the file (a bug in sinew, please report it): {what}"
            )))
        },
    )
}

fn import_unguarded(bytes: &[u8], name: &str, sources: Sources, purpose: Purpose) -> Result<(Scene, ImportTimings)> {
    let start = Instant::now();
    let mut t = ImportTimings::default();
    let mut warnings = Vec::new();
    let (json, blob) = if glb::is_glb(bytes) {
        let g = glb::parse(bytes).map_err(ImportError::Parse)?;
        warnings.extend(g.warnings);
        (g.json, g.bin)
    } else {
        (bytes, None)
    };
    let parsed = document::parse(json).map_err(ImportError::Parse)?;
    warnings.extend(parsed.warnings);
    let doc = gltf::Document::from_json_without_validation(parsed.root);
    t.parse_ms = ms_since(start);
    let at = Instant::now();
    let broken_accessors = validate(&doc)?;
    for (i, why) in &broken_accessors {
        warnings.push(format!("accessor {i}: {why}; the accessor cannot be read"));
    }
    t.validate_ms = ms_since(at);
    let at = Instant::now();
    let used = |name: &str| doc.extensions_used().any(|e| e == name);
    // The extensions the `gltf` crate does not parse are read from the raw JSON.
    // Without the `draco` feature a file that only uses Draco (not requires it) is read from
    // its uncompressed fallback.
    let draco = used("KHR_draco_mesh_compression") && cfg!(feature = "draco");
    let raw = if used("EXT_meshopt_compression") || used("KHR_texture_transform") || draco {
        Some(ext::raw_json(bytes).map_err(ImportError::Parse)?)
    } else {
        None
    };
    let uv_transforms = match &raw {
        Some(root) => (0..doc.materials().len()).map(|m| ext::UvTransform::base_color(root, m)).collect(),
        None => Vec::new(),
    };
    let quantized = used("KHR_mesh_quantization");
    t.extensions_ms = ms_since(at);
    let mut importer = Importer {
        doc: &doc,
        sources,
        buffers: Vec::new(),
        absent: Vec::new(),
        decoded: Cell::new(0),
        nodeless_channels: parsed.nodeless_channels,
        broken_accessors,
        warnings,
        meshopt_views: Vec::new(),
        draco_accessors: HashMap::new(),
        quantized,
        uv_transforms,
        fallback_buffers: raw.as_ref().map(ext::fallback_buffers).unwrap_or_default(),
        clock: Clock::default(),
        decoded_cache: Default::default(),
        bad_images: HashSet::new(),
        image_files: Default::default(),
        purpose,
    };
    let at = Instant::now();
    importer.check_decoded_total()?;
    t.validate_ms += ms_since(at);
    let at = Instant::now();
    importer.load_buffers(blob)?;
    t.buffers_ms = ms_since(at);
    let at = Instant::now();
    if let Some(root) = &raw {
        importer.decode_meshopt(root)?;
        if draco {
            importer.decode_draco(root)?;
        }
    }
    t.extensions_ms += ms_since(at);
    let at = Instant::now();
    importer.check_document();
    let moved = importer.clock.get(Stage::CheckDecode);
    t.validate_ms += (ms_since(at) - moved).max(0.0);
    let at = Instant::now();
    let mut scene = importer.build(name).map_err(|e| with_buffer_faults(e, &importer.warnings))?;
    scene.warnings.append(&mut importer.warnings);
    // The VRM extensions (the gltf crate does not know them): a hook into `scene::vrm`.
    if [vrm::SPRING_BONE, vrm::VRM, vrm::VRM0, node_constraint::NODE_CONSTRAINT].iter().any(|e| used(e)) {
        let root = ext::raw_json(bytes).map_err(ImportError::Parse)?;
        (scene.springs, scene.vrm) = vrm::read(&root, scene.nodes.len(), &mut scene.warnings);
        crate::scene::vrm0::apply(&root, &mut scene);
        scene.constraints = node_constraint::read(&root, &mut scene.warnings);
    }
    let build_ms = ms_since(at);
    let clock = &importer.clock;
    t.validate_ms += clock.get(Stage::Validate);
    t.decode_ms = clock.get(Stage::Decode) + moved;
    t.normals_ms = clock.get(Stage::Normals);
    t.images_ms = clock.get(Stage::Images);
    t.scene_ms = (build_ms
        - clock.get(Stage::Validate)
        - clock.get(Stage::Decode)
        - clock.get(Stage::Normals)
        - clock.get(Stage::Images))
    .max(0.0);
    t.total_ms = ms_since(start);
    Ok((scene, t))
}

/// A refusal that may follow from a buffer's fault (bytes missing, a short file) says so:
/// the buffer warnings found before it are added to its message.
fn with_buffer_faults(e: ImportError, warnings: &[String]) -> ImportError {
    let faults: Vec<&str> = warnings.iter().filter(|w| w.starts_with("buffer ")).take(3).map(String::as_str).collect();
    match e {
        ImportError::Invalid(m) if !faults.is_empty() => {
            ImportError::Invalid(format!("{m} (after: {})", faults.join("; ")))
        }
        other => other,
    }
}

/// The `gltf` crate's validation (index ranges, required fields), minus three checks that are
/// stricter than the glTF 2.0 spec: an accessor may omit `bufferView` (its data are zeros), a
/// texture may omit `source` (an extension supplies the image), and a primitive may omit
/// POSITION (it is skipped with a warning). The reader below handles all three.
fn validate(doc: &gltf::Document) -> Result<BTreeMap<usize, String>> {
    use gltf::json::validation::Validate;
    let root = doc.as_json();
    // Required extensions are sinew's call, not the crate's (it knows none of gltfpack's).
    for (i, name) in root.extensions_required.iter().enumerate() {
        if !ext::SUPPORTED.contains(&name.as_str()) {
            return Err(ImportError::Parse(ext::unsupported(name, i)));
        }
    }
    // gltf-json's own check of POSITION indexes the accessor list unchecked; check it first.
    for (m, mesh) in root.meshes.iter().enumerate() {
        for (p, prim) in mesh.primitives.iter().enumerate() {
            for (semantic, acc) in &prim.attributes {
                if acc.value() >= root.accessors.len() {
                    let name = match semantic {
                        gltf::json::validation::Checked::Valid(s) => s.to_string(),
                        _ => "attribute".into(),
                    };
                    return Err(ImportError::Parse(format!(
                        "/meshes/{m}/primitives/{p}/attributes/{name}: accessor {} does not exist ({} accessors)",
                        acc.value(),
                        root.accessors.len()
                    )));
                }
            }
        }
    }
    let mut errors = Vec::new();
    let mut broken = BTreeMap::new();
    root.validate(root, gltf::json::Path::new, &mut |path, error| {
        let p = path().to_string();
        let spec_allows = matches!(error, gltf::json::validation::Error::Missing)
            && ((p.starts_with("accessors[") && p.ends_with("].bufferView"))
                || (p.starts_with("textures[") && p.ends_with("].source"))
                || (p.starts_with("meshes[") && p.ends_with(".attributes[\"POSITION\"]")));
        // An accessor of an unknown type is an error only once something reads it.
        let bad_type = matches!(error, gltf::json::validation::Error::Invalid)
            && p.starts_with("accessors[")
            && (p.ends_with("].type") || p.ends_with("].componentType"));
        if bad_type {
            let index = p["accessors[".len()..].split(']').next().and_then(|i| i.parse().ok());
            if let Some(i) = index {
                broken.insert(i, format!("{} is not a glTF accessor type", json_pointer(&p)));
                return;
            }
        }
        // Required extensions were checked above against what sinew reads.
        if !spec_allows && !p.starts_with("extensionsRequired") {
            errors.push((path(), error));
        }
    });
    if errors.is_empty() { Ok(broken) } else { Err(describe_gltf_error(gltf::Error::Validation(errors))) }
}

fn describe_gltf_error(err: gltf::Error) -> ImportError {
    match err {
        gltf::Error::Validation(list) => {
            let parts: Vec<String> =
                list.iter().take(8).map(|(path, e)| format!("{}: {}", json_pointer(&path.to_string()), e)).collect();
            let more = if list.len() > 8 { format!(" (and {} more)", list.len() - 8) } else { String::new() };
            ImportError::Parse(format!("{}{}", parts.join("; "), more))
        }
        other => ImportError::Parse(other.to_string()),
    }
}

/// `meshes[0].primitives[1]` -> `/meshes/0/primitives/1`.
fn json_pointer(path: &str) -> String {
    let mut out = String::from("/");
    out.push_str(
        &path.replace("[", ".").replace("]", "").split('.').filter(|s| !s.is_empty()).collect::<Vec<_>>().join("/"),
    );
    out
}

struct Importer<'a> {
    doc: &'a gltf::Document,
    sources: Sources,
    /// Each buffer's bytes; the GLB binary chunk is borrowed from the file, not copied.
    buffers: Vec<Cow<'a, [u8]>>,
    /// Per buffer: why its bytes are absent (a URI that was not fetched, no data at all).
    absent: Vec<Option<String>>,
    /// Bytes decoded so far, against [`MAX_DECODED_BYTES`].
    decoded: Cell<u64>,
    /// (animation, channel) pairs without a target node (see [`document::Parsed`]).
    nodeless_channels: HashSet<(usize, usize)>,
    /// Accessors whose type is not a glTF type, with the reason.
    broken_accessors: BTreeMap<usize, String>,
    warnings: Vec<String>,
    /// EXT_meshopt_compression: a compressed buffer view's decoded bytes, by view index.
    meshopt_views: Vec<Option<Vec<u8>>>,
    /// KHR_draco_mesh_compression: a Draco primitive's accessors, decoded and tightly packed
    /// in their declared component types, by accessor index.
    draco_accessors: HashMap<usize, Vec<u8>>,
    /// KHR_mesh_quantization: POSITION and TEXCOORD may be plain integers.
    quantized: bool,
    /// KHR_texture_transform on each material's base colour texture.
    uv_transforms: Vec<Option<ext::UvTransform>>,
    /// Buffers marked as EXT_meshopt_compression fallbacks.
    fallback_buffers: Vec<usize>,
    /// Time spent per stage while the scene is built.
    clock: Clock,
    /// Accessors the checks already decoded for the build (by index; see
    /// `checks::scan_dense_accessors`), each a `Vec<[f32; N]>` or `Vec<[u32; N]>`, taken by
    /// the first read.
    decoded_cache: std::cell::RefCell<HashMap<usize, Decoded>>,
    /// Images that cannot be read or are cut short (already named in a warning).
    bad_images: HashSet<usize>,
    /// The bytes of images read from URIs by the checks, kept for decoding.
    image_files: std::cell::RefCell<HashMap<usize, Vec<u8>>>,
    /// For [`Purpose::Summary`] the drawing-only arrays are not built.
    purpose: Purpose,
}

/// A decoded accessor waiting in [`Importer::decoded_cache`].
type Decoded = Box<dyn std::any::Any + Send>;

impl<'a> Importer<'a> {
    fn load_buffers(&mut self, blob: Option<&'a [u8]>) -> Result<()> {
        for buffer in self.doc.buffers() {
            let i = buffer.index();
            let what = format!("buffer {i}");
            let declared = buffer.length();
            let mut missing = None;
            let mut data = match buffer.source() {
                // Only the first buffer may live in the GLB chunk. A buffer without data is
                // legal; what reads from it is skipped with a warning (see `absent`).
                gltf::buffer::Source::Bin => match (i, blob) {
                    (0, Some(b)) => {
                        // The chunk is padded to 4 bytes.
                        if b.len() < declared || b.len() > declared + 3 {
                            self.warnings.push(format!(
                                "{what}: byteLength is {declared} but the GLB binary chunk has {} bytes",
                                b.len()
                            ));
                        }
                        Cow::Borrowed(b)
                    }
                    // EXT_meshopt_compression's fallback buffers may have no data: the compressed
                    // views are decoded from elsewhere (`decode_meshopt`).
                    _ if self.fallback_buffers.contains(&i) => {
                        missing = Some(format!("{what} is an EXT_meshopt_compression fallback without data"));
                        Cow::Borrowed(&[][..])
                    }
                    (0, None) => {
                        let why = format!("{what} has no uri and the file has no GLB binary chunk");
                        self.warnings.push(format!("{why}; what uses it is skipped"));
                        missing = Some(why);
                        Cow::Borrowed(&[][..])
                    }
                    _ => {
                        let why = format!("{what} has no uri (only buffer 0 may use the GLB chunk)");
                        self.warnings.push(format!("{why}; what uses it is skipped"));
                        missing = Some(why);
                        Cow::Borrowed(&[][..])
                    }
                },
                gltf::buffer::Source::Uri(uri) => match self.sources.read(uri, Limit::Prefix(declared as u64), &what) {
                    Ok((bytes, mime)) => {
                        if let Some(m) = mime
                            .filter(|m| !matches!(m.as_str(), "application/octet-stream" | "application/gltf-buffer"))
                        {
                            self.warnings.push(format!(
                                "{what}: data URI media type {m:?} is not application/octet-stream or application/gltf-buffer"
                            ));
                        }
                        if bytes.len() != declared {
                            self.warnings.push(format!(
                                "{what}: byteLength is {declared} but its data has {} bytes",
                                bytes.len()
                            ));
                        }
                        Cow::Owned(bytes)
                    }
                    Err(Unread::NotFetched(msg)) => {
                        self.warnings.push(format!("{msg}; what uses it is skipped"));
                        missing = Some(msg);
                        Cow::Borrowed(&[][..])
                    }
                    Err(Unread::Refused(msg)) => return invalid(msg),
                },
            };
            if declared == 0 {
                self.warnings.push(format!("{what}: byteLength is 0 (must be at least 1)"));
            }
            // Bytes past byteLength are not part of the buffer.
            match &mut data {
                Cow::Borrowed(b) => *b = &b[..declared.min(b.len())],
                Cow::Owned(v) => v.truncate(declared),
            }
            self.buffers.push(data);
            self.absent.push(missing);
        }
        Ok(())
    }

    fn read_uri(&self, uri: &str, limit: Limit, what: &str) -> Result<Vec<u8>> {
        match self.sources.read(uri, limit, what) {
            Ok((bytes, _)) => Ok(bytes),
            Err(Unread::NotFetched(m) | Unread::Refused(m)) => invalid(m),
        }
    }

    /// Refuses, before anything is allocated, a file whose accessors would decode into more
    /// than [`MAX_DECODED_BYTES`], counting an accessor once per use.
    fn check_decoded_total(&self) -> Result<()> {
        let doc = self.doc;
        let mut uses: Vec<(gltf::Accessor, String)> = Vec::new();
        for m in doc.meshes() {
            for p in m.primitives() {
                let here = format!("mesh {} primitive {}", m.index(), p.index());
                uses.extend(p.attributes().map(|(sem, a)| (a, format!("{} of {here}", sem.to_string()))));
                uses.extend(p.indices().map(|a| (a, format!("indices of {here}"))));
            }
        }
        for s in doc.skins() {
            uses.extend(s.inverse_bind_matrices().map(|a| (a, format!("inverseBindMatrices of skin {}", s.index()))));
        }
        for a in doc.animations() {
            for s in a.samplers() {
                let here = format!("animation {} sampler {}", a.index(), s.index());
                uses.push((s.input(), format!("input of {here}")));
                uses.push((s.output(), format!("output of {here}")));
            }
        }
        let mut total = 0u64;
        for (acc, role) in uses {
            if self.broken_accessors.contains_key(&acc.index()) {
                continue;
            }
            total = total.saturating_add(decoded_size(&acc));
            if total > MAX_DECODED_BYTES {
                return invalid(format!(
                    "accessor {} ({role}): the file's accessors would decode into more than {} MiB \
                     (counting each use); refused",
                    acc.index(),
                    MAX_DECODED_BYTES >> 20
                ));
            }
        }
        Ok(())
    }

    /// Counts `bytes` against [`MAX_DECODED_BYTES`] before they are allocated.
    fn charge(&self, bytes: u64, what: &str) -> Result<()> {
        let total = self.decoded.get().saturating_add(bytes);
        if total > MAX_DECODED_BYTES {
            return invalid(format!(
                "{what}: the file decodes into more than {} MiB in all; refused",
                MAX_DECODED_BYTES >> 20
            ));
        }
        self.decoded.set(total);
        Ok(())
    }

    fn build(&mut self, name: &str) -> Result<Scene> {
        let nodes = self.nodes()?;
        let (order, roots) = self.order_and_roots(&nodes)?;
        let mut materials = self.materials();
        let textures = self.resolve_textures(&mut materials);
        let skins = self.skins()?;
        let meshes = self.meshes(&nodes, &skins)?;
        let clips = self.animations(nodes.len())?;
        Ok(Scene {
            name: name.to_string(),
            nodes,
            roots,
            order,
            meshes,
            skins,
            materials,
            textures,
            clips,
            warnings: Vec::new(),
            ..Scene::default()
        })
    }

    fn nodes(&mut self) -> Result<Vec<Node>> {
        let mut nodes: Vec<Node> = Vec::new();
        for n in self.doc.nodes() {
            let i = n.index();
            let (rest, rest_matrix) = match n.transform() {
                gltf::scene::Transform::Decomposed { translation, rotation, scale } => {
                    let r = Quat::from_array(rotation);
                    let rotation = if r.length_squared() > 0.0 { r.normalize() } else { Quat::IDENTITY };
                    let t = Transform { translation: Vec3::from(translation), rotation, scale: Vec3::from(scale) };
                    if !(t.translation.is_finite() && t.rotation.is_finite() && t.scale.is_finite()) {
                        return invalid(format!("node {i}: transform has a non-finite value"));
                    }
                    (t, None)
                }
                gltf::scene::Transform::Matrix { matrix } => {
                    let m = Mat4::from_cols_array_2d(&matrix);
                    if !m.is_finite() {
                        return invalid(format!("node {i}: matrix has a non-finite value"));
                    }
                    let (s, r, t) = m.to_scale_rotation_translation();
                    let trs = Transform { translation: t, rotation: r.normalize(), scale: s };
                    // Keep the matrix itself when TRS cannot reproduce it (shear, projection).
                    let exact = trs
                        .to_mat4()
                        .abs_diff_eq(m, 1e-4 * (1.0 + m.abs().to_cols_array().iter().fold(0.0f32, |a, &b| a.max(b))));
                    (trs, if exact { None } else { Some(m) })
                }
            };
            nodes.push(Node {
                name: n.name().map(str::to_string).unwrap_or_else(|| format!("node {i}")),
                parent: None,
                children: n.children().map(|c| c.index()).collect(),
                rest,
                rest_matrix,
                mesh: n.mesh().map(|m| m.index()),
                skin: n.skin().map(|s| s.index()),
            });
        }
        for i in 0..nodes.len() {
            for c in nodes[i].children.clone() {
                if c == i {
                    let listed: Vec<String> = (0..nodes.len())
                        .filter(|&n| n != i && nodes[n].children.contains(&c))
                        .map(|n| format!("node {n}"))
                        .collect();
                    let also = if listed.is_empty() {
                        String::new()
                    } else {
                        format!(" (also a child of {})", listed.join(", "))
                    };
                    return invalid(format!("node {i}: lists itself as a child{also}"));
                }
                if let Some(p) = nodes[c].parent {
                    return invalid(format!("node {c}: is a child of both node {p} and node {i}"));
                }
                nodes[c].parent = Some(i);
            }
        }
        Ok(nodes)
    }

    /// The displayed scene's nodes parents-first, then the nodes outside it that its skins
    /// need (their globals must be computed but they are not drawn), and the scene's roots.
    /// The displayed scene is the default one, else scene 0, else every parentless node.
    /// Cycles are refused.
    fn order_and_roots(&mut self, nodes: &[Node]) -> Result<(Vec<usize>, Vec<usize>)> {
        let parents_first = |starts: &[usize]| {
            let mut order = Vec::with_capacity(nodes.len());
            let mut stack: Vec<usize> = starts.iter().rev().copied().collect();
            while let Some(n) = stack.pop() {
                order.push(n);
                stack.extend(nodes[n].children.iter().rev());
            }
            order
        };
        let all_roots: Vec<usize> = (0..nodes.len()).filter(|&i| nodes[i].parent.is_none()).collect();
        let all = parents_first(&all_roots);
        if all.len() != nodes.len() {
            let mut seen = vec![false; nodes.len()];
            all.iter().for_each(|&n| seen[n] = true);
            let stuck: Vec<String> =
                (0..nodes.len()).filter(|&n| !seen[n]).take(8).map(|n| format!("node {n}")).collect();
            return invalid(format!(
                "{}: is part of a cycle in the node hierarchy (nodes no root reaches: {})",
                stuck[0],
                stuck.join(", ")
            ));
        }
        let scene = self.doc.default_scene().or_else(|| self.doc.scenes().next());
        let roots = match scene {
            Some(s) => {
                let mut roots = Vec::new();
                for n in s.nodes() {
                    if let Some(p) = nodes[n.index()].parent {
                        return invalid(format!(
                            "scene {}: root node {} is also a child of node {p}",
                            s.index(),
                            n.index()
                        ));
                    }
                    if !roots.contains(&n.index()) {
                        roots.push(n.index());
                    }
                }
                roots
            }
            None => all_roots,
        };
        let mut order = parents_first(&roots);
        // Joints (and their ancestors) that live outside the displayed scene still move the
        // displayed meshes: keep them in the order, parents first, after the scene's own.
        let mut needed = vec![false; nodes.len()];
        order.iter().for_each(|&n| needed[n] = true);
        let mut extra = vec![false; nodes.len()];
        for &n in &order {
            let Some(skin) = nodes[n].skin else { continue };
            for j in self.doc.skins().nth(skin).into_iter().flat_map(|s| s.joints()) {
                let mut at = Some(j.index());
                while let Some(i) = at.filter(|&i| !needed[i] && !extra[i]) {
                    extra[i] = true;
                    at = nodes[i].parent;
                }
            }
        }
        order.extend(all.into_iter().filter(|&n| extra[n]));
        Ok((order, roots))
    }

    pub(super) fn decode_image(&self, index: usize) -> std::result::Result<Texture, String> {
        let json = &self.doc.as_json().images[index];
        let bytes = if let Some(view) = json.buffer_view {
            let view = self.doc.views().nth(view.value()).ok_or("buffer view out of range")?;
            self.view_bytes(&view).map_err(|e| e.to_string())?.to_vec()
        } else if let Some(b) = self.image_files.borrow_mut().remove(&index) {
            b
        } else if let Some(uri) = &json.uri {
            self.read_uri(uri, Limit::Whole(MAX_IMAGE_FILE_BYTES), &format!("image {index}"))
                .map_err(|e| e.to_string())?
        } else {
            return Err("has neither uri nor bufferView".into());
        };
        let reader = || -> std::result::Result<_, String> {
            let mut r = image::ImageReader::new(std::io::Cursor::new(&bytes[..]))
                .with_guessed_format()
                .map_err(|e| e.to_string())?;
            let mut limits = image::Limits::default();
            limits.max_image_width = Some(MAX_TEXTURE_SIDE);
            limits.max_image_height = Some(MAX_TEXTURE_SIDE);
            r.limits(limits);
            Ok(r)
        };
        let (w, h) = reader()?.into_dimensions().map_err(|e| e.to_string())?;
        self.charge(w as u64 * h as u64 * 4, &format!("image {index}")).map_err(|e| e.to_string())?;
        let img = reader()?.decode().map_err(|e| e.to_string())?.to_rgba8();
        Ok(Texture { width: img.width(), height: img.height(), rgba8: img.into_raw() })
    }

    fn skins(&mut self) -> Result<Vec<Skin>> {
        let mut out = Vec::new();
        for s in self.doc.skins() {
            let i = s.index();
            let joints: Vec<usize> = s.joints().map(|j| j.index()).collect();
            let inverse_bind = match s.inverse_bind_matrices() {
                None => vec![Mat4::IDENTITY; joints.len()],
                Some(acc) => {
                    let what = format!("accessor {} (inverseBindMatrices of skin {i})", acc.index());
                    self.usable(&acc, &what)?;
                    if acc.dimensions() != Dimensions::Mat4 || acc.data_type() != DataType::F32 {
                        return invalid(format!("{what}: must be MAT4 of FLOAT"));
                    }
                    let m: Vec<[f32; 16]> = match self.read_floats(&acc, &what) {
                        Err(ImportError::Unavailable(why)) => {
                            self.warnings.push(format!("{what}: {why}; identity matrices used"));
                            vec![Mat4::IDENTITY.to_cols_array(); joints.len()]
                        }
                        other => other?,
                    };
                    if m.len() < joints.len() {
                        return invalid(format!("{what}: has {} matrices for {} joints", m.len(), joints.len()));
                    }
                    let mats: Vec<Mat4> = m.iter().take(joints.len()).map(Mat4::from_cols_array).collect();
                    if let Some(k) = mats.iter().position(|m| !m.is_finite()) {
                        return invalid(format!("{what}: matrix {k} has a non-finite value"));
                    }
                    // glTF 2.0 §3.7.3.1: inverse bind matrices are affine and invertible.
                    if let Some(k) = mats.iter().position(|m| !checks::is_affine_invertible(m)) {
                        self.warnings.push(format!(
                            "{what}: matrix {k} is not an invertible affine matrix (last row {:?})",
                            mats[k].row(3).to_array()
                        ));
                    }
                    mats
                }
            };
            out.push(Skin {
                name: s.name().map(str::to_string).unwrap_or_else(|| format!("skin {i}")),
                joints,
                inverse_bind,
            });
        }
        Ok(out)
    }

    fn meshes(&mut self, nodes: &[Node], skins: &[Skin]) -> Result<Vec<Mesh>> {
        // The smallest joint count among the skins each mesh is drawn with.
        let mut skin_of_mesh: HashMap<usize, (usize, usize)> = HashMap::new();
        for n in nodes {
            if let (Some(m), Some(s)) = (n.mesh, n.skin) {
                let len = skins[s].joints.len();
                let e = skin_of_mesh.entry(m).or_insert((s, len));
                if len < e.1 {
                    *e = (s, len);
                }
            }
        }
        let mut out = Vec::new();
        let doc = self.doc;
        for mesh in doc.meshes() {
            let mi = mesh.index();
            let mut prims = Vec::new();
            for p in mesh.primitives() {
                match self.primitive(&p, mi, skin_of_mesh.get(&mi).copied()) {
                    Ok(Some(prim)) => prims.push(prim),
                    Ok(None) => {}
                    Err(ImportError::Unavailable(why)) => {
                        self.warnings.push(format!("mesh {mi} primitive {}: {why}; primitive skipped", p.index()))
                    }
                    Err(e) => return Err(e),
                }
            }
            let targets = prims.iter().map(|p| p.targets.len()).max().unwrap_or(0);
            let mut weights: Vec<f32> = mesh.weights().map(<[f32]>::to_vec).unwrap_or_default();
            weights.resize(targets, 0.0);
            weights.iter_mut().filter(|w| !w.is_finite()).for_each(|w| *w = 0.0);
            // extras.targetNames: the de facto convention (Blender, three.js) for target names.
            let target_names = mesh
                .extras()
                .as_ref()
                .and_then(|raw| serde_json::from_str::<serde_json::Value>(raw.get()).ok())
                .and_then(|v| {
                    let names = v.get("targetNames")?.as_array()?;
                    names.iter().map(|n| n.as_str().map(str::to_string)).collect::<Option<Vec<_>>>()
                })
                .unwrap_or_default();
            out.push(Mesh {
                name: mesh.name().map(str::to_string).unwrap_or_else(|| format!("mesh {mi}")),
                primitives: prims,
                weights,
                target_names,
            });
        }
        Ok(out)
    }

    fn primitive(
        &mut self,
        p: &gltf::mesh::Primitive,
        mi: usize,
        skin: Option<(usize, usize)>,
    ) -> Result<Option<Primitive>> {
        let here = format!("mesh {mi} primitive {}", p.index());
        if p.mode() != gltf::mesh::Mode::Triangles {
            self.warnings
                .push(format!("{here}: mode {:?} is not supported (only TRIANGLES); primitive skipped", p.mode()));
            return Ok(None);
        }
        let Some(pos_acc) = p.get(&gltf::Semantic::Positions) else {
            self.warnings.push(format!("{here}: has no POSITION; primitive skipped"));
            return Ok(None);
        };
        let what = attr_name(&pos_acc, "POSITION", &here);
        let positions: Vec<Vec3> = self.read_attribute::<3>(&pos_acc, &what)?.into_iter().map(Vec3::from).collect();
        if let Some(k) = self.clock.time(Stage::Validate, || first_non_finite(&positions)) {
            return invalid(format!("{what}: vertex {k} is not finite"));
        }
        let at = PrimSite { here: &here, n: positions.len() };
        let indices = self.prim_indices(p, at)?;
        let normals = self.prim_normals(p, at)?;
        // No normals: the spec asks for flat ones, which need a vertex per corner (below).
        let flat = normals.is_empty();
        let uvs = self.prim_uvs(p, at)?;
        let uvs1 = self.prim_uvs1(p, at)?;
        let colors = self.prim_colors(p, at)?;
        let file_tangents = if flat { Vec::new() } else { self.prim_tangents(p, at)? };
        let dqs_blend = self.prim_dqs_blend(p, at)?;
        let (joints, weights, weight_sums) = self.prim_influences(p, at, skin)?;
        let targets = self.prim_targets(p, at, flat)?;
        let material = p.material().index();
        let mut prim = Primitive {
            positions,
            normals,
            uvs,
            uvs1,
            colors,
            tangents: file_tangents,
            joints,
            weights,
            weight_sums,
            flat,
            indices,
            material,
            targets,
            dqs_blend,
        };
        if flat {
            // Zeros stand for "no normal": the renderer derives the faces' own. Allocated
            // zeroed (fresh pages from the system, not written here): 3 M vertices of an
            // unindexed file cost 140 ms to fill.
            self.clock.time(Stage::Normals, || prim.normals = bytemuck::zeroed_vec(prim.positions.len()));
        }
        // Tangents only where a normal map needs them: other primitives pay nothing.
        let mapped = p.material().normal_texture().is_some_and(|n| n.tex_coord() == 0);
        if mapped && prim.tangents.is_empty() && !flat && self.purpose != Purpose::Summary {
            match self.clock.time(Stage::Normals, || super::tangents::mikktspace(&prim)) {
                Some(t) => prim.tangents = t,
                None => self.warnings.push(format!("{here}: MikkTSpace found no tangents; the normal map is ignored")),
            }
        }
        Ok(Some(prim))
    }

    /// The triangle list: the index accessor checked against the vertex count, or 0..n.
    fn prim_indices(&mut self, p: &gltf::mesh::Primitive, at: PrimSite) -> Result<Vec<u32>> {
        let (here, n) = (at.here, at.n);
        let Some(acc) = p.indices() else {
            if !n.is_multiple_of(3) {
                self.warnings.push(format!(
                    "{here}: {n} vertices without indices is not a multiple of 3; the last {} ignored",
                    n % 3
                ));
            }
            return Ok((0..(n / 3 * 3) as u32).collect());
        };
        let what = format!("accessor {} (indices of {here})", acc.index());
        let idx: Vec<[u32; 1]> = self.read_uints(&acc, &what)?;
        let mut idx: Vec<u32> = idx.into_iter().map(|[i]| i).collect();
        // One branch-free pass for the maximum; the position only when it is too big.
        let too_big = self.clock.time(Stage::Validate, || {
            let max = idx.par_chunks(PAR_MIN).map(|c| c.iter().copied().fold(0u32, u32::max)).max().unwrap_or(0);
            if idx.is_empty() || (max as usize) < n { None } else { idx.iter().position(|&i| i as usize >= n) }
        });
        if let Some(k) = too_big {
            return invalid(format!("{what}: index {} at position {k} is out of range for {n} vertices", idx[k]));
        }
        if !idx.len().is_multiple_of(3) {
            self.warnings.push(format!(
                "{what}: {} indices is not a multiple of 3; the last {} ignored",
                idx.len(),
                idx.len() % 3
            ));
            idx.truncate(idx.len() / 3 * 3);
        }
        Ok(idx)
    }

    /// NORMAL, checked finite and made unit (with a warning); empty when absent.
    fn prim_normals(&mut self, p: &gltf::mesh::Primitive, at: PrimSite) -> Result<Vec<Vec3>> {
        let Some(acc) = p.get(&gltf::Semantic::Normals) else { return Ok(Vec::new()) };
        let what = at.attr(&acc, "NORMAL");
        at.same_count(&acc, &what)?;
        let v: Vec<Vec3> = self.read_floats::<3>(&acc, &what)?.into_iter().map(Vec3::from).collect();
        if let Some(k) = self.clock.time(Stage::Validate, || first_non_finite(&v)) {
            return invalid(format!("{what}: normal {k} is not finite"));
        }
        // Quantized normals (KHR_mesh_quantization) are only as unit as their bits allow:
        // half a step of 1/127 per component for bytes.
        let tolerance = if acc.data_type() == DataType::I8 { 0.01 } else { 1e-3 };
        let (v, off) = self.clock.time(Stage::Normals, || normalize_normals(v, tolerance));
        if let Some((k, len)) = off {
            self.warnings.push(format!("{what}: normal {k} has length {len:.4} (normals must be unit); normalized"));
        }
        Ok(v)
    }

    /// TEXCOORD_0 (non-finite pairs read as 0), with the material's KHR_texture_transform
    /// baked in; zeros when absent.
    fn prim_uvs(&mut self, p: &gltf::mesh::Primitive, at: PrimSite) -> Result<Vec<[f32; 2]>> {
        let uvs = match p.get(&gltf::Semantic::TexCoords(0)) {
            Some(acc) => {
                let what = at.attr(&acc, "TEXCOORD_0");
                at.same_count(&acc, &what)?;
                let v: Vec<[f32; 2]> = self.read_attribute(&acc, &what)?;
                v.into_iter().map(|[u, v]| if u.is_finite() && v.is_finite() { [u, v] } else { [0.0, 0.0] }).collect()
            }
            None => vec![[0.0, 0.0]; at.n],
        };
        // KHR_texture_transform (gltfpack's quantized UVs): baked into the coordinates.
        let transform = p.material().index().and_then(|m| self.uv_transforms.get(m).copied().flatten());
        Ok(match transform {
            Some(t) if t.tex_coord.unwrap_or(0) == 0 => uvs.into_iter().map(|uv| t.apply(uv)).collect(),
            _ => uvs,
        })
    }

    /// TEXCOORD_1 (non-finite pairs read as 0); empty when absent.
    fn prim_uvs1(&mut self, p: &gltf::mesh::Primitive, at: PrimSite) -> Result<Vec<[f32; 2]>> {
        let Some(acc) = p.get(&gltf::Semantic::TexCoords(1)) else { return Ok(Vec::new()) };
        let what = at.attr(&acc, "TEXCOORD_1");
        at.same_count(&acc, &what)?;
        let v: Vec<[f32; 2]> = self.read_attribute(&acc, &what)?;
        Ok(v.into_iter().map(|[u, v]| if u.is_finite() && v.is_finite() { [u, v] } else { [0.0, 0.0] }).collect())
    }

    /// COLOR_0 (VEC3 or VEC4; float, or normalized unsigned byte/short) as linear RGBA,
    /// clamped to 0..1 (the checks warn about values outside); empty when absent.
    fn prim_colors(&mut self, p: &gltf::mesh::Primitive, at: PrimSite) -> Result<Vec<[f32; 4]>> {
        let Some(acc) = p.get(&gltf::Semantic::Colors(0)) else { return Ok(Vec::new()) };
        let what = at.attr(&acc, "COLOR_0");
        at.same_count(&acc, &what)?;
        let clamp = |c: f32| if c.is_finite() { c.clamp(0.0, 1.0) } else { 1.0 };
        Ok(match acc.dimensions() {
            Dimensions::Vec3 => self
                .read_floats::<3>(&acc, &what)?
                .into_iter()
                .map(|[r, g, b]| [clamp(r), clamp(g), clamp(b), 1.0])
                .collect(),
            Dimensions::Vec4 => self.read_floats::<4>(&acc, &what)?.into_iter().map(|c| c.map(clamp)).collect(),
            d => return invalid(format!("{what}: type {d:?} must be VEC3 or VEC4")),
        })
    }

    /// TANGENT (VEC4, w = ±1): xyz made unit, w snapped to its sign; a zero or non-finite
    /// tangent is an error naming the vertex. Empty when absent.
    fn prim_tangents(&mut self, p: &gltf::mesh::Primitive, at: PrimSite) -> Result<Vec<[f32; 4]>> {
        let Some(acc) = p.get(&gltf::Semantic::Tangents) else { return Ok(Vec::new()) };
        let what = at.attr(&acc, "TANGENT");
        at.same_count(&acc, &what)?;
        if acc.dimensions() != Dimensions::Vec4 {
            return invalid(format!("{what}: type {:?} must be VEC4", acc.dimensions()));
        }
        let mut v: Vec<[f32; 4]> = self.read_floats::<4>(&acc, &what)?;
        for (k, t) in v.iter_mut().enumerate() {
            let xyz = Vec3::new(t[0], t[1], t[2]);
            let len = xyz.length();
            if !(len.is_finite() && len > 0.0 && t[3].is_finite()) {
                return invalid(format!("{what}: tangent {k} ({t:?}) is zero or not finite"));
            }
            let n = xyz / len;
            *t = [n.x, n.y, n.z, if t[3] < 0.0 { -1.0 } else { 1.0 }];
        }
        Ok(v)
    }

    /// The per-vertex DQS share (custom attribute; gltf names it without its underscore),
    /// each from 0 to 1; empty when absent.
    fn prim_dqs_blend(&mut self, p: &gltf::mesh::Primitive, at: PrimSite) -> Result<Vec<f32>> {
        let Some(acc) = p.get(&gltf::Semantic::Extras(DQS_BLEND_ATTRIBUTE[1..].into())) else {
            return Ok(Vec::new());
        };
        let what = at.attr(&acc, DQS_BLEND_ATTRIBUTE);
        at.same_count(&acc, &what)?;
        let v: Vec<[f32; 1]> = self.read_floats(&acc, &what)?;
        if let Some(bad) = v.iter().position(|[t]| !(0.0..=1.0).contains(t)) {
            return invalid(format!("{what}: vertex {bad} has {} (must be from 0 to 1)", v[bad][0]));
        }
        Ok(v.into_iter().map(|[t]| t).collect())
    }

    /// JOINTS_0/1 and WEIGHTS_0/1 laid out as 8 influences per vertex, weights normalized
    /// (their sums before that kept); empty for a mesh drawn without a skin, and for a
    /// summary (checked, not laid out).
    fn prim_influences(
        &mut self,
        p: &gltf::mesh::Primitive,
        at: PrimSite,
        skin: Option<(usize, usize)>,
    ) -> Result<Influences> {
        let (mut joints, mut weights) = (Vec::new(), Vec::new());
        for set in 0..2u32 {
            use gltf::Semantic;
            let (Some(ja), Some(wa)) = (p.get(&Semantic::Joints(set)), p.get(&Semantic::Weights(set))) else {
                if p.get(&Semantic::Joints(set)).is_some() != p.get(&Semantic::Weights(set)).is_some() {
                    self.warnings
                        .push(format!("{}: JOINTS_{set} and WEIGHTS_{set} must come together; set ignored", at.here));
                }
                continue;
            };
            let (j, w) = self.influence_set(&ja, &wa, set, at, skin)?;
            if joints.is_empty() && self.purpose == Purpose::Scene {
                joints = vec![[0u16; 8]; at.n];
                weights = vec![[0f32; 8]; at.n];
            }
            let base = set as usize * 4;
            // For a summary the influences are checked (in `influence_set`) but not laid out for drawing.
            self.clock.time(Stage::Decode, || {
                let (j, w) = (&j, &w);
                joints
                    .par_iter_mut()
                    .zip(weights.par_iter_mut())
                    .zip(j.par_iter().zip(w))
                    .with_min_len(PAR_MIN)
                    .for_each(|((jo, wo), (jv, wv))| {
                        for k in 0..4 {
                            // A zero-weight influence may name any joint; point it at 0 so it stays harmless.
                            jo[base + k] = if wv[k] > 0.0 { jv[k] as u16 } else { 0 };
                            wo[base + k] = wv[k];
                        }
                    });
            });
        }
        let mut weight_sums = Vec::with_capacity(weights.len());
        weights
            .par_iter_mut()
            .with_min_len(PAR_MIN)
            .map(|w| {
                let sum: f32 = w.iter().sum();
                if sum > 0.0 {
                    w.iter_mut().for_each(|x| *x /= sum);
                }
                sum
            })
            .collect_into_vec(&mut weight_sums);
        if !joints.is_empty() && skin.is_none() {
            // Drawn by a node without a skin: the mesh is rigid there.
            joints.clear();
            weights.clear();
            weight_sums.clear();
        }
        Ok((joints, weights, weight_sums))
    }

    /// One JOINTS_n/WEIGHTS_n pair read and checked: counts, joint component type, weights
    /// finite and ≥ 0, weighted joints inside `skin` (index, joint count).
    fn influence_set(
        &mut self,
        ja: &gltf::Accessor,
        wa: &gltf::Accessor,
        set: u32,
        at: PrimSite,
        skin: Option<(usize, usize)>,
    ) -> Result<InfluenceSet> {
        let jwhat = at.attr(ja, &format!("JOINTS_{set}"));
        let wwhat = at.attr(wa, &format!("WEIGHTS_{set}"));
        at.same_count(ja, &jwhat)?;
        at.same_count(wa, &wwhat)?;
        self.usable(ja, &jwhat)?;
        if !matches!(ja.data_type(), DataType::U8 | DataType::U16) {
            return invalid(format!(
                "{jwhat}: joints must be UNSIGNED_BYTE or UNSIGNED_SHORT, not {:?}",
                ja.data_type()
            ));
        }
        let j: Vec<[u32; 4]> = self.read_uints(ja, &jwhat)?;
        let w: Vec<[f32; 4]> = self.read_floats(wa, &wwhat)?;
        // One pass without early exits (it vectorizes) says whether any influence is bad;
        // only then is the first one looked for, in vertex order.
        let bad = self.clock.time(Stage::Validate, || {
            let count = skin.map_or(usize::MAX, |(_, c)| c);
            j.par_chunks(PAR_MIN).zip(w.par_chunks(PAR_MIN)).any(|(j, w)| {
                j.iter().zip(w).fold(false, |bad, (jv, wv)| {
                    (0..4).fold(bad, |bad, k| {
                        bad | !(wv[k] >= 0.0 && wv[k].is_finite()) | (wv[k] > 0.0 && jv[k] as usize >= count)
                    })
                })
            })
        });
        if bad {
            first_bad_influence(&j, &w, skin, &jwhat, &wwhat)?;
        }
        Ok((j, w))
    }

    /// Morph targets: POSITION and NORMAL deltas (quantized ones allowed, as for POSITION),
    /// checked finite; flat-shaded primitives get their normals from the faces, so their
    /// normal deltas go.
    fn prim_targets(&mut self, p: &gltf::mesh::Primitive, at: PrimSite, flat: bool) -> Result<Vec<MorphTarget>> {
        let mut targets = Vec::new();
        for (t, target) in p.morph_targets().enumerate() {
            let positions = self.target_deltas(target.positions(), at, t, "POSITION")?;
            let normals = if flat { Vec::new() } else { self.target_deltas(target.normals(), at, t, "NORMAL")? };
            let tangents = if flat { Vec::new() } else { self.target_deltas(target.tangents(), at, t, "TANGENT")? };
            targets.push(MorphTarget { positions, normals, tangents });
        }
        Ok(targets)
    }

    /// One morph target attribute's deltas (empty when absent).
    fn target_deltas(&self, acc: Option<gltf::Accessor>, at: PrimSite, t: usize, name: &str) -> Result<Vec<Vec3>> {
        let Some(acc) = acc else { return Ok(Vec::new()) };
        let what = at.attr(&acc, &format!("{name} of morph target {t}"));
        at.same_count(&acc, &what)?;
        let v: Vec<Vec3> = self.read_attribute::<3>(&acc, &what)?.into_iter().map(Vec3::from).collect();
        if let Some(k) = v.iter().position(|d| !d.is_finite()) {
            return invalid(format!("{what}: delta {k} is not finite"));
        }
        Ok(v)
    }

    fn animations(&mut self, node_count: usize) -> Result<Vec<Clip>> {
        let doc = self.doc;
        let mut clips = Vec::new();
        for a in doc.animations() {
            let ai = a.index();
            let name = a.name().map(str::to_string).unwrap_or_else(|| format!("clip {ai}"));
            let mut tracks = Vec::new();
            for ch in a.channels() {
                // The gltf crate leaves channel targets unvalidated (and unwraps them), so
                // check them on the JSON first.
                let target = &doc.as_json().animations[ai].channels[ch.index()].target;
                if self.nodeless_channels.contains(&(ai, ch.index())) {
                    self.warnings.push(format!(
                        "animation {ai} ({name}) channel {}: has no target node (an extension's target); channel skipped",
                        ch.index()
                    ));
                    continue;
                }
                if target.node.value() >= node_count {
                    self.warnings.push(format!(
                        "animation {ai} ({name}) channel {}: target node {} does not exist; channel skipped",
                        ch.index(),
                        target.node.value()
                    ));
                    continue;
                }
                if !matches!(target.path, gltf::json::validation::Checked::Valid(_)) {
                    self.warnings.push(format!(
                        "animation {ai} ({name}) channel {}: unknown target path; channel skipped",
                        ch.index()
                    ));
                    continue;
                }
                let si = ch.sampler().index();
                let here = format!("animation {ai} ({name}) sampler {si}");
                match self.track(&ch, &here, node_count) {
                    Ok(t) => tracks.push(t),
                    Err(e) => self.warnings.push(format!("{e}; channel {} skipped", ch.index())),
                }
            }
            let duration = tracks.iter().filter_map(|t: &Track| t.times.last().copied()).fold(0.0f32, f32::max);
            clips.push(Clip { name, duration, tracks });
        }
        Ok(clips)
    }

    fn track(&mut self, ch: &gltf::animation::Channel, here: &str, node_count: usize) -> Result<Track> {
        let node = ch.target().node().index();
        if node >= node_count {
            return invalid(format!("{here}: target node {node} does not exist"));
        }
        let s = ch.sampler();
        let interpolation = match s.interpolation() {
            gltf::animation::Interpolation::Step => Interpolation::Step,
            gltf::animation::Interpolation::Linear => Interpolation::Linear,
            gltf::animation::Interpolation::CubicSpline => Interpolation::CubicSpline,
        };
        let input = s.input();
        let in_what = format!("accessor {} (input of {here})", input.index());
        let times: Vec<[f32; 1]> = self.read_floats(&input, &in_what)?;
        let times: Vec<f32> = times.into_iter().map(|[t]| t).collect();
        if times.is_empty() {
            return invalid(format!("{in_what}: has no keys"));
        }
        for (k, w) in times.windows(2).enumerate() {
            if w[1].partial_cmp(&w[0]) != Some(std::cmp::Ordering::Greater) {
                return invalid(format!("{in_what}: key {} time {} is not after key {k} time {}", k + 1, w[1], w[0]));
            }
        }
        if let Some(k) = times.iter().position(|t| !t.is_finite() || *t < 0.0) {
            return invalid(format!("{in_what}: key {k} time {} is not finite and >= 0", times[k]));
        }
        let output = s.output();
        let out_what = format!("accessor {} (output of {here})", output.index());
        let per_key = if interpolation == Interpolation::CubicSpline { 3 } else { 1 };
        let expected = times.len() * per_key;
        let property = match ch.target().property() {
            gltf::animation::Property::Translation => Property::Translation,
            gltf::animation::Property::Rotation => Property::Rotation,
            gltf::animation::Property::Scale => Property::Scale,
            gltf::animation::Property::MorphTargetWeights => Property::Weights,
        };
        let check_count = |got: usize| -> Result<()> {
            if got != expected {
                return invalid(format!(
                    "{out_what}: has {got} values, {} keys with {:?} interpolation need {expected}",
                    times.len(),
                    interpolation
                ));
            }
            Ok(())
        };
        let keys = match property {
            Property::Translation | Property::Scale => {
                let v: Vec<Vec3> = self.read_floats::<3>(&output, &out_what)?.into_iter().map(Vec3::from).collect();
                check_count(v.len())?;
                if let Some(k) = v.iter().position(|v| !v.is_finite()) {
                    return invalid(format!("{out_what}: value {k} is not finite"));
                }
                Keys::Vec3(v)
            }
            Property::Rotation => {
                let v: Vec<[f32; 4]> = self.read_floats(&output, &out_what)?;
                check_count(v.len())?;
                let mut q = Vec::with_capacity(v.len());
                // Non-unit keys are reported by `checks`, for every sampler; here they are made unit.
                for (k, r) in v.into_iter().enumerate() {
                    let r = Quat::from_array(r);
                    if !r.is_finite() {
                        return invalid(format!("{out_what}: rotation {k} is not finite"));
                    }
                    let is_tangent = per_key == 3 && k % 3 != 1;
                    if is_tangent {
                        q.push(r);
                        continue;
                    }
                    let len = r.length();
                    if len < 1e-6 {
                        return invalid(format!("{out_what}: rotation {k} is zero"));
                    }
                    q.push(r / len);
                }
                Keys::Quat(q)
            }
            Property::Weights => {
                let values = self.read_scalars(&output, &out_what)?;
                if values.len() % expected != 0 || values.is_empty() {
                    return invalid(format!(
                        "{out_what}: {} weights is not a multiple of {expected} ({} keys)",
                        values.len(),
                        times.len()
                    ));
                }
                if let Some(k) = values.iter().position(|v| !v.is_finite()) {
                    return invalid(format!("{out_what}: weight {k} is not finite"));
                }
                Keys::Scalars { width: values.len() / expected, values }
            }
        };
        Ok(Track { node, property, interpolation, times, keys })
    }

    // ---- accessors -------------------------------------------------------------------

    /// Decodes every EXT_meshopt_compression view from its encoded bytes (the view's own
    /// buffer is then only a fallback, often without data).
    fn decode_meshopt(&mut self, root: &serde_json::Value) -> Result<()> {
        let views = ext::meshopt_views(root).map_err(ImportError::Invalid)?;
        self.meshopt_views = vec![None; self.doc.views().len()];
        for v in views {
            let here = format!("/bufferViews/{}/extensions/EXT_meshopt_compression", v.view);
            let data = self
                .buffers
                .get(v.buffer)
                .ok_or_else(|| ImportError::Invalid(format!("{here}/buffer: buffer {} does not exist", v.buffer)))?;
            let src = v.offset.checked_add(v.length).and_then(|end| data.get(v.offset..end)).ok_or_else(|| {
                ImportError::Invalid(format!(
                    "{here}: bytes {}..{} are outside buffer {} ({} bytes)",
                    v.offset,
                    v.offset.saturating_add(v.length),
                    v.buffer,
                    data.len()
                ))
            })?;
            // Decoded views count against the file's one cap, like every other decoded byte.
            self.charge(v.decoded_len().map_or(u64::MAX, |n| n as u64), &here)?;
            let bytes = ext::decode_meshopt(&v, src).map_err(ImportError::Invalid)?;
            if let Some(slot) = self.meshopt_views.get_mut(v.view) {
                *slot = Some(bytes);
            }
        }
        Ok(())
    }

    /// Decodes every KHR_draco_mesh_compression primitive (`scene::draco`); its accessors are
    /// then read from the decoded bytes instead of a buffer view.
    fn decode_draco(&mut self, root: &serde_json::Value) -> Result<()> {
        let views: Vec<gltf::buffer::View> = self.doc.views().collect();
        let this = &*self;
        let view = |i: usize| -> std::result::Result<&[u8], String> {
            let v = views.get(i).ok_or_else(|| format!("buffer view {i} does not exist"))?;
            this.view_bytes(v).map_err(|e| e.to_string())
        };
        let charge = |n: u64, what: &str| this.charge(n, what).map_err(|e| e.to_string());
        let decoded = draco::decode_all(root, view, charge).map_err(ImportError::Invalid)?;
        self.draco_accessors = decoded;
        Ok(())
    }

    /// An accessor read straight from bytes: a view without sparse substitution, or a Draco
    /// primitive's decoded accessor.
    fn is_dense(&self, acc: &gltf::Accessor) -> bool {
        is_dense(acc) || (self.draco_accessors.contains_key(&acc.index()) && acc.sparse().is_none())
    }

    fn view_bytes(&self, view: &gltf::buffer::View) -> Result<&[u8]> {
        if let Some(Some(bytes)) = self.meshopt_views.get(view.index()) {
            return Ok(bytes);
        }
        let b = view.buffer().index();
        if let Some(Some(why)) = self.absent.get(b) {
            return Err(ImportError::Unavailable(format!("buffer view {}: {why}", view.index())));
        }
        let data = self
            .buffers
            .get(b)
            .ok_or_else(|| ImportError::Invalid(format!("buffer view {}: buffer {b} missing", view.index())))?;
        let end = view.offset().checked_add(view.length());
        match end {
            Some(end) if end <= data.len() => Ok(&data[view.offset()..end]),
            _ => invalid(format!(
                "buffer view {}: bytes {}..{} exceed buffer {b} of {} bytes",
                view.index(),
                view.offset(),
                view.offset().saturating_add(view.length()),
                data.len()
            )),
        }
    }

    /// Reads every component of an accessor as f64, applying glTF's normalization rules and
    /// sparse substitution. Element size, stride and range are checked against the view.
    fn read_components(&self, acc: &gltf::Accessor, what: &str, comps: usize) -> Result<Vec<f64>> {
        self.usable(acc, what)?;
        let dims = acc.dimensions().multiplicity();
        if dims != comps {
            return invalid(format!("{what}: has {} components per element, expected {comps}", dims));
        }
        self.charge(decoded_size(acc), what)?;
        self.clock.time(Stage::Decode, || self.decode(acc, what, acc.normalized()))
    }

    /// The fast path of [`Self::read_components`] for an accessor with a view and no sparse
    /// substitution: the same checks and charge, then `gather` turns the checked layout into
    /// the caller's type without a detour through f64.
    fn read_dense<U: 'static>(
        &self,
        acc: &gltf::Accessor,
        what: &str,
        comps: usize,
        gather: impl FnOnce(&Dense) -> Vec<U>,
    ) -> Result<Vec<U>> {
        self.usable(acc, what)?;
        let dims = acc.dimensions().multiplicity();
        if dims != comps {
            return invalid(format!("{what}: has {} components per element, expected {comps}", dims));
        }
        self.charge(decoded_size(acc), what)?;
        self.clock.time(Stage::Decode, || {
            component_total(acc, what)?;
            match self.dense(acc, what)? {
                Some(d) => {
                    let cached = self.decoded_cache.borrow_mut().remove(&acc.index());
                    match cached.map(|c| c.downcast::<Vec<U>>()) {
                        Some(Ok(v)) => Ok(*v),
                        _ => Ok(gather(&d)),
                    }
                }
                None => invalid(format!("{what}: has no buffer view")),
            }
        })
    }

    /// Refuses an accessor whose type or component type the file spells wrongly (kept as a
    /// warning until something reads it).
    fn usable(&self, acc: &gltf::Accessor, what: &str) -> Result<()> {
        match self.broken_accessors.get(&acc.index()) {
            Some(why) => invalid(format!("{what}: {why}")),
            None => Ok(()),
        }
    }

    /// Where the elements of `acc` lie in its buffer view, checked: every element fits.
    /// None for an accessor without a view (its elements are zeros).
    fn dense(&self, acc: &gltf::Accessor, what: &str) -> Result<Option<Dense<'_>>> {
        let comps = acc.dimensions().multiplicity();
        let elem = acc.data_type().size() * comps;
        let count = acc.count();
        if let Some(bytes) = self.draco_accessors.get(&acc.index()) {
            // Decoded for exactly this layout (`draco::decode_all` checked type and count).
            if bytes.len() != elem.saturating_mul(count) || acc.offset() != 0 {
                return invalid(format!("{what}: its Draco data do not fit the accessor"));
            }
            return Ok(Some(Dense { bytes, stride: elem, elem, count }));
        }
        let Some(view) = acc.view() else { return Ok(None) };
        // A view's fault is reported with the accessor (and its use) that reached it.
        let bytes = self.view_bytes(&view).map_err(|e| match e {
            ImportError::Unavailable(m) => ImportError::Unavailable(format!("{what}: {m}")),
            ImportError::Invalid(m) => ImportError::Invalid(format!("{what}: {m}")),
            other => other,
        })?;
        let stride = view.stride().unwrap_or(elem);
        if stride < elem {
            return invalid(format!(
                "{what}: byteStride {stride} of buffer view {} is smaller than the element ({elem} bytes)",
                view.index()
            ));
        }
        let need = match count {
            0 => 0,
            n => acc.offset().saturating_add(stride.saturating_mul(n - 1)).saturating_add(elem),
        };
        if need > bytes.len() {
            return invalid(format!(
                "{what}: needs {need} bytes from buffer view {} but it has {}",
                view.index(),
                bytes.len()
            ));
        }
        Ok(Some(Dense { bytes: &bytes[acc.offset()..need.max(acc.offset())], stride, elem, count }))
    }

    /// Every component of `acc` as f64 (normalized to [0, 1] or [-1, 1] when `normalized`),
    /// sparse substitution applied. Element size, stride and range are checked against the view.
    fn decode(&self, acc: &gltf::Accessor, what: &str, normalized: bool) -> Result<Vec<f64>> {
        let comps = acc.dimensions().multiplicity();
        let ty = acc.data_type();
        let csize = ty.size();
        let elem = csize * comps;
        let count = acc.count();
        let total = component_total(acc, what)?;
        let in_what = |e: ImportError| match e {
            ImportError::Unavailable(m) => ImportError::Unavailable(format!("{what}: {m}")),
            ImportError::Invalid(m) => ImportError::Invalid(format!("{what}: {m}")),
            other => other,
        };
        let mut out = match self.dense(acc, what)? {
            Some(d) => {
                let mut out = Vec::with_capacity(total);
                for e in 0..count {
                    let el = d.element(e);
                    for c in 0..comps {
                        out.push(component(&el[c * csize..], ty, normalized));
                    }
                }
                out
            }
            None => {
                if total > MAX_VIEWLESS_COMPONENTS {
                    return invalid(format!(
                        "{what}: {count} elements without a buffer view is more than {} components",
                        MAX_VIEWLESS_COMPONENTS
                    ));
                }
                vec![0.0; total]
            }
        };
        if let Some(sparse) = acc.sparse() {
            let n = sparse.count();
            let iview = sparse.indices().view();
            let ibytes = self.view_bytes(&iview).map_err(in_what)?;
            let ity = match sparse.indices().index_type() {
                gltf::accessor::sparse::IndexType::U8 => DataType::U8,
                gltf::accessor::sparse::IndexType::U16 => DataType::U16,
                gltf::accessor::sparse::IndexType::U32 => DataType::U32,
            };
            let ioff = sparse.indices().offset();
            let vview = sparse.values().view();
            let vbytes = self.view_bytes(&vview).map_err(in_what)?;
            let voff = sparse.values().offset();
            let ineed = ioff.checked_add(n.saturating_mul(ity.size()));
            let vneed = voff.checked_add(n.saturating_mul(elem));
            if ineed.is_none_or(|x| x > ibytes.len()) || vneed.is_none_or(|x| x > vbytes.len()) {
                return invalid(format!("{what}: sparse data for {n} elements exceeds its buffer views"));
            }
            for s in 0..n {
                let idx = component(&ibytes[ioff + s * ity.size()..], ity, false) as usize;
                if idx >= count {
                    return invalid(format!("{what}: sparse index {idx} out of range for {count} elements"));
                }
                for c in 0..comps {
                    out[idx * comps + c] = component(&vbytes[voff + s * elem + c * csize..], ty, normalized);
                }
            }
        }
        Ok(out)
    }

    /// A POSITION or TEXCOORD attribute: floats, or with KHR_mesh_quantization also plain
    /// (not normalized) integers, taken at their value.
    fn read_attribute<const N: usize>(&self, acc: &gltf::Accessor, what: &str) -> Result<Vec<[f32; N]>> {
        // An accessor of no glTF type must be refused before its type is asked for.
        self.usable(acc, what)?;
        let int = matches!(acc.data_type(), DataType::I8 | DataType::U8 | DataType::I16 | DataType::U16);
        if self.quantized && int && !acc.normalized() {
            return Ok(to_f32_arrays(&self.read_components(acc, what, N)?));
        }
        self.read_floats(acc, what)
    }

    fn read_floats<const N: usize>(&self, acc: &gltf::Accessor, what: &str) -> Result<Vec<[f32; N]>> {
        self.usable(acc, what)?;
        if acc.data_type() != DataType::F32 && !acc.normalized() {
            return invalid(format!("{what}: component type {:?} must be FLOAT or normalized", acc.data_type()));
        }
        if acc.data_type() == DataType::F32 && self.is_dense(acc) {
            return self.read_dense(acc, what, N, |d| d.gather::<f32, f32, N>(|x| x));
        }
        Ok(to_f32_arrays(&self.read_components(acc, what, N)?))
    }

    fn read_uints<const N: usize>(&self, acc: &gltf::Accessor, what: &str) -> Result<Vec<[u32; N]>> {
        self.usable(acc, what)?;
        if !matches!(acc.data_type(), DataType::U8 | DataType::U16 | DataType::U32) || acc.normalized() {
            return invalid(format!("{what}: component type {:?} must be an unsigned integer", acc.data_type()));
        }
        if self.is_dense(acc) {
            return self.read_dense(acc, what, N, |d| match acc.data_type() {
                DataType::U8 => d.gather::<u8, u32, N>(u32::from),
                DataType::U16 => d.gather::<u16, u32, N>(u32::from),
                _ => d.gather::<u32, u32, N>(|x| x),
            });
        }
        let flat = self.read_components(acc, what, N)?;
        Ok(flat.chunks_exact(N).map(|c| std::array::from_fn(|i| c[i] as u32)).collect())
    }

    /// Scalars of any float/normalized accessor (morph weights), flattened.
    fn read_scalars(&self, acc: &gltf::Accessor, what: &str) -> Result<Vec<f32>> {
        let flat: Vec<[f32; 1]> = self.read_floats(acc, what)?;
        Ok(flat.into_iter().map(|[x]| x).collect())
    }
}

/// Whether `acc` has a view and no sparse substitution: its elements are read straight from
/// the view's bytes.
fn is_dense(acc: &gltf::Accessor) -> bool {
    acc.view().is_some() && acc.sparse().is_none()
}

/// Elements × components of `acc`, refused when it overflows.
fn component_total(acc: &gltf::Accessor, what: &str) -> Result<usize> {
    let count = acc.count();
    count
        .checked_mul(acc.dimensions().multiplicity())
        .ok_or_else(|| ImportError::Invalid(format!("{what}: count {count} is too large")))
}

/// The checked bytes of an accessor with a view: `count` elements of `elem` bytes, `stride`
/// apart, the first at `bytes[0]` (every element lies inside `bytes`).
pub(super) struct Dense<'b> {
    bytes: &'b [u8],
    stride: usize,
    elem: usize,
    count: usize,
}

impl Dense<'_> {
    /// Element `e`'s bytes.
    fn element(&self, e: usize) -> &[u8] {
        &self.bytes[e * self.stride..e * self.stride + self.elem]
    }

    /// Every element as `[U; N]`, each component of type `T` converted by `conv`.
    fn gather<T: Component, U, const N: usize>(&self, conv: impl Fn(T) -> U) -> Vec<[U; N]> {
        let mut out = Vec::with_capacity(self.count);
        self.each::<T, N>(|e| out.push(e.map(&conv)));
        out
    }

    /// Calls `f` with every element, in order, nothing allocated.
    #[inline(always)]
    pub(super) fn each<T: Component, const N: usize>(&self, mut f: impl FnMut([T; N])) {
        let elem = T::SIZE * N;
        assert_eq!(elem, self.elem, "element size");
        let read = |c: &[u8]| -> [T; N] { std::array::from_fn(|i| T::read(&c[i * T::SIZE..(i + 1) * T::SIZE])) };
        if self.stride == elem {
            // Tightly packed: a straight pass the compiler turns into wide loads.
            self.bytes[..self.count * elem].chunks_exact(elem).for_each(|c| f(read(c)));
        } else {
            (0..self.count).for_each(|e| f(read(&self.bytes[e * self.stride..e * self.stride + elem])));
        }
    }

    /// Calls `f(element, component, value)` for every component, in order.
    pub(super) fn for_each<T: Component>(&self, comps: usize, mut f: impl FnMut(usize, usize, T)) {
        for e in 0..self.count {
            let el = self.element(e);
            for c in 0..comps {
                f(e, c, T::read(&el[c * T::SIZE..(c + 1) * T::SIZE]));
            }
        }
    }
}

/// A glTF component type read from its little-endian bytes.
pub(super) trait Component: Copy + Send + Sync {
    const SIZE: usize;
    /// The value in the first `SIZE` bytes of `b` (exactly `SIZE` long).
    fn read(b: &[u8]) -> Self;
    /// The stored value as f64 (exact for every glTF component type).
    fn to_f64(self) -> f64;
    /// Whether the value is neither NaN nor infinite (always, for integers).
    fn is_finite(self) -> bool;
    /// The smaller and the larger of two values (for floats: as `f32::min`/`max`, the
    /// number when one is NaN).
    fn min_of(self, other: Self) -> Self;
    fn max_of(self, other: Self) -> Self;
}

macro_rules! component_type {
    ($($t:ty),*) => {$(
        impl Component for $t {
            const SIZE: usize = std::mem::size_of::<$t>();
            #[inline(always)]
            fn read(b: &[u8]) -> Self {
                <$t>::from_le_bytes(b.try_into().expect("SIZE bytes"))
            }
            #[inline(always)]
            fn to_f64(self) -> f64 {
                self as f64
            }
            #[inline(always)]
            fn is_finite(self) -> bool {
                true
            }
            #[inline(always)]
            fn min_of(self, other: Self) -> Self {
                Ord::min(self, other)
            }
            #[inline(always)]
            fn max_of(self, other: Self) -> Self {
                Ord::max(self, other)
            }
        }
    )*};
}
component_type!(u8, i8, u16, i16, u32);

impl Component for f32 {
    const SIZE: usize = 4;
    #[inline(always)]
    fn read(b: &[u8]) -> Self {
        f32::from_le_bytes(b.try_into().expect("4 bytes"))
    }
    #[inline(always)]
    fn to_f64(self) -> f64 {
        self as f64
    }
    #[inline(always)]
    fn is_finite(self) -> bool {
        f32::is_finite(self)
    }
    #[inline(always)]
    fn min_of(self, other: Self) -> Self {
        self.min(other)
    }
    #[inline(always)]
    fn max_of(self, other: Self) -> Self {
        self.max(other)
    }
}

/// What reading `acc` costs against [`MAX_DECODED_BYTES`]: 4 bytes per component.
fn decoded_size(acc: &gltf::Accessor) -> u64 {
    let comps = acc.dimensions().multiplicity() as u64;
    (acc.count() as u64).saturating_mul(comps).saturating_mul(4)
}

/// Flat f64 components as f32 arrays of `N`.
fn to_f32_arrays<const N: usize>(flat: &[f64]) -> Vec<[f32; N]> {
    flat.chunks_exact(N).map(|c| std::array::from_fn(|i| c[i] as f32)).collect()
}

/// One component at the start of `b`; little-endian, normalized per glTF 2.0 §3.11.
fn component(b: &[u8], ty: DataType, normalized: bool) -> f64 {
    match ty {
        DataType::I8 => {
            let v = b[0] as i8 as f64;
            if normalized { (v / 127.0).max(-1.0) } else { v }
        }
        DataType::U8 => {
            let v = b[0] as f64;
            if normalized { v / 255.0 } else { v }
        }
        DataType::I16 => {
            let v = i16::from_le_bytes([b[0], b[1]]) as f64;
            if normalized { (v / 32767.0).max(-1.0) } else { v }
        }
        DataType::U16 => {
            let v = u16::from_le_bytes([b[0], b[1]]) as f64;
            if normalized { v / 65535.0 } else { v }
        }
        DataType::U32 => u32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
        DataType::F32 => f32::from_le_bytes([b[0], b[1], b[2], b[3]]) as f64,
    }
}

/// Where a primitive's attributes are read: its name for messages (`mesh M primitive P`)
/// and its vertex count (POSITION's), which every other attribute must match.
#[derive(Clone, Copy)]
struct PrimSite<'h> {
    here: &'h str,
    n: usize,
}

impl PrimSite<'_> {
    /// `accessor A (NAME of mesh M primitive P)`.
    fn attr(&self, acc: &gltf::Accessor, name: &str) -> String {
        attr_name(acc, name, self.here)
    }

    fn same_count(&self, acc: &gltf::Accessor, what: &str) -> Result<()> {
        if acc.count() != self.n {
            return invalid(format!("{what}: has {} elements but POSITION has {}", acc.count(), self.n));
        }
        Ok(())
    }
}

fn attr_name(acc: &gltf::Accessor, name: &str, here: &str) -> String {
    format!("accessor {} ({name} of {here})", acc.index())
}

/// One JOINTS_n/WEIGHTS_n pair as read: 4 joints and 4 weights per vertex.
type InfluenceSet = (Vec<[u32; 4]>, Vec<[f32; 4]>);

/// Joints (8 per vertex), normalized weights, and each vertex's weight sum before that.
type Influences = (Vec<[u16; 8]>, Vec<[f32; 8]>, Vec<f32>);

/// The first bad influence in vertex order, as an error: a weight that is not finite or
/// negative, or a weighted joint index outside `skin` (index, joint count).
fn first_bad_influence(
    j: &[[u32; 4]],
    w: &[[f32; 4]],
    skin: Option<(usize, usize)>,
    jwhat: &str,
    wwhat: &str,
) -> Result<()> {
    for v in 0..j.len().min(w.len()) {
        for k in 0..4 {
            let wt = w[v][k];
            if !wt.is_finite() || wt < 0.0 {
                return invalid(format!("{wwhat}: weight {k} of vertex {v} is {wt} (must be finite and >= 0)"));
            }
            let jt = j[v][k];
            if let Some((s, count)) = skin
                && jt as usize >= count
                && wt > 0.0
            {
                return invalid(format!("{jwhat}: joint index {jt} out of range for skin {s} with {count} joints"));
            }
        }
    }
    Ok(())
}

/// The first element with a NaN or infinite component.
fn first_non_finite(v: &[Vec3]) -> Option<usize> {
    // The common case (all finite) in one pass without an early exit, which vectorizes.
    let all = v.par_chunks(PAR_MIN).all(|c| c.iter().fold(true, |ok, p| ok & p.is_finite()));
    if all { None } else { v.iter().position(|p| !p.is_finite()) }
}

/// The file's normals made unit (a zero one becomes +Y), and the first one whose length is
/// off by more than `tolerance`, with that length.
fn normalize_normals(mut v: Vec<Vec3>, tolerance: f32) -> (Vec<Vec3>, Option<(usize, f32)>) {
    // Ranges in parallel; the earliest finding wins.
    let off = v
        .par_chunks_mut(PAR_MIN)
        .enumerate()
        .map(|(c, chunk)| {
            let mut off = None;
            for (k, n) in chunk.iter_mut().enumerate() {
                let len = n.length();
                if off.is_none() && (len - 1.0).abs() > tolerance {
                    off = Some((c * PAR_MIN + k, len));
                }
                // As `try_normalize`: a zero or non-finite reciprocal gives +Y.
                let r = len.recip();
                *n = if r.is_finite() && r > 0.0 { *n * r } else { Vec3::Y };
            }
            off
        })
        .collect::<Vec<_>>()
        .into_iter()
        .flatten()
        .next();
    (v, off)
}

/// Elements per parallel task in the per-vertex passes (smaller arrays stay on one thread).
const PAR_MIN: usize = 1 << 15;

#[cfg(test)]
mod tests {
    use super::*;

    /// Bytes from a little generator: every value of each component type occurs.
    pub(super) fn noise(n: usize) -> Vec<u8> {
        let mut x = 0x2545_f491_u32;
        (0..n)
            .map(|_| {
                x ^= x << 13;
                x ^= x >> 17;
                x ^= x << 5;
                x as u8
            })
            .collect()
    }

    #[test]
    fn dense_reads_match_the_generic_component_reader() {
        let bytes = noise(4096);
        for (stride, count) in [(12, 100), (16, 90), (28, 50), (12, 0)] {
            let d = Dense { bytes: &bytes[4..], stride, elem: 12, count };
            let f: Vec<[f32; 3]> = d.gather::<f32, f32, 3>(|x| x);
            let u: Vec<[u32; 3]> = d.gather::<u32, u32, 3>(|x| x);
            assert_eq!(f.len(), count);
            for e in 0..count {
                for c in 0..3 {
                    let at = &bytes[4 + e * stride + c * 4..];
                    let want = component(at, DataType::F32, false);
                    assert!(f[e][c] as f64 == want || (want.is_nan() && f[e][c].is_nan()), "{e} {c}");
                    assert_eq!(u[e][c] as f64, component(at, DataType::U32, false));
                }
            }
        }
        for stride in [2, 4, 6] {
            let d = Dense { bytes: &bytes, stride, elem: 2, count: 300 };
            let v: Vec<[u32; 1]> = d.gather::<u16, u32, 1>(u32::from);
            let i: Vec<[i16; 1]> = d.gather::<i16, i16, 1>(|x| x);
            for e in 0..300 {
                assert_eq!(v[e][0] as f64, component(&bytes[e * stride..], DataType::U16, false));
                assert_eq!(i[e][0] as f64, component(&bytes[e * stride..], DataType::I16, false));
            }
        }
        let d = Dense { bytes: &bytes, stride: 5, elem: 4, count: 200 };
        let mut seen = Vec::new();
        d.for_each::<u8>(4, |e, c, v| seen.push((e, c, v)));
        assert_eq!(seen.len(), 800);
        assert!(seen.iter().all(|&(e, c, v)| v == bytes[e * 5 + c]));
    }

    #[test]
    fn json_pointer_from_path() {
        assert_eq!(json_pointer("meshes[0].primitives[1].attributes"), "/meshes/0/primitives/1/attributes");
    }
}
