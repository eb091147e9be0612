//! Every lighting function, instantiated in f64 and in f32, against the same formula evaluated in
//! double-double arithmetic (`twofloat`, ~106 bits) on the very same inputs (the f32 instantiation's
//! inputs are its f32 roundings, widened exactly). Inputs: proptest random cases plus a fixed
//! adversarial list (magnitudes 1e-30 … 1e30, near-cancellation, needle and near-flat triangles,
//! near-singular and badly scaled matrices, grazing n·l and r·e at 0 and a few ulps from it, shininess
//! 1 … 10⁴, lights at distance → 0 and very far).
//!
//! `cargo test -p shadecheck-lighting --test double_double -- --nocapture` prints the worst error of
//! each function in each precision; `-- --ignored` runs the heavy configuration (100× the cases).
//!
//! # The error measure and the bounds
//! ε is the instantiation's machine epsilon (the ulp of 1.0: 2⁻⁵² for f64, 2⁻²³ for f32) and u = ε/2
//! the unit roundoff; every basic operation and `sqrt` rounds with relative error ≤ u, `powf` is
//! within 1 ulp. An error "in ulps" is |computed − exact| / (ε · S), S the scale the function's error is
//! naturally proportional to, stated per function below with its derivation (first-order in u; each
//! bound is rounded up). A dot product of 3 terms errs by ≤ γ₃ Σ|xᵢyᵢ| ≈ 3u |x| |y|.
//!
//! - [`NORMALIZE_BOUND`] = 3, S = 1 (the result is unit): x/m (u), the squared length of the scaled
//!   vector (3u, all terms positive), √ (halves it, + u: 2.5u), 1/length (u), the product (u): 5.5u =
//!   2.75ε per component.
//! - [`FACE_NORMAL_BOUND`] = 10, S = 1 / sin θ (θ the angle at A; the cross product's relative error
//!   grows as the triangle flattens): the edges round (u each component; the power-of-two rescaling is
//!   exact); a cross component d₁ᵧd₂_z − d₁_zd₂ᵧ errs by ≤ 4u (|d₁ᵧd₂_z| + |d₁_zd₂ᵧ|) ≤ 4u|d₁||d₂|
//!   (Cauchy–Schwarz), the vector by ≤ 4√3 u |d₁||d₂|; a perturbation δ of c moves c/|c| by ≤ 2|δ|/|c|,
//!   so 8√3 u / sin θ ≈ 6.9ε / sin θ, plus normalize's 2.75ε ≤ 2.75ε / sin θ: 9.7. When that bound
//!   exceeds 1 (sin θ < 10ε) no direction is guaranteed and `Err(Degenerate::Zero)` is also accepted.
//! - [`normal_matrix_bound`] = 4 + 8/r for entry (i, j) of K, S_j = ‖m_{j+1}‖‖m_{j+2}‖ / |det M|
//!   (the size of cofactor column j over the determinant), r = |det M| / (‖m₀‖‖m₁‖‖m₂‖) the code's own
//!   conditioning ratio: the columns are scaled by 1/s (2u per entry); a cofactor component errs by
//!   ≤ 6u‖b‖‖c‖ (the inputs' 4u, the product's u, the difference's u); det = a·(b×c) by
//!   ≤ 6√3 u + 5u ≈ 15.4u ‖a‖‖b‖‖c‖, i.e. 15.4u/r relatively; 1/det and the product add 2u:
//!   (8u + 15.4u/r) S_j = (4 + 7.7/r) ε S_j. Near [`lighting::SINGULARITY_THRESHOLD`] either answer is
//!   accepted (within 1 % of r, far more than the ratio's own error there).
//! - [`REFLECT_BOUND`] = 5, S = 1: l·n (3u), ×2 exact, ×nᵢ (u), −lᵢ (u): 3u·2 + 2u + u = 9u = 4.5ε.
//! - [`LAMBERT_BOUND`] = 3, S = C_l C_m per channel: the product C_l C_m (u), n·l (3u absolute, max(·, 0)
//!   is 1-Lipschitz), the last product (u): 5u = 2.5ε.
//! - [`PHONG_BOUND`] = 10, S = C_l C_m (n x₊'ⁿ⁻¹ + x₊ⁿ) with x = r·e, x₊ = max(x, 0) and x₊' = x₊ + 10ε:
//!   r errs by 4.5ε per component (4.5√3 ≈ 7.8ε in length), r·e adds 1.5ε, so x̂ is within δ ≈ 9.3ε of
//!   x and, by the mean value theorem, x̂ⁿ within n ξⁿ⁻¹ δ ≤ n x₊'ⁿ⁻¹ · 9.3ε of xⁿ; `powf` (ε) and the two
//!   colour products (ε) add 2ε xⁿ. The guard n·l > 0 is a discontinuity: where |n·l| ≤ 2ε (the dot
//!   product's own error) either side is accepted.
//! - [`ATTENUATION_BOUND`] = 3, S = the exact attenuation (a relative error): every term of
//!   kc + kl d + kq d² is non-negative, so the denominator's relative error is at most its worst term's
//!   (kq d²: 2u) plus the two sums' (2u); the division adds u: 5u = 2.5ε. Valid where every non-zero
//!   intermediate is a normal number of the type; elsewhere the result must only be ≥ 0 and not NaN.
//! - [`SHADE_BOUND`] = 35, S = C_a I_a + Σ_j att_j (C_d + C_s (n x₊'ⁿ⁻¹ + x₊ⁿ)) per channel, x₊' =
//!   x₊ + 32ε: e = normalize(−p) errs by 2.75√3 ≈ 4.8ε in length; l by 4.8ε (+ ε from rounding
//!   position − p); n·l by ≤ 7.3ε, so Lambert by ≤ 8.3ε C_d; r = 2(n·l)n − l amplifies l's error at most
//!   3× and adds its own 7.8ε: 25.2ε, so r·e is within 25.2 + 4.8 + 1.5 ≈ 31.5ε (hence x₊' = x₊ + 32ε
//!   and a coefficient 32 of the specular's slope); the distance (√ of a rounded square, exact
//!   rescaling) errs by 3.5u, the attenuation by 12u = 6ε; the products by att and the sum over ≤ 2
//!   lights add ≤ 3ε. The largest coefficient is the specular's 32 (the others sum to ≤ 17.3): 35.
//!   The guard n·l > 0 is again either side within |n·l| ≤ 8ε.
//!
//! # Measured (the heavy run, ~400 000 cases per function and precision)
//! | function | f64 worst | f32 worst | bound |
//! |---|---|---|---|
//! | normalize | 1.38 | 1.13 | 3 |
//! | face_normal (ulps of 1/sin θ) | 1.33 | 1.13 | 10 |
//! | normal_matrix (ulps of S_j; bound at r ≈ 1) | 3.13 | 2.73 | 4 + 8/r |
//! | reflect_about | 2.01 | 2.10 | 5 |
//! | lambert | 1.49 | 1.57 | 3 |
//! | attenuation | 1.70 | 1.48 | 3 |
//! | phong_specular | 2.03 | 1.94 | 10 |
//! | shade | 3.69 | 2.54 | 35 |

use std::cell::RefCell;
use std::fmt::Debug;

use glam::{DMat3, DVec3, Mat3, Vec3};
use lighting::{
    attenuation, blinn_phong_specular, face_normal, lambert, normal_matrix, normalize, phong_specular, reflect_about,
    shade, Degenerate, Light, LightSource, Material, Matrix3, Real, ReflectionModel, Terms, Vector3,
    SINGULARITY_THRESHOLD,
};
use proptest::prelude::*;
use proptest::test_runner::{Config, FileFailurePersistence, TestCaseError, TestRunner};
use twofloat::TwoFloat as Dd;

