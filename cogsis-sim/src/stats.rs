//! Statistics for comparing two arms of an experiment: the Mann–Whitney–Wilcoxon rank-sum test
//! (two-sided), the Vargha–Delaney effect size A and a seeded bootstrap interval for A.
//!
//! The test follows R's `wilcox.test(x, y)` defaults (and agrees with scipy's
//! `mannwhitneyu(x, y, alternative="two-sided")` wherever scipy makes the same choice of
//! method):
//!
//! - **exact** null distribution of U when both samples have fewer than 50 values and there are
//!   no ties (R's rule; scipy's `method="auto"` switches to the normal approximation as soon as
//!   both samples exceed 8 values, so for 9 to 49 values without ties compare against scipy's
//!   `method="exact"`);
//! - otherwise the **normal approximation** with the tie correction of the variance and a
//!   continuity correction of ½.
//!
//! All functions reject empty samples and NaN or infinite values with a [`StatsError`] instead
//! of panicking.
//!
//! ```
//! use cogsis_sim::stats::{mann_whitney, vargha_delaney_a, Method};
//! let cdm = [10.0, 11.0, 12.0, 13.0, 14.0, 15.0];
//! let threshold = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
//! let t = mann_whitney(&cdm, &threshold)?;
//! assert_eq!(t.method, Method::Exact);
//! assert!((t.p - 0.0021645021645021645).abs() < 1e-12); // scipy 1.17 / R
//! assert_eq!(vargha_delaney_a(&cdm, &threshold)?, 1.0);
//! # Ok::<(), cogsis_sim::stats::StatsError>(())
//! ```

use core::fmt;

use rand_core::{Rng, SeedableRng};
use rand_pcg::Pcg64;
use serde::{Deserialize, Serialize};

/// Samples below this size on both sides (and without ties) get the exact test, as in R.
pub const EXACT_LIMIT: usize = 50;

/// What was wrong with the input of a statistics function.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[non_exhaustive]
pub enum StatsErrorKind {
    /// One of the samples is empty.
    EmptySample,
    /// A value is NaN or infinite.
    NonFinite,
    /// A parameter (confidence level, number of resamples) is out of range.
    BadParameter,
}

/// An error of the statistics functions: its [`kind`](StatsError::kind) and a message.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StatsError {
    kind: StatsErrorKind,
    what: &'static str,
}

impl StatsError {
    fn new(kind: StatsErrorKind, what: &'static str) -> Self {
        StatsError { kind, what }
    }

    /// The kind of error.
    pub fn kind(&self) -> StatsErrorKind {
        self.kind
    }
}

impl fmt::Display for StatsError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.what)
    }
}

impl std::error::Error for StatsError {}

/// How the p-value of a [`MannWhitney`] result was computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// The exact null distribution of U (no ties, both samples smaller than [`EXACT_LIMIT`]).
    Exact,
    /// The normal approximation with tie and continuity correction.
    Normal,
}

/// The result of the two-sided Mann–Whitney–Wilcoxon test.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MannWhitney {
    /// U of the first sample: the number of pairs (x, y) with x > y, ties counted ½ (R's `W`,
    /// scipy's `statistic`).
    pub u: f64,
    /// The two-sided p-value, in `[0, 1]`. When every value of both samples is equal the test
    /// is undefined (R and scipy give NaN); it is reported as 1 (no evidence of a difference).
    pub p: f64,
    /// How `p` was computed.
    pub method: Method,
}

fn check(x: &[f64], y: &[f64]) -> Result<(), StatsError> {
    if x.is_empty() || y.is_empty() {
        return Err(StatsError::new(
            StatsErrorKind::EmptySample,
            "both samples need at least one value",
        ));
    }
    if x.iter().chain(y).any(|v| !v.is_finite()) {
        return Err(StatsError::new(
            StatsErrorKind::NonFinite,
            "samples must not contain NaN or infinite values",
        ));
    }
    Ok(())
}

