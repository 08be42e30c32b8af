//! The `sinew` program: the viewer, and the headless subcommands (`render`, `export`, `info`,
//! `check`, `metaballs`, `bench …`), each in its own file under `src/cli/`.
//!
//! Exit codes ([`cli::Exit`]): 0 success, 1 the file was refused, 2 a usage error, 3 another
//! failure (no GPU adapter, output not writable).

mod cli;

use std::process::ExitCode;

use clap::Parser;

/// Mesa's Vulkan loader complains on stderr when XDG_RUNTIME_DIR is unset (common on CI and
/// over ssh); give it a private one so headless output stays clean.
fn ensure_runtime_dir() {
    if std::env::var_os("XDG_RUNTIME_DIR").is_some() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("sinew-runtime-{}", std::process::id()));
    if std::fs::create_dir_all(&dir).is_ok() {
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            let _ = std::fs::set_permissions(&dir, std::fs::Permissions::from_mode(0o700));
        }
        // SAFETY: called first thing in main, before any other thread exists.
        unsafe { std::env::set_var("XDG_RUNTIME_DIR", &dir) };
    }
}

fn main() -> ExitCode {
    ensure_runtime_dir();
    env_logger::Builder::from_env(env_logger::Env::default().default_filter_or("warn")).init();
    let cli = match cli::Cli::try_parse() {
        Ok(c) => c,
        Err(e) => {
            // --help and --version are "errors" printed on stdout; real usage errors exit 2.
            let code = if e.use_stderr() { cli::Exit::Usage.into() } else { ExitCode::SUCCESS };
            let _ = e.print();
            return code;
        }
    };
    match cli::run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(exit) => exit.into(),
    }
}
