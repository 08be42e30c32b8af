//! Checks that the glTF-Validator counts as errors but that leave a file loadable: each
//! becomes one warning naming the object, so a technical artist sees what an engine may
//! reject. Data checks (min/max, NaN, sparse order) read every accessor that has data,
//! whether the scene uses it or not.

use std::borrow::Cow;
use std::collections::{HashMap, HashSet};

use gltf::Semantic;

use gltf::accessor::DataType;

use super::{Component, Dense, Importer, MAX_VIEWLESS_COMPONENTS, formats};

/// glTF 2.0 §3.6.2.4: a vertex buffer view's stride is a multiple of 4 in 4..=252.
const MAX_STRIDE: usize = 252;
/// `bufferView.target` for index data (ELEMENT_ARRAY_BUFFER).
const ELEMENT_ARRAY_BUFFER: u32 = 34963;

impl Importer<'_> {
    /// Every check below, warnings appended in the order of the file's objects.
    pub(super) fn check_document(&mut self) {
        self.check_views();
        self.check_accessors();
        self.check_meshes();
        self.check_animations();
        self.check_images();
    }

    fn check_views(&mut self) {
        let doc = self.doc;
        for v in doc.views() {
            let i = v.index();
            if v.length() == 0 {
                self.warnings.push(format!("buffer view {i}: byteLength is 0 (must be at least 1)"));
            }
            let (end, buffer) = (v.offset().saturating_add(v.length()), v.buffer());
            if end > buffer.length() {
                self.warnings.push(format!(
                    "buffer view {i}: bytes {}..{end} exceed the byteLength {} of buffer {}",
                    v.offset(),
                    buffer.length(),
                    buffer.index()
                ));
            }
            // From the JSON: the crate reads a stride of 0 as none.
            if let Some(stride) = doc.as_json().buffer_views[i].byte_stride.map(|s| s.0) {
                if !(4..=MAX_STRIDE).contains(&stride) || !stride.is_multiple_of(4) {
                    self.warnings.push(format!(
                        "buffer view {i}: byteStride {stride} is not a multiple of 4 in 4..={MAX_STRIDE}"
                    ));
                }
                if stride > v.length() {
                    self.warnings.push(format!(
                        "buffer view {i}: byteStride {stride} is more than its byteLength {}",
                        v.length()
                    ));
                }
                if v.target() == Some(gltf::buffer::Target::ElementArrayBuffer) {
                    self.warnings.push(format!(
                        "buffer view {i}: byteStride is set on index data (target {ELEMENT_ARRAY_BUFFER})"
                    ));
                }
            }
        }
    }

    fn check_accessors(&mut self) {
        let doc = self.doc;
        // The data checks of dense accessors run first, in parallel (they only read the
        // bytes); their warnings are emitted below in the file's order. What a primitive will
        // read is kept, decoded, for the build.
        let mut scans = self.scan_dense_accessors();
        for acc in doc.accessors() {
            let i = acc.index();
            if self.broken_accessors.contains_key(&i) {
                continue;
            }
            let here = format!("accessor {i}");
            let ty = acc.data_type();
            let csize = ty.size();
            let comps = acc.dimensions().multiplicity();
            let elem = csize * comps;
            let json = &doc.as_json().accessors[i];
            if acc.normalized() && matches!(ty, gltf::accessor::DataType::F32 | gltf::accessor::DataType::U32) {
                self.warnings.push(format!("{here}: normalized is not allowed for {ty:?} components"));
            }
            match acc.view() {
                None if acc.offset() != 0 => {
                    self.warnings.push(format!("{here}: byteOffset {} without a bufferView", acc.offset()))
                }
                None => {}
                Some(view) => {
                    if !acc.offset().is_multiple_of(csize) || !(view.offset() + acc.offset()).is_multiple_of(csize) {
                        self.warnings.push(format!(
                            "{here}: byteOffset {} (buffer view {} at {}) is not a multiple of its component size {csize}",
                            acc.offset(),
                            view.index(),
                            view.offset()
                        ));
                    }
                    let stride = view.stride().unwrap_or(elem);
                    if stride < elem {
                        self.warnings.push(format!(
                            "{here}: byteStride {stride} of buffer view {} is smaller than the element ({elem} bytes)",
                            view.index()
                        ));
                    }
                    let need = match acc.count() {
                        0 => 0,
                        n => acc.offset().saturating_add(stride.saturating_mul(n - 1)).saturating_add(elem),
                    };
                    if need > view.length() {
                        self.warnings.push(format!(
                            "{here}: needs {need} bytes but buffer view {} has {}",
                            view.index(),
                            view.length()
                        ));
                    }
                }
            }
            for (name, bound) in [("min", &json.min), ("max", &json.max)] {
                if let Some(v) = bound {
                    let len = v.as_array().map_or(1, Vec::len);
                    if len != comps {
                        self.warnings.push(format!("{here}: {name} has {len} values for {comps} components"));
                    }
                }
            }
            if let Some(sparse) = acc.sparse()
                && sparse.count() > acc.count()
            {
                self.warnings.push(format!(
                    "{here}: sparse count {} is more than the accessor's count {}",
                    sparse.count(),
                    acc.count()
                ));
            }
            match scans[i].take() {
                Some(scan) => self.report_scan(&acc, comps, scan),
                None => self.check_accessor_data(&acc, comps),
            }
        }
    }

    /// For every accessor with a view and no sparse data: its per-component bounds and first
    /// non-finite value, computed in parallel. Accessors that a primitive reads as FLOAT (any
    /// attribute) or as unsigned integers (indices, JOINTS_n) are decoded into the type the
    /// build asks for, and that decoding is kept in `self.decoded_cache`.
    fn scan_dense_accessors(&mut self) -> Vec<Option<Scan>> {
        use rayon::prelude::*;
        let doc = self.doc;
        let (mut floats, mut uints) = (HashSet::new(), HashSet::new());
        for m in doc.meshes() {
            for p in m.primitives() {
                for (sem, a) in p.attributes() {
                    floats.insert(a.index());
                    if matches!(sem, Semantic::Joints(_)) {
                        uints.insert(a.index());
                    }
                }
                for t in p.morph_targets() {
                    floats.extend([t.positions(), t.normals(), t.tangents()].into_iter().flatten().map(|a| a.index()));
                }
                uints.extend(p.indices().map(|a| a.index()));
            }
        }
        let jobs: Vec<(usize, Dense, DataType, usize, Keep)> = doc
            .accessors()
            .filter_map(|acc| {
                let i = acc.index();
                // An accessor of no glTF type has no dimensions to ask for.
                if self.broken_accessors.contains_key(&i) {
                    return None;
                }
                let comps = acc.dimensions().multiplicity();
                if !super::is_dense(&acc) || acc.count().saturating_mul(comps) > MAX_VIEWLESS_COMPONENTS {
                    return None;
                }
                // An accessor that cannot be read here is left to the report where it is used.
                let d = self.dense(&acc, "").ok().flatten()?;
                let ty = acc.data_type();
                let keep = match ty {
                    DataType::F32 if floats.contains(&i) => Keep::Floats,
                    DataType::U8 | DataType::U16 | DataType::U32 if uints.contains(&i) && !acc.normalized() => {
                        Keep::Uints
                    }
                    _ => Keep::Nothing,
                };
                Some((i, d, ty, comps, keep))
            })
            .collect();
        let start = std::time::Instant::now();
        let results: Vec<(usize, Scan, Option<super::Decoded>, [f64; 2])> = jobs
            .into_par_iter()
            .map(|(i, d, ty, comps, keep)| {
                let (scan, kept, spent) = scan_keep(&d, ty, comps, keep);
                (i, scan, kept, spent)
            })
            .collect();
        // The pass's wall time, split between decoding and checking as their CPU time was.
        let (decode, check) = results.iter().fold((0.0, 0.0), |(a, b), r| (a + r.3[0], b + r.3[1]));
        if decode + check > 0.0 {
            self.clock.add(super::Stage::CheckDecode, super::ms_since(start) * decode / (decode + check));
        }
        let mut scans: Vec<Option<Scan>> = (0..doc.accessors().len()).map(|_| None).collect();
        let cache = self.decoded_cache.get_mut();
        for (i, scan, kept, _) in results {
            scans[i] = Some(scan);
            if let Some(k) = kept {
                cache.insert(i, k);
            }
        }
        scans
    }

    /// The warnings of one dense accessor's [`Scan`] (as [`Self::check_accessor_data`] gives).
    fn report_scan(&mut self, acc: &gltf::Accessor, comps: usize, scan: Scan) {
        let here = format!("accessor {}", acc.index());
        if let Some((k, v)) = scan.non_finite {
            self.warnings.push(format!(
                "{here}: component {} of element {} is {v} (floats must be finite)",
                k % comps,
                k / comps
            ));
            return;
        }
        if acc.count() > 0 {
            self.check_bounds(acc, &here, comps, &scan.lo, &scan.hi);
        }
    }

    /// NaN or infinite floats, values outside the declared min/max (and bounds the data never
    /// reach), sparse indices that do not increase. Compared in the stored domain (before
    /// normalization), as the spec defines min and max.
    fn check_accessor_data(&mut self, acc: &gltf::Accessor, comps: usize) {
        let here = format!("accessor {}", acc.index());
        let has_data = acc.view().is_some() || acc.sparse().is_some();
        if !has_data || acc.count().saturating_mul(comps) > MAX_VIEWLESS_COMPONENTS {
            return;
        }
        if super::is_dense(acc) {
            // Straight from the view's bytes: one pass, nothing allocated per component.
            // An accessor that cannot be read here is left to the report where it is used.
            let Ok(Some(d)) = self.dense(acc, &here) else { return };
            let scan = match acc.data_type() {
                DataType::I8 => scan::<i8>(&d, comps),
                DataType::U8 => scan::<u8>(&d, comps),
                DataType::I16 => scan::<i16>(&d, comps),
                DataType::U16 => scan::<u16>(&d, comps),
                DataType::U32 => scan::<u32>(&d, comps),
                DataType::F32 => scan::<f32>(&d, comps),
            };
            self.report_scan(acc, comps, scan);
            return;
        }
        // Faults of the data themselves are reported where the accessor is used; an
        // accessor that cannot be read here is left to that report (or to the view checks).
        let Ok(values) = self.decode(acc, &here, false) else { return };
        if let Some(sparse) = acc.sparse() {
            let idx = sparse.indices();
            let ity = match idx.index_type() {
                gltf::accessor::sparse::IndexType::U8 => DataType::U8,
                gltf::accessor::sparse::IndexType::U16 => DataType::U16,
                gltf::accessor::sparse::IndexType::U32 => DataType::U32,
            };
            if let Ok(bytes) = self.view_bytes(&idx.view()) {
                let read = |s: usize| {
                    let at = idx.offset() + s * ity.size();
                    bytes.get(at..at + ity.size()).map(|b| super::component(b, ity, false))
                };
                let order =
                    (1..sparse.count()).find(|&s| matches!((read(s - 1), read(s)), (Some(a), Some(b)) if b <= a));
                if let Some(s) = order {
                    self.warnings.push(format!("{here}: sparse index {s} does not increase over index {}", s - 1));
                }
            }
        }
        if acc.data_type() == DataType::F32
            && let Some(k) = values.iter().position(|v| !v.is_finite())
        {
            self.warnings.push(format!(
                "{here}: component {} of element {} is {} (floats must be finite)",
                k % comps,
                k / comps,
                values[k]
            ));
            return;
        }
        if values.is_empty() {
            return;
        }
        let mut lo = vec![f64::INFINITY; comps];
        let mut hi = vec![f64::NEG_INFINITY; comps];
        for e in values.chunks_exact(comps) {
            for c in 0..comps {
                lo[c] = lo[c].min(e[c]);
                hi[c] = hi[c].max(e[c]);
            }
        }
        self.check_bounds(acc, &here, comps, &lo, &hi);
    }

    /// The data's per-component `lo` and `hi` against the accessor's declared min and max.
    fn check_bounds(&mut self, acc: &gltf::Accessor, here: &str, comps: usize, lo: &[f64], hi: &[f64]) {
        let json = &self.doc.as_json().accessors[acc.index()];
        let declared = |b: &Option<gltf::json::Value>| -> Option<Vec<f64>> {
            let v: Vec<f64> = b.as_ref()?.as_array()?.iter().filter_map(|x| x.as_f64()).collect();
            (v.len() == comps).then_some(v)
        };
        // JSON bounds of float data are the f32 values written in decimal: equal once read
        // back as f32 (as the validator compares them); integer data compare exactly.
        let float = acc.data_type() == DataType::F32;
        let same = |a: f64, b: f64| if float { a as f32 == b as f32 } else { a == b };
        for (name, bound, actual, outside) in [
            ("min", declared(&json.min), lo, (|v: f64, d: f64| v < d) as fn(f64, f64) -> bool),
            ("max", declared(&json.max), hi, |v: f64, d: f64| v > d),
        ] {
            let Some(d) = bound else { continue };
            if let Some(c) = (0..comps).find(|&c| outside(actual[c], d[c]) && !same(actual[c], d[c])) {
                self.warnings
                    .push(format!("{here}: component {c} reaches {} beyond its declared {name} {}", actual[c], d[c]));
            } else if let Some(c) = (0..comps).find(|&c| !same(actual[c], d[c])) {
                self.warnings.push(format!(
                    "{here}: declared {name} {} of component {c} is not the data's {name} {}",
                    d[c], actual[c]
                ));
            }
        }
    }

    fn check_meshes(&mut self) {
        let doc = self.doc;
        // The fewest joints among the skins each mesh is drawn with.
        let mut joints_of_mesh: HashMap<usize, (usize, usize)> = HashMap::new();
        for n in doc.nodes() {
            if let (Some(m), Some(s)) = (n.mesh(), n.skin()) {
                let len = s.joints().count();
                let e = joints_of_mesh.entry(m.index()).or_insert((s.index(), len));
                if len < e.1 {
                    *e = (s.index(), len);
                }
            }
        }
        for mesh in doc.meshes() {
            let mi = mesh.index();
            let target_counts: Vec<usize> = mesh.primitives().map(|p| p.morph_targets().count()).collect();
            if let Some(&first) = target_counts.first()
                && let Some(p) = target_counts.iter().position(|&n| n != first)
            {
                self.warnings.push(format!(
                    "mesh {mi} primitive {p}: has {} morph targets where primitive 0 has {first} (all must have the same)",
                    target_counts[p]
                ));
            }
            if let (Some(w), Some(&n)) = (mesh.weights(), target_counts.first())
                && w.len() != n
            {
                self.warnings.push(format!("mesh {mi}: has {} weights for {n} morph targets", w.len()));
            }
            for p in mesh.primitives() {
                self.check_primitive(&p, mi);
                self.check_influences(&p, mi, joints_of_mesh.get(&mi).copied());
            }
        }
    }

    fn check_primitive(&mut self, p: &gltf::mesh::Primitive, mi: usize) {
        let here = format!("mesh {mi} primitive {}", p.index());
        let mut views_used: HashMap<usize, usize> = HashMap::new();
        for (sem, acc) in p.attributes() {
            if self.broken_accessors.contains_key(&acc.index()) {
                continue;
            }
            let what = format!("accessor {} ({} of {here})", acc.index(), sem.to_string());
            if formats::attribute_allows(&sem.to_string(), format_of(&acc), self.quantized) == Some(false) {
                self.warnings.push(format!("{what}: {} is not a format this attribute may have", describe(&acc)));
            }
            // Float colours are clamped to 0..1 (the validator's ACCESSOR_NON_CLAMPED).
            if matches!(sem, Semantic::Colors(_))
                && acc.data_type() == DataType::F32
                && acc.view().is_some()
                && let Ok(values) = self.decode(&acc, &what, false)
                && let Some(k) = values.iter().position(|v| !(0.0..=1.0).contains(v))
            {
                let comps = acc.dimensions().multiplicity();
                self.warnings.push(format!(
                    "{what}: component {} of element {} is {} (colours must lie in 0..1)",
                    k % comps,
                    k / comps,
                    values[k]
                ));
            }
            if acc.data_type() == gltf::accessor::DataType::U32 {
                self.warnings.push(format!("{what}: vertex attributes cannot be UNSIGNED_INT"));
            }
            if let Some(view) = acc.view() {
                *views_used.entry(view.index()).or_default() += 1;
                if !(acc.offset() + view.offset()).is_multiple_of(4) {
                    self.warnings.push(format!(
                        "{what}: starts at byte {} of buffer {}, not a multiple of 4 as vertex data must",
                        acc.offset() + view.offset(),
                        view.buffer().index()
                    ));
                }
            }
        }
        for (view, n) in views_used {
            if n > 1 && self.doc.views().nth(view).is_some_and(|v| v.stride().is_none()) {
                self.warnings.push(format!("{here}: {n} attributes share buffer view {view}, which has no byteStride"));
            }
        }
        if let Some(acc) = p.indices()
            && !self.broken_accessors.contains_key(&acc.index())
            && !formats::indices_allow(format_of(&acc))
        {
            self.warnings.push(format!(
                "accessor {} (indices of {here}): {} is not an index format (unsigned integer scalars)",
                acc.index(),
                describe(&acc)
            ));
        }
        for (t, target) in p.morph_targets().enumerate() {
            for (name, acc) in
                [("POSITION", target.positions()), ("NORMAL", target.normals()), ("TANGENT", target.tangents())]
            {
                if let Some(acc) = acc.filter(|a| !self.broken_accessors.contains_key(&a.index()))
                    && !formats::target_allows(format_of(&acc), self.quantized)
                {
                    self.warnings.push(format!(
                        "accessor {} ({name} of {here} morph target {t}): {} is not a morph target format",
                        acc.index(),
                        describe(&acc)
                    ));
                }
            }
        }
        let has = |s: &Semantic| p.get(s).is_some();
        for (t, target) in p.morph_targets().enumerate() {
            for (name, present, base) in [
                ("POSITION", target.positions().is_some(), Semantic::Positions),
                ("NORMAL", target.normals().is_some(), Semantic::Normals),
                ("TANGENT", target.tangents().is_some(), Semantic::Tangents),
            ] {
                if present && !has(&base) {
                    self.warnings.push(format!("{here}: morph target {t} has {name} but the primitive has none"));
                }
            }
        }
        let material = p.material();
        let pbr = material.pbr_metallic_roughness();
        let uses = [
            ("baseColorTexture", pbr.base_color_texture().map(|t| t.tex_coord())),
            ("metallicRoughnessTexture", pbr.metallic_roughness_texture().map(|t| t.tex_coord())),
            ("normalTexture", material.normal_texture().map(|t| t.tex_coord())),
            ("occlusionTexture", material.occlusion_texture().map(|t| t.tex_coord())),
            ("emissiveTexture", material.emissive_texture().map(|t| t.tex_coord())),
        ];
        for (name, set) in uses {
            if let Some(set) = set
                && !has(&Semantic::TexCoords(set))
            {
                self.warnings.push(format!(
                    "{here}: material {} {name} uses TEXCOORD_{set}, which the primitive lacks",
                    material.index().map_or("default".to_string(), |m| m.to_string())
                ));
            }
        }
    }

    /// JOINTS_n / WEIGHTS_n of any primitive (drawn or not): weights not negative and summing
    /// to 1, no joint named twice, joint indices inside the skin that draws the mesh.
    fn check_influences(&mut self, p: &gltf::mesh::Primitive, mi: usize, skin: Option<(usize, usize)>) {
        if self.check_influences_dense(p, mi, skin) {
            return;
        }
        let here = format!("mesh {mi} primitive {}", p.index());
        let mut influences: Vec<Vec<(f64, f64)>> = Vec::new();
        for set in 0.. {
            let (Some(ja), Some(wa)) = (p.get(&Semantic::Joints(set)), p.get(&Semantic::Weights(set))) else { break };
            if self.broken_accessors.contains_key(&ja.index()) || self.broken_accessors.contains_key(&wa.index()) {
                return;
            }
            let (jwhat, wwhat) = (format!("JOINTS_{set} of {here}"), format!("WEIGHTS_{set} of {here}"));
            // Like the validator, judge only data a file stores (not the zeros of a view-less
            // accessor).
            let stored = |a: &gltf::Accessor| a.view().is_some() || a.sparse().is_some();
            if ja.count() != wa.count() || ja.count().saturating_mul(4) > MAX_VIEWLESS_COMPONENTS || !stored(&wa) {
                return;
            }
            let (Ok(j), Ok(w)) = (self.decode(&ja, &jwhat, false), self.decode(&wa, &wwhat, wa.normalized())) else {
                return;
            };
            if j.len() != w.len() {
                return;
            }
            if let Some(k) = w.iter().position(|x| *x < 0.0) {
                self.warnings.push(format!(
                    "accessor {} ({wwhat}): weight {} of vertex {} is {} (weights must not be negative)",
                    wa.index(),
                    k % 4,
                    k / 4,
                    w[k]
                ));
            }
            if let Some((s, count)) = skin
                && let Some(k) = (0..j.len()).find(|&k| j[k] as usize >= count)
            {
                self.warnings.push(format!(
                    "accessor {} ({jwhat}): vertex {} names joint {} but skin {s} has {count} joints",
                    ja.index(),
                    k / 4,
                    j[k]
                ));
            }
            influences.resize(ja.count(), Vec::new());
            for (v, inf) in influences.iter_mut().enumerate() {
                inf.extend((0..4).map(|c| (j[v * 4 + c], w[v * 4 + c])));
            }
        }
        let sum_off = influences.iter().enumerate().find_map(|(v, inf)| {
            let sum: f64 = inf.iter().map(|(_, w)| w).sum();
            ((sum - 1.0).abs() > 2e-3).then_some((v, sum))
        });
        if let Some((v, sum)) = sum_off {
            self.warnings.push(format!("{here}: the weights of vertex {v} sum to {sum:.4}, not 1"));
        }
        let twice = influences.iter().enumerate().find_map(|(v, inf)| {
            let live: Vec<f64> = inf.iter().filter(|(_, w)| *w != 0.0).map(|(j, _)| *j).collect();
            live.iter().enumerate().find(|(a, j)| live[..*a].contains(j)).map(|(_, j)| (v, *j))
        });
        if let Some((v, j)) = twice {
            self.warnings.push(format!("{here}: vertex {v} names joint {j} in two influences"));
        }
    }

    /// [`Self::check_influences`] for the usual layout, straight from the views' bytes in a
    /// few passes with nothing allocated per vertex: every set dense, joints unsigned
    /// integers, weights FLOAT or normalized UNSIGNED_BYTE/SHORT, all sets of one count.
    /// The same warnings in the same order; false (nothing checked) for any other layout.
    fn check_influences_dense(&mut self, p: &gltf::mesh::Primitive, mi: usize, skin: Option<(usize, usize)>) -> bool {
        let mut sets = Vec::new();
        for set in 0.. {
            let (Some(ja), Some(wa)) = (p.get(&Semantic::Joints(set)), p.get(&Semantic::Weights(set))) else { break };
            // An accessor of no glTF type has no component type to ask for.
            if set >= 2
                || self.broken_accessors.contains_key(&ja.index())
                || self.broken_accessors.contains_key(&wa.index())
            {
                return false;
            }
            let joints_ok = matches!(ja.data_type(), DataType::U8 | DataType::U16 | DataType::U32);
            let weights_ok = match wa.data_type() {
                DataType::F32 => true,
                DataType::U8 | DataType::U16 => wa.normalized(),
                _ => false,
            };
            let four = ja.dimensions().multiplicity() == 4 && wa.dimensions().multiplicity() == 4;
            if !(joints_ok && weights_ok && four && super::is_dense(&ja) && super::is_dense(&wa))
                || sets.first().is_some_and(|(a, _): &(gltf::Accessor, gltf::Accessor)| a.count() != ja.count())
            {
                return false;
            }
            sets.push((ja, wa));
        }
        let here = format!("mesh {mi} primitive {}", p.index());
        // The build's decodings where the accessor scan kept them, else decoded here.
        let cache = self.decoded_cache.borrow();
        let kept_joints = |i: usize| cache.get(&i).and_then(|d| d.downcast_ref::<Vec<[u32; 4]>>());
        let kept_weights = |i: usize| cache.get(&i).and_then(|d| d.downcast_ref::<Vec<[f32; 4]>>());
        let mut decoded: Vec<InfluenceSet> = Vec::new();
        for (set, (ja, wa)) in sets.iter().enumerate() {
            let (jwhat, wwhat) = (format!("JOINTS_{set} of {here}"), format!("WEIGHTS_{set} of {here}"));
            if ja.count() != wa.count() || ja.count().saturating_mul(4) > MAX_VIEWLESS_COMPONENTS {
                return true;
            }
            let (Ok(Some(jd)), Ok(Some(wd))) = (self.dense(ja, &jwhat), self.dense(wa, &wwhat)) else { return true };
            let j: Cow<[[u32; 4]]> = match (kept_joints(ja.index()), ja.data_type()) {
                (Some(v), _) => Cow::Borrowed(&v[..]),
                (None, DataType::U8) => Cow::Owned(jd.gather::<u8, u32, 4>(u32::from)),
                (None, DataType::U16) => Cow::Owned(jd.gather::<u16, u32, 4>(u32::from)),
                (None, _) => Cow::Owned(jd.gather::<u32, u32, 4>(|x| x)),
            };
            // Weights as stored (exact in f32); the normalized value is stored / divisor in
            // f64, exactly as the generic decoder computes it.
            let (w, div): (Cow<[[f32; 4]]>, f64) = match (kept_weights(wa.index()), wa.data_type()) {
                (Some(v), DataType::F32) => (Cow::Borrowed(&v[..]), 1.0),
                (_, DataType::U8) => (Cow::Owned(wd.gather::<u8, f32, 4>(f32::from)), 255.0),
                (_, DataType::U16) => (Cow::Owned(wd.gather::<u16, f32, 4>(f32::from)), 65535.0),
                _ => (Cow::Owned(wd.gather::<f32, f32, 4>(|x| x)), 1.0),
            };
            let flat_w = w.as_flattened();
            // Each check first as one pass without an early exit (it vectorizes); the position
            // only when there is something to find.
            let negative = flat_w.iter().fold(false, |any, x| any | (*x < 0.0));
            if let Some(k) = negative.then(|| flat_w.iter().position(|x| *x < 0.0)).flatten() {
                self.warnings.push(format!(
                    "accessor {} ({wwhat}): weight {} of vertex {} is {} (weights must not be negative)",
                    wa.index(),
                    k % 4,
                    k / 4,
                    flat_w[k] as f64 / div
                ));
            }
            if let Some((s, count)) = skin {
                let flat_j = j.as_flattened();
                // Weighted or not, as the validator counts it (an unweighted one is only a warning).
                let outside = |(_, j): (&f32, &u32)| *j as usize >= count;
                let any = flat_w.iter().zip(flat_j).fold(false, |any, p| any | outside(p));
                if let Some(k) = any.then(|| flat_w.iter().zip(flat_j).position(outside)).flatten() {
                    self.warnings.push(format!(
                        "accessor {} ({jwhat}): vertex {} names joint {} but skin {s} has {count} joints",
                        ja.index(),
                        k / 4,
                        flat_j[k]
                    ));
                }
            }
            decoded.push((j, w, div));
        }
        let Some(n) = decoded.first().map(|(j, _, _)| j.len()) else { return true };
        // One pass for both: the first vertex whose weights do not sum to 1, the first that
        // names a joint twice among its non-zero influences; vertex ranges in parallel, the
        // earliest finding of each kind wins.
        use rayon::prelude::*;
        const RANGE: usize = 1 << 15;
        let found: Vec<InfluenceFaults> = (0..n.div_ceil(RANGE))
            .into_par_iter()
            .map(|r| influence_faults(&decoded, r * RANGE..n.min((r + 1) * RANGE)))
            .collect();
        let sum_off = found.iter().find_map(|f| f.0);
        let twice = found.iter().find_map(|f| f.1);
        if let Some((v, sum)) = sum_off {
            self.warnings.push(format!("{here}: the weights of vertex {v} sum to {sum:.4}, not 1"));
        }
        if let Some((v, j)) = twice {
            self.warnings.push(format!("{here}: vertex {v} names joint {j} in two influences"));
        }
        true
    }

    fn check_animations(&mut self) {
        let doc = self.doc;
        for a in doc.animations() {
            let ai = a.index();
            let json = &doc.as_json().animations[ai];
            let mut seen = HashSet::new();
            for (c, ch) in json.channels.iter().enumerate() {
                if self.nodeless_channels.contains(&(ai, c)) {
                    continue;
                }
                let node = ch.target.node.value();
                let path = format!("{:?}", ch.target.path);
                if !seen.insert((node, path.clone())) {
                    self.warnings.push(format!(
                        "animation {ai} channel {c}: node {node} {path} is already animated by another channel"
                    ));
                }
                let weights = matches!(
                    ch.target.path,
                    gltf::json::validation::Checked::Valid(gltf::json::animation::Property::MorphTargetWeights)
                );
                if weights
                    && let Some(n) = doc.nodes().nth(node)
                    && n.mesh().is_none_or(|m| m.primitives().all(|p| p.morph_targets().next().is_none()))
                {
                    self.warnings.push(format!(
                        "animation {ai} channel {c}: animates the morph weights of node {node}, which has no morph targets"
                    ));
                }
            }
            let name = a.name().map(str::to_string).unwrap_or_else(|| format!("clip {ai}"));
            let mut rotation_samplers: Vec<usize> = json
                .channels
                .iter()
                .filter(|ch| {
                    matches!(
                        ch.target.path,
                        gltf::json::validation::Checked::Valid(gltf::json::animation::Property::Rotation)
                    )
                })
                .map(|ch| ch.sampler.value())
                .collect();
            rotation_samplers.sort_unstable();
            rotation_samplers.dedup();
            for si in rotation_samplers {
                if let Some(s) = a.samplers().nth(si) {
                    self.check_rotation_keys(&s, &format!("animation {ai} ({name}) sampler {si}"));
                }
            }
            self.check_sampler_formats(&a);
            for s in a.samplers() {
                for (role, acc) in [("input", s.input()), ("output", s.output())] {
                    if let Some(stride) = acc.view().and_then(|v| v.stride()) {
                        self.warnings.push(format!(
                            "animation {ai} sampler {}: {role} accessor {} has a byteStride ({stride}), not allowed for animation data",
                            s.index(),
                            acc.index()
                        ));
                    }
                }
            }
        }
    }

    /// Rotation keys must be unit quaternions (CUBICSPLINE tangents excepted); one warning per
    /// sampler, the first key that is not.
    fn check_rotation_keys(&mut self, s: &gltf::animation::Sampler, here: &str) {
        let out = s.output();
        let what = format!("accessor {} (output of {here})", out.index());
        if self.broken_accessors.contains_key(&out.index())
            || out.dimensions().multiplicity() != 4
            || out.count().saturating_mul(4) > MAX_VIEWLESS_COMPONENTS
        {
            return;
        }
        let Ok(v) = self.decode(&out, &what, out.normalized()) else { return };
        let cubic = s.interpolation() == gltf::animation::Interpolation::CubicSpline;
        let bad = v.chunks_exact(4).enumerate().find_map(|(k, q)| {
            let len = q.iter().map(|x| x * x).sum::<f64>().sqrt();
            let is_value = !cubic || k % 3 == 1;
            (is_value && len > 1e-6 && (len - 1.0).abs() > 1e-3).then_some((k, len))
        });
        if let Some((k, len)) = bad {
            self.warnings.push(format!("{what}: rotation {k} has length {len:.4}; normalized"));
        }
    }

    /// Data URIs of every image must decode as base64, used or not.
    /// Every image, used or not: readable, a whole PNG or JPEG, of the MIME type it declares.
    /// An image that cannot be read is named once here and left out of the textures.
    fn check_images(&mut self) {
        let doc = self.doc;
        let (mut warnings, mut bad) = (Vec::new(), Vec::new());
        // The first material that draws each image as its base colour, for the messages.
        let mut material_of: HashMap<usize, usize> = HashMap::new();
        for m in doc.materials() {
            let tex =
                doc.as_json().materials[m.index().unwrap_or(0)].pbr_metallic_roughness.base_color_texture.as_ref();
            let source = tex.and_then(|t| doc.as_json().textures.get(t.index.value())).map(|t| t.source);
            if let (Some(mi), Some(src)) = (m.index(), source) {
                material_of.entry(src.value()).or_insert(mi);
            }
        }
        for (i, img) in doc.as_json().images.iter().enumerate() {
            let short = format!("image {i}");
            let here = match material_of.get(&i) {
                Some(m) => format!("image {i} (base color of material {m})"),
                None => short.clone(),
            };
            let (bytes, media): (Result<Cow<[u8]>, String>, Option<String>) = if let Some(v) = img.buffer_view {
                let bytes = match doc.views().nth(v.value()) {
                    Some(view) => self.view_bytes(&view).map(Cow::Borrowed).map_err(|e| e.to_string()),
                    None => continue,
                };
                (bytes, None)
            } else if let Some(uri) = img.uri.as_deref() {
                match self.sources.read(uri, super::Limit::Whole(super::MAX_IMAGE_FILE_BYTES), &short) {
                    Ok((b, media)) => (Ok(Cow::Owned(b)), media),
                    Err(super::Unread::NotFetched(m) | super::Unread::Refused(m)) => (Err(m), None),
                }
            } else {
                continue;
            };
            let bytes = match bytes {
                Ok(b) => b,
                Err(why) => {
                    let why = why.strip_prefix(&format!("{short}: ")).unwrap_or(&why).to_string();
                    warnings.push(format!("{here}: {why}; drawn without texture"));
                    bad.push(i);
                    continue;
                }
            };
            let declared = img.mime_type.as_ref().map(|m| m.0.clone()).or(media.filter(|m| m.starts_with("image/")));
            match formats::sniff(&bytes) {
                formats::Sniffed::Image(found) => {
                    if let Some(d) = declared.filter(|d| d != found) {
                        warnings.push(format!("{here}: the data are {found} but the file declares {d}"));
                    }
                }
                formats::Sniffed::Broken(found, why) => {
                    warnings.push(format!("{here}: {why} ({found}); drawn without texture"));
                    bad.push(i);
                    continue;
                }
                formats::Sniffed::Unknown => {}
            }
            if let Cow::Owned(b) = bytes {
                self.image_files.borrow_mut().insert(i, b);
            }
        }
        self.warnings.append(&mut warnings);
        self.bad_images.extend(bad);
    }

    /// Sampler inputs are float scalars; outputs have the format their channel's path needs.
    fn check_sampler_formats(&mut self, a: &gltf::Animation) {
        let ai = a.index();
        for s in a.samplers() {
            let input = s.input();
            if !self.broken_accessors.contains_key(&input.index()) && !formats::input_allows(format_of(&input)) {
                self.warnings.push(format!(
                    "animation {ai} sampler {}: input accessor {} is {}, key times must be FLOAT scalars",
                    s.index(),
                    input.index(),
                    describe(&input)
                ));
            }
        }
        for ch in a.channels().filter(|c| !self.nodeless_channels.contains(&(ai, c.index()))) {
            let out = ch.sampler().output();
            // Morph weights: one value per target per key (three with CUBICSPLINE).
            let node = self.doc.as_json().animations[ai].channels[ch.index()].target.node.value();
            if ch.target().property() == gltf::animation::Property::MorphTargetWeights
                && let Some(mesh) = self.doc.nodes().nth(node).and_then(|n| n.mesh())
            {
                let targets = mesh.primitives().next().map_or(0, |p| p.morph_targets().count());
                let per_key =
                    if ch.sampler().interpolation() == gltf::animation::Interpolation::CubicSpline { 3 } else { 1 };
                let need = ch.sampler().input().count() * targets * per_key;
                if targets > 0 && out.count() != need {
                    self.warnings.push(format!(
                        "animation {ai} channel {}: output accessor {} has {} values, {} keys of {targets} morph weights need {need}",
                        ch.index(),
                        out.index(),
                        out.count(),
                        ch.sampler().input().count()
                    ));
                }
            }
            if !self.broken_accessors.contains_key(&out.index())
                && !formats::output_allows(ch.target().property(), format_of(&out))
            {
                self.warnings.push(format!(
                    "animation {ai} sampler {}: output accessor {} is {}, not a format for {:?}",
                    ch.sampler().index(),
                    out.index(),
                    describe(&out),
                    ch.target().property()
                ));
            }
        }
    }
}

