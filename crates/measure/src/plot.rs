//! The plot of time against error (plotters, bitmap backend, PNG): left, the mutation score's slack
//! (the weakest mistake's second-best margin) against the time to grade one submission; middle, the
//! evidence (the fewest pixels a mistake's margin rests on) against the same time; right, the noise
//! floor of the project's shader. Pareto fronts are drawn as lines, the chosen defaults ringed (in the
//! middle panel, the choice with the evidence floor).

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::analysis::{CurvePoint, MIN_EVIDENCE};
use crate::matrix::MIN_MARGIN;
use crate::MeasureError;
use reference::Precision;

/// The plot's size in pixels.
pub const SIZE: (u32, u32) = (2100, 620);

/// The families plotters looks fonts up by; [`register_font`] puts one under this name.
const FAMILY: &str = "sans-serif";

/// Makes `ttf` (a TrueType font file) the font of the plot's text. Without one the plot is drawn
/// without any text (axes, points and lines only).
///
/// Errors: the bytes are not a font.
pub fn register_font(ttf: Vec<u8>) -> Result<(), MeasureError> {
    // plotters keeps fonts for the life of the process.
    let bytes: &'static [u8] = Box::leak(ttf.into_boxed_slice());
    plotters::style::register_font(FAMILY, FontStyle::Normal, bytes)
        .map_err(|_| MeasureError::Plot("the font file is not a TrueType font plotters can read".into()))
}

/// Well-known places of a free sans-serif font (Debian's fonts-dejavu-core, fonts-liberation).
pub const FONT_PATHS: &[&str] = &[
    "/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf",
    "/usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf",
    "/usr/share/fonts/TTF/DejaVuSans.ttf",
];

fn plot_error<E: std::fmt::Debug>(e: E) -> MeasureError {
    MeasureError::Plot(format!("{e:?}"))
}

/// The size colours, smallest first.
fn colour(i: usize) -> RGBColor {
    const COLOURS: [RGBColor; 6] = [
        RGBColor(0x44, 0x77, 0xaa),
        RGBColor(0x22, 0x88, 0x33),
        RGBColor(0xcc, 0xbb, 0x44),
        RGBColor(0xee, 0x66, 0x77),
        RGBColor(0xaa, 0x33, 0x77),
        RGBColor(0x66, 0xcc, 0xee),
    ];
    COLOURS[i % COLOURS.len()]
}

struct Panel<'a> {
    title: &'a str,
    y_desc: &'a str,
    /// The value plotted for a point.
    y: &'a dyn Fn(&CurvePoint) -> f64,
    /// Whether larger is better (the Pareto front maximises it).
    larger_is_better: bool,
    /// A horizontal reference line and its label.
    line: Option<(f64, &'a str)>,
    /// A logarithmic value axis (else linear from 0).
    log: bool,
    /// The point ringed, and its legend label.
    chosen: Option<(&'a CurvePoint, &'a str)>,
}

/// Draws `curve` into an RGB PNG, `chosen` ringed (`visible`, the choice with the evidence floor, in
/// the evidence panel); `text`: whether a font was registered.
pub fn png(
    curve: &[CurvePoint],
    chosen: Option<&CurvePoint>,
    visible: Option<&CurvePoint>,
    text: bool,
) -> Result<Vec<u8>, MeasureError> {
    let (w, h) = SIZE;
    let mut rgb = vec![0u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        root.fill(&WHITE).map_err(plot_error)?;
        let panels = root.split_evenly((1, 3));
        let slack = |p: &CurvePoint| f64::from(p.score.weakest);
        let evidence = |p: &CurvePoint| p.evidence as f64;
        let noise = |p: &CurvePoint| f64::from(p.noise_ratio);
        let floor = format!("{MIN_EVIDENCE} px: the floor");
        let chosen = chosen.map(|c| (c, "chosen defaults"));
        panel(
            &panels[0],
            curve,
            text,
            &Panel {
                title: "mutation score: weakest mistake's 2nd-best margin",
                y_desc: "margin over the widest tolerance (x)",
                y: &slack,
                larger_is_better: true,
                line: Some((f64::from(MIN_MARGIN), "10x: caught")),
                log: true,
                chosen,
            },
        )?;
        panel(
            &panels[1],
            curve,
            text,
            &Panel {
                title: "evidence: pixels the weakest margin rests on",
                y_desc: "pixels over 10x the tolerance, 2nd-best scene",
                y: &evidence,
                larger_is_better: true,
                line: Some((MIN_EVIDENCE as f64, &floor)),
                log: true,
                chosen: visible.map(|c| (c, "chosen, with the floor")),
            },
        )?;
        panel(
            &panels[2],
            curve,
            text,
            &Panel {
                title: "noise floor: project's shader vs the reference",
                y_desc: "max error / tolerance",
                y: &noise,
                larger_is_better: false,
                line: Some((1.0, "tolerance")),
                log: false,
                chosen,
            },
        )?;
        root.present().map_err(plot_error)?;
    }
    let mut out = Vec::new();
    image::codecs::png::PngEncoder::new(&mut out)
        .write_image(&rgb, w, h, image::ExtendedColorType::Rgb8)
        .map_err(plot_error)?;
    Ok(out)
}

use image::ImageEncoder;