/// See the module documentation for each bound's derivation.
const NORMALIZE_BOUND: f64 = 3.0;
const FACE_NORMAL_BOUND: f64 = 10.0;
const REFLECT_BOUND: f64 = 5.0;
const LAMBERT_BOUND: f64 = 3.0;
const PHONG_BOUND: f64 = 10.0;
const BLINN_BOUND: f64 = 6.0;
const ATTENUATION_BOUND: f64 = 3.0;
const SHADE_BOUND: f64 = 35.0;

/// 4 + 8/r ulps of S_j for the normal matrix (module documentation).
fn normal_matrix_bound(r: f64) -> f64 {
    4.0 + 8.0 / r
}

/// Random cases per function in `cargo test`; the ignored heavy test runs [`HEAVY`]× as many.
const CASES: u32 = 4000;
const HEAVY: u32 = 100;

// ---------------------------------------------------------------------------------------------------
// The double-double side.

/// A 3-vector of double-doubles: the exact (to ~2⁻¹⁰⁶) value of a formula on f64 inputs.
#[derive(Clone, Copy, Debug)]
struct X3([Dd; 3]);

impl X3 {
    fn of<V: Vector3>(v: V) -> X3 {
        X3(v.to_array().map(|x| Dd::from(x.to_f64())))
    }
    fn dot(self, o: X3) -> Dd {
        self.0[0] * o.0[0] + self.0[1] * o.0[1] + self.0[2] * o.0[2]
    }
    fn cross(self, o: X3) -> X3 {
        let ([ax, ay, az], [bx, by, bz]) = (self.0, o.0);
        X3([ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx])
    }
    fn add(self, o: X3) -> X3 {
        X3([self.0[0] + o.0[0], self.0[1] + o.0[1], self.0[2] + o.0[2]])
    }
    fn sub(self, o: X3) -> X3 {
        X3([self.0[0] - o.0[0], self.0[1] - o.0[1], self.0[2] - o.0[2]])
    }
    fn scale(self, s: Dd) -> X3 {
        X3(self.0.map(|x| x * s))
    }
    fn norm(self) -> Dd {
        self.dot(self).sqrt()
    }
    /// v / |v|, or zero for the zero vector (as `normalize_or_zero`). v is first scaled by the power of
    /// two that brings its largest component into [1, 2) (exact), so that v·v cannot underflow: l + e is
    /// as short as 2⁻¹⁰²¹ when l = (1, 0, 2⁻¹⁰²²) and e = (−1, 0, 2⁻¹⁰²²).
    fn unit(self) -> X3 {
        let m = self.0.iter().fold(0.0f64, |m, x| m.max(x.hi().abs()));
        if m == 0.0 {
            return self;
        }
        let k = -m.exponent();
        let scaled = X3(self.0.map(|x| Dd::new_add(x.hi().scale_pow2(k), x.lo().scale_pow2(k))));
        scaled.scale(div(Dd::from(1.0), scaled.norm()))
    }
}

/// a / b to ~2⁻¹⁰⁴. twofloat's `TwoFloat / TwoFloat` forms the residual 1 − b_hi · (1/b_hi) without
/// an FMA, so its quotient is only as accurate as f64's (1 / 1.4507730601339013 comes back with a zero
/// low word): one Newton step, the residual a − q b in double-double, restores the precision. (It
/// matters where a cancellation amplifies the oracle's own error: h = (l + e)/|l + e| for l ≈ −e.)
fn div(a: Dd, b: Dd) -> Dd {
    let q = a / b;
    q + (a - q * b) / b.hi()
}

/// xⁿ for x ≥ 0, n ≥ 1, to a few 2⁻¹⁰⁶ relative: `powi` (repeated squaring) for the integer part of n,
/// and for the fraction f = Σ b_k 2⁻ᵏ (exact binary digits of an f64) the product of the repeated
/// square roots x^(2⁻ᵏ) whose bit b_k is set. (twofloat's own `powf` goes through its `exp`/`ln`, which
/// err by ~1e-14 — coarser than f64 — so it cannot serve as the oracle.)
fn pow(x: Dd, n: f64) -> Dd {
    if x <= 0.0 {
        return Dd::from(0.0);
    }
    let whole = n.floor();
    let (mut frac, mut result, mut root) = (n - whole, x.powi(whole as i32), x);
    while frac > 0.0 {
        root = root.sqrt();
        frac *= 2.0;
        if frac >= 1.0 {
            result *= root;
            frac -= 1.0;
        }
    }
    result
}

/// max over components of |computed − exact|, as an f64.
fn abs_err<V: Vector3>(computed: V, exact: X3) -> f64 {
    computed.to_array().iter().zip(exact.0).map(|(c, x)| (Dd::from(c.to_f64()) - x).abs().hi()).fold(0.0, f64::max)
}

fn eps<V: Vector3>() -> f64 {
    V::Real::EPSILON.to_f64()
}

/// The type's smallest normal number: the absolute error allowed on top of the bound where a result
/// underflows (x̂ⁿ below it, e.g. 0.5^217 in f32, is subnormal or zero); in `shade`, times the factor
/// (the attenuation) that multiplies such a product afterwards.
fn tiny<V: Vector3>() -> f64 {
    if eps::<V>() == f64::EPSILON {
        f64::MIN_POSITIVE
    } else {
        f64::from(f32::MIN_POSITIVE)
    }
}

// ---------------------------------------------------------------------------------------------------
// The harness: one precision's verdict on one case, the worst per precision, proptest plus the list.

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Precision {
    F64,
    F32,
}

/// One instantiation's result on one case: outside the stated domain (or a documented non-numeric
/// result that was checked), or an error in ulps of S with the bound it must meet.
type Outcome = Result<Option<(f64, f64)>, String>;

#[derive(Clone, Debug, Default)]
struct Worst {
    /// Largest error / bound seen, with its error and bound and the input.
    ratio: f64,
    ulps: f64,
    bound: f64,
    input: String,
    measured: usize,
}

fn check<T: Clone + Debug>(
    name: &str,
    cases: u32,
    strategy: impl Strategy<Value = T>,
    adversarial: &[T],
    eval: impl Fn(&T, Precision) -> Outcome,
) {
    let worst = RefCell::new([Worst::default(), Worst::default()]);
    let one = |t: &T| -> Result<(), TestCaseError> {
        for (slot, p) in [Precision::F64, Precision::F32].into_iter().enumerate() {
            match eval(t, p) {
                Err(why) => return Err(TestCaseError::fail(format!("{name} {p:?}: {why}; input {t:?}"))),
                Ok(None) => {}
                Ok(Some((ulps, bound))) => {
                    let w = &mut worst.borrow_mut()[slot];
                    w.measured += 1;
                    if ulps.is_nan() || ulps > bound {
                        return Err(TestCaseError::fail(format!(
                            "{name} {p:?}: error {ulps:.3} ulp exceeds the bound {bound:.3}; input {t:?}"
                        )));
                    }
                    if ulps / bound > w.ratio || w.measured == 1 {
                        *w = Worst { ratio: ulps / bound, ulps, bound, input: format!("{t:?}"), measured: w.measured };
                    }
                }
            }
        }
        Ok(())
    };
    for t in adversarial {
        if let Err(e) = one(t) {
            panic!("adversarial case: {e}");
        }
    }
    let config = Config {
        cases,
        source_file: Some(file!()),
        failure_persistence: Some(Box::new(FileFailurePersistence::WithSource("proptest-regressions"))),
        ..Config::default()
    };
    if let Err(e) = TestRunner::new(config).run(&strategy, |t| one(&t)) {
        panic!("{e}");
    }
    for (w, p) in worst.borrow().iter().zip(["f64", "f32"]) {
        assert!(w.measured > 0, "{name} {p}: no case inside the domain");
        println!(
            "{name:>16} {p}: worst {:.3} ulp (bound {:.2}, {:.0}% of it) over {} cases; at {}",
            w.ulps,
            w.bound,
            100.0 * w.ratio,
            w.measured,
            w.input
        );
    }
}

