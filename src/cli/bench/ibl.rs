//! `sinew bench ibl`: the cost of prefiltering an environment (cube, specular mips, SH, BRDF
//! table and the total), the median of N runs per size, on the default adapter.

use std::time::Instant;

use serde::Serialize;
use sinew::render::Gpu;
use sinew::render::ibl::{self, Prefilter, StageTimes};

use crate::cli::common::{self, Context, Exit, Outcome, fail};

/// Prefiltering time per stage (median of the runs) for the studio environment at each size.
#[derive(clap::Args, Debug)]
pub struct IblArgs {
    /// Equirect sizes as WIDTHxHEIGHT, comma separated (1024x512 gives 256-texel cube faces,
    /// 256x256 gives 64).
    #[arg(long, default_value = "1024x512,256x256", value_delimiter = ',', value_parser = common::parse_size)]
    size: Vec<(u32, u32)>,
    /// Timed runs per size (after one untimed warm-up).
    #[arg(long, default_value_t = 7, value_parser = clap::value_parser!(u64).range(1..=1000))]
    runs: u64,
    /// Print one JSON object per size.
    #[arg(long)]
    json: bool,
}

#[derive(Serialize)]
struct Report {
    adapter: String,
    width: u32,
    height: u32,
    face: u32,
    mips: u32,
    specular_samples: Vec<u32>,
    lut_size: u32,
    lut_samples: u32,
    runs: usize,
    /// Compiling the pipelines and making the BRDF table, once per device.
    setup_ms: f64,
    cube_ms: f64,
    specular_ms: f64,
    sh_ms: f64,
    /// The BRDF table (once per device, inside `setup_ms`).
    lut_ms: f64,
    /// Cube + specular + SH: what a new environment costs (median of the runs' sums).
    environment_ms: f64,
    /// environment_ms + lut_ms.
    total_ms: f64,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Prints one report per size; no GPU exits 3.
pub fn run(args: IblArgs, _ctx: &Context) -> Outcome {
    let gpu = Gpu::headless().map_err(|e| fail(Exit::Failed, e))?;
    let start = Instant::now();
    let prefilter = Prefilter::new(&gpu).map_err(|e| fail(Exit::Failed, e))?;
    // Compiling the pipelines and the BRDF table, once per device.
    let setup_ms = start.elapsed().as_secs_f64() * 1e3;
    for &(w, h) in &args.size {
        let env = sinew::env::studio::studio(w, h).map_err(|e| fail(Exit::Usage, e))?;
        let mut runs: Vec<StageTimes> = Vec::new();
        let mut face = 0;
        for i in 0..=args.runs {
            let maps = prefilter.build(&gpu, &env).map_err(|e| fail(Exit::Failed, e))?;
            face = maps.face_size;
            if i > 0 {
                runs.push(maps.times);
            }
        }
        let pick = |f: fn(&StageTimes) -> f64| median(runs.iter().map(f).collect());
        let r = Report {
            adapter: gpu.adapter_name(),
            width: w,
            height: h,
            face,
            mips: ibl::SPECULAR_MIPS,
            specular_samples: ibl::SPECULAR_SAMPLES[1..].to_vec(),
            lut_size: ibl::LUT_SIZE,
            lut_samples: ibl::LUT_SAMPLES,
            runs: runs.len(),
            setup_ms,
            cube_ms: pick(|t| t.cube_ms),
            specular_ms: pick(|t| t.specular_ms),
            sh_ms: pick(|t| t.sh_ms),
            lut_ms: pick(|t| t.lut_ms),
            environment_ms: pick(StageTimes::environment_ms),
            total_ms: pick(StageTimes::total_ms),
        };
        let summary = format!(
            "ibl {w}x{h} (cube face {face}, {} mips, samples {:?}, LUT {}² × {}) on {}: cube {:.1} ms, specular {:.1} ms, SH {:.1} ms: environment {:.1} ms (median of {}); LUT {:.1} ms once per device, total with it {:.1} ms; setup {:.0} ms",
            r.mips,
            r.specular_samples,
            r.lut_size,
            r.lut_samples,
            r.adapter,
            r.cube_ms,
            r.specular_ms,
            r.sh_ms,
            r.environment_ms,
            r.runs,
            r.lut_ms,
            r.total_ms,
            r.setup_ms
        );
        super::print_report(args.json, &r, summary);
    }
    Ok(())
}
