#[cfg(test)]
mod probe {
    #[test]
    #[ignore]
    fn probe_models() {
        for f in ["CesiumMan.glb", "Fox.glb", "RiggedSimple.glb", "SimpleSkin.gltf"] {
            let p = format!("{}/../shared/samples/gltf/{f}", env!("CARGO_MANIFEST_DIR"));
            let s = crate::scene::import_file(std::path::Path::new(&p)).unwrap();
            println!("== {f}: nodes {} order {} skins {:?} meshnodes {:?}", s.nodes.len(), s.order.len(),
                s.skins.iter().map(|k| k.joints.len()).collect::<Vec<_>>(),
                s.mesh_nodes().map(|n| (n, s.nodes[n].skin, s.nodes[n].parent)).collect::<Vec<_>>());
            for c in &s.clips {
                let mut uniq: Vec<&Vec<f32>> = Vec::new();
                for t in &c.tracks { if !uniq.iter().any(|u| **u == t.times) { uniq.push(&t.times); } }
                println!("  clip {} dur {} tracks {} unique_times {} ", c.name, c.duration, c.tracks.len(), uniq.len());
                for u in &uniq { println!("    keys {} first {} last {}", u.len(), u[0], u[u.len()-1]); }
                let mut kinds = std::collections::BTreeMap::new();
                for t in &c.tracks { *kinds.entry(format!("{:?}/{:?}", t.property, t.interpolation)).or_insert(0) += 1; }
                println!("    {kinds:?}");
            }
        }
    }
}