fn panel(
    area: &DrawingArea<BitMapBackend<'_>, Shift>,
    curve: &[CurvePoint],
    text: bool,
    p: &Panel<'_>,
) -> Result<(), MeasureError> {
    let ms = |c: &CurvePoint| (c.seconds * 1000.0).max(1e-3);
    let finite: Vec<f64> = curve.iter().map(|c| (p.y)(c)).filter(|v| v.is_finite() && *v > 0.0).collect();
    let (mut y0, mut y1) = finite.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), &v| (lo.min(v), hi.max(v)));
    if let Some((v, _)) = p.line {
        y0 = y0.min(v);
        y1 = y1.max(v);
    }
    if !(y0.is_finite() && y1 > 0.0) {
        (y0, y1) = (0.1, 10.0);
    }
    let (y0, y1) = (y0 / 2.0, y1 * if p.log { 2.0 } else { 1.8 });
    let clamp = |v: f64| {
        if v.is_finite() && v > 0.0 {
            v
        } else if v > 0.0 {
            y1
        } else {
            y0
        }
    };
    let (x0, x1) = curve.iter().fold((f64::INFINITY, 0.0f64), |(lo, hi), c| (lo.min(ms(c)), hi.max(ms(c))));
    // A linear time axis from 0: the points' times span one decade or so.
    let (x0, x1) = if x0.is_finite() && x1 > 0.0 { (0.0, x1 * 1.1) } else { (0.0, 10.0) };
    let mut builder = ChartBuilder::on(area);
    builder.margin(16);
    if text {
        builder.caption(p.title, (FAMILY, 20)).x_label_area_size(44).y_label_area_size(64);
    }
    // The same drawing on a logarithmic or a linear value axis (two coordinate types).
    macro_rules! draw {
        ($y:expr) => {{
            let mut chart = builder.build_cartesian_2d(x0..x1, $y).map_err(plot_error)?;
            let mut mesh = chart.configure_mesh();
            if text {
                mesh.x_desc("time to grade one submission over the catalog (ms, in-process)")
                    .y_desc(p.y_desc)
                    .label_style((FAMILY, 14))
                    .x_labels(10)
                    .x_label_formatter(&|v| format!("{v:.0}"))
                    .y_label_formatter(&|v| if *v >= 10.0 { format!("{v:.0}") } else { format!("{v:.1}") });
            } else {
                mesh.x_labels(0).y_labels(0);
            }
            mesh.draw().map_err(plot_error)?;
            if let Some((v, label)) = p.line {
                let series = chart
                    .draw_series(LineSeries::new([(x0, v), (x1, v)], BLACK.mix(0.5).stroke_width(1)))
                    .map_err(plot_error)?;
                if text {
                    series.label(label).legend(|(x, y)| PathElement::new([(x, y), (x + 16, y)], BLACK.mix(0.5)));
                }
            }
            let mut sizes: Vec<u32> = curve.iter().map(|c| c.side).collect();
            sizes.sort_unstable();
            sizes.dedup();
            for precision in Precision::ALL {
                // The Pareto front of this arithmetic, by time.
                let mine: Vec<&CurvePoint> = curve.iter().filter(|c| c.precision == precision).collect();
                let xy: Vec<(f64, f64)> = mine.iter().map(|c| (c.seconds, (p.y)(c))).collect();
                let flags = crate::analysis::pareto(&xy, p.larger_is_better);
                let mut front: Vec<&CurvePoint> =
                    mine.into_iter().zip(flags).filter(|(_, f)| *f).map(|(c, _)| c).collect();
                front.sort_by(|a, b| a.seconds.total_cmp(&b.seconds));
                let style = match precision {
                    Precision::F64 => RGBColor(0xcc, 0x22, 0x22).stroke_width(2),
                    Precision::F32 => RGBColor(0x88, 0x88, 0x88).stroke_width(1),
                };
                let series = chart
                    .draw_series(LineSeries::new(front.iter().map(|c| (ms(c), clamp((p.y)(c)))), style))
                    .map_err(plot_error)?;
                if text {
                    let name = format!("Pareto front, {} reference", precision.name());
                    series.label(name).legend(move |(x, y)| PathElement::new([(x, y), (x + 16, y)], style));
                }
                // A front of one point is no line: ring each point of it too.
                chart
                    .draw_series(front.iter().map(|c| Circle::new((ms(c), clamp((p.y)(c))), 8, style)))
                    .map_err(plot_error)?;
            }
            for (i, side) in sizes.iter().enumerate() {
                let c = colour(i);
                for precision in Precision::ALL {
                    let points: Vec<(f64, f64)> = curve
                        .iter()
                        .filter(|q| q.side == *side && q.precision == precision)
                        .map(|q| (ms(q), clamp((p.y)(q))))
                        .collect();
                    let series = match precision {
                        Precision::F64 => chart
                            .draw_series(points.iter().map(|&xy| Circle::new(xy, 5, c.filled())))
                            .map_err(plot_error)?,
                        Precision::F32 => chart
                            .draw_series(points.iter().map(|&xy| TriangleMarker::new(xy, 5, c.stroke_width(2))))
                            .map_err(plot_error)?,
                    };
                    if text && precision == Precision::F64 {
                        series.label(format!("{side}²")).legend(move |(x, y)| Circle::new((x + 8, y), 5, c.filled()));
                    }
                }
            }
            if let Some((d, label)) = p.chosen {
                let at = (ms(d), clamp((p.y)(d)));
                let series = chart.draw_series([Circle::new(at, 11, BLACK.stroke_width(2))]).map_err(plot_error)?;
                if text {
                    series.label(label).legend(|(x, y)| Circle::new((x + 8, y), 6, BLACK.stroke_width(2)));
                }
            }
            if text {
                chart
                    .configure_series_labels()
                    .position(SeriesLabelPosition::LowerRight)
                    .label_font((FAMILY, 13))
                    .border_style(BLACK.mix(0.4))
                    .background_style(WHITE.mix(0.85))
                    .draw()
                    .map_err(plot_error)?;
            }
        }};
    }
    if p.log {
        draw!((y0..y1).log_scale());
    } else {
        draw!(0.0..y1 / 1.5);
    }
    Ok(())
}