// ---------------------------------------------------------------------------------------------------
// Generators.

/// A component in [−1, 1] · 10^[−30, 30] (mixed magnitudes within one vector).
fn component() -> impl Strategy<Value = f64> {
    (-1.0..1.0f64, -30i32..=30).prop_map(|(m, e)| m * 10f64.powi(e))
}

/// Vectors of magnitude 1e-30 … 1e30: one scale for the whole vector, or one per component.
fn vector() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![
        ((-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64), -30i32..=30).prop_map(|((x, y, z), e)| {
            let s = 10f64.powi(e);
            [x * s, y * s, z * s]
        }),
        [component(), component(), component()],
    ]
}

fn unit() -> impl Strategy<Value = [f64; 3]> {
    (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64)
        .prop_filter("not tiny", |(x, y, z)| x * x + y * y + z * z > 1e-4)
        .prop_map(|(x, y, z)| DVec3::new(x, y, z).normalize().to_array())
}

fn colour() -> impl Strategy<Value = [f64; 3]> {
    prop_oneof![[0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64], (0.0..50.0f64, 0.0..2.0f64).prop_map(|(r, g)| [r, g, 0.0])]
}

/// Shininess 1 … 10⁴, log-uniform, half of them integers.
fn shininess() -> impl Strategy<Value = f64> {
    prop_oneof![(0.0..4.0f64).prop_map(|e| 10f64.powf(e)), (0.0..4.0f64).prop_map(|e| 10f64.powf(e).round())]
}

fn v(a: [f64; 3]) -> DVec3 {
    DVec3::from_array(a)
}

/// A unit vector making dot product `t` with unit `n` (t ∈ [−1, 1]), in the plane of n and `side`.
fn at_dot(n: DVec3, side: DVec3, t: f64) -> DVec3 {
    let tangent = (side - n * side.dot(n)).normalize();
    (n * t + tangent * (1.0 - t * t).max(0.0).sqrt()).normalize()
}

/// Dot products at 0, a few ulps either side of it, and near ±1.
const AT_ZERO: [f64; 9] =
    [0.0, f64::MIN_POSITIVE, -f64::MIN_POSITIVE, 1e-300, f64::EPSILON, -f64::EPSILON, 1e-8, 1.0, -1.0];

// ---------------------------------------------------------------------------------------------------
// The functions.

fn normalize_case<V: Vector3>(input: &[f64; 3]) -> Outcome {
    let v = V::from_f64s(*input);
    let x = X3::of(v);
    let length = x.norm();
    match normalize(v) {
        Err(Degenerate::Zero) if length == 0.0 => Ok(None),
        Ok(n) if length > 0.0 => Ok(Some((abs_err(n, x.unit()) / eps::<V>(), NORMALIZE_BOUND))),
        other => Err(format!("{other:?} for a vector of length {:e}", length.hi())),
    }
}

fn normalize_adversarial() -> Vec<[f64; 3]> {
    let mut cases = vec![[0.0; 3], [1e-30, 0.0, 0.0], [1e30, 1e30, 1e30], [1e30, 1e-30, 0.0], [3e-30, 4e-30, 0.0]];
    for s in [1e-30, 1e-20, 1e-10, 1.0, 1e10, 1e20, 1e30] {
        cases.push([s, s * (1.0 + f64::EPSILON), -s]);
        cases.push([s, s * 1e-8, s * 1e-16]);
    }
    cases
}

#[test]
fn normalize_is_within_its_bound() {
    check("normalize", CASES, vector(), &normalize_adversarial(), |v, p| match p {
        Precision::F64 => normalize_case::<DVec3>(v),
        Precision::F32 => normalize_case::<Vec3>(v),
    });
}

fn face_normal_case<V: Vector3>(t: &[[f64; 3]; 3]) -> Outcome {
    let [a, b, c] = t.map(V::from_f64s);
    let (d1, d2) = (X3::of(b).sub(X3::of(a)), X3::of(c).sub(X3::of(a)));
    let cross = d1.cross(d2);
    let sin = if cross.norm() == 0.0 { 0.0 } else { (cross.norm() / (d1.norm() * d2.norm())).hi() };
    let edges_finite = (b - a).to_array().iter().chain((c - a).to_array().iter()).all(|x| x.is_finite());
    match face_normal(a, b, c) {
        // In ulps of 1/sin θ, so the bound is a constant.
        Ok(n) => Ok(Some((abs_err(n, cross.unit()) / eps::<V>() * sin, FACE_NORMAL_BOUND))),
        Err(Degenerate::Zero) if sin < FACE_NORMAL_BOUND * eps::<V>() => Ok(None),
        Err(Degenerate::NonFinite) if !edges_finite => Ok(None),
        Err(e) => Err(format!("{e:?} with sin θ = {sin:e}")),
    }
}

/// Random triangles: arbitrary (1e±30 vectors), needles (one edge 1e-12 … 1e-3 of the others), nearly
/// flat (C within 1e-14 … 1e-3 of line AB), and all of them translated far (cancellation in B − A).
fn triangle() -> impl Strategy<Value = [[f64; 3]; 3]> {
    let shape = prop_oneof![
        (vector(), vector(), vector()).prop_map(|(a, b, c)| [a, b, c]),
        (unit(), unit(), -12i32..=-3).prop_map(|(u, w, e)| [[0.0; 3], (v(u) * 10f64.powi(e)).to_array(), w]),
        (unit(), unit(), -14i32..=-3).prop_map(|(u, w, e)| [
            [0.0; 3],
            u,
            (v(u) * 0.5 + v(w) * 10f64.powi(e)).to_array()
        ]),
    ];
    (shape, prop_oneof![Just(0.0), (-30i32..=30).prop_map(|e| 10f64.powi(e))], unit())
        .prop_map(|(t, s, dir)| t.map(|p| (v(p) + v(dir) * s * 1e3).to_array()))
}

fn face_normal_adversarial() -> Vec<[[f64; 3]; 3]> {
    let mut cases = vec![];
    for s in [1e-30, 1e-20, 1.0, 1e20, 1e30] {
        cases.push([[0.0; 3], [s, 0.0, 0.0], [0.0, s, 0.0]]);
        // A needle: C − A nearly parallel to B − A.
        cases.push([[s, s, s], [2.0 * s, s, s], [3.0 * s, s * (1.0 + 1e-9), s]]);
    }
    for t in [1e6, 1e12, 1e15] {
        // A unit triangle translated far: B − A cancels all but a few digits.
        cases.push([[t, t, -t], [t + 1.0, t, -t], [t, t + 1.0, -t]]);
    }
    cases.push([[0.0; 3], [1.0, 0.0, 0.0], [2.0, 0.0, 0.0]]); // collinear
    cases.push([[1.0, 2.0, 3.0]; 3]); // repeated
    cases
}

