//! `sinew env studio --out FILE.hdr`: writes the generated studio environment as a Radiance
//! `.hdr`, so other tools (three.js in the comparison) load exactly the map `--env studio` uses;
//! `sinew env preview FILE|studio --out PNG` draws the prefiltered maps as spheres.

use std::path::PathBuf;

use super::common::{self, Context, Exit, Outcome, fail};

/// Environments for image-based light.
#[derive(clap::Subcommand, Debug)]
pub enum EnvCommand {
    Studio(StudioArgs),
    Preview(PreviewArgs),
}

/// Render the prefiltered maps as spheres, read back as a shader reads them: a row of
/// mirror-like spheres at roughness 0, 0.2 … 1 (the specular cube's mips) and one diffuse
/// sphere (the SH9 irradiance), seen along −Z, PBR Neutral, as a PNG. For checking the maps
/// by eye.
#[derive(clap::Args, Debug)]
pub struct PreviewArgs {
    /// FILE.hdr or `studio`.
    env: String,
    /// The PNG to write.
    #[arg(long)]
    out: PathBuf,
    /// Pixels per sphere.
    #[arg(long, default_value_t = 128, value_parser = clap::value_parser!(u32).range(8..=1024))]
    sphere: u32,
    /// Turn the environment about +Y, degrees.
    #[arg(long, default_value_t = 0.0)]
    env_rotate: f32,
}

/// Write the generated studio environment (soft grey sky and floor, three softboxes) as a
/// Radiance .hdr: the same map `--env studio` lights with.
#[derive(clap::Args, Debug)]
pub struct StudioArgs {
    /// The .hdr file to write.
    #[arg(long)]
    out: PathBuf,
    /// Equirect size as WIDTHxHEIGHT (2:1 is usual).
    #[arg(long, default_value = "1024x512", value_parser = common::parse_size)]
    size: (u32, u32),
}

/// Runs `command`: a bad size exits 2, an unwritable file 3.
pub fn run(command: EnvCommand, _ctx: &Context) -> Outcome {
    match command {
        EnvCommand::Studio(a) => {
            let env = sinew::env::studio::studio(a.size.0, a.size.1).map_err(|e| fail(Exit::Usage, e))?;
            sinew::env::hdr::write(&env, &a.out).map_err(|e| fail(Exit::Failed, e))?;
            println!("wrote {} ({}×{}, studio)", a.out.display(), env.width, env.height);
            Ok(())
        }
        EnvCommand::Preview(a) => preview(&a),
    }
}

/// PBR Neutral (Khronos) on linear RGB, then the sRGB encoding, as bytes.
fn display(c: [f32; 4]) -> [u8; 4] {
    let mut c = [c[0], c[1], c[2]];
    let x = c[0].min(c[1]).min(c[2]);
    let offset = if x < 0.08 { x - 6.25 * x * x } else { 0.04 };
    c.iter_mut().for_each(|v| *v -= offset);
    let peak = c[0].max(c[1]).max(c[2]);
    if peak >= 0.76 {
        let d = 0.24;
        let new_peak = 1.0 - d * d / (peak + d - 0.76);
        let g = 1.0 - 1.0 / (0.15 * (peak - new_peak) + 1.0);
        c.iter_mut().for_each(|v| *v = *v * new_peak / peak * (1.0 - g) + new_peak * g);
    }
    let srgb = |v: f32| {
        let v = v.clamp(0.0, 1.0);
        let e = if v <= 0.0031308 { 12.92 * v } else { 1.055 * v.powf(1.0 / 2.4) - 0.055 };
        (e * 255.0).round() as u8
    };
    [srgb(c[0]), srgb(c[1]), srgb(c[2]), 255]
}

fn preview(a: &PreviewArgs) -> Outcome {
    use sinew::render::ibl::{self, EnvView, ProbeMode};
    let env = sinew::env::EnvSource::parse(&a.env).load().map_err(|e| fail(Exit::Refused, e))?;
    let gpu = sinew::render::Gpu::headless().map_err(|e| fail(Exit::Failed, e))?;
    let maps = ibl::EnvironmentMaps::build(&gpu, &env).map_err(|e| fail(Exit::Failed, e))?;
    let (n, mips) = (a.sphere, maps.mip_count);
    let (w, h) = (n * (mips + 1), n);
    let mut image = image::RgbaImage::from_pixel(w, h, image::Rgba([30, 30, 34, 255]));
    let view = EnvView { rotate_deg: a.env_rotate, intensity: 1.0 };
    for k in 0..=mips {
        let (mut queries, mut at) = (Vec::new(), Vec::new());
        for y in 0..n {
            for x in 0..n {
                let (u, v) = ((x as f32 + 0.5) / n as f32 * 2.0 - 1.0, 1.0 - (y as f32 + 0.5) / n as f32 * 2.0);
                let z2 = 1.0 - u * u - v * v;
                if z2 <= 0.0 {
                    continue;
                }
                let normal = [u, v, z2.sqrt()];
                // Seen along −Z: V = +Z, R = 2(N·V)N − V.
                let d = if k < mips {
                    [2.0 * normal[2] * u, 2.0 * normal[2] * v, 2.0 * normal[2] * normal[2] - 1.0]
                } else {
                    normal
                };
                queries.push([d[0], d[1], d[2], k as f32]);
                at.push((k * n + x, y));
            }
        }
        let mode = if k < mips { ProbeMode::Specular } else { ProbeMode::Irradiance };
        let got = ibl::probe(&gpu, &maps, view, mode, &queries).map_err(|e| fail(Exit::Failed, e))?;
        for ((x, y), c) in at.into_iter().zip(got) {
            image.put_pixel(x, y, image::Rgba(display(c)));
        }
    }
    image.save(&a.out).map_err(|e| fail(Exit::Failed, format!("cannot write {}: {e}", a.out.display())))?;
    println!(
        "wrote {} ({} specular mips, then the SH9 diffuse sphere; cube {}²)",
        a.out.display(),
        mips,
        maps.face_size
    );
    Ok(())
}
