//! What several subcommands share: the exit codes, opening a model, the camera angles and the
//! pose flags, and the value parsers of flags that more than one subcommand has.
//!
//! A subcommand prints its own error (`sinew: …` on stderr, through [`fail`]) and returns the
//! [`Exit`] code; `main` only turns that into the process's exit status.

use std::fmt::Display;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

use sinew::anim::sample::RotationBlend;
use sinew::instance::Instance;
use sinew::model::Model;
use sinew::{assets, scene};

/// How `sinew` ends when it fails (0 is success; README.md lists the same codes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Exit {
    /// 1: the file was refused (cannot be read, or is not valid glTF; the message names the
    /// object and the problem), a benchmark's model was refused, or `sinew check` found
    /// error-level findings.
    Refused = 1,
    /// 2: a usage error: clap's (unknown flag, bad value) or ours (no such clip, joint or
    /// finding; an output extension that is not written).
    Usage = 2,
    /// 3: another failure: no GPU adapter, an output that cannot be written.
    Failed = 3,
}

impl From<Exit> for ExitCode {
    fn from(e: Exit) -> ExitCode {
        ExitCode::from(e as u8)
    }
}

/// What a subcommand's `run` returns: success, or the exit code of a failure already reported.
pub type Outcome<T = ()> = Result<T, Exit>;

/// Reports `message` as `sinew: MESSAGE` on stderr and gives `exit` back, for `map_err`.
pub fn fail(exit: Exit, message: impl Display) -> Exit {
    eprintln!("sinew: {message}");
    exit
}

/// What every subcommand may read from the top-level flags.
#[derive(Clone, Copy, Debug, Default)]
pub struct Context {
    /// `--allow-outside-files` (a global flag): what an import may read.
    pub import: scene::ImportOptions,
}

/// Reads `path` as a model (its warnings are not printed: see [`print_warnings`]); a file that
/// cannot be read or is refused exits 1 with the importer's message.
pub fn open_model(path: &Path, import: scene::ImportOptions) -> Outcome<Model> {
    let scene =
        scene::import_file_with(path, import).map_err(|e| fail(Exit::Refused, format!("{}: {e}", path.display())))?;
    let mut model = Model::from_scene(scene);
    model.path = Some(path.to_path_buf());
    Ok(model)
}

/// The import's warnings, one `sinew: warning: …` line each on stderr.
pub fn print_warnings(model: &Model) {
    for w in &model.scene.warnings {
        eprintln!("sinew: warning: {w}");
    }
}

/// The default model: `assets/` of the source tree, or the same model generated in memory.
pub fn default_model() -> Outcome<Model> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("assets").join(assets::DEFAULT_MODEL);
    if path.exists() {
        return open_model(&path, scene::ImportOptions::default());
    }
    let bytes = assets::character::character();
    let scene = scene::import_slice(&bytes, assets::DEFAULT_MODEL, None)
        .map_err(|e| fail(Exit::Refused, format!("built-in model: {e}")))?;
    Ok(Model::from_scene(scene))
}

/// A model for a benchmark: `name` from ../shared/samples when present, else the project's own.
pub fn sample_or_default(name: &str) -> PathBuf {
    let sample = Path::new(env!("CARGO_MANIFEST_DIR")).join("../shared/samples/gltf").join(name);
    if sample.exists() {
        sample
    } else {
        Path::new(env!("CARGO_MANIFEST_DIR")).join("assets").join(assets::DEFAULT_MODEL)
    }
}

/// Writes `bytes` to `path`; a failure exits 3 with `sinew: cannot write PATH: …`.
pub fn write_file(path: &Path, bytes: impl AsRef<[u8]>) -> Outcome {
    std::fs::write(path, bytes).map_err(|e| fail(Exit::Failed, format!("cannot write {}: {e}", path.display())))
}

/// The camera's direction around the target.
#[derive(clap::Args, Clone, Copy, Debug)]
pub struct ViewAngles {
    /// Camera yaw around +Y in degrees.
    #[arg(long, default_value_t = sinew::camera::DEFAULT_YAW_DEG, allow_negative_numbers = true)]
    pub yaw: f32,
    /// Camera pitch above the horizon in degrees.
    #[arg(long, default_value_t = sinew::camera::DEFAULT_PITCH_DEG, allow_negative_numbers = true)]
    pub pitch: f32,
}