#[test]
fn face_normal_is_within_its_bound() {
    check("face_normal", CASES, triangle(), &face_normal_adversarial(), |t, p| match p {
        Precision::F64 => face_normal_case::<DVec3>(t),
        Precision::F32 => face_normal_case::<Vec3>(t),
    });
}

fn normal_matrix_case<M: Matrix3>(cols: &[[f64; 3]; 3]) -> Outcome {
    let [c0, c1, c2] = cols.map(<M::Vector as Vector3>::from_f64s);
    let m = M::from_cols(c0, c1, c2);
    let x = [X3::of(c0), X3::of(c1), X3::of(c2)];
    let det = x[0].dot(x[1].cross(x[2]));
    let norms = x.map(|c| c.norm());
    let r = if det == 0.0 { 0.0 } else { (det.abs() / (norms[0] * norms[1] * norms[2])).hi() };
    let threshold = SINGULARITY_THRESHOLD * eps::<M::Vector>();
    // The domain of the bound: M/s (s its largest entry) has a determinant that is a normal number of
    // the type with 24 bits to spare, so no cofactor product underflows. Outside it (column lengths
    // more than ~1e37 apart in f32, diag(1e-30, 1, 1e30) say) the documented result is the refusal,
    // or a finite K.
    let s =
        cols.iter().flatten().map(|&x| <M::Vector as Vector3>::Real::from_f64(x).to_f64().abs()).fold(0.0, f64::max);
    if !in_range::<M::Vector>((det / (Dd::from(s) * s * s)).hi() / 2f64.powi(24)) {
        return match normal_matrix(m) {
            Ok(k) if !(0..3).all(|j| k.col(j).to_array().iter().all(|x| x.is_finite())) => Err(format!("{k:?}")),
            _ => Ok(None),
        };
    }
    match normal_matrix(m) {
        Err(_) if r <= 1.01 * threshold => Ok(None),
        Err(e) => Err(format!("refused a matrix with r = {r:e}: {e}")),
        Ok(_) if r < 0.99 * threshold => Err(format!("accepted a matrix with r = {r:e}")),
        Ok(k) => {
            let mut ulps = 0.0f64;
            for j in 0..3 {
                let (b, c) = (x[(j + 1) % 3], x[(j + 2) % 3]);
                let exact = b.cross(c).scale(div(Dd::from(1.0), det));
                let s = (norms[(j + 1) % 3] * norms[(j + 2) % 3] / det.abs()).hi();
                ulps = ulps.max(abs_err(k.col(j), exact) / (eps::<M::Vector>() * s));
            }
            Ok(Some((ulps, normal_matrix_bound(r))))
        }
    }
}

/// Rotation × non-uniform scale (1e-4 … 1e4 per axis), random entries, and near-singular columns
/// (c = αa + βb + 10^k d), all scaled by 10^[−30, 30].
fn matrix() -> impl Strategy<Value = [[f64; 3]; 3]> {
    let shape = prop_oneof![
        (unit(), -3.2..3.2f64, [-4.0..4.0f64, -4.0..4.0f64, -4.0..4.0f64]).prop_map(|(axis, angle, e)| {
            let m = DMat3::from_axis_angle(v(axis), angle) * DMat3::from_diagonal(v(e.map(|e| 10f64.powf(e))));
            m.to_cols_array_2d()
        }),
        [
            [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64],
            [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64],
            [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64]
        ],
        (unit(), unit(), unit(), -1.0..1.0f64, -1.0..1.0f64, -16.0..-1.0f64)
            .prop_map(|(a, b, d, al, be, k)| { [a, b, (v(a) * al + v(b) * be + v(d) * 10f64.powf(k)).to_array()] }),
    ];
    (shape, -30i32..=30).prop_map(|(m, e)| m.map(|c| c.map(|x| x * 10f64.powi(e))))
}

fn normal_matrix_adversarial() -> Vec<[[f64; 3]; 3]> {
    let diag = |x: f64, y: f64, z: f64| [[x, 0.0, 0.0], [0.0, y, 0.0], [0.0, 0.0, z]];
    let mut cases =
        vec![diag(1e-4, 1.0, 1e4), diag(1e-30, 1e-30, 1e-30), diag(1e30, 1e30, 1e30), diag(1e-30, 1.0, 1e30)];
    for t in [1e-3, 1e-6, 1e-9, 1e-12, 1e-13, 1e-14] {
        cases.push([[1.0, 0.0, 0.0], [1.0, t, 0.0], [0.0, 0.0, 1.0]]);
    }
    cases.push(diag(1.0, 0.0, 1.0));
    cases
}

#[test]
fn normal_matrix_is_within_its_bound() {
    check("normal_matrix", CASES, matrix(), &normal_matrix_adversarial(), |m, p| match p {
        Precision::F64 => normal_matrix_case::<DMat3>(m),
        Precision::F32 => normal_matrix_case::<Mat3>(m),
    });
}

fn reflect_case<V: Vector3>((l, n): &([f64; 3], [f64; 3])) -> Outcome {
    let (l, n) = (V::from_f64s(*l), V::from_f64s(*n));
    let (xl, xn) = (X3::of(l), X3::of(n));
    let exact = xn.scale(Dd::from(2.0) * xl.dot(xn)).sub(xl);
    Ok(Some((abs_err(reflect_about(l, n), exact) / eps::<V>(), REFLECT_BOUND)))
}

/// (l, n) pairs with l·n at 0, a few ulps either side, ±1, and near-cancellation.
fn grazing_pairs() -> Vec<([f64; 3], [f64; 3])> {
    let n = DVec3::new(0.3, -0.5, 0.8).normalize();
    let mut cases: Vec<_> = AT_ZERO.iter().map(|&t| (at_dot(n, DVec3::X, t).to_array(), n.to_array())).collect();
    cases.push((DVec3::Z.to_array(), DVec3::Z.to_array()));
    cases.push(((-DVec3::Z).to_array(), DVec3::Z.to_array()));
    cases
}

fn pair() -> impl Strategy<Value = ([f64; 3], [f64; 3])> {
    prop_oneof![
        (unit(), unit()),
        (unit(), unit(), prop::sample::select(AT_ZERO.to_vec()))
            .prop_map(|(n, side, t)| (at_dot(v(n), v(side), t).to_array(), n)),
    ]
}

#[test]
fn reflect_about_is_within_its_bound() {
    check("reflect_about", CASES, pair(), &grazing_pairs(), |c, p| match p {
        Precision::F64 => reflect_case::<DVec3>(c),
        Precision::F32 => reflect_case::<Vec3>(c),
    });
}

type LambertCase = ([f64; 3], [f64; 3], ([f64; 3], [f64; 3]));

fn lambert_case<V: Vector3>((c_l, c_m, (l, n)): &LambertCase) -> Outcome {
    let (c_l, c_m, l, n) = (V::from_f64s(*c_l), V::from_f64s(*c_m), V::from_f64s(*l), V::from_f64s(*n));
    let got = lambert(c_l, c_m, n, l).to_array();
    let cos = X3::of(n).dot(X3::of(l)).max(Dd::from(0.0));
    let mut ulps = 0.0f64;
    for (ch, &g) in got.iter().enumerate() {
        let c = Dd::from(c_l.to_array()[ch].to_f64()) * Dd::from(c_m.to_array()[ch].to_f64());
        let err = (Dd::from(g.to_f64()) - c * cos).abs().hi();
        if c == 0.0 {
            if err != 0.0 {
                return Err(format!("channel {ch} is {g:?} with C_l C_m = 0"));
            }
        } else {
            ulps = ulps.max(err / (eps::<V>() * c.hi()));
        }
    }
    Ok(Some((ulps, LAMBERT_BOUND)))
}

