//! Checks of a triangle mesh's topology, independent of how it was made: closedness, consistent
//! orientation, Euler characteristic, connected components, degenerate triangles.

use std::collections::HashMap;

use super::polygonize::Mesh;

/// The area, in cell faces (step²), under which a marching-cubes triangle counts as
/// degenerate. Crossings are kept [`super::polygonize::T_EPS`] (1e-4) of an edge away from its
/// ends, so two vertices of a triangle are never closer than about 1e-4 cells; thin slivers
/// of MC's near-corner cases still go down to about 1e-8 cell faces.
pub const DEGENERATE_AREA: f32 = 1e-10;

/// What [`check`] found.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Topology {
    pub vertices: usize,
    pub edges: usize,
    pub triangles: usize,
    /// Undirected edges not shared by exactly two triangles.
    pub open_edges: usize,
    /// Edges whose two triangles run along them in the same direction (inconsistent winding).
    pub misoriented_edges: usize,
    /// V − E + F over the vertices that triangles use.
    pub euler: i64,
    /// Connected components (through shared vertices).
    pub components: usize,
    /// Triangles with an area below `degenerate_area`, or repeating a vertex.
    pub degenerate: usize,
}

impl Topology {
    /// Closed and consistently oriented: a watertight surface.
    pub fn watertight(&self) -> bool {
        self.open_edges == 0 && self.misoriented_edges == 0
    }
}

/// Counts edges, components and defects of `mesh`; triangles with an area under
/// `degenerate_area` count as degenerate.
pub fn check(mesh: &Mesh, degenerate_area: f32) -> Topology {
    let mut directed: HashMap<(u32, u32), u32> = HashMap::new();
    let mut degenerate = 0;
    let mut parent: Vec<u32> = (0..mesh.vertices.len() as u32).collect();
    fn find(p: &mut [u32], mut a: u32) -> u32 {
        while p[a as usize] != a {
            p[a as usize] = p[p[a as usize] as usize];
            a = p[a as usize];
        }
        a
    }
    let mut used = vec![false; mesh.vertices.len()];
    for t in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [t[0], t[1], t[2]];
        for k in 0..3 {
            *directed.entry((t[k], t[(k + 1) % 3])).or_default() += 1;
            used[t[k] as usize] = true;
        }
        let p = |i: u32| glam::Vec3::from(mesh.vertices[i as usize].position);
        let area = 0.5 * (p(b) - p(a)).cross(p(c) - p(a)).length();
        // NaN areas count as degenerate too.
        if a == b || b == c || a == c || area.is_nan() || area < degenerate_area {
            degenerate += 1;
        }
        for (x, y) in [(a, b), (b, c)] {
            let (rx, ry) = (find(&mut parent, x), find(&mut parent, y));
            if rx != ry {
                parent[rx as usize] = ry;
            }
        }
    }
    let mut undirected: HashMap<(u32, u32), (u32, u32)> = HashMap::new();
    for (&(a, b), &n) in &directed {
        let e = undirected.entry((a.min(b), a.max(b))).or_default();
        if a < b { e.0 += n } else { e.1 += n }
    }
    let open_edges = undirected.values().filter(|&&(f, r)| f + r != 2).count();
    let misoriented_edges = undirected.values().filter(|&&(f, r)| f + r == 2 && f != 1).count();
    let vertices = used.iter().filter(|&&u| u).count();
    let mut roots = std::collections::HashSet::new();
    for v in 0..mesh.vertices.len() as u32 {
        if used[v as usize] {
            roots.insert(find(&mut parent, v));
        }
    }
    let triangles = mesh.indices.len() / 3;
    Topology {
        vertices,
        edges: undirected.len(),
        triangles,
        open_edges,
        misoriented_edges,
        euler: vertices as i64 - undirected.len() as i64 + triangles as i64,
        components: roots.len(),
        degenerate,
    }
}
