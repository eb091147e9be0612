//! The scene-needs analysis: which work of the colour equation and of the pipeline a frame needs.
//!
//! Every skip here is exact: a term left out is exactly zero (or a factor exactly one) for the frame, a
//! state left out cannot change a pixel. So a renderer that specialises from [`Specialisation`] gives the
//! image it would give computing everything — bit for bit on the CPU reference (tested), within the
//! tolerance on a GPU, whose compiler may contract the remaining arithmetic differently (tested).

use crate::frame::{Frame, Uniforms};

/// What a frame needs. Each flag is `true` when the work is needed; [`Specialisation::FULL`] needs all.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct Specialisation {
    /// Lights in use (= `Lighting::count`): the light loop's trip count.
    pub light_count: u32,
    /// Normals are needed: some light is in use. With no light the colour is C_a ⊙ I_a whatever n is,
    /// so neither K·n nor its normalization is computed (per vertex, and per fragment for Phong).
    pub normals: bool,
    /// Some light in use has a non-zero specular colour and the material's specular colour is non-zero:
    /// otherwise r = 2(n·l)n − l and the pow are not computed.
    pub specular: bool,
    /// Some positional light in use has attenuation other than (1, 0, 0): otherwise (directional lights
    /// only, or unattenuated positional ones) neither the distance d nor 1 / (kc + kl d + kq d²) is.
    pub attenuation: bool,
    /// The mesh's front faces may overlap on screen, so the depth test decides what shows. False for a
    /// convex mesh ([`crate::MeshData::convex`]) with back faces culled, as the renderers always draw:
    /// each sample is then covered by at most one front face, and the pipeline has no depth buffer.
    pub depth_test: bool,
    /// K is not M's 3×3: the model-view has a scale. When it is a rotation and translation only
    /// (the scene's `scale` is (1, 1, 1)), [`crate::Scene::frame`] takes K = M₃ instead of inverting,
    /// since (R⁻¹)ᵀ = R. The renderers read K from the uniforms either way; this flag says which way the
    /// frame was resolved (false exactly when K and M₃ are the same f32s).
    pub inverse: bool,
}

impl Specialisation {
    /// Everything on, for all four lights: what an unspecialised shader and pipeline compute.
    pub const FULL: Specialisation = Specialisation {
        light_count: 4,
        normals: true,
        specular: true,
        attenuation: true,
        depth_test: true,
        inverse: true,
    };

    /// Nothing forced: the neutral element of [`Specialisation::union`].
    pub const NONE: Specialisation = Specialisation {
        light_count: 0,
        normals: false,
        specular: false,
        attenuation: false,
        depth_test: false,
        inverse: false,
    };

    /// The terms `uniforms` needs; see the field docs for the rules. Knowing nothing of the mesh, it
    /// keeps the depth test ([`Frame::specialisation`] knows).
    pub fn of(uniforms: &Uniforms) -> Self {
        let lighting = &uniforms.lighting;
        let used = &lighting.lights[..lighting.count.min(4) as usize];
        let nonzero = |c: &[f32; 3]| c.iter().any(|&v| v != 0.0);
        let t = &uniforms.transforms;
        let m3: [[f32; 3]; 3] = std::array::from_fn(|c| std::array::from_fn(|r| t.model_view[c][r]));
        let same = |a: &[[f32; 3]; 3], b: &[[f32; 3]; 3]| {
            a.as_flattened().iter().zip(b.as_flattened()).all(|(x, y)| x.to_bits() == y.to_bits())
        };
        Specialisation {
            light_count: lighting.count,
            normals: lighting.count > 0,
            specular: nonzero(&uniforms.material.specular) && used.iter().any(|l| nonzero(&l.specular)),
            attenuation: used.iter().any(|l| l.position[3] != 0.0 && l.attenuation != [1.0, 0.0, 0.0]),
            depth_test: true,
            inverse: !same(&m3, &t.normal_matrix),
        }
    }

