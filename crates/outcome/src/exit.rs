//! The exit codes of every `shadecheck` command, defined once.

/// How a command ended, as its process exit code. Every command uses these four and only these: a
/// platform's script (Gradescope's `run_autograder`, a CI job) can tell a student's failure from a
/// rejected file and both from the tool's own failure.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Exit {
    /// 0: everything judged passed (every scene, every case, every check).
    Passed,
    /// 1: something judged failed (a scene over tolerance, a golden not current).
    Failed,
    /// 2: a submission was rejected before rendering (read, validate, lint, contract).
    Rejected,
    /// 3: the tool could not do its job: bad arguments, an unreadable catalog, an unwritable output,
    /// no adapter, a worker that died of something other than the shader.
    ToolFailed,
}

impl Exit {
    /// The process exit code: 0, 1, 2 or 3.
    pub fn code(self) -> u8 {
        match self {
            Exit::Passed => 0,
            Exit::Failed => 1,
            Exit::Rejected => 2,
            Exit::ToolFailed => 3,
        }
    }

    /// The outcome a process exit code says ([`Exit::code`] read back); `None` for any other code.
    pub fn from_code(code: i32) -> Option<Exit> {
        [Exit::Passed, Exit::Failed, Exit::Rejected, Exit::ToolFailed].into_iter().find(|e| i32::from(e.code()) == code)
    }

    /// The worst of several outcomes (a run over several adapters or submissions).
    pub fn worst(all: impl IntoIterator<Item = Exit>) -> Option<Exit> {
        all.into_iter().max()
    }
}

impl From<Exit> for std::process::ExitCode {
    fn from(exit: Exit) -> Self {
        std::process::ExitCode::from(exit.code())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_are_the_documented_ones_and_the_worst_is_the_largest() {
        let all = [Exit::Passed, Exit::Failed, Exit::Rejected, Exit::ToolFailed];
        assert_eq!(all.map(Exit::code), [0, 1, 2, 3]);
        assert_eq!(Exit::worst([Exit::Failed, Exit::Passed, Exit::Rejected]), Some(Exit::Rejected));
        assert_eq!(Exit::worst([]), None);
        assert_eq!(all.map(|e| Exit::from_code(e.code().into())), all.map(Some));
        assert_eq!(Exit::from_code(101), None);
    }
}
