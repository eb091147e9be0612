//! How a [`Comparison`] reads to a person: a multi-line report and a one-line summary for tables.

use std::fmt;

use crate::{Comparison, COVERAGE_ALPHA_THRESHOLD};

/// Six decimals show a single 16-bit code (1/65535 ≈ 0.000015) and stay readable for colour values.
fn rgba(v: &[f32; 4]) -> String {
    format!("[{:.6} {:.6} {:.6} {:.6}]", v[0], v[1], v[2], v[3])
}

fn verdict(c: &Comparison) -> &'static str {
    if c.passed() {
        "PASS"
    } else {
        "FAIL"
    }
}

impl Comparison {
    /// One line for a results table: verdict, tolerance, the largest channel error and RMSE, and the counts.
    pub fn summary(&self) -> String {
        format!(
            "{} tol {}={:.6} max|diff| {:.6} rmse {:.6} over {}/{} exempt {} exempt-differing {} coverage-mismatch {} \
             non-finite {}",
            verdict(self),
            self.tolerance.name,
            self.tolerance.max_abs,
            self.max_error(),
            self.max_rmse(),
            self.over_tolerance,
            self.compared,
            self.exempt.total,
            self.exempt_differing,
            self.coverage_mismatches,
            self.non_finite,
        )
    }
}

/// The full report: verdict and tolerance (with its reason), pixel counts, per-channel maximum error and
/// RMSE, and the worst pixels as `(x, y): expected [r g b a] actual [r g b a]`.
impl fmt::Display for Comparison {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let t = &self.tolerance;
        write!(f, "{}: {} of {} compared pixels over tolerance", verdict(self), self.over_tolerance, self.compared)?;
        match self.exempt_differing {
            0 => writeln!(f)?,
            n => writeln!(f, ", and {n} exempt pixels both images cover with a wrong colour")?,
        }
        writeln!(f, "  tolerance      {} = {:.6} per channel ({})", t.name, t.max_abs, t.why)?;
        writeln!(
            f,
            "  image          {}x{}, {} exempt (coverage {}, depth {})",
            self.width, self.height, self.exempt.total, self.exempt.coverage, self.exempt.depth
        )?;
        writeln!(
            f,
            "  exempt         {} covered by both compared for colour: {} differing, {} matching another surface",
            self.exempt_covered, self.exempt_differing, self.exempt_alternative
        )?;
        if let Some(p) = &self.exempt_worst {
            writeln!(
                f,
                "    worst exempt ({}, {}): expected {} actual {}  error {:.6}",
                p.x,
                p.y,
                rgba(&p.expected),
                rgba(&p.actual),
                p.error
            )?;
        }
        writeln!(f, "  max |diff|     R G B A {}", rgba(&self.max_abs))?;
        writeln!(f, "  RMSE           R G B A {}", rgba(&self.rmse))?;
        writeln!(
            f,
            "  coverage       {} pixels where one image has a fragment and the other none (|alpha diff| > {})",
            self.coverage_mismatches, COVERAGE_ALPHA_THRESHOLD
        )?;
        writeln!(f, "  non-finite     {} pixels with NaN or infinity (left out of max and RMSE)", self.non_finite)?;
        if self.worst.is_empty() {
            return writeln!(f, "  no pixel differs");
        }
        writeln!(f, "  worst pixels (x, y), largest channel error first:")?;
        for p in &self.worst {
            writeln!(
                f,
                "    ({}, {}): expected {} actual {}  error {:.6}",
                p.x,
                p.y,
                rgba(&p.expected),
                rgba(&p.actual),
                p.error
            )?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::{compare, Tolerance};
    use framebuffer::{Exemption, Image, Mask};

    #[test]
    fn report_and_summary_show_the_figures() {
        let expected = Image::new(4, 4, [0.5, 0.5, 0.5, 1.0]);
        let mut actual = expected.clone();
        actual.set(2, 1, [0.5, 0.75, 0.5, 1.0]);
        actual.set(3, 3, [f32::NAN, 0.5, 0.5, 1.0]);
        let mut mask = Mask::none(4, 4);
        mask.exempt(0, 0, Exemption::Depth);
        let c = compare(&expected, &actual, &mask, &Tolerance::new("gpu", 0.01, "f32 rounding")).unwrap();

        // RMSE over the 14 finite compared pixels: sqrt(0.25² / 14) = 0.066815.
        let report = c.to_string();
        assert!(report.starts_with("FAIL: 2 of 15 compared pixels over tolerance\n"), "{report}");
        assert!(report.contains("gpu = 0.010000 per channel (f32 rounding)"), "{report}");
        assert!(report.contains("1 exempt (coverage 0, depth 1)"), "{report}");
        assert!(report.contains("max |diff|     R G B A [0.000000 0.250000 0.000000 0.000000]"), "{report}");
        assert!(report.contains(
            "(3, 3): expected [0.500000 0.500000 0.500000 1.000000] actual [NaN 0.500000 0.500000 1.000000]  error inf"
        ));
        assert!(report.contains("(2, 1): expected [0.500000 0.500000 0.500000 1.000000] actual [0.500000 0.750000"));

        assert!(report.contains("1 covered by both compared for colour: 0 differing, 0 matching"), "{report}");

        // A wrong colour on the exempt pixel: said in the first line, with the pixel.
        actual.set(0, 0, [0.5, 0.5, 0.25, 1.0]);
        let e = compare(&expected, &actual, &mask, &Tolerance::new("gpu", 0.01, "f32 rounding")).unwrap();
        let report = e.to_string();
        assert!(
            report.starts_with("FAIL: 2 of 15 compared pixels over tolerance, and 1 exempt pixels both"),
            "{report}"
        );
        assert!(report.contains("worst exempt (0, 0): expected [0.500000 0.500000 0.500000 1.000000] actual [0.500000 0.500000 0.250000"), "{report}");
        assert!(e.summary().contains("exempt 1 exempt-differing 1 "), "{}", e.summary());

        assert_eq!(
            c.summary(),
            "FAIL tol gpu=0.010000 max|diff| 0.250000 rmse 0.066815 over 2/15 exempt 1 exempt-differing 0 coverage-mismatch 0 \
             non-finite 1"
        );
    }
}
