//! Image-based light: the prefiltered maps against f64 integrals written here (not sinew's
//! own code), read back the way a shader reads them (`ibl::probe`), plus the `.hdr` reader's
//! refusals.
//!
//! The test environment is analytic and smooth: a coloured vertical gradient plus one bright
//! soft lobe 5·exp(20(d·c − 1)) around c, each channel different so a swapped channel or
//! mirrored face shows. It is generated at 1024×512 (cube face 256), the default size.

mod common;

use std::f64::consts::PI;

use sinew::env::{Environment, hdr};
use sinew::render::Gpu;
use sinew::render::ibl::{self, EnvView, EnvironmentMaps, ProbeMode};

type V3 = [f64; 3];

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn norm(a: V3) -> V3 {
    let l = dot(a, a).sqrt();
    [a[0] / l, a[1] / l, a[2] / l]
}
fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}
fn cross(a: V3, b: V3) -> V3 {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

const LOBE: V3 = [0.8, 0.45, 0.4];

fn lobe_dir() -> V3 {
    norm(LOBE)
}

/// The analytic test environment.
fn radiance(d: V3) -> V3 {
    let lobe = 5.0 * (20.0 * (dot(d, lobe_dir()) - 1.0)).exp();
    let y = d[1];
    [0.3 + 0.2 * y + lobe, 0.25 + 0.1 * y + 0.6 * lobe, 0.2 - 0.1 * y + 0.3 * lobe]
}

fn test_env() -> Environment {
    Environment::from_fn("analytic", 1024, 512, radiance)
}

/// ∫ f(l) dω over the hemisphere around `n`, by a polar grid in a frame around `n` whose
/// rings crowd towards `n` (θ = π/2 · s²) so a narrow lobe there is resolved.
fn hemisphere(n: V3, rings: usize, sectors: usize, f: impl Fn(V3, f64) -> V3) -> V3 {
    let up = if n[2].abs() < 0.9 { [0.0, 0.0, 1.0] } else { [1.0, 0.0, 0.0] };
    let tx = norm(cross(up, n));
    let ty = cross(n, tx);
    let mut sum = [0.0; 3];
    for i in 0..rings {
        let s = (i as f64 + 0.5) / rings as f64;
        let theta = PI / 2.0 * s * s;
        let d_theta = PI * s / rings as f64;
        let (st, ct) = theta.sin_cos();
        for j in 0..sectors {
            let phi = 2.0 * PI * (j as f64 + 0.5) / sectors as f64;
            let l = add(add(scale(tx, st * phi.cos()), scale(ty, st * phi.sin())), scale(n, ct));
            let w = st * d_theta * 2.0 * PI / sectors as f64;
            sum = add(sum, scale(f(l, ct), w));
        }
    }
    sum
}

fn d_ggx(n_h: f64, alpha: f64) -> f64 {
    let a2 = alpha * alpha;
    let f = n_h * n_h * (a2 - 1.0) + 1.0;
    a2 / (PI * f * f)
}

/// The prefiltered radiance for N = V = R = `r`: ∫ L(l) D(h) (n·l) dl / ∫ D(h) (n·l) dl.
fn prefiltered(r: V3, roughness: f64) -> V3 {
    let alpha = roughness * roughness;
    let weight = |l: V3, n_l: f64| d_ggx(dot(norm(add(l, r)), r), alpha) * n_l;
    let num = hemisphere(r, 3000, 360, |l, n_l| scale(radiance(l), weight(l, n_l)));
    let den = hemisphere(r, 3000, 360, |l, n_l| [weight(l, n_l); 3]);
    [num[0] / den[0], num[1] / den[0], num[2] / den[0]]
}

/// Lambert irradiance / π: (1/π) ∫ L(l) (n·l) dl.
fn irradiance(n: V3, env: impl Fn(V3) -> V3) -> V3 {
    scale(hemisphere(n, 400, 400, |l, n_l| scale(env(l), n_l)), 1.0 / PI)
}

fn gpu_and_maps() -> Option<(Gpu, EnvironmentMaps)> {
    let gpu = common::gpu()?;
    let maps = EnvironmentMaps::build(&gpu, &test_env()).expect("prefilter");
    Some((gpu, maps))
}

fn directions() -> Vec<V3> {
    vec![
        lobe_dir(),
        norm([0.6, 0.7, 0.2]),
        norm([-0.3, 0.2, 0.9]),
        norm([0.1, -0.9, -0.3]),
        norm([-0.7, 0.1, -0.7]),
        norm([0.9, 0.3, 0.5]),
    ]
}

fn query(d: V3, w: f64) -> [f32; 4] {
    [d[0] as f32, d[1] as f32, d[2] as f32, w as f32]
}

fn rel_err(got: [f32; 4], want: V3) -> f64 {
    (0..3).map(|k| (got[k] as f64 - want[k]).abs() / want[k].abs().max(0.05)).fold(0.0, f64::max)
}

#[test]
fn specular_mips_match_an_f64_ggx_integral_of_the_source() {
    let Some((gpu, maps)) = gpu_and_maps() else { return };
    assert_eq!(maps.mip_count, 6);
    assert_eq!(maps.face_size, 256);
    let mut worst: f64 = 0.0;
    for mip in 0..6u32 {
        let roughness = mip as f64 / 5.0;
        let dirs = directions();
        let queries: Vec<_> = dirs.iter().map(|&d| query(d, mip as f64)).collect();
        let got = ibl::probe(&gpu, &maps, EnvView::default(), ProbeMode::Specular, &queries).unwrap();
        for (d, g) in dirs.iter().zip(&got) {
            let want = if mip == 0 { radiance(*d) } else { prefiltered(*d, roughness) };
            let e = rel_err(*g, want);
            eprintln!("mip {mip} dir {d:.3?}: gpu {:.4?} f64 {want:.4?} rel err {e:.4}", &g[..3]);
            // Stated tolerance: 2% at mip 0 (f16, bilinear), 4% when prefiltered (sampling
            // noise, the Křivánek source-level blur and bilinear between texel centres).
            let tol = if mip == 0 { 0.02 } else { 0.04 };
            assert!(e < tol, "mip {mip} (roughness {roughness}) at {d:?}: gpu {g:?} vs f64 {want:?} ({e:.4} > {tol})");
            worst = worst.max(e);
        }
    }
    eprintln!("worst relative error {worst:.4}");
}

/// The nine real SH functions in the contract's order, in f64.
fn sh_basis(d: V3) -> [f64; 9] {
    let (x, y, z) = (d[0], d[1], d[2]);
    [
        0.5 * (1.0 / PI).sqrt(),
        (3.0 / (4.0 * PI)).sqrt() * y,
        (3.0 / (4.0 * PI)).sqrt() * z,
        (3.0 / (4.0 * PI)).sqrt() * x,
        0.5 * (15.0 / PI).sqrt() * x * y,
        0.5 * (15.0 / PI).sqrt() * y * z,
        0.25 * (5.0 / PI).sqrt() * (3.0 * z * z - 1.0),
        0.5 * (15.0 / PI).sqrt() * x * z,
        0.25 * (15.0 / PI).sqrt() * (x * x - y * y),
    ]
}

#[test]
fn sh_irradiance_matches_the_f64_cosine_integral() {
    let Some((gpu, maps)) = gpu_and_maps() else { return };
    // The SH9 (band-limited) irradiance of this environment, projected in f64 over the sphere:
    // separates the GPU's error from SH9's own truncation.
    let mut coeffs = [[0.0f64; 3]; 9];
    for n in [[0.0, 0.0, 1.0], [0.0, 0.0, -1.0]] {
        let part = |k: usize| hemisphere(n, 600, 600, |l, _| scale(radiance(l), sh_basis(l)[k]));
        for (k, c) in coeffs.iter_mut().enumerate() {
            *c = add(*c, part(k));
        }
    }
    let band = [1.0, 2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 0.25, 0.25, 0.25, 0.25, 0.25];
    for (k, c) in maps.sh.iter().enumerate() {
        let want = scale(coeffs[k], band[k]);
        for ch in 0..3 {
            assert!(
                (c[ch] as f64 - want[ch]).abs() < 0.01 * 1.0f64.max(want[ch].abs()),
                "sh[{k}] {c:?} vs f64 {want:?}"
            );
        }
    }
    let dirs = directions();
    let queries: Vec<_> = dirs.iter().map(|&d| query(d, 0.0)).collect();
    let got = ibl::probe(&gpu, &maps, EnvView::default(), ProbeMode::Irradiance, &queries).unwrap();
    let want: Vec<V3> = dirs.iter().map(|&d| irradiance(d, radiance)).collect();
    let brightest = want.iter().flat_map(|w| w.iter().copied()).fold(0.0, f64::max);
    for ((d, g), want) in dirs.iter().zip(&got).zip(&want) {
        let e = (0..3).map(|k| (g[k] as f64 - want[k]).abs()).fold(0.0, f64::max) / brightest;
        eprintln!(
            "normal {d:.3?}: SH9 on the GPU {:.4?}, f64 cosine integral {want:.4?}, error {e:.4} of the brightest",
            &g[..3]
        );
        // Stated tolerance: 4% of the brightest irradiance. SH9 drops the clamped cosine's
        // bands ≥ 4 (band 3 is zero), which for a lobe this narrow is a few per cent; the GPU's
        // own error is the 1% of the coefficient check above.
        assert!(e < 0.04, "irradiance at {d:?}: {g:?} vs {want:?}");
    }
}

#[test]
fn a_uniform_environment_gives_exactly_its_radiance_as_diffuse() {
    let Some(gpu) = common::gpu() else { return };
    let l = [0.7f32, 0.35, 1.5];
    let maps = EnvironmentMaps::build(&gpu, &Environment::uniform(l, 256, 128)).unwrap();
    let dirs = directions();
    let queries: Vec<_> = dirs.iter().map(|&d| query(d, 0.0)).collect();
    for view in [EnvView::default(), EnvView { rotate_deg: 33.0, intensity: 2.0 }] {
        let got = ibl::probe(&gpu, &maps, view, ProbeMode::Irradiance, &queries).unwrap();
        for g in &got {
            for ch in 0..3 {
                let want = l[ch] * view.intensity;
                // f16 rounding of the source (2^-11 relative) only.
                assert!((g[ch] - want).abs() < 2e-3 * want, "uniform {l:?} × {}: {g:?}", view.intensity);
            }
        }
        let spec = ibl::probe(
            &gpu,
            &maps,
            view,
            ProbeMode::Specular,
            &queries.iter().map(|q| [q[0], q[1], q[2], 3.3]).collect::<Vec<_>>(),
        )
        .unwrap();
        for g in &spec {
            assert!(
                (g[0] - l[0] * view.intensity).abs() < 2e-3 * l[0] * view.intensity,
                "specular of a uniform map: {g:?}"
            );
        }
    }
}

/// Smith height-correlated GGX visibility (the pbr shader's), f64.
fn vis(n_v: f64, n_l: f64, alpha: f64) -> f64 {
    let a2 = alpha * alpha;
    0.5 / (n_l * (n_v * n_v * (1.0 - a2) + a2).sqrt() + n_v * (n_l * n_l * (1.0 - a2) + a2).sqrt())
}

/// The split-sum terms (r, g) = ∫ D·Vis·(1 − Fc, Fc)·(n·l) dl, integrated over half vectors
/// (dl = 4 (v·h) dh), f64.
fn split_sum(n_v: f64, roughness: f64) -> (f64, f64) {
    let alpha = roughness * roughness;
    let v = [(1.0 - n_v * n_v).sqrt(), 0.0, n_v];
    let s = hemisphere([0.0, 0.0, 1.0], 4000, 256, |h, n_h| {
        let v_h = dot(v, h);
        let l = add(scale(h, 2.0 * v_h), scale(v, -1.0));
        if l[2] <= 0.0 || v_h <= 0.0 {
            return [0.0; 3];
        }
        let f = d_ggx(n_h, alpha) * vis(n_v, l[2], alpha) * l[2] * 4.0 * v_h;
        let fc = (1.0 - v_h).powi(5);
        [(1.0 - fc) * f, fc * f, 0.0]
    });
    (s[0], s[1])
}

#[test]
fn the_brdf_table_matches_an_f64_split_sum_integral() {
    let Some((gpu, maps)) = gpu_and_maps() else { return };
    let size = ibl::LUT_SIZE as f64;
    let texels = [(12u32, 12u32), (64, 25), (100, 40), (30, 64), (127, 90), (20, 127), (90, 127), (64, 100)];
    let queries: Vec<_> = texels
        .iter()
        .map(|&(i, j)| [((i as f64 + 0.5) / size) as f32, ((j as f64 + 0.5) / size) as f32, 0.0, 0.0])
        .collect();
    let got = ibl::probe(&gpu, &maps, EnvView::default(), ProbeMode::Lut, &queries).unwrap();
    for (q, g) in queries.iter().zip(&got) {
        let (r, gg) = split_sum(q[0] as f64, q[1] as f64);
        eprintln!("N·V {:.3} roughness {:.3}: gpu ({:.4}, {:.4}) f64 ({r:.4}, {gg:.4})", q[0], q[1], g[0], g[1]);
        // Stated tolerance 0.01 absolute: Hammersley sampling at LUT_SAMPLES plus f16.
        assert!(
            (g[0] as f64 - r).abs() < 0.01 && (g[1] as f64 - gg).abs() < 0.01,
            "LUT at {q:?}: {g:?} vs ({r}, {gg})"
        );
    }
}

#[test]
fn white_furnace_f0_one_loses_energy_only_as_single_scattering_does() {
    let Some((gpu, maps)) = gpu_and_maps() else { return };
    let n = ibl::LUT_SIZE;
    let mut queries = Vec::new();
    for j in 0..n {
        for i in 0..n {
            queries.push([((i as f32) + 0.5) / n as f32, ((j as f32) + 0.5) / n as f32, 0.0, 0.0]);
        }
    }
    let got = ibl::probe(&gpu, &maps, EnvView::default(), ProbeMode::Lut, &queries).unwrap();
    let max_sum = got.iter().map(|g| g[0] + g[1]).fold(0.0f32, f32::max);
    assert!(max_sum <= 1.0 + 2e-3, "F0 = 1: r + g reaches {max_sum} > 1 (energy created)");
    // The single-scattering loss 1 − (r + g) at the roughest row, against f64: it is what
    // the furnace test of the pbr shader must allow for (multiple scattering is not modelled).
    for i in [8usize, 32, 64, 127] {
        let k = (n as usize - 1) * n as usize + i;
        let (q, g) = (queries[k], got[k]);
        let (r, gg) = split_sum(q[0] as f64, q[1] as f64);
        let loss = 1.0 - (r + gg);
        let gpu_loss = 1.0 - (g[0] + g[1]) as f64;
        eprintln!(
            "F0 = 1, N·V {:.3}, roughness {:.3}: single-scattering loss f64 {loss:.4}, gpu {gpu_loss:.4}",
            q[0], q[1]
        );
        assert!((gpu_loss - loss).abs() < 0.01, "loss at {q:?}: gpu {gpu_loss} vs f64 {loss}");
    }
    eprintln!("max r+g = {max_sum:.4}");
}

#[test]
fn rotating_by_90_degrees_equals_sampling_the_unrotated_maps_at_the_rotated_direction() {
    let Some((gpu, maps)) = gpu_and_maps() else { return };
    let dirs = directions();
    // world_to_env for +90° about +Y, written out: (x, y, z) → (-z, y, x)... as a rotation by −90°.
    let rotated = |d: V3| -> V3 { [-d[2], d[1], d[0]] };
    for (mode, lod) in [(ProbeMode::Specular, 0.0), (ProbeMode::Specular, 2.5), (ProbeMode::Irradiance, 0.0)] {
        let turned = EnvView { rotate_deg: 90.0, intensity: 1.0 };
        let a =
            ibl::probe(&gpu, &maps, turned, mode, &dirs.iter().map(|&d| query(d, lod)).collect::<Vec<_>>()).unwrap();
        let b = ibl::probe(
            &gpu,
            &maps,
            EnvView::default(),
            mode,
            &dirs.iter().map(|&d| query(rotated(d), lod)).collect::<Vec<_>>(),
        )
        .unwrap();
        for (x, y) in a.iter().zip(&b) {
            assert!(
                (0..3).all(|k| (x[k] - y[k]).abs() <= 1e-3 * y[k].abs().max(1.0)),
                "{mode:?} lod {lod}: {x:?} vs {y:?}"
            );
        }
    }
    // And the bright lobe turns with the environment: at +90° the lobe seen in world
    // direction R(+90°)·c is the unrotated peak.
    let c = lobe_dir();
    let world = [c[2], c[1], -c[0]];
    let peak = ibl::probe(
        &gpu,
        &maps,
        EnvView { rotate_deg: 90.0, intensity: 1.0 },
        ProbeMode::Specular,
        &[query(world, 0.0)],
    )
    .unwrap();
    assert!(rel_err(peak[0], radiance(c)) < 0.02, "lobe after rotation: {peak:?} vs {:?}", radiance(c));
}

fn write_tmp(name: &str, bytes: &[u8]) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("sinew-ibl-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let p = dir.join(name);
    std::fs::write(&p, bytes).unwrap();
    p
}

#[test]
fn bad_hdr_files_are_refused_with_the_file_named() {
    let good = hdr::encode(&Environment::from_fn("g", 64, 32, radiance)).unwrap();
    let cases: Vec<(&str, Vec<u8>, &str)> = vec![
        ("text.hdr", b"hello, not an image\n".to_vec(), "not a Radiance .hdr"),
        ("png.hdr", b"\x89PNG\r\n\x1a\n\0\0\0\rIHDR".to_vec(), "not a Radiance .hdr"),
        ("cut.hdr", good[..good.len() / 2].to_vec(), "truncated"),
        (
            "huge.hdr",
            b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 100000 +X 200000\n".to_vec(),
            "not a usable environment",
        ),
        ("claims.hdr", b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 4096 +X 8192\nxxxx".to_vec(), "truncated"),
        ("empty.hdr", Vec::new(), "not a Radiance .hdr"),
    ];
    for (name, bytes, why) in cases {
        let path = write_tmp(name, &bytes);
        let err = hdr::read(&path).expect_err(name);
        eprintln!("{name}: {err}");
        assert!(err.contains(&path.display().to_string()), "{name}: the message does not name the file: {err}");
        assert!(err.contains(why), "{name}: expected {why:?} in {err}");
    }
    let missing = std::env::temp_dir().join("sinew-no-such-env.hdr");
    assert!(hdr::read(&missing).unwrap_err().contains("sinew-no-such-env.hdr"));
    // Non-finite and negative radiance cannot come from RGBE, but are refused as data.
    let nan = Environment::from_fn("nan-map", 8, 4, |d| if d[1] > 0.9 { [f64::NAN, 0.0, 0.0] } else { [1.0; 3] });
    assert!(nan.validate().unwrap_err().contains("nan-map"));
    let neg = Environment::from_fn("neg-map", 8, 4, |_| [-1.0, 0.0, 0.0]);
    assert!(neg.validate().unwrap_err().contains("finite and non-negative"));
}

#[test]
fn hdr_files_round_trip_within_rgbe_precision() {
    let env = Environment::from_fn("rt", 64, 32, radiance);
    let path = write_tmp("rt.hdr", &hdr::encode(&env).unwrap());
    let back = hdr::read(&path).unwrap();
    assert_eq!((back.width, back.height), (64, 32));
    for (a, b) in env.pixels.iter().zip(&back.pixels) {
        for k in 0..3 {
            // RGBE: an 8-bit mantissa shared by the three channels (relative to the largest).
            let m = a.iter().copied().fold(0.0f32, f32::max);
            assert!((a[k] - b[k]).abs() <= m / 128.0, "{a:?} → {b:?}");
        }
    }
}

/// sRGB encoding of a linear value, as the Rgba8UnormSrgb target does it.
fn srgb(x: f64) -> f64 {
    let x = x.clamp(0.0, 1.0);
    if x <= 0.0031308 { 12.92 * x } else { 1.055 * x.powf(1.0 / 2.4) - 0.055 }
}

/// Khronos PBR Neutral for a grey value (min = max channel), f64.
fn neutral_grey(x: f64) -> f64 {
    let offset = if x < 0.08 { x - 6.25 * x * x } else { 0.04 };
    let c = x - offset;
    let start = 0.76;
    if c < start {
        return c;
    }
    let d = 1.0 - start;
    1.0 - d * d / (c + d - start)
}

fn render_with_env(gpu: &Gpu, env: sinew::env::EnvOptions) -> image::RgbaImage {
    let model = sinew::model::Model::load(&common::asset("bend.glb")).expect("bend.glb");
    let opts = sinew::headless::RenderOptions { width: 160, height: 120, show_grid: false, env, ..Default::default() };
    let mut r = sinew::render::Renderer::new(gpu, sinew::render::OFFSCREEN_FORMAT);
    r.set_scene(gpu, &model.scene, &model.bounds);
    sinew::headless::set_environment(gpu, &mut r, &opts.env).unwrap();
    sinew::headless::render_image(gpu, &mut r, &model, &model.instance(), &opts)
}

#[test]
fn the_background_pass_draws_the_tone_mapped_environment_and_turns_with_it() {
    let Some(gpu) = common::gpu() else { return };
    let arc = |e: Environment| Some(std::sync::Arc::new(e));
    // A uniform grey: every background pixel is sRGB(PBR Neutral(L · intensity)).
    for (l, intensity) in [(0.5f32, 1.0f32), (0.25, 4.0)] {
        let env = sinew::env::EnvOptions {
            environment: arc(Environment::uniform([l; 3], 64, 32)),
            intensity,
            background: true,
            ..Default::default()
        };
        let img = render_with_env(&gpu, env);
        let want = (srgb(neutral_grey((l * intensity) as f64)) * 255.0).round() as i32;
        for (x, y) in [(0, 0), (159, 0), (0, 119), (159, 119), (80, 2)] {
            let p = img.get_pixel(x, y).0;
            assert!(
                (0..3).all(|k| (p[k] as i32 - want).abs() <= 1),
                "L {l} × {intensity} at ({x}, {y}): {p:?}, want {want}"
            );
        }
    }
    // +X half red, −X half blue: turned 180° about +Y the two swap at every background pixel
    // away from the seam.
    let halves = || {
        arc(Environment::from_fn("halves", 256, 128, |d| if d[0] > 0.0 { [0.6, 0.0, 0.0] } else { [0.0, 0.0, 0.6] }))
    };
    let a =
        render_with_env(&gpu, sinew::env::EnvOptions { environment: halves(), background: true, ..Default::default() });
    let b = render_with_env(
        &gpu,
        sinew::env::EnvOptions { environment: halves(), background: true, rotate_deg: 180.0, ..Default::default() },
    );
    let mut checked = 0;
    for (x, y) in [(0, 0), (159, 0), (0, 119), (159, 119)] {
        let (p, q) = (a.get_pixel(x, y).0, b.get_pixel(x, y).0);
        if p[0].abs_diff(p[2]) > 100 {
            assert_eq!((p[0], p[2]), (q[2], q[0]), "({x}, {y}): {p:?} vs turned {q:?}");
            checked += 1;
        }
    }
    assert!(checked >= 2, "too few corners away from the seam");
    // `none` keeps the clear colour.
    let none = render_with_env(&gpu, sinew::env::EnvOptions { environment: halves(), ..Default::default() });
    let c = sinew::render::CLEAR_COLOR;
    let want = [srgb(c.r), srgb(c.g), srgb(c.b)].map(|v| (v * 255.0).round() as i32);
    let p = none.get_pixel(0, 0).0;
    assert!((0..3).all(|k| (p[k] as i32 - want[k]).abs() <= 1), "background none: {p:?} vs clear {want:?}");
}

#[test]
fn the_command_line_refuses_a_bad_env_file_by_name_and_writes_the_studio() {
    let bad = write_tmp("cli-bad.hdr", b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 8 +X 16\n\x02\x02");
    let out = std::env::temp_dir().join(format!("sinew-ibl-{}-x.png", std::process::id()));
    let model = common::asset("bend.glb");
    let run = std::process::Command::new(common::sinew_bin())
        .args([
            "render".as_ref(),
            model.as_os_str(),
            "--out".as_ref(),
            out.as_os_str(),
            "--env".as_ref(),
            bad.as_os_str(),
        ])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(1), "{err}");
    assert!(err.contains(&bad.display().to_string()) && err.contains("truncated"), "{err}");
    // `sinew env studio` writes the map `--env studio` uses, bit for bit after RGBE.
    let hdr_path = std::env::temp_dir().join(format!("sinew-ibl-{}-studio.hdr", std::process::id()));
    let run = std::process::Command::new(common::sinew_bin())
        .args([
            "env".as_ref(),
            "studio".as_ref(),
            "--out".as_ref(),
            hdr_path.as_os_str(),
            "--size".as_ref(),
            "256x128".as_ref(),
        ])
        .output()
        .unwrap();
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let read = hdr::read(&hdr_path).unwrap();
    let made = sinew::env::studio::studio(256, 128).unwrap();
    assert_eq!(read.pixels, made.pixels);
    // The studio is what it says: brighter softboxes over a grey sky over a darker floor.
    let up = sinew::env::studio::radiance([0.0, 1.0, 0.0])[0];
    let down = sinew::env::studio::radiance([0.0, -1.0, 0.0])[0];
    assert!(made.max_value() > 5.0 && up > down && down > 0.0, "max {} up {up} down {down}", made.max_value());
}
