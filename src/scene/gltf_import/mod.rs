//! glTF 2.0 import: the only file that touches the `gltf` crate.
//!
//! The `gltf` crate parses and validates the JSON; buffers, accessors and images are read here
//! with explicit bounds checks so that a broken file produces an [`ImportError`] that names the
//! object and the problem, never a panic or an allocation larger than the file's own data.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

use glam::{Mat4, Quat, Vec3};
use gltf::accessor::{DataType, Dimensions};

use super::{Material, Mesh, Node, Primitive, Scene, Skin, Texture, Transform};
use crate::anim::{Clip, Interpolation, Keys, Property, Track};

/// Why a file was refused. The message always names the object (and JSON pointer where known).
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    #[error("cannot read {path}: {source}")]
    Io { path: String, source: std::io::Error },
    #[error("not a valid glTF file: {0}")]
    Parse(String),
    #[error("{0}")]
    Invalid(String),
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

/// Imports a `.gltf` (external or data-URI buffers) or `.glb` file.
pub fn import_file(path: &Path) -> Result<Scene> {
    let bytes = std::fs::read(path).map_err(|source| ImportError::Io { path: path.display().to_string(), source })?;
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| path.display().to_string());
    import_slice(&bytes, &name, path.parent())
}

/// Imports from memory; `base_dir` resolves relative URIs (None: external files are refused).
pub fn import_slice(bytes: &[u8], name: &str, base_dir: Option<&Path>) -> Result<Scene> {
    // The gltf crate unwraps in places its validation does not cover; a panic there must
    // still end as a refusal, never as a crash of the viewer.
    std::panic::catch_unwind(|| import_unguarded(bytes, name, base_dir)).unwrap_or_else(|p| {
        let what = p
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| p.downcast_ref::<String>().cloned())
            .unwrap_or_default();
        Err(ImportError::Invalid(format!(
            "internal error while reading the file (a bug in sinew, please report it): {what}"
        )))
    })
}

fn import_unguarded(bytes: &[u8], name: &str, base_dir: Option<&Path>) -> Result<Scene> {
    let gltf = gltf::Gltf::from_slice_without_validation(bytes).map_err(describe_gltf_error)?;
    validate(&gltf.document)?;
    let mut importer = Importer {
        doc: &gltf.document,
        base_dir: base_dir.map(Path::to_path_buf),
        buffers: Vec::new(),
        warnings: Vec::new(),
    };
    importer.load_buffers(gltf.blob.as_deref())?;
    let mut scene = importer.build(name)?;
    scene.warnings.append(&mut importer.warnings);
    Ok(scene)
}

/// The `gltf` crate's validation (index ranges, required fields), minus two checks that are
/// stricter than the glTF 2.0 spec: an accessor may omit `bufferView` (its data are zeros), and
/// a texture may omit `source` (an extension supplies the image). The reader below handles both.
fn validate(doc: &gltf::Document) -> Result<()> {
    use gltf::json::validation::Validate;
    let root = doc.as_json();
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
    root.validate(root, gltf::json::Path::new, &mut |path, error| {
        let p = path().to_string();
        let spec_allows = matches!(error, gltf::json::validation::Error::Missing)
            && ((p.starts_with("accessors[") && p.ends_with("].bufferView"))
                || (p.starts_with("textures[") && p.ends_with("].source")));
        if !spec_allows {
            errors.push((path(), error));
        }
    });
    if errors.is_empty() { Ok(()) } else { Err(describe_gltf_error(gltf::Error::Validation(errors))) }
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
    base_dir: Option<PathBuf>,
    buffers: Vec<Vec<u8>>,
    warnings: Vec<String>,
}

