//! The IK flags of `render` and `export`: goals in the scene's world coordinates (as `export`
//! writes them), solved on the pose the pose flags give, before skinning.

use sinew::ik::layer::{self, Goal, IkRequest, IkState, Solver};
use sinew::instance::Instance;
use sinew::model::Model;

use super::common::{Exit, Outcome, fail};

/// `--ik JOINT=x,y,z[,weight]…`, `--look-at x,y,z`, `--ik-solver`.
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
}

impl IkArgs {
    /// Applies the goals to `instance`; an unknown joint, a joint that ends no limb or a bad
    /// target exits 2 with the solver's message. Prints each goal's remaining distance.
    pub fn apply(&self, model: &Model, instance: &mut Instance) -> Outcome {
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