fn format_of(acc: &gltf::Accessor) -> formats::Format {
    (acc.dimensions(), acc.data_type(), acc.normalized())
}

fn describe(acc: &gltf::Accessor) -> String {
    format!("{:?} of {:?}{}", acc.dimensions(), acc.data_type(), if acc.normalized() { " (normalized)" } else { "" })
}

/// An inverse bind matrix (or any transform) that is affine, last row (0, 0, 0, 1), and
/// invertible.
pub(super) fn is_affine_invertible(m: &glam::Mat4) -> bool {
    let row = m.row(3);
    (row - glam::Vec4::W).abs().max_element() <= 1e-5 && is_invertible(&glam::Mat3::from_mat4(*m))
}

/// Invertible at any scale: the determinant against the product of the column lengths (the
/// volume of the box the columns span), so a dequantizing 1/16384 scale still counts.
pub(super) fn is_invertible(m: &glam::Mat3) -> bool {
    let volume = m.x_axis.length() * m.y_axis.length() * m.z_axis.length();
    volume > 0.0 && volume.is_finite() && m.determinant().abs() > 1e-6 * volume
}

/// What one pass over an accessor's stored values finds.
struct Scan {
    /// Per component, the smallest and largest value.
    lo: Vec<f64>,
    hi: Vec<f64>,
    /// The first NaN or infinite component (flat index) and its value.
    non_finite: Option<(usize, f64)>,
}