impl<'a> Importer<'a> {
    fn load_buffers(&mut self, blob: Option<&[u8]>) -> Result<()> {
        for buffer in self.doc.buffers() {
            let i = buffer.index();
            let data = match buffer.source() {
                // Only the first buffer may live in the GLB chunk; a buffer without data is
                // legal as long as nothing reads from it (reads are range-checked).
                gltf::buffer::Source::Bin => match (i, blob) {
                    (0, Some(b)) => b.to_vec(),
                    _ => Vec::new(),
                },
                gltf::buffer::Source::Uri(uri) => self.read_uri(uri, &format!("buffer {i}"))?,
            };
            if data.len() < buffer.length() && !data.is_empty() {
                self.warnings.push(format!(
                    "buffer {i}: byteLength is {} but only {} bytes are present",
                    buffer.length(),
                    data.len()
                ));
            }
            self.buffers.push(data);
        }
        Ok(())
    }

    fn read_uri(&self, uri: &str, what: &str) -> Result<Vec<u8>> {
        if let Some(rest) = uri.strip_prefix("data:") {
            let Some((_, payload)) = rest.split_once(";base64,") else {
                return invalid(format!("{what}: data URI is not base64"));
            };
            return base64_decode(payload)
                .ok_or_else(|| ImportError::Invalid(format!("{what}: data URI has invalid base64")));
        }
        if uri.contains("://") {
            return invalid(format!("{what}: URI scheme of {uri:?} is not supported (only files and data URIs)"));
        }
        let Some(dir) = &self.base_dir else {
            return invalid(format!("{what}: refers to external file {uri:?} but no folder was given"));
        };
        let path = dir.join(percent_decode(uri));
        std::fs::read(&path).map_err(|e| ImportError::Invalid(format!("{what}: cannot read {}: {e}", path.display())))
    }