/// U of `x` (ties ½) and the tie term Σ(t³ − t) over groups of equal values, from midranks of
/// the pooled sample. `pooled` is scratch space (cleared and refilled).
fn rank_u(x: &[f64], y: &[f64], pooled: &mut Vec<(f64, bool)>) -> (f64, f64) {
    pooled.clear();
    pooled.extend(x.iter().map(|&v| (v, true)));
    pooled.extend(y.iter().map(|&v| (v, false)));
    pooled.sort_unstable_by(|a, b| a.0.total_cmp(&b.0));
    let mut rank_sum_x = 0.0;
    let mut ties = 0.0;
    let mut i = 0;
    while i < pooled.len() {
        let mut j = i + 1;
        while j < pooled.len() && pooled[j].0 == pooled[i].0 {
            j += 1;
        }
        // Ranks i+1 ..= j share the midrank.
        let mid = (i + 1 + j) as f64 / 2.0;
        let in_x = pooled[i..j].iter().filter(|p| p.1).count() as f64;
        rank_sum_x += mid * in_x;
        let t = (j - i) as f64;
        ties += t * t * t - t;
        i = j;
    }
    let n1 = x.len() as f64;
    (rank_sum_x - n1 * (n1 + 1.0) / 2.0, ties)
}

/// P(U ≤ u) under the null hypothesis for samples of sizes `m` and `n`, no ties, by the
/// recursion P_{m,n}(u) = m/(m+n) P_{m−1,n}(u − n) + n/(m+n) P_{m,n−1}(u), in probabilities
/// (all terms positive, so no cancellation).
fn exact_cdf(m: usize, n: usize, u: usize) -> f64 {
    // prev[j] is the pmf for (i-1, j), cur[j] for (i, j); pmfs indexed by U in 0..=i*j.
    let mut prev: Vec<Vec<f64>> = (0..=n).map(|_| vec![1.0]).collect();
    for i in 1..=m {
        let mut cur: Vec<Vec<f64>> = Vec::with_capacity(n + 1);
        cur.push(vec![1.0]);
        for j in 1..=n {
            let len = i * j + 1;
            let mut pmf = vec![0.0; len];
            let wi = i as f64 / (i + j) as f64;
            let wj = j as f64 / (i + j) as f64;
            // From (i-1, j): the largest value is an x, which beats all j values of y.
            for (k, &p) in prev[j].iter().enumerate() {
                if let Some(slot) = pmf.get_mut(k + j) {
                    *slot += wi * p;
                }
            }
            // From (i, j-1): the largest value is a y, which adds nothing to U.
            for (k, &p) in cur[j - 1].iter().enumerate() {
                if let Some(slot) = pmf.get_mut(k) {
                    *slot += wj * p;
                }
            }
            cur.push(pmf);
        }
        prev = cur;
    }
    prev.get(n)
        .map(|pmf| pmf.iter().take(u + 1).sum::<f64>())
        .unwrap_or(1.0)
        .min(1.0)
}

/// Upper tail of the standard normal distribution.
fn normal_sf(z: f64) -> f64 {
    0.5 * libm::erfc(z / core::f64::consts::SQRT_2)
}

/// The two-sided Mann–Whitney–Wilcoxon rank-sum test of `x` against `y` (see the module doc
/// for the choice of method).
///
/// # Errors
/// [`StatsErrorKind::EmptySample`] or [`StatsErrorKind::NonFinite`].
pub fn mann_whitney(x: &[f64], y: &[f64]) -> Result<MannWhitney, StatsError> {
    check(x, y)?;
    let (n1, n2) = (x.len(), y.len());
    let mut pooled = Vec::with_capacity(n1 + n2);
    let (u, ties) = rank_u(x, y, &mut pooled);
    let mn = (n1 * n2) as f64;
    if ties == 0.0 && n1 < EXACT_LIMIT && n2 < EXACT_LIMIT {
        // Without ties U is an integer.
        let u_int = u.round() as usize;
        let p = if u > mn / 2.0 {
            // P(U >= u) = 1 - P(U <= u - 1)
            1.0 - exact_cdf(n1, n2, u_int.saturating_sub(1))
        } else {
            exact_cdf(n1, n2, u_int)
        };
        return Ok(MannWhitney {
            u,
            p: (2.0 * p).clamp(0.0, 1.0),
            method: Method::Exact,
        });
    }
    let n = (n1 + n2) as f64;
    let var = mn / 12.0 * ((n + 1.0) - ties / (n * (n - 1.0)));
    let p = if var <= 0.0 {
        1.0
    } else {
        let d = u - mn / 2.0;
        let z = (d - 0.5 * d.signum()) / var.sqrt();
        (2.0 * normal_sf(z.abs())).clamp(0.0, 1.0)
    };
    Ok(MannWhitney {
        u,
        p,
        method: Method::Normal,
    })
}