#[test]
fn lambert_is_within_its_bound() {
    let adversarial: Vec<LambertCase> =
        grazing_pairs().into_iter().map(|p| ([1.0, 0.5, 0.0], [0.7, 1.0, 1.0], p)).collect();
    check("lambert", CASES, (colour(), colour(), pair()), &adversarial, |c, p| match p {
        Precision::F64 => lambert_case::<DVec3>(c),
        Precision::F32 => lambert_case::<Vec3>(c),
    });
}

/// (C_l, C_m, n, l, e, shininess).
type PhongCase = ([f64; 3], [f64; 3], [f64; 3], [f64; 3], [f64; 3], f64);

fn phong_case<V: Vector3>(&(c_l, c_m, n, l, e, shininess): &PhongCase) -> Outcome {
    let [c_l, c_m, n, l, e] = [c_l, c_m, n, l, e].map(V::from_f64s);
    let sh = V::Real::from_f64(shininess);
    let got = phong_specular(c_l, c_m, n, l, e, sh);
    let (xn, xl, xe) = (X3::of(n), X3::of(l), X3::of(e));
    let nl = xn.dot(xl);
    let r = xn.scale(Dd::from(2.0) * nl).sub(xl);
    specular_outcome(got, c_l, c_m, nl, r.dot(xe), sh.to_f64(), PHONG_BOUND)
}

/// The verdict on a specular term `got` = [n·l > 0] C_l ⊙ C_m · max(x, 0)ⁿ, given the exact n·l and x
/// (r·e or n·h): its error in ulps of S = C_l C_m (n x₊'ⁿ⁻¹ + x₊ⁿ), x₊' = x₊ + `bound` ε (x̂'s own
/// error is below `bound` ε, so ξ ≤ x₊' in the mean value theorem), either side of the guard where
/// |n·l| ≤ 2ε, and the type's smallest normal number allowed on top where x̂ⁿ underflows.
fn specular_outcome<V: Vector3>(got: V, c_l: V, c_m: V, nl: Dd, x: Dd, sh: f64, bound: f64) -> Outcome {
    let x = x.max(Dd::from(0.0));
    let lit = pow(x, sh);
    let ambiguous = nl.abs().hi() <= 2.0 * eps::<V>();
    let slope = sh * (x.hi() + bound * eps::<V>()).powf(sh - 1.0) + lit.hi();
    let mut ulps = 0.0f64;
    for (ch, &g) in got.to_array().iter().enumerate() {
        let c = Dd::from(c_l.to_array()[ch].to_f64()) * Dd::from(c_m.to_array()[ch].to_f64());
        let g = Dd::from(g.to_f64());
        let on = (g - c * lit).abs().hi();
        let err = if ambiguous {
            on.min(g.abs().hi())
        } else if nl > 0.0 {
            on
        } else {
            g.abs().hi()
        };
        let err = (err - tiny::<V>()).max(0.0);
        if c == 0.0 || slope == 0.0 {
            if err != 0.0 {
                return Err(format!("channel {ch} is {} where the exact value is 0", g.hi()));
            }
        } else {
            ulps = ulps.max(err / (eps::<V>() * c.hi() * slope));
        }
    }
    Ok(Some((ulps, bound)))
}

/// Geometry for the specular term: random; n·l at and near 0 (the guard); r·e at and near 0 (the
/// clamp); r·e = 1 − 10^−k (the peak, where a high exponent amplifies x's error n-fold).
fn phong_geometry() -> impl Strategy<Value = ([f64; 3], [f64; 3], [f64; 3])> {
    let at = prop::sample::select(AT_ZERO.to_vec());
    prop_oneof![
        (unit(), unit(), unit()),
        (unit(), unit(), unit(), at.clone()).prop_map(|(n, side, e, t)| (n, at_dot(v(n), v(side), t).to_array(), e)),
        (unit(), unit(), unit(), at).prop_map(|(n, side, side2, t)| {
            let l = at_dot(v(n), v(side), 0.6);
            let r = reflect_about(l, v(n));
            (n, l.to_array(), at_dot(r, v(side2), t).to_array())
        }),
        (unit(), unit(), unit(), 1.0..16.0f64).prop_map(|(n, side, side2, k)| {
            let l = at_dot(v(n), v(side), 0.6);
            let r = reflect_about(l, v(n));
            (n, l.to_array(), at_dot(r, v(side2), 1.0 - 10f64.powf(-k)).to_array())
        }),
    ]
}

fn phong_adversarial() -> Vec<PhongCase> {
    let (c, n) = ([1.0, 0.5, 0.25], DVec3::Z);
    let l = at_dot(n, DVec3::X, 0.6);
    let r = reflect_about(l, n);
    let mut cases = vec![];
    for sh in [1.0, 2.0, 40.0, 200.0, 1e3, 1e4, 9999.5] {
        for t in AT_ZERO.iter().chain(&[1.0 - 1e-12, 1.0 - 1e-6, 1.0 - f64::EPSILON]) {
            cases.push((c, c, n.to_array(), l.to_array(), at_dot(r, DVec3::Y, *t).to_array(), sh));
        }
        for t in AT_ZERO {
            // The guard: l at n·l = t, e along the would-be highlight.
            let l = at_dot(n, DVec3::X, t);
            cases.push((c, c, n.to_array(), l.to_array(), reflect_about(l, n).to_array(), sh));
        }
    }
    cases
}

#[test]
fn phong_specular_is_within_its_bound() {
    let strategy =
        (colour(), colour(), phong_geometry(), shininess()).prop_map(|(cl, cm, (n, l, e), sh)| (cl, cm, n, l, e, sh));
    check("phong_specular", CASES, strategy, &phong_adversarial(), |c, p| match p {
        Precision::F64 => phong_case::<DVec3>(c),
        Precision::F32 => phong_case::<Vec3>(c),
    });
}

fn blinn_case<V: Vector3>(&(c_l, c_m, n, l, e, shininess): &PhongCase) -> Outcome {
    let [c_l, c_m, n, l, e] = [c_l, c_m, n, l, e].map(V::from_f64s);
    let sh = V::Real::from_f64(shininess);
    let got = blinn_phong_specular(c_l, c_m, n, l, e, sh);
    let (xn, xl, xe) = (X3::of(n), X3::of(l), X3::of(e));
    // h = (l + e) / |l + e| exactly, zero where l = −e exactly (as `normalize_or_zero`).
    let h = xl.add(xe).unit();
    specular_outcome(got, c_l, c_m, xn.dot(xl), xn.dot(h), sh.to_f64(), BLINN_BOUND)
}

/// l and e = its mirror image about the unit h at l·h = c > 0: l + e = 2c h, so the half vector is h
/// (to the rounding of e).
fn about_half_vector(h: DVec3, side: DVec3, c: f64) -> ([f64; 3], [f64; 3]) {
    let l = at_dot(h, side, c);
    (l.to_array(), reflect_about(l, h).to_array())
}