/// Which pose to show: a clip and a time. Without them: the first clip at 0 s (the frame the
/// viewer opens on), or the rest pose for a model without clips.
#[derive(clap::Args, Clone, Debug)]
pub struct PoseArgs {
    /// Clip name or index.
    #[arg(long)]
    pub clip: Option<String>,
    /// Clip time in seconds (clamped to the clip).
    #[arg(long, value_parser = parse_time, allow_negative_numbers = true)]
    pub time: Option<f32>,
    /// Blend in another clip at the same time with this weight (repeatable); the --clip clip
    /// keeps 1 − the sum (without --clip, the rest pose fills what is left).
    #[arg(long = "blend", value_name = "CLIP:WEIGHT", value_parser = sinew::anim::blend::parse_blend_arg)]
    pub blend: Vec<(String, f32)>,
    /// How LINEAR rotation tracks blend between keys: slerp (what glTF asks), nlerp, lerp
    /// (raw), squad, matrix (the keys' matrices lerped entry by entry, not re-orthonormalized:
    /// the mesh shears and shrinks), or euler-xyz, euler-xzy, euler-yxz, euler-yzx, euler-zxy,
    /// euler-zyx (Euler angles lerped in that order; XYZ = Rx·Ry·Rz).
    #[arg(long = "rotation-blend", value_name = "METHOD", default_value = "slerp", value_parser = parse_rotation_blend)]
    pub rotation_blend: RotationBlend,
    /// The spring bones' internal step in seconds (the springs are simulated from t = 0 to
    /// --time at this step, so the pose at T depends on the file and T alone).
    #[arg(long = "spring-step", value_name = "SECONDS", default_value_t = sinew::spring::DEFAULT_STEP, value_parser = parse_spring_step)]
    pub spring_step: f64,
    /// Leave the spring bones (VRMC_springBone) at their clip pose.
    #[arg(long = "no-springs")]
    pub no_springs: bool,
}

/// `--spring-step SECONDS`: a finite step from 1e-4 s to 0.1 s.
fn parse_spring_step(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(x) if (1e-4..=0.1).contains(&x) => Ok(x),
        _ => Err(format!("{s:?}: the spring step is a number of seconds from 0.0001 to 0.1")),
    }
}

/// `--rotation-blend METHOD`: [`RotationBlend`]'s names.
fn parse_rotation_blend(s: &str) -> Result<RotationBlend, String> {
    s.parse()
}

impl PoseArgs {
    /// An instance of `model` posed as these flags ask (slerp unless `--rotation-blend` says
    /// otherwise). A clip the model lacks exits 2, listing the clips it has.
    pub fn posed_instance(&self, model: &Model) -> Outcome<Instance> {
        self.posed_at(model, self.time)
    }

    /// The clip `--clip` names (without it: the first clip, unless --blend layers are the
    /// whole pose) and the time the pose is at (clamped to it).
    pub fn clip_and_time(&self, model: &Model) -> Outcome<(Option<usize>, f32)> {
        let clip = match &self.clip {
            Some(c) => Some(find_clip(model, c)?),
            None if self.blend.is_empty() => (!model.scene.clips.is_empty()).then_some(0),
            None => None,
        };
        let time = clip.map_or(0.0, |c| self.time.unwrap_or(0.0).clamp(0.0, model.scene.clips[c].duration));
        Ok((clip, time))
    }

    /// The same pose (clip, blend layers) at another `time` (seconds; None: 0), with the
    /// model's spring bones simulated from 0 to that time at `--spring-step` (unless
    /// `--no-springs`); a spring the job refuses exits 2 naming it.
    pub fn posed_at(&self, model: &Model, time: Option<f32>) -> Outcome<Instance> {
        let mut instance = self.posed_without_springs(model, time)?;
        if self.no_springs || model.scene.springs.is_empty() {
            return Ok(instance);
        }
        let rig = sinew::spring::SpringRig::new(&model.scene).map_err(|e| fail(Exit::Usage, e.to_string()))?;
        let mut state = rig.state();
        let end = time.unwrap_or(0.0) as f64;
        let plan = sinew::spring::SpringClock::from_zero(self.spring_step, end);
        let mut at = self.posed_without_springs(model, Some(0.0))?;
        at.reset_springs(&model.scene, &rig, &mut state);
        for &t in &plan.steps {
            at = self.posed_without_springs(model, Some(t as f32))?;
            at.step_springs(&model.scene, &rig, &mut state, plan.step);
        }
        // The pose at `time` itself (up to a step after the last one) keeps the last step's
        // rotations, as a frame between steps does.
        instance.hold_springs(&model.scene, &rig, &state);
        Ok(instance)
    }