/// Per-component bounds of `d`'s values (in the stored domain), and its first non-finite one.
fn scan<T: Component>(d: &Dense, comps: usize) -> Scan {
    match comps {
        1 => scan_n::<T, 1>(d),
        2 => scan_n::<T, 2>(d),
        3 => scan_n::<T, 3>(d),
        4 => scan_n::<T, 4>(d),
        9 => scan_n::<T, 9>(d),
        16 => scan_n::<T, 16>(d),
        _ => scan_any::<T>(d, comps),
    }
}

/// [`scan`] for `N` components: bounds kept in the component type (exact: f64 holds every
/// value of every glTF component type), so the pass has no conversions and no early exit.
fn scan_n<T: Component, const N: usize>(d: &Dense) -> Scan {
    let mut bounds: Option<([T; N], [T; N])> = None;
    let mut finite = true;
    d.each::<T, N>(|e| {
        let (lo, hi) = bounds.get_or_insert((e, e));
        for c in 0..N {
            finite &= e[c].is_finite();
            lo[c] = lo[c].min_of(e[c]);
            hi[c] = hi[c].max_of(e[c]);
        }
    });
    let Some((lo, hi)) = bounds else {
        return Scan { lo: vec![f64::INFINITY; N], hi: vec![f64::NEG_INFINITY; N], non_finite: None };
    };
    let mut non_finite = None;
    if !finite {
        let mut k = 0;
        d.each::<T, N>(|e| {
            for x in e {
                if non_finite.is_none() && !x.is_finite() {
                    non_finite = Some((k, x.to_f64()));
                }
                k += 1;
            }
        });
    }
    Scan { lo: lo.iter().map(|x| x.to_f64()).collect(), hi: hi.iter().map(|x| x.to_f64()).collect(), non_finite }
}