/// The Vargha–Delaney effect size A = P(X > Y) + ½ P(X = Y) for a value X drawn from `x` and
/// Y from `y`: 0.5 is no effect, 1 means every x beats every y. (Vargha & Delaney 2000 call
/// 0.56, 0.64 and 0.71 small, medium and large effects.)
///
/// # Errors
/// [`StatsErrorKind::EmptySample`] or [`StatsErrorKind::NonFinite`].
pub fn vargha_delaney_a(x: &[f64], y: &[f64]) -> Result<f64, StatsError> {
    check(x, y)?;
    let mut pooled = Vec::with_capacity(x.len() + y.len());
    let (u, _) = rank_u(x, y, &mut pooled);
    Ok(u / (x.len() * y.len()) as f64)
}

/// Settings of [`bootstrap_a`].
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Bootstrap {
    /// Number of bootstrap resamples (at least 1).
    pub resamples: usize,
    /// Confidence level in (0, 1), e.g. 0.95.
    pub level: f64,
    /// Seed of the resampling generator (PCG-64).
    pub seed: u64,
}

impl Default for Bootstrap {
    /// 2,000 resamples, 95 %, seed 0.
    fn default() -> Self {
        Bootstrap {
            resamples: 2000,
            level: 0.95,
            seed: 0,
        }
    }
}

/// Uniform index in `0..n` (n ≥ 1) by a widening multiply; the bias is below n / 2⁶⁴.
fn index(rng: &mut Pcg64, n: usize) -> usize {
    ((u128::from(rng.next_u64()) * n as u128) >> 64) as usize
}

/// Quantile of sorted data with linear interpolation between order statistics (R type 7,
/// numpy's default).
fn quantile_sorted(sorted: &[f64], q: f64) -> f64 {
    if sorted.is_empty() {
        return f64::NAN;
    }
    let h = (sorted.len() - 1) as f64 * q.clamp(0.0, 1.0);
    let lo = h.floor() as usize;
    let hi = (lo + 1).min(sorted.len() - 1);
    let (a, b) = (sorted[lo], sorted[hi]);
    a + (h - lo as f64) * (b - a)
}

/// A percentile bootstrap interval for the Vargha–Delaney A of `x` against `y`: both samples
/// are resampled with replacement, each on its own (stratified), `settings.resamples` times;
/// the interval runs between the (1 − level)/2 and (1 + level)/2 quantiles of the resampled A
/// (linear interpolation). The same seed gives the same interval.
///
/// # Errors
/// [`StatsErrorKind::EmptySample`], [`StatsErrorKind::NonFinite`], or
/// [`StatsErrorKind::BadParameter`] for zero resamples or a level outside (0, 1).
pub fn bootstrap_a(x: &[f64], y: &[f64], settings: Bootstrap) -> Result<[f64; 2], StatsError> {
    check(x, y)?;
    if settings.resamples == 0 {
        return Err(StatsError::new(
            StatsErrorKind::BadParameter,
            "the bootstrap needs at least one resample",
        ));
    }
    if !(settings.level > 0.0 && settings.level < 1.0) {
        return Err(StatsError::new(
            StatsErrorKind::BadParameter,
            "the confidence level must lie strictly between 0 and 1",
        ));
    }
    let mut rng = Pcg64::seed_from_u64(settings.seed);
    let (mut bx, mut by) = (vec![0.0; x.len()], vec![0.0; y.len()]);
    let mut pooled = Vec::with_capacity(x.len() + y.len());
    let mn = (x.len() * y.len()) as f64;
    let mut stats = Vec::with_capacity(settings.resamples);
    for _ in 0..settings.resamples {
        for v in bx.iter_mut() {
            *v = x.get(index(&mut rng, x.len())).copied().unwrap_or(0.0);
        }
        for v in by.iter_mut() {
            *v = y.get(index(&mut rng, y.len())).copied().unwrap_or(0.0);
        }
        let (u, _) = rank_u(&bx, &by, &mut pooled);
        stats.push(u / mn);
    }
    stats.sort_unstable_by(f64::total_cmp);
    let tail = (1.0 - settings.level) / 2.0;
    Ok([
        quantile_sorted(&stats, tail),
        quantile_sorted(&stats, 1.0 - tail),
    ])
}