/// Geometry for Blinn's term: random; n·l at and near 0 (the guard); n·h at and near 0 (the clamp);
/// n·h = 1 − 10^−k (h nearly n, the peak, where a high exponent amplifies x's error n-fold); and e → −l
/// (|l + e| ≈ √2 · 10^(−k/2) down to exactly 0, where h degenerates), with l lit.
fn blinn_geometry() -> impl Strategy<Value = ([f64; 3], [f64; 3], [f64; 3])> {
    let at = prop::sample::select(AT_ZERO.to_vec());
    prop_oneof![
        (unit(), unit(), unit()),
        (unit(), unit(), unit(), at.clone()).prop_map(|(n, side, e, t)| (n, at_dot(v(n), v(side), t).to_array(), e)),
        (unit(), unit(), unit(), at, 0.05..1.0f64).prop_map(|(n, side, side2, t, c)| {
            let (l, e) = about_half_vector(at_dot(v(n), v(side), t), v(side2), c);
            (n, l, e)
        }),
        (unit(), unit(), unit(), 1.0..16.0f64, 0.05..1.0f64).prop_map(|(n, side, side2, k, c)| {
            let (l, e) = about_half_vector(at_dot(v(n), v(side), 1.0 - 10f64.powf(-k)), v(side2), c);
            (n, l, e)
        }),
        (unit(), unit(), unit(), 0.0..17.0f64, 0.02..1.0f64).prop_map(|(n, side, side2, k, t)| {
            let l = at_dot(v(n), v(side), t);
            (n, l.to_array(), at_dot(-l, v(side2), 1.0 - 10f64.powf(-k)).to_array())
        }),
    ]
}

fn blinn_adversarial() -> Vec<PhongCase> {
    let (c, n) = ([1.0, 0.5, 0.25], DVec3::Z);
    let l = at_dot(n, DVec3::X, 0.6);
    // e = −l, and e an ulp (of f64, then of f32: 2⁻⁵³ and 2⁻²⁴ for l's components 0.8 and 0.6) from −l
    // in one component or in both: l + e is then one ulp along an axis, or along a diagonal.
    let mut near_minus_l = vec![-l];
    for ulp in [2f64.powi(-53), 2f64.powi(-24)] {
        for (dx, dz) in [(1.0, 0.0), (0.0, -1.0), (1.0, 1.0)] {
            near_minus_l.push(-l + DVec3::new(dx, 0.0, dz) * ulp);
        }
    }
    let mut cases = vec![];
    for sh in [1.0, 2.0, 40.0, 200.0, 1e3, 1e4, 9999.5] {
        let mut push = |l: DVec3, e: [f64; 3]| cases.push((c, c, n.to_array(), l.to_array(), e, sh));
        for t in AT_ZERO.iter().chain(&[1.0 - 1e-12, 1.0 - 1e-6, 1.0 - f64::EPSILON]) {
            // The clamp and the peak: h at n·h = t, in the plane of n and l (l·h = 0.8 √(1 − t²)) and
            // across it (l·h = 0.6 t: as t → 0, e → −l and h degenerates too).
            for side in [DVec3::X, DVec3::Y] {
                let h = at_dot(n, side, *t);
                push(l, reflect_about(l, h).to_array());
            }
        }
        for t in AT_ZERO {
            // The guard: l at n·l = t, e its mirror image (h = n, the peak) and e = n.
            let l = at_dot(n, DVec3::X, t);
            push(l, reflect_about(l, n).to_array());
            push(l, n.to_array());
        }
        for k in [0.0, 2.0, 4.0, 8.0, 12.0, 14.0, 15.0, 16.0, 17.0] {
            // Grazing: e → −l, |l + e| ≈ √2 · 10^(−k/2), exactly 0 at k = 17 (1 − 10⁻¹⁷ rounds to 1).
            push(l, at_dot(-l, DVec3::Y, 1.0 - 10f64.powf(-k)).to_array());
        }
        for &e in &near_minus_l {
            push(l, e.to_array());
        }
    }
    cases
}

#[test]
fn blinn_phong_specular_is_within_its_bound() {
    let strategy =
        (colour(), colour(), blinn_geometry(), shininess()).prop_map(|(cl, cm, (n, l, e), sh)| (cl, cm, n, l, e, sh));
    check("blinn_phong", CASES, strategy, &blinn_adversarial(), |c, p| match p {
        Precision::F64 => blinn_case::<DVec3>(c),
        Precision::F32 => blinn_case::<Vec3>(c),
    });
}

/// Whether a non-zero exact intermediate value is a normal number of `V`'s type (the bounds assume no
/// underflow or overflow).
fn in_range<V: Vector3>(x: f64) -> bool {
    let max = if eps::<V>() == f64::EPSILON { f64::MAX } else { f64::from(f32::MAX) };
    x == 0.0 || (tiny::<V>()..=max).contains(&x.abs())
}

fn attenuation_case<V: Vector3>(&(k, d): &([f64; 3], f64)) -> Outcome {
    let k = k.map(V::Real::from_f64);
    let d = V::Real::from_f64(d);
    let got = attenuation(k, d).to_f64();
    let [kc, kl, kq] = k.map(|k| Dd::from(k.to_f64()));
    let xd = Dd::from(d.to_f64());
    let terms = [kl * xd, xd * xd, kq * xd * xd];
    let denominator = kc + terms[0] + terms[2];
    let exact = div(Dd::from(1.0), denominator);
    let valid = terms.iter().chain([&denominator, &exact]).all(|t| in_range::<V>(t.hi()));
    if !valid || denominator == 0.0 {
        return if got.is_nan() || got < 0.0 { Err(format!("attenuation {got} outside its domain")) } else { Ok(None) };
    }
    Ok(Some(((Dd::from(got) - exact).abs().hi() / (eps::<V>() * exact.hi()), ATTENUATION_BOUND)))
}

/// Coefficients 0, 0 … 2 or 10^[−6, 6] (not all zero); distances 1e-30 … 1e30 and 0 … 100.
fn attenuation_strategy() -> impl Strategy<Value = ([f64; 3], f64)> {
    let coefficient = prop_oneof![Just(0.0), 0.0..2.0f64, (-6i32..=6).prop_map(|e| 10f64.powi(e))];
    let distance = prop_oneof![(-30i32..=30, 1.0..10.0f64).prop_map(|(e, m)| m * 10f64.powi(e)), 0.0..100.0f64];
    ([coefficient.clone(), coefficient.clone(), coefficient], distance)
        .prop_filter("not [0, 0, 0]", |(k, _)| k.iter().any(|&x| x > 0.0))
}

#[test]
fn attenuation_is_within_its_bound() {
    let strategy = attenuation_strategy();
    let mut adversarial = vec![];
    for k in [[0.0, 1.0, 0.0], [0.0, 0.0, 1.0], [1.0, 0.5, 0.25], [1e-6, 1e-3, 1e3]] {
        for d in [0.0, 1e-30, 1e-20, 1e-10, 1e-5, 1.0, 1e5, 1e10, 1e15, 1e20, 1e30] {
            adversarial.push((k, d));
        }
    }
    check("attenuation", CASES, strategy, &adversarial, |c, p| match p {
        Precision::F64 => attenuation_case::<DVec3>(c),
        Precision::F32 => attenuation_case::<Vec3>(c),
    });
}

#[test]
fn attenuation_of_a_light_on_the_surface_is_infinite_and_shade_then_adds_nothing() {
    // The documented value for the invalid input d = 0 with kc = 0: ∞ (1/0), in both precisions ...
    assert_eq!(attenuation([0.0f64, 1.0, 0.0], 0.0), f64::INFINITY);
    assert_eq!(attenuation([0.0f32, 0.0, 1.0], 0.0), f32::INFINITY);
    // ... and shade's: the light exactly at p has no direction, so it adds nothing (not 0 · ∞ = NaN).
    let light = Light {
        source: LightSource::Positional { position: Vec3::new(1e6, -1e6, -1e6), attenuation: [0.0, 1.0, 0.0] },
        diffuse: Vec3::ONE,
        specular: Vec3::ONE,
    };
    let m = Material { ambient: Vec3::splat(0.5), diffuse: Vec3::ONE, specular: Vec3::ONE, shininess: 1e4 };
    for model in ReflectionModel::ALL {
        let c = shade(Vec3::new(1e6, -1e6, -1e6), Vec3::Z, Vec3::splat(0.1), &[light], &m, model, Terms::ALL);
        assert_eq!(c, Vec3::splat(0.05), "{model}");
    }
}