fn scan_any<T: Component>(d: &Dense, comps: usize) -> Scan {
    let mut lo = vec![f64::INFINITY; comps];
    let mut hi = vec![f64::NEG_INFINITY; comps];
    let mut non_finite = None;
    d.for_each::<T>(comps, |e, c, v| {
        let x = v.to_f64();
        if !x.is_finite() && non_finite.is_none() {
            non_finite = Some((e * comps + c, x));
        }
        lo[c] = lo[c].min(x);
        hi[c] = hi[c].max(x);
    });
    Scan { lo, hi, non_finite }
}

/// One JOINTS_n/WEIGHTS_n set as the influence checks read it: joints, weights as stored, and
/// the divisor that normalizes them (1 for floats).
type InfluenceSet<'a> = (Cow<'a, [[u32; 4]]>, Cow<'a, [[f32; 4]]>, f64);

/// The first vertex whose weights do not sum to 1 (with the sum), the first that names a joint
/// twice (with the joint).
type InfluenceFaults = (Option<(usize, f64)>, Option<(usize, u32)>);

/// In `range` of vertices: the first whose weights (over every set, normalized values
/// stored / divisor) do not sum to 1 within 2e-3, with the sum; the first that names a joint
/// twice among its non-zero influences, with that joint.
fn influence_faults(sets: &[InfluenceSet], range: std::ops::Range<usize>) -> InfluenceFaults {
    let (mut sum_off, mut twice) = (None, None);
    for v in range {
        // From -0.0, as `Iterator::sum` of f64 starts (the generic check's sum).
        let mut sum = -0.0f64;
        let mut live = [0u32; 8];
        let mut len = 0;
        let mut dup = None;
        for (j, w, div) in sets {
            let (jv, wv) = (&j[v], &w[v]);
            for c in 0..4 {
                let x = wv[c] as f64;
                sum += if *div == 1.0 { x } else { x / div };
                if wv[c] != 0.0 {
                    if dup.is_none() && live[..len].contains(&jv[c]) {
                        dup = Some(jv[c]);
                    }
                    live[len] = jv[c];
                    len += 1;
                }
            }
        }
        if sum_off.is_none() && (sum - 1.0).abs() > 2e-3 {
            sum_off = Some((v, sum));
        }
        if twice.is_none() {
            twice = dup.map(|j| (v, j));
        }
        if sum_off.is_some() && twice.is_some() {
            break;
        }
    }
    (sum_off, twice)
}

