//! The Khronos glTF-Validator (npm `gltf-validator` 2.0.0-dev.3.10, the reference
//! implementation) as the oracle, on generated files nobody chose: every file the validator
//! finds an error in gets a warning or a refusal from sinew naming the error's object (its
//! JSON pointer or a parent of it), and every file it finds no error in loads.
//!
//! The files are seeded mutations (tests/common/gltf_mutate.rs) of the project's assets, the
//! shared samples and a tiny file with one of everything sinew reads. One node process
//! validates them all (tests/oracle/validate.mjs, `validateBytes` with the files beside each
//! model served from memory), while this process generates and imports.
//!
//! `SINEW_ORACLE_SEED=N` picks the run's seed (printed; default fixed, so CI is repeatable),
//! `SINEW_ORACLE_CASES=N` how many files (default 10 000), `SINEW_ORACLE_CASE=K` replays case
//! K alone and prints it in full (the file is written to the temporary folder).

mod common;
#[path = "common/gltf_gen.rs"]
mod gltf_gen;
#[path = "common/gltf_mutate.rs"]
mod gltf_mutate;

use std::collections::BTreeMap;
use std::io::{BufRead, BufReader, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

use gltf_gen::{Case, Doc, Rng, base64_encode};

const VALIDATOR: &str = "gltf-validator@2.0.0-dev.3.10";
const DEFAULT_SEED: u64 = 0x05EE_D0F0_AC1E;

/// Error codes sinew may leave unreported, each with the reason: they concern what sinew
/// does not read, so the file shows as the validator's readers would show it.
const SILENT_OK: &[(&str, &str)] = &[];

/// Codes the validator reports below error (warning, information) for which sinew refuses the
/// file on purpose, each with the reason.
const REFUSE_OK: &[(&str, &str)] = &[];

/// A validator message: code, severity (0 error … 3 hint), JSON pointer.
#[derive(Clone, Debug)]
struct Message {
    code: String,
    severity: u64,
    pointer: String,
}

/// The npm package installed once in a cache folder; None (with a note) off CI when it cannot be.
fn install() -> Option<PathBuf> {
    let dir = std::env::temp_dir().join("sinew-oracle").join(VALIDATOR.replace('@', "-"));
    let modules = dir.join("node_modules");
    if modules.join("gltf-validator/package.json").is_file() {
        return Some(modules);
    }
    std::fs::create_dir_all(&dir).unwrap();
    let out = Command::new("npm")
        .args(["install", "--no-audit", "--no-fund", "--loglevel=error", "--prefix"])
        .arg(&dir)
        .arg(VALIDATOR)
        .output();
    match out {
        Ok(o) if o.status.success() && modules.join("gltf-validator/package.json").is_file() => Some(modules),
        other => {
            let why = match other {
                Ok(o) => String::from_utf8_lossy(&o.stderr).into_owned(),
                Err(e) => e.to_string(),
            };
            assert!(!common::on_ci(), "CI is set but npm could not install {VALIDATOR}: {why}");
            eprintln!("note: npm could not install {VALIDATOR} ({why}); test skipped");
            None
        }
    }
}

/// The long-running validator: one JSON line per file in, one report line out, in order.
struct Oracle {
    child: std::process::Child,
    out: BufReader<std::process::ChildStdout>,
}

impl Oracle {
    fn start(modules: &Path) -> Oracle {
        let script = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/oracle/validate.mjs");
        let mut child = Command::new("node")
            .arg(script)
            .env("SINEW_ORACLE_MODULES", modules)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .spawn()
            .expect("node runs");
        let out = BufReader::new(child.stdout.take().unwrap());
        Oracle { child, out }
    }

    fn request(id: usize, case: &Case) -> String {
        let res: serde_json::Map<String, serde_json::Value> =
            case.resources.iter().map(|(k, v)| (k.clone(), base64_encode(v).into())).collect();
        let line =
            serde_json::json!({ "id": id, "uri": case.name, "data": base64_encode(&case.bytes), "resources": res });
        format!("{line}\n")
    }

    /// The messages, or Err with the validator's own failure (it throws on a few inputs).
    fn answer(&mut self, id: usize) -> Result<Vec<Message>, String> {
        let mut line = String::new();
        self.out.read_line(&mut line).expect("the validator answers");
        let v: serde_json::Value =
            serde_json::from_str(&line).unwrap_or_else(|e| panic!("validator said {line:?}: {e}"));
        assert_eq!(v["id"].as_u64(), Some(id as u64), "answers come in order");
        if let Some(f) = v.get("failed") {
            return Err(f.to_string());
        }
        Ok(v["messages"]
            .as_array()
            .unwrap()
            .iter()
            .map(|m| Message {
                code: m["code"].as_str().unwrap().to_string(),
                severity: m["severity"].as_u64().unwrap(),
                pointer: m["pointer"].as_str().unwrap_or("").to_string(),
            })
            .collect())
    }
}

/// The files mutations start from, with how often each is drawn: small ones most.
fn bases() -> Vec<(String, u32, Doc)> {
    let mut out = vec![
        ("tiny".to_string(), 50, gltf_gen::tiny()),
        ("tentacle 4x6".to_string(), 10, Doc::parse(&sinew::assets::tentacle_with(4, 6))),
    ];
    for (name, weight) in [("twist.glb", 3), ("bend.glb", 3), (sinew::assets::TENTACLE_MODEL, 3)] {
        out.push((name.to_string(), weight, Doc::parse(&std::fs::read(common::asset(name)).unwrap())));
    }
    if let Some(samples) = common::samples() {
        for (name, weight) in [
            ("SimpleSkin.gltf", 15),
            ("RiggedSimple.glb", 8),
            ("Fox.glb", 4),
            ("CesiumMan.glb", 2),
            ("MorphStressTest.gltf", 2),
        ] {
            out.push((name.to_string(), weight, Doc::parse(&std::fs::read(samples.join("gltf").join(name)).unwrap())));
        }
    }
    out
}

/// Case `k` of the run `seed`: a base, one to three mutations, a container.
fn make_case(bases: &[(String, u32, Doc)], seed: u64, k: u64) -> Case {
    let mut rng = Rng::new(seed, k);
    let total: u32 = bases.iter().map(|b| b.1).sum();
    let mut r = rng.below(total as usize) as u32;
    let (base_name, _, base) = bases
        .iter()
        .find(|b| {
            if r < b.1 {
                true
            } else {
                r -= b.1;
                false
            }
        })
        .unwrap();
    let mut doc = base.clone();
    let mut resources = Vec::new();
    // One mutation mostly (one rule broken), sometimes none (the base must load), sometimes more.
    let n = match rng.below(20) {
        0 => 0,
        1..=15 => 1,
        16..=18 => 2,
        _ => 3,
    };
    let mut what: Vec<String> = (0..n).map(|_| gltf_mutate::mutate(&mut doc, &mut rng, &mut resources)).collect();
    let form = rng.below(3);
    what.push(["as GLB", "as glTF with data URIs", "as glTF with .bin files"][form].to_string());
    let (name, mut bytes, resources) = doc.write(form, &format!("case{k}"), resources);
    if form == 0 && rng.chance(25) {
        what.push(glb_container_fault(&mut bytes, &mut rng));
    }
    Case { name, bytes, resources, what: format!("{base_name}: {}", what.join("; ")) }
}

/// One fault in a GLB's header or chunk headers (the JSON and data themselves intact).
fn glb_container_fault(b: &mut Vec<u8>, rng: &mut Rng) -> String {
    let put = |b: &mut Vec<u8>, at: usize, v: u32| b[at..at + 4].copy_from_slice(&v.to_le_bytes());
    let get = |b: &[u8], at: usize| u32::from_le_bytes(b[at..at + 4].try_into().unwrap());
    let json_len = get(b, 12) as usize;
    let bin_at = 20 + json_len;
    match rng.below(8) {
        0 => {
            b[0] = b'g';
            "GLB magic glTf -> gltF".into()
        }
        1 => {
            put(b, 4, 1);
            "GLB version 1".into()
        }
        2 => {
            let total = get(b, 8);
            put(b, 8, total + 4);
            "GLB total length 4 too long".into()
        }
        3 => {
            put(b, 12, json_len as u32 + 3);
            "JSON chunk length 3 too long".into()
        }
        4 => {
            b.extend_from_slice(&[0; 8]);
            "8 bytes after the GLB's end (length not updated)".into()
        }
        5 if b.len() >= bin_at + 8 => {
            b[bin_at + 4..bin_at + 8].copy_from_slice(b"XYZ\0");
            "BIN chunk type unknown".into()
        }
        6 => {
            b[16..20].copy_from_slice(b"BIN\0");
            "first chunk typed BIN".into()
        }
        _ => {
            let cut = b.len() - 4;
            b.truncate(cut);
            "GLB cut 4 bytes short".into()
        }
    }
}

/// What sinew made of a case.
enum Outcome {
    Clean,
    Warned(Vec<String>),
    Refused(String),
}

fn import(case: &Case, dir: &Path) -> Outcome {
    // The files beside the model, in a folder of their own (an empty one when there are none).
    let _ = std::fs::remove_dir_all(dir);
    std::fs::create_dir_all(dir).unwrap();
    for (name, bytes) in &case.resources {
        std::fs::write(dir.join(name), bytes).unwrap();
    }
    match sinew::scene::import_slice(&case.bytes, &case.name, Some(dir)) {
        Ok(s) if s.warnings.is_empty() => Outcome::Clean,
        Ok(s) => Outcome::Warned(s.warnings),
        Err(e) => Outcome::Refused(e.to_string()),
    }
}

/// None when sinew's outcome agrees with the validator's messages, else the problem.
fn judge(messages: &[Message], outcome: &Outcome) -> Option<String> {
    let errors: Vec<&Message> =
        messages.iter().filter(|m| m.severity == 0 && !SILENT_OK.iter().any(|(c, _)| *c == m.code)).collect();
    let refusal_ok = messages.iter().any(|m| REFUSE_OK.iter().any(|(c, _)| *c == m.code));
    let named = |msgs: &[String]| errors.iter().any(|e| msgs.iter().any(|m| common::names_object(m, &e.pointer)));
    let list = || errors.iter().map(|e| format!("{} {}", e.code, e.pointer)).collect::<Vec<_>>().join(", ");
    match outcome {
        Outcome::Refused(m) if m.contains("internal error") => Some(format!("sinew panicked: {m}")),
        Outcome::Refused(m) if errors.is_empty() && !refusal_ok => Some(format!("error-free file refused: {m}")),
        Outcome::Clean if !errors.is_empty() => Some(format!("loaded without a warning; validator: {}", list())),
        Outcome::Warned(w) if !errors.is_empty() && !named(w) => {
            Some(format!("no warning names the validator's errors ({}): {w:?}", list()))
        }
        Outcome::Refused(m) if !errors.is_empty() && !named(std::slice::from_ref(m)) => {
            Some(format!("the refusal does not name the validator's errors ({}): {m}", list()))
        }
        _ => None,
    }
}

fn env_u64(name: &str) -> Option<u64> {
    let v = std::env::var(name).ok()?;
    let v = v.trim();
    Some(v.strip_prefix("0x").map_or_else(|| v.parse().unwrap(), |h| u64::from_str_radix(h, 16).unwrap()))
}

#[test]
fn sinew_agrees_with_the_validator_on_generated_files() {
    let Some(modules) = install() else { return };
    let seed = env_u64("SINEW_ORACLE_SEED").unwrap_or(DEFAULT_SEED);
    let only = env_u64("SINEW_ORACLE_CASE");
    let cases = env_u64("SINEW_ORACLE_CASES").unwrap_or(10_000);
    let bases = bases();
    eprintln!("oracle: seed {seed:#x}, {cases} cases, {} bases, {VALIDATOR}", bases.len());
    let started = Instant::now();
    let mut oracle = Oracle::start(&modules);
    let ids: Vec<u64> = match only {
        Some(k) => vec![k],
        None => (0..cases).collect(),
    };
    // Generation and the requests run on a thread of their own; this one imports and judges.
    let (tx, rx) = std::sync::mpsc::sync_channel::<(u64, Case)>(64);
    let mut stdin = oracle.child.stdin.take().unwrap();
    let gen_bases = bases;
    let feeder = std::thread::spawn(move || {
        for (id, &k) in ids.iter().enumerate() {
            let case = make_case(&gen_bases, seed, k);
            stdin.write_all(Oracle::request(id, &case).as_bytes()).unwrap();
            if tx.send((k, case)).is_err() {
                break;
            }
        }
    });
    let dir = common::temp_dir("oracle");
    let mut validator_failed = Vec::new();
    // Validator error codes over the run, and how many messages of each.
    let mut seen = BTreeMap::<String, usize>::new();
    let (mut mismatches, mut tally, mut by_code) = (Vec::new(), [0usize; 4], BTreeMap::<String, usize>::new());
    let mut slowest = (0.0f64, 0u64);
    for (id, (k, case)) in rx.iter().enumerate() {
        let asked = Instant::now();
        if only.is_some() {
            eprintln!("case {k}: {}", case.what);
        }
        let outcome = import(&case, &dir.join("model"));
        let answer = oracle.answer(id);
        let waited = asked.elapsed().as_secs_f64();
        if waited > slowest.0 {
            slowest = (waited, k);
        }
        if (id + 1) % 1000 == 0 {
            eprintln!("oracle: {} files, {:.1} s", id + 1, started.elapsed().as_secs_f64());
        }
        let messages = match answer {
            Ok(m) => m,
            Err(why) => {
                // No verdict to compare with; sinew must still not panic.
                if let Outcome::Refused(m) = &outcome {
                    assert!(!m.contains("internal error"), "case {k}: sinew panicked: {m}");
                }
                validator_failed.push(format!("case {k} ({}): {why}", case.what));
                continue;
            }
        };
        let has_errors = messages.iter().any(|m| m.severity == 0);
        for m in messages.iter().filter(|m| m.severity == 0) {
            *seen.entry(m.code.clone()).or_default() += 1;
        }
        tally[usize::from(has_errors) * 2 + usize::from(!matches!(outcome, Outcome::Refused(_)))] += 1;
        if only.is_some() {
            let file = dir.join(&case.name);
            std::fs::write(&file, &case.bytes).unwrap();
            eprintln!("case {k} ({}): {}\nvalidator: {messages:#?}", file.display(), case.what);
            match &outcome {
                Outcome::Clean => eprintln!("sinew: loaded clean"),
                Outcome::Warned(w) => eprintln!("sinew: loaded with warnings {w:#?}"),
                Outcome::Refused(m) => eprintln!("sinew: refused: {m}"),
            }
        }
        if let Some(problem) = judge(&messages, &outcome) {
            for m in messages.iter().filter(|m| m.severity == 0) {
                *by_code.entry(m.code.clone()).or_default() += 1;
            }
            mismatches.push(format!("case {k} ({}): {problem}", case.what));
        }
    }
    feeder.join().unwrap();
    let _ = oracle.child.kill();
    let secs = started.elapsed().as_secs_f64();
    let n = tally.iter().sum::<usize>();
    assert!(validator_failed.len() * 100 <= n.max(1), "the validator failed on more than 1% of the files");
    eprintln!(
        "oracle: {n} files in {secs:.1} s; validator errors: {} ({} refused, {} loaded with a warning); no errors: {} ({} loaded)",
        tally[2] + tally[3],
        tally[2],
        tally[3],
        tally[0] + tally[1],
        tally[1]
    );
    eprintln!("the validator itself failed on {} files (not judged):", validator_failed.len());
    for f in validator_failed.iter().take(5) {
        eprintln!("  {f}");
    }
    eprintln!("allowed to be silent: {SILENT_OK:?}\nallowed to refuse: {REFUSE_OK:?}");
    eprintln!("longest wait for one verdict: {:.2} s (case {})", slowest.0, slowest.1);
    eprintln!("validator error codes met ({}): {seen:?}", seen.len());
    eprintln!("mismatches by validator error code: {by_code:?}");
    let shown: Vec<&String> = mismatches.iter().take(40).collect();
    assert!(
        mismatches.is_empty(),
        "{} of {n} files do not match the validator (seed {seed:#x}; replay one with SINEW_ORACLE_SEED={seed:#x} SINEW_ORACLE_CASE=K):\n{}",
        mismatches.len(),
        shown.iter().map(|s| s.as_str()).collect::<Vec<_>>().join("\n")
    );
    assert!(only.is_some() || (n + validator_failed.len()) as u64 == cases, "only {n} of {cases} files were judged");
}

/// The judge itself: it must be able to fail.
#[test]
fn the_judge_sees_silence_unnamed_warnings_and_refused_good_files() {
    let err = |code: &str, pointer: &str| Message { code: code.into(), severity: 0, pointer: pointer.into() };
    let errors = [err("NODE_MATRIX_NON_TRS", "/nodes/2/matrix")];
    assert!(judge(&errors, &Outcome::Clean).is_some());
    assert!(judge(&errors, &Outcome::Warned(vec!["node 3: x".into()])).is_some());
    assert!(judge(&errors, &Outcome::Warned(vec!["node 2: matrix is not TRS".into()])).is_none());
    assert!(judge(&errors, &Outcome::Refused("/nodes/2/matrix: bad".into())).is_none());
    assert!(judge(&[], &Outcome::Refused("no".into())).is_some());
    assert!(judge(&[], &Outcome::Warned(vec!["anything".into()])).is_none());
    // The generator is deterministic per (seed, case).
    let b = vec![("tiny".to_string(), 1, gltf_gen::tiny())];
    assert_eq!(make_case(&b, 7, 3).bytes, make_case(&b, 7, 3).bytes);
    assert_ne!(make_case(&b, 7, 3).what, make_case(&b, 7, 4).what);
}

/// A texture that is missing, cut short or not what its MIME type says: the model still
/// loads, drawn with its base colour factor, and one warning names the image.
#[test]
fn a_missing_or_broken_image_is_a_warning_and_the_model_still_shows() {
    let png = gltf_gen::png_4x4();
    let dir = common::temp_dir("oracle-images");
    type Files = Vec<(&'static str, Vec<u8>)>;
    let cases: Vec<(&str, serde_json::Value, Files)> = vec![
        ("missing file", serde_json::json!({ "uri": "missing.png" }), vec![]),
        ("cut PNG", serde_json::json!({ "uri": "cut.png" }), vec![("cut.png", png[..png.len() / 2].to_vec())]),
        (
            "PNG signature then garbage",
            serde_json::json!({ "uri": "g.png" }),
            vec![("g.png", b"\x89PNG\r\n\x1a\nxx".to_vec())],
        ),
    ];
    for (what, image, files) in cases {
        let mut doc = gltf_gen::tiny();
        doc.json["images"][0] = image;
        let (name, bytes, _) = doc.write(0, "image", Vec::new());
        let model = dir.join(what.replace(' ', "-"));
        let _ = std::fs::remove_dir_all(&model);
        std::fs::create_dir_all(&model).unwrap();
        for (f, b) in &files {
            std::fs::write(model.join(f), b).unwrap();
        }
        let scene = sinew::scene::import_slice(&bytes, &name, Some(&model)).unwrap_or_else(|e| panic!("{what}: {e}"));
        let named: Vec<&String> = scene.warnings.iter().filter(|w| common::names_object(w, "/images/0")).collect();
        assert_eq!(named.len(), 1, "{what}: one warning names image 0: {:?}", scene.warnings);
        assert!(scene.textures.is_empty(), "{what}: no texture is made of it");
        let m = &scene.materials[0];
        assert_eq!((m.base_color, m.base_color_texture), ([1.0, 0.8, 0.6, 1.0], None), "{what}: the factor stays");
        assert_eq!(scene.meshes[0].primitives.len(), 1, "{what}: the mesh is still drawn");
    }
    // The intact tiny file has its texture and no warning.
    let (name, bytes, _) = gltf_gen::tiny().write(0, "image", Vec::new());
    let scene = sinew::scene::import_slice(&bytes, &name, Some(&dir)).unwrap();
    assert!(scene.warnings.is_empty() && scene.textures.len() == 1, "{:?}", scene.warnings);
}
