//! The conformance plan: which cases run through which shaders on which adapters. `shadecheck conform`
//! and the conformance test run the same [`Plan`], so `cargo test` checks exactly what the command does.

use std::path::PathBuf;
use std::sync::Arc;
use std::time::Duration;

use golden::Case;
use gpu::{AdapterDescription, Gpu};
use scene::ReflectionModel;

use crate::{conform, unopened, ConformanceReport, Expected, FlipPolicy, GlslAnswers, GradeError, ShaderPair};

/// A conformance run, as data.
#[derive(Clone, Debug)]
pub struct Plan {
    /// The cases (scene × model) to render.
    pub cases: Vec<Case>,
    /// The reflection model every case is judged in (the goldens hold the contract's Phong: another
    /// model is held to the live reference only).
    pub reflection: ReflectionModel,
    /// The goldens each render is also held to (`None`: the CPU reference only).
    pub golden: Option<PathBuf>,
    /// The WGSL pair judged on every case.
    pub shaders: ShaderPair,
    /// The GLSL ES pairs judged beside it, each on the cases its interface can draw, set as its
    /// interface's rule for what it leaves out says ([`glsl::defaults`]).
    pub glsl: Vec<GlslAnswers>,
    /// Where failures leave their images (`None`: none written).
    pub artifacts: Option<PathBuf>,
    pub perceptual: FlipPolicy,
    /// How long one draw may take before its case is an error (set on each adapter's shared device for
    /// the process; the default is the device's own, `gpu::DRAW_TIMEOUT`).
    pub draw_timeout: Duration,
}

impl Plan {
    /// The project's own answers over `cases`: the WGSL pair and the GLSL ES answers of every interface,
    /// held to the goldens in `golden`, FLIP for failures only, no images, the devices' default draw limit.
    pub fn project(cases: Vec<Case>, golden: Option<PathBuf>) -> Result<Self, String> {
        Plan::project_in(cases, golden, ReflectionModel::Phong)
    }

    /// [`Plan::project`] in reflection model `reflection`: the WGSL model answers in that model
    /// ([`shaders::model_answer_in`]) and every interface's GLSL ES answers in it
    /// ([`GlslAnswers::of_in`]).
    pub fn project_in(cases: Vec<Case>, golden: Option<PathBuf>, reflection: ReflectionModel) -> Result<Self, String> {
        let glsl = glsl::profile::INTERFACES
            .iter()
            .map(|&p| GlslAnswers::of_in(p, reflection))
            .collect::<Result<_, String>>()?;
        Ok(Plan {
            cases,
            reflection,
            golden,
            shaders: ShaderPair::project_in(reflection),
            glsl,
            artifacts: None,
            perceptual: FlipPolicy::OnFailure,
            draw_timeout: gpu::DRAW_TIMEOUT,
        })
    }

    /// How many rows [`Plan::run`] gives per adapter: every case through the WGSL pair, and through each
    /// GLSL pair whose interface can draw it.
    pub fn rows_per_adapter(&self) -> usize {
        self.cases.iter().map(|c| 1 + self.glsl.iter().filter(|g| g.draws(&c.frame)).count()).sum()
    }

    /// Runs the plan on `adapters`: each adapter's device opened once (one that cannot be opened still
    /// gets an error row per case), then one case at a time on every adapter, so peak memory is one
    /// scene's renders whatever the catalog. Errors only when a case's reference cannot be rendered or
    /// its golden read.
    pub fn run(&self, adapters: &[AdapterDescription]) -> Result<ConformanceReport, GradeError> {
        let devices: Vec<(String, Result<Arc<Gpu>, String>)> = adapters
            .iter()
            .map(|a| {
                let device = Gpu::open(a).map_err(|e| e.to_string());
                if let Ok(g) = &device {
                    g.set_draw_timeout(self.draw_timeout);
                }
                (a.to_string(), device)
            })
            .collect();
        let mut report = ConformanceReport::default();
        for case in &self.cases {
            let expected = Expected::prepare(vec![case.clone()], self.golden.as_deref(), self.reflection)?;
            let mut through = vec![(&self.shaders, expected)];
            for answers in self.glsl.iter().filter(|g| g.draws(&case.frame)) {
                let pair = &answers.pair;
                match interface_case(answers, case) {
                    None => through.push((pair, through[0].1.clone())),
                    // The golden holds the scene as written: this case is held to the live reference.
                    Some(set) => through.push((pair, Expected::prepare(vec![set], None, self.reflection)?)),
                }
            }
            for (pair, expected) in &through {
                for (adapter, device) in &devices {
                    report.results.extend(match device {
                        Ok(g) => conform(expected, g, pair, self.artifacts.as_deref(), self.perceptual),
                        Err(e) => unopened(expected, adapter, e),
                    });
                }
            }
        }
        Ok(report)
    }
}

/// `case` as GLSL `answers` are graded on it: with the substitutions of their interface's rule, or
/// `None` when they change nothing.
fn interface_case(answers: &GlslAnswers, case: &Case) -> Option<Case> {
    let frame = answers.frame(&case.frame);
    (frame != case.frame).then(|| Case { frame, ..case.clone() })
}