/// Which decoding of an accessor the build will want.
#[derive(Clone, Copy)]
enum Keep {
    Nothing,
    /// `[f32; N]` elements.
    Floats,
    /// `[u32; N]` elements.
    Uints,
}

/// [`scan`], and the accessor decoded for the build when `keep` asks (for 1 to 4
/// components), with the milliseconds spent [decoding, checking].
fn scan_keep(d: &Dense, ty: DataType, comps: usize, keep: Keep) -> (Scan, Option<super::Decoded>, [f64; 2]) {
    fn go<T: Component, U: Component + 'static, const N: usize>(
        d: &Dense,
        conv: impl Fn(T) -> U,
    ) -> (Scan, Option<super::Decoded>, [f64; 2]) {
        let t = std::time::Instant::now();
        let v: Vec<[U; N]> = d.gather::<T, U, N>(conv);
        let decode = super::ms_since(t);
        let t = std::time::Instant::now();
        let scan = scan_slice(&v);
        (scan, Some(Box::new(v)), [decode, super::ms_since(t)])
    }
    let only_scan = |f: fn(&Dense, usize) -> Scan| {
        let t = std::time::Instant::now();
        let scan = f(d, comps);
        (scan, None, [0.0, super::ms_since(t)])
    };
    macro_rules! by_comps {
        ($t:ty, $u:ty, $conv:expr) => {
            match comps {
                1 => go::<$t, $u, 1>(d, $conv),
                2 => go::<$t, $u, 2>(d, $conv),
                3 => go::<$t, $u, 3>(d, $conv),
                4 => go::<$t, $u, 4>(d, $conv),
                _ => only_scan(scan::<$t>),
            }
        };
    }
    match (keep, ty) {
        (Keep::Floats, DataType::F32) => by_comps!(f32, f32, |x| x),
        (Keep::Uints, DataType::U8) => by_comps!(u8, u32, u32::from),
        (Keep::Uints, DataType::U16) => by_comps!(u16, u32, u32::from),
        (Keep::Uints, DataType::U32) => by_comps!(u32, u32, |x| x),
        (_, DataType::I8) => only_scan(scan::<i8>),
        (_, DataType::U8) => only_scan(scan::<u8>),
        (_, DataType::I16) => only_scan(scan::<i16>),
        (_, DataType::U16) => only_scan(scan::<u16>),
        (_, DataType::U32) => only_scan(scan::<u32>),
        (_, DataType::F32) => only_scan(scan::<f32>),
    }
}

