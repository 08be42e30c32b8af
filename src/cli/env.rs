//! `sinew env studio --out FILE.hdr`: writes the generated studio environment as a Radiance
//! `.hdr`, so other tools (three.js in the comparison) load exactly the map `--env studio` uses.

use std::path::PathBuf;

use super::common::{self, Context, Exit, Outcome, fail};

/// Environments for image-based light.
#[derive(clap::Subcommand, Debug)]
pub enum EnvCommand {
    Studio(StudioArgs),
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
    }
}