/// One light of a shade case: positional (Some(k)) at `at`, or directional along `at`.
type ShadeLight = ([f64; 3], Option<[f64; 3]>, [f64; 3], [f64; 3]);
/// (p, n, I_a, lights, [C_a, C_d, C_s], shininess).
type ShadeCase = ([f64; 3], [f64; 3], [f64; 3], Vec<ShadeLight>, [[f64; 3]; 3], f64);

fn shade_case<V: Vector3>(case: &ShadeCase, model: ReflectionModel) -> Outcome {
    let (p, n, i_a, lights, [c_a, c_d, c_s], sh) = case;
    let (p, n, i_a) = (V::from_f64s(*p), V::from_f64s(*n), V::from_f64s(*i_a));
    let material = Material {
        ambient: V::from_f64s(*c_a),
        diffuse: V::from_f64s(*c_d),
        specular: V::from_f64s(*c_s),
        shininess: V::Real::from_f64(*sh),
    };
    let lights: Vec<Light<V>> = lights
        .iter()
        .map(|&(at, k, diffuse, specular)| Light {
            source: match k {
                Some(k) => {
                    LightSource::Positional { position: V::from_f64s(at), attenuation: k.map(V::Real::from_f64) }
                }
                None => LightSource::Directional { direction: V::from_f64s(at) },
            },
            diffuse: V::from_f64s(diffuse),
            specular: V::from_f64s(specular),
        })
        .collect();
    let got = shade(p, n, i_a, &lights, &material, model, Terms::ALL);
    let sh = material.shininess.to_f64();
    let eps = eps::<V>();
    // The exact colour, per channel, with every combination of guard sides for ambiguous lights; and S.
    let (xp, xn) = (X3::of(p), X3::of(n));
    let e = X3([Dd::from(0.0); 3]).sub(xp).unit();
    let ch = |v: V, i: usize| Dd::from(v.to_array()[i].to_f64());
    let mut scale = [0.0f64; 3];
    // The absolute underflow allowance: a product below the smallest normal number (x̂ⁿ, C_l C_m n·l)
    // may lose its digits before the attenuation multiplies it up.
    let mut allowance = [tiny::<V>(); 3];
    let mut options: Vec<[Dd; 3]> = vec![[0, 1, 2].map(|i| ch(material.ambient, i) * ch(i_a, i))];
    for i in 0..3 {
        scale[i] = options[0][i].hi();
    }
    for light in &lights {
        let (l, att, att_ok) = match light.source {
            LightSource::Directional { direction } => {
                (X3([Dd::from(0.0); 3]).sub(X3::of(direction)).unit(), Dd::from(1.0), true)
            }
            LightSource::Positional { position, attenuation: k } => {
                let t = X3::of(position).sub(xp);
                let d = t.norm();
                let [kc, kl, kq] = k.map(|k| Dd::from(k.to_f64()));
                let denominator = kc + kl * d + kq * d * d;
                let att = div(Dd::from(1.0), denominator);
                let terms = [kl * d, d * d, kq * d * d, denominator, att];
                (t.unit(), att, terms.iter().all(|t| in_range::<V>(t.hi())))
            }
        };
        if !att_ok {
            // Outside the bound's domain (the attenuation under- or overflows the type).
            return if got.to_array().iter().any(|c| c.to_f64().is_nan()) { Err("NaN".into()) } else { Ok(None) };
        }
        let nl = xn.dot(l);
        // The specular's x (r·e or n·h) and the bound δ on x̂'s error (module documentation): the slope
        // term of S is n x₊'ⁿ⁻¹ · δ/32ε, x₊' = x₊ + δ, so that 32ε times it bounds x̂'s contribution.
        let (x, delta, reach) = match model {
            ReflectionModel::Lambert => (Dd::from(0.0), 0.0, 0.0),
            ReflectionModel::Phong => (xn.scale(Dd::from(2.0) * nl).sub(l).dot(e), 32.0 * eps, f64::INFINITY),
            ReflectionModel::BlinnPhong => {
                // |l̂ + ê − (l + e)| ≤ 10.6ε moves h by ≤ 21.2ε / |l + e|: unbounded as l → −e, where no
                // bound beyond |x̂ − x| ≤ 2.1 holds (then x₊' reaches the cap, x̂ ≤ 1 + 8ε).
                let w = l.add(e);
                (xn.dot(w.unit()), ((8.0 + 22.0 / w.norm().hi()) * eps).min(2.1), 1.0 + 8.0 * eps)
            }
        };
        let x = x.max(Dd::from(0.0));
        let lit = pow(x, sh);
        let slope = if model.has_specular() {
            sh * (x.hi() + delta).min(reach).powf(sh - 1.0) * (delta / (32.0 * eps)) + lit.hi()
        } else {
            0.0
        };
        let sides: &[bool] = if !model.has_specular() {
            &[false]
        } else if nl.abs().hi() <= 8.0 * eps {
            &[false, true]
        } else if nl > 0.0 {
            &[true]
        } else {
            &[false]
        };
        let mut next = vec![];
        for base in &options {
            for &on in sides {
                next.push([0, 1, 2].map(|i| {
                    let diffuse = ch(light.diffuse, i) * ch(material.diffuse, i) * nl.max(Dd::from(0.0));
                    let specular =
                        if on { ch(light.specular, i) * ch(material.specular, i) * lit } else { Dd::from(0.0) };
                    base[i] + att * (diffuse + specular)
                }));
            }
        }
        options = next;
        for (i, s) in scale.iter_mut().enumerate() {
            let cd = (ch(light.diffuse, i) * ch(material.diffuse, i)).hi();
            let cs = if model.has_specular() { (ch(light.specular, i) * ch(material.specular, i)).hi() } else { 0.0 };
            *s += att.hi() * (cd + cs * slope);
            allowance[i] += tiny::<V>() * att.hi() * (cd + cs);
        }
    }
    let got = got.to_array().map(|c| Dd::from(c.to_f64()));
    if options.iter().flatten().any(|c| !in_range::<V>(c.hi() * 8.0)) {
        return if got.iter().any(|c| c.hi().is_nan()) { Err("NaN".into()) } else { Ok(None) };
    }
    let ulps = options
        .iter()
        .map(|exact| {
            (0..3)
                .map(|i| {
                    let err = ((got[i] - exact[i]).abs().hi() - allowance[i]).max(0.0);
                    if scale[i] == 0.0 {
                        if err == 0.0 {
                            0.0
                        } else {
                            f64::INFINITY
                        }
                    } else {
                        err / (eps * scale[i])
                    }
                })
                .fold(0.0, f64::max)
        })
        .fold(f64::INFINITY, f64::min);
    Ok(Some((ulps, SHADE_BOUND)))
}

fn shade_light() -> impl Strategy<Value = ShadeLight> {
    let k = [0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64].prop_filter("not [0, 0, 0]", |k| k.iter().any(|&x| x > 0.0));
    (prop::option::of(k), vector(), colour(), colour()).prop_map(|(k, at, d, s)| (at, k, d, s))
}