/// [`scan`] over decoded elements (u32 holds every unsigned value exactly, so the bounds are
/// those of the stored values).
fn scan_slice<U: Component, const N: usize>(v: &[[U; N]]) -> Scan {
    let Some(first) = v.first() else {
        return Scan { lo: vec![f64::INFINITY; N], hi: vec![f64::NEG_INFINITY; N], non_finite: None };
    };
    let (mut lo, mut hi, mut finite) = (*first, *first, true);
    for e in v {
        for c in 0..N {
            finite &= e[c].is_finite();
            lo[c] = lo[c].min_of(e[c]);
            hi[c] = hi[c].max_of(e[c]);
        }
    }
    let non_finite = if finite {
        None
    } else {
        let flat = v.as_flattened();
        flat.iter().position(|x| !x.is_finite()).map(|k| (k, flat[k].to_f64()))
    };
    Scan { lo: lo.iter().map(|x| x.to_f64()).collect(), hi: hi.iter().map(|x| x.to_f64()).collect(), non_finite }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::scene::gltf_import::tests::noise;

    fn same(a: &Scan, b: &Scan) -> bool {
        let eq = |x: f64, y: f64| x == y || (x.is_nan() && y.is_nan());
        a.lo.len() == b.lo.len()
            && a.lo.iter().zip(&b.lo).all(|(x, y)| eq(*x, *y))
            && a.hi.iter().zip(&b.hi).all(|(x, y)| eq(*x, *y))
            && match (a.non_finite, b.non_finite) {
                (None, None) => true,
                (Some((k, x)), Some((l, y))) => k == l && eq(x, y),
                _ => false,
            }
    }

    /// The typed scans (by component count, and over kept decodings) find what the plain
    /// per-component f64 scan finds, for every component type, finite floats or not.
    #[test]
    fn typed_scans_match_the_plain_scan() {
        let mut bytes = noise(8192);
        for comps in [1, 2, 3, 4, 9, 16] {
            for ty in [DataType::I8, DataType::U8, DataType::I16, DataType::U16, DataType::U32, DataType::F32] {
                let elem = ty.size() * comps;
                let count = 4096 / elem.max(1) / 2;
                let d = Dense { bytes: &bytes, stride: elem, elem, count };
                let plain = match ty {
                    DataType::I8 => scan_any::<i8>(&d, comps),
                    DataType::U8 => scan_any::<u8>(&d, comps),
                    DataType::I16 => scan_any::<i16>(&d, comps),
                    DataType::U16 => scan_any::<u16>(&d, comps),
                    DataType::U32 => scan_any::<u32>(&d, comps),
                    DataType::F32 => scan_any::<f32>(&d, comps),
                };
                let typed = match ty {
                    DataType::I8 => scan::<i8>(&d, comps),
                    DataType::U8 => scan::<u8>(&d, comps),
                    DataType::I16 => scan::<i16>(&d, comps),
                    DataType::U16 => scan::<u16>(&d, comps),
                    DataType::U32 => scan::<u32>(&d, comps),
                    DataType::F32 => scan::<f32>(&d, comps),
                };
                assert!(same(&plain, &typed), "{ty:?} x{comps}");
                for keep in [Keep::Floats, Keep::Uints, Keep::Nothing] {
                    let (kept, _, _) = scan_keep(&d, ty, comps, keep);
                    assert!(same(&plain, &kept), "{ty:?} x{comps} kept");
                }
            }
        }
        // Finite floats: the bounds themselves are compared.
        for (i, b) in bytes.iter_mut().enumerate() {
            if i % 4 == 3 {
                *b &= 0x3f;
            }
        }
        let d = Dense { bytes: &bytes, stride: 12, elem: 12, count: 600 };
        let (kept, v, _) = scan_keep(&d, DataType::F32, 3, Keep::Floats);
        assert!(kept.non_finite.is_none());
        assert!(same(&scan_any::<f32>(&d, 3), &kept));
        assert_eq!(v.unwrap().downcast::<Vec<[f32; 3]>>().unwrap().len(), 600);
    }
}
