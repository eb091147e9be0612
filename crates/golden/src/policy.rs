//! Whether a run may write goldens, from the environment.

/// Whether goldens may be written.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Policy {
    /// Rewrite what is not current (a deliberate change, blessed by a person).
    Write,
    /// Never write; anything not current is a failure (CI, and plain `cargo test`).
    CheckOnly,
}

impl Policy {
    /// CheckOnly when `CI` is set to anything but `false`/`0` (CI never blesses); otherwise Write when
    /// `UPDATE_GOLDEN=1` (the insta-style opt-in), else CheckOnly.
    pub fn from_env() -> Policy {
        if env_set("UPDATE_GOLDEN") {
            Policy::for_bless()
        } else {
            Policy::CheckOnly
        }
    }

    /// What an explicit request to bless (`shadecheck bless`) may do: Write, unless `CI` is set.
    pub fn for_bless() -> Policy {
        if env_set("CI") {
            Policy::CheckOnly
        } else {
            Policy::Write
        }
    }
}

/// Whether the variable is set to something other than empty, `0` or `false`.
fn env_set(name: &str) -> bool {
    std::env::var(name).is_ok_and(|v| !v.is_empty() && v != "0" && v != "false")
}