    fn posed_without_springs(&self, model: &Model, time: Option<f32>) -> Outcome<Instance> {
        let mut instance = Instance::new(&model.scene);
        let clip = match &self.clip {
            Some(c) => Some(find_clip(model, c)?),
            // With --blend and no --clip the blend layers are the whole pose.
            None if self.blend.is_empty() => (!model.scene.clips.is_empty()).then_some(0),
            None => None,
        };
        let at = |c: usize| time.unwrap_or(0.0).clamp(0.0, model.scene.clips[c].duration);
        let blend = self.rotation_blend;
        if self.blend.is_empty() {
            let time = clip.map_or(0.0, at);
            instance.pose_at(&model.scene, clip, time, blend);
            constrain(model, &mut instance)?;
            return Ok(instance);
        }
        let mut layers = Vec::new();
        for (name, weight) in &self.blend {
            let c = find_clip(model, name)?;
            layers.push(sinew::anim::blend::Layer { clip: c, time: at(c), weight: *weight });
        }
        if let Some(c) = clip {
            let rest: f32 = self.blend.iter().map(|(_, w)| w).sum();
            layers.insert(0, sinew::anim::blend::Layer { clip: c, time: at(c), weight: (1.0 - rest).max(0.0) });
        }
        instance.pose_layers(&model.scene, &layers, blend);
        constrain(model, &mut instance)?;
        Ok(instance)
    }
}

/// The model's node constraints on a sampled pose (before its springs); a set the job
/// refuses (a circle) exits 2 naming the node.
fn constrain(model: &Model, instance: &mut Instance) -> Outcome<()> {
    if model.scene.constraints.is_empty() {
        return Ok(());
    }
    let rig = sinew::constraint::ConstraintRig::new(&model.scene).map_err(|e| fail(Exit::Usage, e.to_string()))?;
    instance.apply_constraints(&model.scene, &rig);
    Ok(())
}

/// The clip `name` (a name, or an index) of `model`; exit 2 naming the clips it has.
pub fn find_clip(model: &Model, name: &str) -> Outcome<usize> {
    model.find_clip(name).ok_or_else(|| {
        let names: Vec<String> =
            model.scene.clips.iter().enumerate().map(|(i, c)| format!("{i}: {}", c.name)).collect();
        let list = if names.is_empty() { "none".into() } else { names.join(", ") };
        fail(Exit::Usage, format!("no clip {name:?} in {} (clips: {list})", model.scene.name))
    })
}

/// `--msaa N`: the sample counts wgpu knows (whether the adapter has N is checked later).
pub fn parse_msaa(s: &str) -> Result<u32, String> {
    match s.parse::<u32>() {
        Ok(n) if [1, 2, 4, 8, 16].contains(&n) => Ok(n),
        _ => Err(format!("{s:?}: MSAA samples are 1, 2, 4, 8 or 16")),
    }
}

/// `--size WIDTHxHEIGHT` (or `X`), each side 1 to 16384 pixels.
pub fn parse_size(s: &str) -> Result<(u32, u32), String> {
    let (w, h) = s.split_once(['x', 'X']).ok_or("expected WIDTHxHEIGHT, for example 800x600")?;
    let w: u32 = w.trim().parse().map_err(|_| format!("bad width {w:?}"))?;
    let h: u32 = h.trim().parse().map_err(|_| format!("bad height {h:?}"))?;
    if !(1..=16384).contains(&w) || !(1..=16384).contains(&h) {
        return Err("width and height must be between 1 and 16384".into());
    }
    Ok((w, h))
}

/// A time in seconds: any finite number (negative times are clamped by their user).
pub fn parse_time(s: &str) -> Result<f32, String> {
    let t: f32 = s.parse().map_err(|_| format!("bad time {s:?}"))?;
    if !t.is_finite() {
        return Err("time must be a finite number of seconds".into());
    }
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn size_reads_both_separators_and_refuses_bad_sides() {
        assert_eq!(parse_size("800x600"), Ok((800, 600)));
        assert_eq!(parse_size(" 3 X 4 "), Ok((3, 4)));
        assert_eq!(parse_size("800"), Err("expected WIDTHxHEIGHT, for example 800x600".into()));
        assert_eq!(parse_size("ax2"), Err("bad width \"a\"".into()));
        assert_eq!(parse_size("2x-1"), Err("bad height \"-1\"".into()));
        assert!(parse_size("0x600").is_err());
        assert!(parse_size("16385x1").is_err());
        assert_eq!(parse_size("16384x1"), Ok((16384, 1)));
    }

    #[test]
    fn msaa_is_a_power_of_two_up_to_16() {
        for n in [1, 2, 4, 8, 16] {
            assert_eq!(parse_msaa(&n.to_string()), Ok(n));
        }
        for s in ["0", "3", "32", "four", ""] {
            assert!(parse_msaa(s).is_err(), "{s:?}");
        }
    }

    #[test]
    fn time_is_finite() {
        assert_eq!(parse_time("-0.5"), Ok(-0.5));
        assert!(parse_time("nan").is_err());
        assert!(parse_time("inf").is_err());
        assert_eq!(parse_time("x"), Err("bad time \"x\"".into()));
    }

    #[test]
    fn exit_codes_are_the_documented_numbers() {
        assert_eq!([Exit::Refused as u8, Exit::Usage as u8, Exit::Failed as u8], [1, 2, 3]);
    }
}
