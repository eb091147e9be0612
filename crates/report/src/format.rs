//! The course-platform formats by name, for a caller that picks one at run time.

use outcome::Graded;

/// A course platform's result format.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    /// Gradescope autograder `results.json` ([`crate::gradescope`]).
    Gradescope,
    /// PrairieLearn external grading results ([`crate::prairielearn`]).
    Prairielearn,
    /// GitHub Classroom autograding, version 1 ([`crate::github_classroom`]).
    GithubClassroom,
    /// JUnit XML, one `<testsuite>` per submission ([`crate::junit`]).
    Junit,
}

/// `graded` in `format`: one document for one submission; for several, JUnit's one document of
/// suites, and for the JSON formats an array of one document per submission.
pub fn formatted(format: Format, graded: &[Graded]) -> String {
    match (format, graded) {
        (Format::Junit, all) => crate::junit(all),
        (Format::Gradescope, [one]) => crate::gradescope(one),
        (Format::Prairielearn, [one]) => crate::prairielearn(one),
        (Format::GithubClassroom, [one]) => crate::github_classroom(one),
        (f, all) => {
            let each: Vec<String> = all.iter().map(|g| formatted(f, std::slice::from_ref(g))).collect();
            format!("[\n{}\n]\n", each.join(",\n"))
        }
    }
}
