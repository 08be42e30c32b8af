//! `sinew export`: the posed model in world space as PLY or OBJ, for vertex-by-vertex
//! comparison with other tools. Primitives come mesh by mesh (and, for a mesh drawn by several
//! nodes, node by node), primitive by primitive; vertices in accessor order. Floats are written
//! in Rust's shortest round-trip form, so reading them back gives the same f32 bits. A primitive
//! without normals in the file (drawn flat) has none in the export either: zeros in PLY, whose
//! vertex element has one layout for the whole file, and no `vn` lines in OBJ.

use std::fmt::Write as _;
use std::path::Path;

use crate::scene::Scene;
use crate::skin::PosedPrimitive;

/// Output format, from the file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Ply,
    Obj,
}

impl Format {
    pub fn from_path(path: &Path) -> Option<Self> {
        match path.extension()?.to_str()?.to_ascii_lowercase().as_str() {
            "ply" => Some(Self::Ply),
            "obj" => Some(Self::Obj),
            _ => None,
        }
    }
}

/// `posed` reordered mesh by mesh (stable within a mesh: node order, then primitive order).
pub fn export_order(mut posed: Vec<PosedPrimitive>) -> Vec<PosedPrimitive> {
    posed.sort_by_key(|p| (p.mesh, p.node, p.primitive));
    posed
}

/// The file text for `posed` (already in export order).
pub fn to_text(scene: &Scene, posed: &[PosedPrimitive], format: Format, comment: &str) -> String {
    let verts: usize = posed.iter().map(|p| p.positions.len()).sum();
    let tris: usize = posed.iter().map(|p| scene.meshes[p.mesh].primitives[p.primitive].indices.len() / 3).sum();
    let mut s = String::with_capacity(verts * 64 + tris * 24);
    match format {
        Format::Ply => {
            ply_header(&mut s, verts, tris, comment);
            for p in posed {
                // A primitive without normals (flat-shaded) writes zeros: no normal.
                let flat = scene.meshes[p.mesh].primitives[p.primitive].flat;
                for (v, n) in p.positions.iter().zip(&p.normals) {
                    let n = if flat { glam::Vec3::ZERO } else { *n };
                    let _ = writeln!(s, "{} {} {} {} {} {}", v.x, v.y, v.z, n.x, n.y, n.z);
                }
            }
            let mut base = 0u32;
            for p in posed {
                for t in scene.meshes[p.mesh].primitives[p.primitive].indices.chunks_exact(3) {
                    let _ = writeln!(s, "3 {} {} {}", base + t[0], base + t[1], base + t[2]);
                }
                base += p.positions.len() as u32;
            }
        }
        Format::Obj => {
            let _ = writeln!(s, "# {comment}");
            let mut base = 1u32;
            for p in posed {
                let _ = writeln!(s, "o mesh{}_node{}_primitive{}", p.mesh, p.node, p.primitive);
                for v in &p.positions {
                    let _ = writeln!(s, "v {} {} {}", v.x, v.y, v.z);
                }
                let prim = &scene.meshes[p.mesh].primitives[p.primitive];
                // A primitive without normals (flat-shaded) writes none, and faces without them.
                for n in p.normals.iter().filter(|_| !prim.flat) {
                    let _ = writeln!(s, "vn {} {} {}", n.x, n.y, n.z);
                }
                for t in prim.indices.chunks_exact(3) {
                    let (a, b, c) = (base + t[0], base + t[1], base + t[2]);
                    if prim.flat {
                        let _ = writeln!(s, "f {a} {b} {c}");
                    } else {
                        let _ = writeln!(s, "f {a}//{a} {b}//{b} {c}//{c}");
                    }
                }
                base += p.positions.len() as u32;
            }
        }
    }
    s
}

/// An ASCII PLY header for vertices with normals and triangle faces.
fn ply_header(s: &mut String, verts: usize, tris: usize, comment: &str) {
    let _ = write!(
        s,
        "ply\nformat ascii 1.0\ncomment {comment}\nelement vertex {verts}\nproperty float x\nproperty float y\nproperty float z\n\
         property float nx\nproperty float ny\nproperty float nz\nelement face {tris}\nproperty list uchar uint vertex_indices\nend_header\n"
    );
}

/// The file text of a plain indexed mesh (positions, normals, triangles), e.g. metaballs.
pub fn mesh_text(mesh: &crate::mc::Mesh, format: Format, comment: &str) -> String {
    let (verts, tris) = (mesh.vertices.len(), mesh.indices.len() / 3);
    let mut s = String::with_capacity(verts * 64 + tris * 24);
    match format {
        Format::Ply => {
            ply_header(&mut s, verts, tris, comment);
            for v in &mesh.vertices {
                let ([x, y, z], [a, b, c]) = (v.position, v.normal);
                let _ = writeln!(s, "{x} {y} {z} {a} {b} {c}");
            }
            for t in mesh.indices.chunks_exact(3) {
                let _ = writeln!(s, "3 {} {} {}", t[0], t[1], t[2]);
            }
        }
        Format::Obj => {
            let _ = writeln!(s, "# {comment}");
            for v in &mesh.vertices {
                let [x, y, z] = v.position;
                let _ = writeln!(s, "v {x} {y} {z}");
            }
            for v in &mesh.vertices {
                let [x, y, z] = v.normal;
                let _ = writeln!(s, "vn {x} {y} {z}");
            }
            for t in mesh.indices.chunks_exact(3) {
                let (a, b, c) = (t[0] + 1, t[1] + 1, t[2] + 1);
                let _ = writeln!(s, "f {a}//{a} {b}//{b} {c}//{c}");
            }
        }
    }
    s
}