    fn build(&mut self, name: &str) -> Result<Scene> {
        let nodes = self.nodes()?;
        let (order, roots) = self.order_and_roots(&nodes)?;
        let (mut materials, wanted_images) = self.materials();
        let (textures, texture_of_material) = self.textures(&wanted_images);
        for (m, t) in materials.iter_mut().zip(texture_of_material) {
            m.base_color_texture = t;
        }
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
                    return invalid(format!("node {i}: lists itself as a child"));
                }
                if let Some(p) = nodes[c].parent {
                    return invalid(format!("node {c}: is a child of both node {p} and node {i}"));
                }
                nodes[c].parent = Some(i);
            }
        }
        Ok(nodes)
    }

    /// All nodes parents-first (cycles refused) and the roots of the displayed scene.
    fn order_and_roots(&mut self, nodes: &[Node]) -> Result<(Vec<usize>, Vec<usize>)> {
        let mut order = Vec::with_capacity(nodes.len());
        let mut stack: Vec<usize> = (0..nodes.len()).rev().filter(|&i| nodes[i].parent.is_none()).collect();
        while let Some(n) = stack.pop() {
            order.push(n);
            stack.extend(nodes[n].children.iter().rev());
        }
        if order.len() != nodes.len() {
            let stuck = (0..nodes.len()).find(|i| !order.contains(i)).unwrap_or(0);
            return invalid(format!("node {stuck}: is part of a cycle in the node hierarchy"));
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
                    roots.push(n.index());
                }
                roots
            }
            None => (0..nodes.len()).filter(|&i| nodes[i].parent.is_none()).collect(),
        };
        Ok((order, roots))
    }

    /// Materials plus, per material, the image it wants as base color (resolved later).
    fn materials(&mut self) -> (Vec<Material>, Vec<Option<usize>>) {
        let mut out = Vec::new();
        let mut images = Vec::new();
        let doc = self.doc;
        for m in doc.materials() {
            let i = m.index().unwrap_or(0);
            let pbr = m.pbr_metallic_roughness();
            let mut image = None;
            if let Some(info) = pbr.base_color_texture() {
                if info.tex_coord() != 0 {
                    self.warnings.push(format!(
                        "material {i}: base color texture uses TEXCOORD_{}; only TEXCOORD_0 is supported, texture ignored",
                        info.tex_coord()
                    ));
                } else {
                    // `source` may be absent (an extension supplies the image).
                    image = doc
                        .as_json()
                        .textures
                        .get(info.texture().index())
                        .map(|t| t.source.value())
                        .filter(|&s| s < doc.as_json().images.len());
                }
            }
            let mut base_color = pbr.base_color_factor();
            if !base_color.iter().all(|c| c.is_finite()) {
                self.warnings.push(format!("material {i}: base color factor is not finite, using white"));
                base_color = [1.0; 4];
            }
            out.push(Material {
                name: m.name().map(str::to_string).unwrap_or_else(|| format!("material {i}")),
                base_color,
                base_color_texture: None,
                double_sided: m.double_sided(),
            });
            images.push(image);
        }
        (out, images)
    }

    /// Decodes the images that materials use; a bad image becomes a warning, not a refusal.
    /// Returns the textures and, per material, the index of its texture.
    fn textures(&mut self, wanted: &[Option<usize>]) -> (Vec<Texture>, Vec<Option<usize>>) {
        let mut textures = Vec::new();
        let mut by_image: HashMap<usize, Option<usize>> = HashMap::new();
        let mut resolved = Vec::with_capacity(wanted.len());
        for (mi, w) in wanted.iter().enumerate() {
            let Some(img) = *w else {
                resolved.push(None);
                continue;
            };
            let slot = *by_image.entry(img).or_insert_with(|| match self.decode_image(img) {
                Ok(t) => {
                    textures.push(t);
                    Some(textures.len() - 1)
                }
                Err(msg) => {
                    self.warnings
                        .push(format!("image {img} (base color of material {mi}): {msg}; drawn without texture"));
                    None
                }
            });
            resolved.push(slot);
        }
        (textures, resolved)
    }

    fn decode_image(&self, index: usize) -> std::result::Result<Texture, String> {
        let json = &self.doc.as_json().images[index];
        let bytes = if let Some(view) = json.buffer_view {
            let view = self.doc.views().nth(view.value()).ok_or("buffer view out of range")?;
            self.view_bytes(&view).map_err(|e| e.to_string())?.to_vec()
        } else if let Some(uri) = &json.uri {
            self.read_uri(uri, &format!("image {index}")).map_err(|e| e.to_string())?
        } else {
            return Err("has neither uri nor bufferView".into());
        };
        let mut reader =
            image::ImageReader::new(std::io::Cursor::new(bytes)).with_guessed_format().map_err(|e| e.to_string())?;
        let mut limits = image::Limits::default();
        limits.max_image_width = Some(MAX_TEXTURE_SIDE);
        limits.max_image_height = Some(MAX_TEXTURE_SIDE);
        reader.limits(limits);
        let img = reader.decode().map_err(|e| e.to_string())?.to_rgba8();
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
                    if acc.dimensions() != Dimensions::Mat4 || acc.data_type() != DataType::F32 {
                        return invalid(format!("{what}: must be MAT4 of FLOAT"));
                    }
                    let m: Vec<[f32; 16]> = self.read_floats(&acc, &what)?;
                    if m.len() < joints.len() {
                        return invalid(format!("{what}: has {} matrices for {} joints", m.len(), joints.len()));
                    }
                    let mats: Vec<Mat4> = m.iter().take(joints.len()).map(Mat4::from_cols_array).collect();
                    if let Some(k) = mats.iter().position(|m| !m.is_finite()) {
                        return invalid(format!("{what}: matrix {k} has a non-finite value"));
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
                match self.primitive(&p, mi, skin_of_mesh.get(&mi).copied())? {
                    Some(prim) => prims.push(prim),
                    None => continue,
                }
            }
            out.push(Mesh {
                name: mesh.name().map(str::to_string).unwrap_or_else(|| format!("mesh {mi}")),
                primitives: prims,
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
        use gltf::Semantic;
        let pi = p.index();
        let here = format!("mesh {mi} primitive {pi}");
        if p.mode() != gltf::mesh::Mode::Triangles {
            self.warnings
                .push(format!("{here}: mode {:?} is not supported (only TRIANGLES); primitive skipped", p.mode()));
            return Ok(None);
        }
        let Some(pos_acc) = p.get(&Semantic::Positions) else {
            self.warnings.push(format!("{here}: has no POSITION; primitive skipped"));
            return Ok(None);
        };
        let attr = |acc: &gltf::Accessor, name: &str| format!("accessor {} ({name} of {here})", acc.index());
        let what = attr(&pos_acc, "POSITION");
        let positions: Vec<Vec3> = self.read_floats::<3>(&pos_acc, &what)?.into_iter().map(Vec3::from).collect();
        if let Some(k) = positions.iter().position(|v| !v.is_finite()) {
            return invalid(format!("{what}: vertex {k} is not finite"));
        }
        let n = positions.len();
        let same_count = |acc: &gltf::Accessor, what: &str| -> Result<()> {
            if acc.count() != n {
                return invalid(format!("{what}: has {} elements but POSITION has {n}", acc.count()));
            }
            Ok(())
        };

        let indices: Vec<u32> = match p.indices() {
            Some(acc) => {
                let what = format!("accessor {} (indices of {here})", acc.index());
                let idx: Vec<[u32; 1]> = self.read_uints(&acc, &what)?;
                let mut idx: Vec<u32> = idx.into_iter().map(|[i]| i).collect();
                if let Some(k) = idx.iter().position(|&i| i as usize >= n) {
                    return invalid(format!(
                        "{what}: index {} at position {k} is out of range for {n} vertices",
                        idx[k]
                    ));
                }
                if !idx.len().is_multiple_of(3) {
                    self.warnings.push(format!(
                        "{what}: {} indices is not a multiple of 3; the last {} ignored",
                        idx.len(),
                        idx.len() % 3
                    ));
                    idx.truncate(idx.len() / 3 * 3);
                }
                idx
            }
            None => {
                if !n.is_multiple_of(3) {
                    self.warnings.push(format!(
                        "{here}: {n} vertices without indices is not a multiple of 3; the last {} ignored",
                        n % 3
                    ));
                }
                (0..(n / 3 * 3) as u32).collect()
            }
        };

        let normals = match p.get(&Semantic::Normals) {
            Some(acc) => {
                let what = attr(&acc, "NORMAL");
                same_count(&acc, &what)?;
                let v: Vec<Vec3> = self.read_floats::<3>(&acc, &what)?.into_iter().map(Vec3::from).collect();
                if let Some(k) = v.iter().position(|v| !v.is_finite()) {
                    return invalid(format!("{what}: normal {k} is not finite"));
                }
                v.into_iter().map(|v| v.try_normalize().unwrap_or(Vec3::Y)).collect()
            }
            None => smooth_normals(&positions, &indices),
        };

        let uvs = match p.get(&Semantic::TexCoords(0)) {
            Some(acc) => {
                let what = attr(&acc, "TEXCOORD_0");
                same_count(&acc, &what)?;
                let v: Vec<[f32; 2]> = self.read_floats(&acc, &what)?;
                v.into_iter().map(|[u, v]| if u.is_finite() && v.is_finite() { [u, v] } else { [0.0, 0.0] }).collect()
            }
            None => vec![[0.0, 0.0]; n],
        };

        let (mut joints, mut weights) = (Vec::new(), Vec::new());
        for set in 0..2u32 {
            let (Some(ja), Some(wa)) = (p.get(&Semantic::Joints(set)), p.get(&Semantic::Weights(set))) else {
                if p.get(&Semantic::Joints(set)).is_some() != p.get(&Semantic::Weights(set)).is_some() {
                    self.warnings
                        .push(format!("{here}: JOINTS_{set} and WEIGHTS_{set} must come together; set ignored"));
                }
                continue;
            };
            let jwhat = attr(&ja, &format!("JOINTS_{set}"));
            let wwhat = attr(&wa, &format!("WEIGHTS_{set}"));
            same_count(&ja, &jwhat)?;
            same_count(&wa, &wwhat)?;
            if !matches!(ja.data_type(), DataType::U8 | DataType::U16) {
                return invalid(format!(
                    "{jwhat}: joints must be UNSIGNED_BYTE or UNSIGNED_SHORT, not {:?}",
                    ja.data_type()
                ));
            }
            let j: Vec<[u32; 4]> = self.read_uints(&ja, &jwhat)?;
            let w: Vec<[f32; 4]> = self.read_floats(&wa, &wwhat)?;
            if joints.is_empty() {
                joints = vec![[0u16; 8]; n];
                weights = vec![[0f32; 8]; n];
            }
            let base = set as usize * 4;
            for v in 0..n {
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
                        return invalid(format!(
                            "{jwhat}: joint index {jt} out of range for skin {s} with {count} joints"
                        ));
                    }
                    // A zero-weight influence may name any joint; point it at 0 so it stays harmless.
                    joints[v][base + k] = if wt > 0.0 { jt as u16 } else { 0 };
                    weights[v][base + k] = wt;
                }
            }
        }
        for w in &mut weights {
            let sum: f32 = w.iter().sum();
            if sum > 0.0 {
                w.iter_mut().for_each(|x| *x /= sum);
            }
        }
        if !joints.is_empty() && skin.is_none() {
            // Drawn by a node without a skin: the mesh is rigid there.
            joints.clear();
            weights.clear();
        }

        let material = p.material().index();
        Ok(Some(Primitive { positions, normals, uvs, joints, weights, indices, material }))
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
                let mut warned = false;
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
                    if (len - 1.0).abs() > 1e-3 && !warned {
                        // Reported once per sampler; every key is normalized.
                        warned = true;
                        self.warnings.push(format!("{out_what}: rotation {k} has length {len:.4}; normalized"));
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

    fn view_bytes(&self, view: &gltf::buffer::View) -> Result<&[u8]> {
        let b = view.buffer().index();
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
        let dims = acc.dimensions().multiplicity();
        if dims != comps {
            return invalid(format!("{what}: has {} components per element, expected {comps}", dims));
        }
        let ty = acc.data_type();
        let csize = ty.size();
        let elem = csize * comps;
        let count = acc.count();
        let total = count
            .checked_mul(comps)
            .ok_or_else(|| ImportError::Invalid(format!("{what}: count {count} is too large")))?;
        let normalized = acc.normalized();
        let mut out = match acc.view() {
            Some(view) => {
                let bytes = self.view_bytes(&view)?;
                let stride = view.stride().unwrap_or(elem);
                if stride < elem {
                    return invalid(format!(
                        "{what}: byteStride {stride} of buffer view {} is smaller than the element ({elem} bytes)",
                        view.index()
                    ));
                }
                let need = if count == 0 { 0 } else { acc.offset() + stride * (count - 1) + elem };
                if need > bytes.len() {
                    return invalid(format!(
                        "{what}: needs {need} bytes from buffer view {} but it has {}",
                        view.index(),
                        bytes.len()
                    ));
                }
                let mut out = Vec::with_capacity(total);
                for e in 0..count {
                    let start = acc.offset() + e * stride;
                    for c in 0..comps {
                        out.push(component(&bytes[start + c * csize..], ty, normalized));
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
            let ibytes = self.view_bytes(&iview)?;
            let ity = match sparse.indices().index_type() {
                gltf::accessor::sparse::IndexType::U8 => DataType::U8,
                gltf::accessor::sparse::IndexType::U16 => DataType::U16,
                gltf::accessor::sparse::IndexType::U32 => DataType::U32,
            };
            let ioff = sparse.indices().offset();
            let vview = sparse.values().view();
            let vbytes = self.view_bytes(&vview)?;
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

    fn read_floats<const N: usize>(&self, acc: &gltf::Accessor, what: &str) -> Result<Vec<[f32; N]>> {
        if acc.data_type() != DataType::F32 && !acc.normalized() {
            return invalid(format!("{what}: component type {:?} must be FLOAT or normalized", acc.data_type()));
        }
        let flat = self.read_components(acc, what, N)?;
        Ok(flat.chunks_exact(N).map(|c| std::array::from_fn(|i| c[i] as f32)).collect())
    }

    fn read_uints<const N: usize>(&self, acc: &gltf::Accessor, what: &str) -> Result<Vec<[u32; N]>> {
        if !matches!(acc.data_type(), DataType::U8 | DataType::U16 | DataType::U32) || acc.normalized() {
            return invalid(format!("{what}: component type {:?} must be an unsigned integer", acc.data_type()));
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

/// Area-weighted vertex normals; isolated or degenerate vertices get +Y.
pub(crate) fn smooth_normals(positions: &[Vec3], indices: &[u32]) -> Vec<Vec3> {
    let mut n = vec![Vec3::ZERO; positions.len()];
    for t in indices.chunks_exact(3) {
        let (a, b, c) = (t[0] as usize, t[1] as usize, t[2] as usize);
        let face = (positions[b] - positions[a]).cross(positions[c] - positions[a]);
        n[a] += face;
        n[b] += face;
        n[c] += face;
    }
    n.into_iter().map(|v| v.try_normalize().unwrap_or(Vec3::Y)).collect()
}

fn base64_decode(s: &str) -> Option<Vec<u8>> {
    fn val(c: u8) -> Option<u32> {
        Some(match c {
            b'A'..=b'Z' => c - b'A',
            b'a'..=b'z' => c - b'a' + 26,
            b'0'..=b'9' => c - b'0' + 52,
            b'+' | b'-' => 62,
            b'/' | b'_' => 63,
            _ => return None,
        } as u32)
    }
    let bytes: Vec<u8> = s.bytes().filter(|c| !c.is_ascii_whitespace() && *c != b'=').collect();
    let mut out = Vec::with_capacity(bytes.len() * 3 / 4);
    for chunk in bytes.chunks(4) {
        let mut acc = 0u32;
        for (i, &c) in chunk.iter().enumerate() {
            acc |= val(c)? << (18 - 6 * i);
        }
        match chunk.len() {
            4 => out.extend_from_slice(&[(acc >> 16) as u8, (acc >> 8) as u8, acc as u8]),
            3 => out.extend_from_slice(&[(acc >> 16) as u8, (acc >> 8) as u8]),
            2 => out.push((acc >> 16) as u8),
            _ => return None,
        }
    }
    Some(out)
}

fn percent_decode(s: &str) -> String {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        let hex = |c: u8| (c as char).to_digit(16);
        if b[i] == b'%'
            && i + 2 < b.len()
            && let (Some(h), Some(l)) = (hex(b[i + 1]), hex(b[i + 2]))
        {
            out.push((h * 16 + l) as u8);
            i += 3;
            continue;
        }
        out.push(b[i]);
        i += 1;
    }
    String::from_utf8_lossy(&out).into_owned()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn base64_round_trips_known_values() {
        assert_eq!(base64_decode("aGVsbG8=").unwrap(), b"hello");
        assert_eq!(base64_decode("aGVsbG8hIQ==").unwrap(), b"hello!!");
        assert!(base64_decode("a$bc").is_none());
    }

    #[test]
    fn percent_decoding_handles_spaces() {
        assert_eq!(percent_decode("my%20file.bin"), "my file.bin");
        assert_eq!(percent_decode("100%"), "100%");
    }

    #[test]
    fn json_pointer_from_path() {
        assert_eq!(json_pointer("meshes[0].primitives[1].attributes"), "/meshes/0/primitives/1/attributes");
    }
}