/// How two samples differ, as every experiment reports it: the Mann-Whitney p, Vargha and
/// Delaney's A and A's bootstrap interval (the default resamples and level, seeded).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Effect {
    /// The Mann-Whitney test (its two-sided p and how it was computed).
    pub mann_whitney: MannWhitney,
    /// A: the chance that a value of the first sample exceeds one of the second.
    pub a: f64,
    /// A's 95 % bootstrap interval.
    pub a_ci95: [f64; 2],
}

/// [`Effect`] of `x` against `y`, the bootstrap seeded with `seed`.
///
/// # Errors
/// As [`mann_whitney`], [`vargha_delaney_a`] and [`bootstrap_a`].
pub fn effect(x: &[f64], y: &[f64], seed: u64) -> Result<Effect, StatsError> {
    Ok(Effect {
        mann_whitney: mann_whitney(x, y)?,
        a: vargha_delaney_a(x, y)?,
        a_ci95: bootstrap_a(
            x,
            y,
            Bootstrap {
                seed,
                ..Bootstrap::default()
            },
        )?,
    })
}

/// The median of `values` (mean of the two middle values for an even count); NaN when empty.
pub fn median(values: &[f64]) -> f64 {
    let mut v: Vec<f64> = values.to_vec();
    v.sort_unstable_by(f64::total_cmp);
    quantile_sorted(&v, 0.5)
}

/// Lower quartile, median and upper quartile (R type 7); NaN when empty.
pub fn quartiles(values: &[f64]) -> [f64; 3] {
    let mut v: Vec<f64> = values.to_vec();
    v.sort_unstable_by(f64::total_cmp);
    [
        quantile_sorted(&v, 0.25),
        quantile_sorted(&v, 0.5),
        quantile_sorted(&v, 0.75),
    ]
}

