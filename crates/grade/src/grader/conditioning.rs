//! Stage 5's note on a failing scene: whether f32 arithmetic may legitimately miss the tolerance there
//! (`reference::conditioning`), said as messages a student can read. The verdict is not changed: the
//! scene fails either way, and the note tells the student (and the instructor) that the failure may be
//! the GPU's rounding rather than their shader.

use reference::{Cause, Conditioning, COVERAGE_MARGIN_PIXELS};

use crate::Lang;
use outcome::message::{sci, Message};
use outcome::{IllConditioned, Text};

/// The message of one cause: `cause-<kind>` with its figures.
pub fn cause_message(cause: &Cause) -> Message {
    match cause {
        Cause::Coverage { error_px, eye_distance } => Message::new("cause-coverage")
            .arg("distance", sci(*eye_distance))
            .arg("pixels", sci(*error_px))
            .arg("margin", sci(COVERAGE_MARGIN_PIXELS)),
        Cause::PositionRounding { eye_distance, nearest_light: None, colour_error } => {
            Message::new("cause-position-rounding").arg("distance", sci(*eye_distance)).arg("error", sci(*colour_error))
        }
        Cause::PositionRounding { eye_distance, nearest_light: Some((light, distance)), colour_error } => {
            Message::new("cause-position-rounding-light")
                .arg("distance", sci(*eye_distance))
                .arg("light", *light as u32)
                .arg("light-distance", sci(*distance))
                .arg("error", sci(*colour_error))
        }
        Cause::NormalMatrix { amplification, colour_error } => Message::new("cause-normal-matrix")
            .arg("amplification", sci(*amplification))
            .arg("error", sci(*colour_error)),
        Cause::Shininess { shininess, colour_error } => {
            Message::new("cause-shininess").arg("shininess", format!("{shininess}")).arg("error", sci(*colour_error))
        }
        Cause::GrazingLight { colour_error } => Message::new("cause-grazing-light").arg("error", sci(*colour_error)),
        Cause::Unrenderable { reason } => Message::new("cause-unrenderable").arg("reason", reason.as_str()),
    }
}

/// The note for a failing scene whose judgement found it ill-conditioned (`conditioning`, estimated
/// against `tolerance`), in `lang`.
pub fn note(c: &Conditioning, tolerance: f32, lang: Lang) -> IllConditioned {
    let note = Message::new("scene-ill-conditioned")
        .arg("estimate", sci(c.estimated_colour_error))
        .arg("tolerance", sci(f64::from(tolerance)));
    IllConditioned {
        estimated_error: c.estimated_colour_error,
        estimated_position_error_px: c.estimated_position_error_px,
        note: Text::new(note, lang),
        causes: c.causes.iter().map(|cause| Text::new(cause_message(cause), lang)).collect(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_cause_has_a_message_in_every_language() {
        let causes = [
            Cause::Coverage { error_px: 0.01, eye_distance: 1e7 },
            Cause::PositionRounding { eye_distance: 3e3, nearest_light: None, colour_error: 2e-4 },
            Cause::PositionRounding { eye_distance: 3e3, nearest_light: Some((1, 0.01)), colour_error: 2e-4 },
            Cause::NormalMatrix { amplification: 1e5, colour_error: 3e-3 },
            Cause::Shininess { shininess: 2000.0, colour_error: 1e-3 },
            Cause::GrazingLight { colour_error: 0.2 },
            Cause::Unrenderable { reason: "the mesh has no triangles".into() },
        ];
        for lang in Lang::ALL {
            for cause in &causes {
                let text = Text::new(cause_message(cause), lang).text;
                assert!(!text.contains("{") && !text.contains("Unknown"), "{lang:?} {cause:?}: {text}");
            }
        }
        let en = Text::new(cause_message(&causes[2]), Lang::En).text;
        assert!(en.contains("1.00e-2 from light 1") && en.contains("2.00e-4"), "{en}");
    }
}
