//! MikkTSpace tangents (what Blender bakes and the glTF spec asks for when a normal-mapped
//! primitive has no TANGENT), computed at import by the `mikktspace` crate.

use super::Primitive;

/// The primitive as the MikkTSpace algorithm reads it: triangles of indexed corners.
struct Geometry<'a> {
    p: &'a Primitive,
    out: Vec<[f32; 4]>,
}

impl Geometry<'_> {
    fn corner(&self, face: usize, vert: usize) -> usize {
        self.p.indices[face * 3 + vert] as usize
    }
}

impl mikktspace::Geometry for Geometry<'_> {
    fn num_faces(&self) -> usize {
        self.p.indices.len() / 3
    }
    fn num_vertices_of_face(&self, _face: usize) -> usize {
        3
    }
    fn position(&self, face: usize, vert: usize) -> [f32; 3] {
        self.p.positions[self.corner(face, vert)].to_array()
    }
    fn normal(&self, face: usize, vert: usize) -> [f32; 3] {
        self.p.normals[self.corner(face, vert)].to_array()
    }
    fn tex_coord(&self, face: usize, vert: usize) -> [f32; 2] {
        // glTF's v runs down the image, MikkTSpace's (Blender's) up: with v flipped the
        // tangents and signs are the ones Blender bakes into glTF files.
        let [u, v] = self.p.uvs[self.corner(face, vert)];
        [u, 1.0 - v]
    }
    fn set_tangent_encoded(&mut self, tangent: [f32; 4], face: usize, vert: usize) {
        // Corners that share a vertex agree except across a mirror seam on one vertex (the
        // exporters split those); the last one written wins.
        let v = self.corner(face, vert);
        self.out[v] = tangent;
    }
}

/// MikkTSpace tangents of `p` (xyz unit, w = ±1, glTF's convention: bitangent =
/// cross(normal, tangent.xyz) · w), one per vertex, from its positions, normals and
/// TEXCOORD_0. None when the primitive lacks normals (flat) or the algorithm gives up.
pub fn mikktspace(p: &Primitive) -> Option<Vec<[f32; 4]>> {
    if p.flat || p.indices.len() < 3 || p.normals.len() != p.positions.len() || p.uvs.len() != p.positions.len() {
        return None;
    }
    let mut g = Geometry { p, out: vec![[1.0, 0.0, 0.0, 1.0]; p.positions.len()] };
    mikktspace::generate_tangents(&mut g).then_some(g.out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::Vec3;

    /// A unit quad in the XY plane facing +Z with u along +x and glTF's v down the image
    /// (v = 1 − y): the tangent is +X, the bitangent +Y, so w = +1; u mirrored (u = 1 − x)
    /// turns the tangent to −X and w to −1 (cross(+Z, −X) = −Y, the bitangent stays +Y).
    fn quad(mirror_u: bool) -> Primitive {
        let corners = [[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        Primitive {
            positions: corners.iter().map(|&[x, y]| Vec3::new(x, y, 0.0)).collect(),
            normals: vec![Vec3::Z; 4],
            uvs: corners.iter().map(|&[x, y]| [if mirror_u { 1.0 - x } else { x }, 1.0 - y]).collect(),
            indices: vec![0, 1, 2, 0, 2, 3],
            ..Primitive::default()
        }
    }

    #[test]
    fn a_quad_gets_the_tangents_its_uvs_imply() {
        for (mirror, want) in [(false, [1.0, 0.0, 0.0, 1.0]), (true, [-1.0, 0.0, 0.0, -1.0])] {
            let t = mikktspace(&quad(mirror)).expect("tangents");
            for got in t {
                for k in 0..4 {
                    assert!((got[k] - want[k]).abs() < 1e-5, "mirror {mirror}: {got:?} != {want:?}");
                }
            }
        }
    }

    #[test]
    fn flat_primitives_get_none() {
        let mut p = quad(false);
        p.flat = true;
        assert!(mikktspace(&p).is_none());
    }
}