/// Holm's step-down correction of `p` values for a family of tests (Holm 1979): sorted
/// ascending, the k-th smallest (from 0) is multiplied by `m − k`, made monotone (never below
/// the one before) and capped at 1; returned in the input's order. It controls the
/// family-wise error rate at the nominal level, without assuming independence.
///
/// ```
/// let adj = cogsis_sim::stats::holm(&[0.01, 0.04, 0.03]);
/// let want = [0.03, 0.06, 0.06];
/// assert!(adj.iter().zip(want).all(|(a, w)| (a - w).abs() < 1e-12));
/// ```
pub fn holm(p: &[f64]) -> Vec<f64> {
    let m = p.len();
    let mut order: Vec<usize> = (0..m).collect();
    order.sort_by(|&a, &b| p[a].total_cmp(&p[b]));
    let mut out = vec![0.0; m];
    let mut running: f64 = 0.0;
    for (k, &i) in order.iter().enumerate() {
        let v = (p[i] * (m - k) as f64).min(1.0);
        running = running.max(v);
        out[i] = running;
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() <= 1e-12 * b.abs().max(1e-300) + 1e-15
    }

    // Reference values: scipy 1.17.1, `scipy.stats.mannwhitneyu(x, y,
    // alternative="two-sided", method=...)`, computed on this machine while writing the tests.
    #[test]
    fn exact_small_matches_scipy() {
        let r = mann_whitney(&[1.2, 3.4, 5.6, 7.8, 9.1], &[2.3, 4.5, 6.7]).unwrap();
        assert_eq!(r.method, Method::Exact);
        assert_eq!(r.u, 9.0);
        assert!(close(r.p, 0.7857142857142857), "{}", r.p);
    }

    #[test]
    fn exact_separated_matches_scipy() {
        let x = [10.0, 11.0, 12.0, 13.0, 14.0, 15.0];
        let y = [1.0, 2.0, 3.0, 4.0, 5.0, 6.0];
        let r = mann_whitney(&x, &y).unwrap();
        assert_eq!((r.u, r.method), (36.0, Method::Exact));
        assert!(close(r.p, 0.0021645021645021645));
        // Symmetric: swapping the samples keeps p and mirrors U.
        let s = mann_whitney(&y, &x).unwrap();
        assert_eq!(s.u, 0.0);
        assert!(close(s.p, r.p));
    }

    #[test]
    fn exact_medium_matches_scipy_exact() {
        // 30 vs 30 without ties: R uses the exact test; scipy method="exact".
        let x: Vec<f64> = (0..30).map(|i| f64::from(1 + 2 * i)).collect();
        let y: Vec<f64> = (0..30).map(|i| f64::from(10 + 2 * i) + 0.5).collect();
        let r = mann_whitney(&x, &y).unwrap();
        assert_eq!((r.u, r.method), (325.0, Method::Exact));
        assert!((r.p - 0.0653991147132789).abs() < 1e-12, "{}", r.p);
        // 12 vs 9.
        let x = [3.1, 4.1, 5.9, 2.6, 5.3, 5.8, 9.7, 9.3, 2.3, 8.4, 6.2, 6.4];
        let y = [3.3, 8.3, 2.7, 9.5, 0.2, 8.8, 4.19, 7.1, 6.9];
        let r = mann_whitney(&x, &y).unwrap();
        assert_eq!((r.u, r.method), (51.0, Method::Exact));
        assert!((r.p - 0.8620692001496956).abs() < 1e-12, "{}", r.p);
    }

    #[test]
    fn ties_use_normal_approximation_like_scipy() {
        let x = [29.0, 29.0, 29.0, 12.5, 8.0, 29.0, 20.1];
        let y = [29.0, 5.5, 8.0, 12.5, 3.0, 29.0, 7.7, 9.9];
        let r = mann_whitney(&x, &y).unwrap();
        assert_eq!((r.u, r.method), (43.0, Method::Normal));
        assert!((r.p - 0.08249453648836715).abs() < 1e-12, "{}", r.p);
        let r = mann_whitney(&[1.0, 1.0, 2.0, 2.0, 3.0], &[2.0, 2.0, 3.0, 3.0, 4.0]).unwrap();
        assert_eq!(r.u, 5.0);
        assert!((r.p - 0.12512238701328704).abs() < 1e-12, "{}", r.p);
    }

    #[test]
    fn large_samples_use_normal_approximation_like_scipy() {
        // 60 vs 60 and 60 vs 55 without ties: both R and scipy use the normal approximation.
        let x: Vec<f64> = (0..60).map(|i| f64::from(2 * i)).collect();
        let y: Vec<f64> = (0..60).map(|i| f64::from(2 * i) + 1.0).collect();
        let r = mann_whitney(&x, &y).unwrap();
        assert_eq!((r.u, r.method), (1770.0, Method::Normal));
        assert!((r.p - 0.8769515201868247).abs() < 1e-12, "{}", r.p);
        let x: Vec<f64> = (0..60).map(f64::from).collect();
        let y: Vec<f64> = (0..55).map(|i| f64::from(i) + 20.5).collect();
        let r = mann_whitney(&x, &y).unwrap();
        assert_eq!(r.u, 780.0);
        assert!((r.p - 1.1258207796772894e-06).abs() < 1e-15, "{}", r.p);
    }

    #[test]
    fn all_equal_gives_p_one() {
        let r = mann_whitney(&[29.0; 5], &[29.0; 7]).unwrap();
        assert_eq!((r.p, r.u), (1.0, 17.5));
        assert_eq!(vargha_delaney_a(&[29.0; 5], &[29.0; 7]).unwrap(), 0.5);
    }

    #[test]
    fn vargha_delaney_by_hand() {
        // Pairs: 3>1,3>2,3=3 | 2>1,2=2,2<3 | 1=1,1<2,1<3 → wins 3, ties 3 → (3 + 1.5)/9.
        let a = vargha_delaney_a(&[1.0, 2.0, 3.0], &[1.0, 2.0, 3.0]).unwrap();
        assert!(close(a, 0.5));
        let a = vargha_delaney_a(&[3.0, 2.0], &[1.0, 2.0, 3.0]).unwrap();
        // 3: beats 1,2, ties 3 → 2.5; 2: beats 1, ties 2 → 1.5; total 4 / 6.
        assert!(close(a, 4.0 / 6.0));
        assert_eq!(vargha_delaney_a(&[0.0], &[1.0]).unwrap(), 0.0);
    }

    #[test]
    fn bootstrap_is_seeded_and_brackets_a() {
        let x = [29.0, 29.0, 29.0, 12.5, 8.0, 29.0, 20.1, 17.0, 29.0];
        let y = [29.0, 5.5, 8.0, 12.5, 3.0, 29.0, 7.7, 9.9, 4.0];
        let s = Bootstrap {
            seed: 7,
            ..Bootstrap::default()
        };
        let ci = bootstrap_a(&x, &y, s).unwrap();
        assert_eq!(ci, bootstrap_a(&x, &y, s).unwrap());
        let a = vargha_delaney_a(&x, &y).unwrap();
        assert!(ci[0] <= a && a <= ci[1], "{ci:?} {a}");
        assert!(ci[0] >= 0.0 && ci[1] <= 1.0 && ci[0] < ci[1]);
        let other = bootstrap_a(&x, &y, Bootstrap { seed: 8, ..s }).unwrap();
        assert_ne!(ci, other);
    }

    #[test]
    fn bad_input_is_an_error() {
        assert_eq!(
            mann_whitney(&[], &[1.0]).unwrap_err().kind(),
            StatsErrorKind::EmptySample
        );
        assert_eq!(
            vargha_delaney_a(&[f64::NAN], &[1.0]).unwrap_err().kind(),
            StatsErrorKind::NonFinite
        );
        let bad = Bootstrap {
            level: 1.0,
            ..Bootstrap::default()
        };
        assert_eq!(
            bootstrap_a(&[1.0], &[2.0], bad).unwrap_err().kind(),
            StatsErrorKind::BadParameter
        );
        let bad = Bootstrap {
            resamples: 0,
            ..Bootstrap::default()
        };
        assert!(bootstrap_a(&[1.0], &[2.0], bad).is_err());
    }

    #[test]
    fn quartiles_type7() {
        // numpy.percentile([1,2,3,4], [25,50,75]) = [1.75, 2.5, 3.25]
        assert_eq!(quartiles(&[4.0, 1.0, 3.0, 2.0]), [1.75, 2.5, 3.25]);
        assert_eq!(median(&[5.0, 1.0, 3.0]), 3.0);
        assert!(median(&[]).is_nan());
    }

    proptest::proptest! {
        #[test]
        fn p_in_unit_interval_and_a_symmetric(
            x in proptest::collection::vec(0u8..20, 1..30),
            y in proptest::collection::vec(0u8..20, 1..30),
        ) {
            let x: Vec<f64> = x.into_iter().map(f64::from).collect();
            let y: Vec<f64> = y.into_iter().map(f64::from).collect();
            let r = mann_whitney(&x, &y).unwrap();
            proptest::prop_assert!((0.0..=1.0).contains(&r.p));
            let s = mann_whitney(&y, &x).unwrap();
            proptest::prop_assert!((r.p - s.p).abs() < 1e-9);
            let a = vargha_delaney_a(&x, &y).unwrap();
            let b = vargha_delaney_a(&y, &x).unwrap();
            proptest::prop_assert!((a + b - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn holm_adjusts_step_down_and_keeps_order() {
        assert_eq!(holm(&[]), Vec::<f64>::new());
        assert_eq!(holm(&[0.2]), vec![0.2]);
        // Sorted 0.01, 0.03, 0.04 times 3, 2, 1: 0.03, 0.06, 0.04 → monotone 0.06.
        let a = holm(&[0.01, 0.04, 0.03]);
        assert!(
            close(a[0], 0.03) && close(a[1], 0.06) && close(a[2], 0.06),
            "{a:?}"
        );
        assert_eq!(holm(&[0.9, 0.8]), vec![1.0, 1.0]);
        assert!(
            holm(&[0.001, 0.5, 0.02, 0.04])
                .iter()
                .zip([0.001, 0.5, 0.02, 0.04])
                .all(|(a, p)| *a >= p)
        );
    }
}