    /// Each piece of work needed by either: `self` with `force`'s work added (the light count is the
    /// larger). Forcing [`Specialisation::FULL`] turns every skip off, which is how the skips are
    /// measured and tested; nothing can turn off work the frame needs.
    pub fn union(self, force: Specialisation) -> Self {
        Specialisation {
            light_count: self.light_count.max(force.light_count),
            normals: self.normals || force.normals,
            specular: self.specular || force.specular,
            attenuation: self.attenuation || force.attenuation,
            depth_test: self.depth_test || force.depth_test,
            inverse: self.inverse || force.inverse,
        }
    }

    /// The skips in effect, by the names the report uses: `no-normals`, `no-specular`,
    /// `no-attenuation`, `no-depth-test`, `no-inverse`. (A light count under 4 is not listed: it is a
    /// loop bound, not a skip.)
    pub fn skips(&self) -> Vec<Skip> {
        Skip::ALL.into_iter().filter(|s| s.applies(self)).collect()
    }
}

/// One piece of work the analysis can leave out, as the report names it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Skip {
    /// No light: no K·n, no normalization.
    Normals,
    /// No specular contribution: no reflection vector, no pow.
    Specular,
    /// No attenuated positional light: no distance, no attenuation.
    Attenuation,
    /// A convex mesh, back faces culled: no depth buffer, no depth test.
    DepthTest,
    /// A rigid model-view: K = M₃, no matrix inverse.
    Inverse,
}

impl Skip {
    /// Every skip, in report order.
    pub const ALL: [Skip; 5] = [Skip::Normals, Skip::Specular, Skip::Attenuation, Skip::DepthTest, Skip::Inverse];

    /// The report's name: `no-normals`, `no-specular`, `no-attenuation`, `no-depth-test`, `no-inverse`.
    pub fn name(self) -> &'static str {
        match self {
            Skip::Normals => "no-normals",
            Skip::Specular => "no-specular",
            Skip::Attenuation => "no-attenuation",
            Skip::DepthTest => "no-depth-test",
            Skip::Inverse => "no-inverse",
        }
    }

    /// Whether `spec` leaves this work out.
    pub fn applies(self, spec: &Specialisation) -> bool {
        match self {
            Skip::Normals => !spec.normals,
            Skip::Specular => !spec.specular,
            Skip::Attenuation => !spec.attenuation,
            Skip::DepthTest => !spec.depth_test,
            Skip::Inverse => !spec.inverse,
        }
    }

    /// `spec` with this skip turned off (the work done again), every other one kept: what the skip's
    /// saving is measured against.
    pub fn undo(self, spec: Specialisation) -> Specialisation {
        let mut s = spec;
        match self {
            Skip::Normals => s.normals = true,
            Skip::Specular => s.specular = true,
            Skip::Attenuation => s.attenuation = true,
            Skip::DepthTest => s.depth_test = true,
            Skip::Inverse => s.inverse = true,
        }
        s
    }
}

impl std::fmt::Display for Skip {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

impl Frame {
    /// What this frame needs: [`Specialisation::of`] its uniforms, and the depth test unless its mesh
    /// is [`crate::MeshData::convex`].
    pub fn specialisation(&self) -> Specialisation {
        Specialisation { depth_test: !self.mesh.convex, ..Specialisation::of(&self.uniforms) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn union_adds_work_and_undo_turns_one_skip_off() {
        let lean = Specialisation { light_count: 1, ..Specialisation::NONE };
        assert_eq!(lean.union(Specialisation::FULL), Specialisation::FULL);
        assert_eq!(lean.union(Specialisation::NONE), lean);
        assert_eq!(lean.skips(), Skip::ALL.to_vec());
        for skip in Skip::ALL {
            let undone = skip.undo(lean);
            assert!(!skip.applies(&undone), "{skip}");
            assert_eq!(undone.skips().len(), Skip::ALL.len() - 1, "{skip}");
        }
        assert!(Specialisation::FULL.skips().is_empty());
    }
}
