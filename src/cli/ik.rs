//! The IK flags of `render` and `export`: goals in the scene's world coordinates (as `export`
//! writes them), solved on the pose the pose flags give, before skinning.

use sinew::ik::contact::ContactSettings;
use sinew::ik::foot::{self, FootPlan, FootReport, FootRig};
use sinew::ik::ground;
use sinew::ik::layer::{self, Goal, IkRequest, IkState, Solver};
use sinew::instance::Instance;
use sinew::model::Model;

use super::common::{Exit, Outcome, PoseArgs, fail};

/// `--ik JOINT=x,y,z[,weight]…`, `--look-at x,y,z`, `--ik-solver`, `--foot-lock`.
#[derive(clap::Args, Clone, Debug)]
pub struct IkArgs {
    /// Put joint JOINT (a hand, a foot: the end of a limb) at the world point x,y,z, with an
    /// optional weight 0…1 (repeatable).
    #[arg(long = "ik", value_name = "JOINT=x,y,z[,weight]", value_parser = layer::parse_goal_arg, allow_negative_numbers = true)]
    pub goals: Vec<(String, glam::Vec3, f32)>,
    /// Turn the head (spread over the neck and spine) to look at the world point x,y,z.
    #[arg(long, value_name = "x,y,z", value_parser = layer::parse_point, allow_negative_numbers = true)]
    pub look_at: Option<glam::Vec3>,
    /// The solver for the --ik goals: two-bone, ccd, fabrik or dls (all goals at once).
    #[arg(long, default_value = "two-bone")]
    pub ik_solver: Solver,
    /// Lock the feet where they land (contacts found from the clip's foot speed, read from
    /// the clip's start), lower the pelvis so both reach, keep them above --ground; prints
    /// the sliding and penetration before and after on stderr.
    #[arg(long)]
    pub foot_lock: bool,
    /// The ground for --foot-lock: plane (the grid's: the rest pose's lowest point), plane:Y,
    /// slope:DEG (rising toward +Z), metaballs or metaballs:SCALE (metres per metaball unit).
    #[arg(long, value_name = "SPEC", default_value = "plane", value_parser = check_ground, requires = "foot_lock")]
    pub ground: String,
    /// With --foot-lock: also print the report as one JSON object on stdout.
    #[arg(long, requires = "foot_lock")]
    pub foot_json: bool,
}

/// `--ground SPEC`: checked when the flags are read (the height comes with the model).
fn check_ground(s: &str) -> Result<String, String> {
    ground::parse_ground(s, 0.0).map(|_| s.to_string())
}

/// The foot lock's plan for the pose flags' clip on `ground_spec`: the clip read from its
/// start. A model without feet or a clip exits 2.
pub fn foot_plan(model: &Model, pose: &PoseArgs, ground_spec: &str) -> Outcome<FootPlan> {
    let scene = &model.scene;
    let (Some(clip), _) = pose.clip_and_time(model)? else {
        return Err(fail(Exit::Usage, format!("--foot-lock needs a clip to play, and {} has none", scene.name)));
    };
    let base = foot::rest_ground(scene);
    let ground = ground::parse_ground(ground_spec, base).map_err(|e| fail(Exit::Usage, e))?;
    let rig = FootRig::find(scene, base).map_err(|e| fail(Exit::Usage, e))?;
    let duration = scene.clips[clip].duration;
    let mut source = pose_source(model, pose);
    foot::plan(scene, rig, ground, ContactSettings::default(), duration, &mut source).map_err(|e| fail(Exit::Usage, e))
}

/// The pose flags' pose at a clip time, as locals and globals.
fn pose_source<'a>(
    model: &'a Model,
    pose: &'a PoseArgs,
) -> impl FnMut(f32, &mut Vec<sinew::scene::Transform>, &mut Vec<glam::Mat4>) + 'a {
    move |t, locals, globals| {
        if let Ok(i) = pose.posed_at(model, Some(t)) {
            *locals = i.local;
            *globals = i.globals;
        }
    }
}

/// The report of `plan` over its clip.
pub fn foot_report(model: &Model, pose: &PoseArgs, plan: &FootPlan) -> Outcome<FootReport> {
    let mut source = pose_source(model, pose);
    foot::report(&model.scene, plan, &mut source).map_err(|e| fail(Exit::Failed, e))
}

impl IkArgs {
    /// The foot lock (with --foot-lock), then the goals, on `instance` (posed by `pose`); an
    /// unknown joint, a joint that ends no limb or a bad target exits 2 with the solver's
    /// message. Prints each goal's remaining distance and the foot lock's report.
    pub fn apply(&self, model: &Model, pose: &PoseArgs, instance: &mut Instance) -> Outcome {
        if self.foot_lock {
            let plan = foot_plan(model, pose, &self.ground)?;
            let (_, t) = pose.clip_and_time(model)?;
            instance.apply_foot_lock(&model.scene, &plan, t).map_err(|e| fail(Exit::Usage, e))?;
            let report = foot_report(model, pose, &plan)?;
            report.lines().iter().for_each(|l| eprintln!("{l}"));
            if self.foot_json {
                println!("{}", serde_json::to_string(&report).unwrap_or_default());
            }
        }
        if self.goals.is_empty() && self.look_at.is_none() {
            return Ok(());
        }
        let scene = &model.scene;
        let mut goals = Vec::new();
        for (name, target, weight) in &self.goals {
            let joint = layer::find_node(scene, name).map_err(|e| fail(Exit::Usage, e))?;
            goals.push(Goal { joint, target: *target, weight: *weight });
        }
        let request = IkRequest { goals, look_at: self.look_at.map(|t| (t, 1.0)), solver: self.ik_solver };
        let report = instance.apply_ik(scene, &request, &mut IkState::default()).map_err(|e| fail(Exit::Usage, e))?;
        for ((name, _, _), e) in self.goals.iter().zip(&report.goal_errors) {
            eprintln!("sinew: ik {name}: {:.3} mm from the goal", e * 1000.0);
        }
        if let Some(a) = report.look_error {
            eprintln!("sinew: look-at: {:.2}° off", a.to_degrees());
        }
        Ok(())
    }
}
