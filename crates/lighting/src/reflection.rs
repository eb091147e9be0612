//! The reflection model: which terms the colour equation sums ("Uso dos modelos de iluminação
//! lambertianos e de Phong"). The lecture sets it apart from the shading method (Gouraud or Phong:
//! where the equation is evaluated); an assignment names both.

/// Which light a surface reflects, per light in use (ambient always added once):
///
/// ```text
/// lambert:     colour = C_a ⊙ I_a + Σ att (C_m,d ⊙ C_l,d max(n·l, 0))
/// phong:       … + Σ att [n·l > 0] C_m,s ⊙ C_l,s max(r·e, 0)ⁿ,       r = 2 (n·l) n − l
/// blinn-phong: … + Σ att [n·l > 0] C_m,s ⊙ C_l,s max(n·h, 0)ⁿ,       h = normalize(l + e)
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default, PartialOrd, Ord, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ReflectionModel {
    /// Ambient + Lambert diffuse: a matte surface, no highlight.
    Lambert,
    /// Ambient + diffuse + Phong's specular: the contract's normative equation.
    #[default]
    Phong,
    /// Ambient + diffuse + Blinn's half-vector specular, for courses that teach it.
    BlinnPhong,
}

impl ReflectionModel {
    /// Every model, in the order reports list them.
    pub const ALL: [ReflectionModel; 3] =
        [ReflectionModel::Lambert, ReflectionModel::Phong, ReflectionModel::BlinnPhong];

    /// `lambert`, `phong`, `blinn-phong`: the name on the command line, in files and in reports.
    pub fn name(self) -> &'static str {
        match self {
            ReflectionModel::Lambert => "lambert",
            ReflectionModel::Phong => "phong",
            ReflectionModel::BlinnPhong => "blinn-phong",
        }
    }

    /// Parses [`ReflectionModel::name`]'s output.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }

    /// Whether the model has a specular term at all.
    pub fn has_specular(self) -> bool {
        self != ReflectionModel::Lambert
    }
}

impl std::fmt::Display for ReflectionModel {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_phong_is_the_default() {
        for m in ReflectionModel::ALL {
            assert_eq!(ReflectionModel::from_name(m.name()), Some(m));
        }
        assert_eq!(ReflectionModel::from_name("blinn"), None);
        assert_eq!(ReflectionModel::default(), ReflectionModel::Phong);
        assert!(!ReflectionModel::Lambert.has_specular() && ReflectionModel::BlinnPhong.has_specular());
    }
}