/// Random shading points: p anywhere (1e±30, translations far from the eye), lights positional at any
/// distance (1e-30 … 1e30 away) or directional, n·l near 0 for a quarter of them.
fn shade_strategy() -> impl Strategy<Value = ShadeCase> {
    let near = (-30i32..=2, unit()).prop_map(|(e, u)| (v(u) * 10f64.powi(e)).to_array());
    (
        vector(),
        unit(),
        colour(),
        prop::collection::vec(shade_light(), 1..=2),
        [colour(), colour(), colour()],
        shininess(),
        near,
        any::<bool>(),
    )
        .prop_map(|(p, n, i_a, mut lights, m, sh, offset, close)| {
            if close {
                // The first light near p: distance 1e-30 … 100.
                lights[0].0 = (v(p) + v(offset)).to_array();
                lights[0].1.get_or_insert([0.0, 1.0, 0.0]);
            }
            (p, n, i_a, lights, m, sh)
        })
}

fn shade_adversarial() -> Vec<ShadeCase> {
    let m = [[0.2, 0.1, 0.0], [0.8, 0.6, 0.4], [1.0, 1.0, 1.0]];
    let white = [1.0; 3];
    let mut cases = vec![];
    for t in [0.0, 1e3, 1e6, 1e9, 1e12] {
        let p = [t, -t, -t - 5.0];
        let n = DVec3::new(0.0, 0.0, 1.0);
        for d in [1e-30, 1e-12, 1e-3, 1.0, 1e6, 1e15] {
            let above = (v(p) + DVec3::new(0.6, 0.0, 0.8) * d).to_array();
            for sh in [1.0, 40.0, 1e4] {
                cases.push((p, n.to_array(), [0.1; 3], vec![(above, Some([0.0, 1.0, 0.0]), white, white)], m, sh));
            }
        }
        for s in AT_ZERO {
            let dir = -at_dot(n, DVec3::X, s);
            cases.push((p, n.to_array(), [0.1; 3], vec![(dir.to_array(), None, white, white)], m, 1e4));
        }
    }
    // l → −e, Blinn's half vector degenerating: the eye (e = +z) sees the back of a face lit from behind
    // (n·l ≈ 0.6), the light directional or 2 away, |l + e| ≈ √2 · 10^(−k/2) down to exactly 0.
    let (p, n) = ([0.0, 0.0, -5.0], at_dot(-DVec3::Z, DVec3::X, 0.6));
    for k in [0.0, 4.0, 8.0, 12.0, 14.0, 16.0, 17.0] {
        let l = at_dot(-DVec3::Z, DVec3::Y, 1.0 - 10f64.powf(-k));
        for sh in [1.0, 40.0, 1e4] {
            let at = (v(p) + l * 2.0).to_array();
            cases.push((p, n.to_array(), [0.1; 3], vec![((-l).to_array(), None, white, white)], m, sh));
            cases.push((p, n.to_array(), [0.1; 3], vec![(at, Some([1.0, 0.0, 0.0]), white, white)], m, sh));
        }
    }
    cases
}

/// Each reflection model on the same cases, so each gets its own worst error.
#[test]
fn shade_is_within_its_bound() {
    for model in ReflectionModel::ALL {
        check(&format!("shade {model}"), CASES, shade_strategy(), &shade_adversarial(), |c, p| match p {
            Precision::F64 => shade_case::<DVec3>(c, model),
            Precision::F32 => shade_case::<Vec3>(c, model),
        });
    }
}

/// The oracle's own accuracy: √a squares back to a, a quotient multiplies back to its dividend, and xⁿ
/// for a dyadic n = k/2^m raised to 2^m by repeated squaring gives x^k by `powi`, all to ~2⁻¹⁰⁰ — far
/// below the f64 ulps measured above (2⁻⁵²), so every error reported is the instantiation's.
#[test]
fn the_double_double_oracle_is_accurate_enough() {
    // twofloat's own quotient here is 1/b rounded to f64 (see `div`).
    let b = Dd::from(1.4507730601339013);
    assert!((div(Dd::from(1.0), b) * b - Dd::from(1.0)).abs().hi() < 1e-30);
    let mut runner = TestRunner::deterministic();
    runner
        .run(&(1e-30..1e30f64, 0.7..1.0f64, 1u32..1000, 0u32..12), |(a, x, k, m)| {
            let s = Dd::from(a).sqrt();
            prop_assert!(((s * s - Dd::from(a)) / Dd::from(a)).abs().hi() < 1e-30);
            // s has a non-zero low word: a double-double divisor.
            let q = div(Dd::from(x), s);
            prop_assert!(((q * s - Dd::from(x)) / Dd::from(x)).abs().hi() < 1e-30);
            let n = f64::from(k) / f64::from(1u32 << m);
            prop_assume!(n >= 1.0);
            let mut p = pow(Dd::from(x), n);
            for _ in 0..m {
                p = p * p;
            }
            let direct = Dd::from(x).powi(k as i32);
            prop_assert!(((p - direct) / direct).abs().hi() < 1e-26, "{} {}", p.hi(), direct.hi());
            Ok(())
        })
        .unwrap();
}

#[test]
#[ignore = "the heavy configuration: 100× the cases"]
fn heavy_every_function_is_within_its_bound() {
    let n = CASES * HEAVY;
    check("normalize", n, vector(), &[], |v, p| match p {
        Precision::F64 => normalize_case::<DVec3>(v),
        Precision::F32 => normalize_case::<Vec3>(v),
    });
    check("face_normal", n, triangle(), &[], |t, p| match p {
        Precision::F64 => face_normal_case::<DVec3>(t),
        Precision::F32 => face_normal_case::<Vec3>(t),
    });
    check("normal_matrix", n, matrix(), &[], |m, p| match p {
        Precision::F64 => normal_matrix_case::<DMat3>(m),
        Precision::F32 => normal_matrix_case::<Mat3>(m),
    });
    check("reflect_about", n, pair(), &[], |c, p| match p {
        Precision::F64 => reflect_case::<DVec3>(c),
        Precision::F32 => reflect_case::<Vec3>(c),
    });
    check("lambert", n, (colour(), colour(), pair()), &[], |c, p| match p {
        Precision::F64 => lambert_case::<DVec3>(c),
        Precision::F32 => lambert_case::<Vec3>(c),
    });
    check("attenuation", n, attenuation_strategy(), &[], |c, p| match p {
        Precision::F64 => attenuation_case::<DVec3>(c),
        Precision::F32 => attenuation_case::<Vec3>(c),
    });
    let strategy =
        (colour(), colour(), phong_geometry(), shininess()).prop_map(|(cl, cm, (n, l, e), sh)| (cl, cm, n, l, e, sh));
    check("phong_specular", n, strategy, &[], |c, p| match p {
        Precision::F64 => phong_case::<DVec3>(c),
        Precision::F32 => phong_case::<Vec3>(c),
    });
    let strategy =
        (colour(), colour(), blinn_geometry(), shininess()).prop_map(|(cl, cm, (n, l, e), sh)| (cl, cm, n, l, e, sh));
    check("blinn_phong", n, strategy, &[], |c, p| match p {
        Precision::F64 => blinn_case::<DVec3>(c),
        Precision::F32 => blinn_case::<Vec3>(c),
    });
    for model in ReflectionModel::ALL {
        check(&format!("shade {model}"), n, shade_strategy(), &[], |c, p| match p {
            Precision::F64 => shade_case::<DVec3>(c, model),
            Precision::F32 => shade_case::<Vec3>(c, model),
        });
    }
}
