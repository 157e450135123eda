//! The Mann-Whitney U test (Wilcoxon rank-sum) with midranks, tie and continuity corrections,
//! the exact null distribution for small untied samples, and the Vargha-Delaney A12 effect size.

use super::normal::{normal_cdf, normal_sf};

/// How the p-values are computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Exact when there are no ties and the smaller sample has at most 8 values, else asymptotic
    /// (scipy's `auto` rule).
    Auto,
    /// The exact null distribution of U (Mann & Whitney's recurrence); an error when there are ties.
    Exact,
    /// The normal approximation with tie-corrected variance and a continuity correction.
    Asymptotic,
}

/// Why a test could not be computed.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum StatsError {
    /// One of the samples is empty.
    #[error("mann-whitney needs two non-empty samples, got sizes {0} and {1}")]
    EmptySample(usize, usize),
    /// A value is NaN, which has no rank.
    #[error("mann-whitney samples must not contain NaN")]
    NaN,
    /// The exact method was asked for data with ties, where its table is wrong.
    #[error("the exact mann-whitney distribution does not hold with tied values; use the asymptotic method")]
    ExactWithTies,
}

/// The result of [`mann_whitney`] for samples `x` and `y`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MannWhitney {
    /// U of `x`: the number of (x, y) pairs with x > y, plus half the ties (scipy's statistic).
    pub u1: f64,
    /// U of `y`: `n1 * n2 - u1`.
    pub u2: f64,
    /// The signed normal deviate (u1 - mean) / sd with the tie-corrected sd and no continuity
    /// correction; 0 when the sd is 0.
    pub z: f64,
    /// Two-sided p-value: no difference in location.
    pub p_two_sided: f64,
    /// One-sided p-value for the alternative that `x` tends to be larger than `y`: P(U >= u1).
    pub p_greater: f64,
    /// One-sided p-value for the alternative that `x` tends to be smaller than `y`: P(U <= u1).
    pub p_less: f64,
    /// Vargha-Delaney A12 = u1 / (n1 n2): the probability that a random x beats a random y, ties half.
    pub a12: f64,
    /// The method actually used (never `Auto`).
    pub method: Method,
}

/// Tests whether `x` and `y` come from the same distribution.
pub fn mann_whitney(x: &[f64], y: &[f64], method: Method) -> Result<MannWhitney, StatsError> {
    let (n1, n2) = (x.len(), y.len());
    if n1 == 0 || n2 == 0 {
        return Err(StatsError::EmptySample(n1, n2));
    }
    if x.iter().chain(y).any(|v| v.is_nan()) {
        return Err(StatsError::NaN);
    }
    let (r1, tie_sum) = rank_sum(x, y);
    let (f1, f2) = (n1 as f64, n2 as f64);
    let u1 = r1 - f1 * (f1 + 1.0) / 2.0;
    let u2 = f1 * f2 - u1;
    let has_ties = tie_sum > 0.0;
    let method = match method {
        Method::Auto if !has_ties && n1.min(n2) <= 8 => Method::Exact,
        Method::Auto => Method::Asymptotic,
        Method::Exact if has_ties => return Err(StatsError::ExactWithTies),
        m => m,
    };
    let n = f1 + f2;
    let mean = f1 * f2 / 2.0;
    let var = f1 * f2 / 12.0 * ((n + 1.0) - tie_sum / (n * (n - 1.0)));
    let sd = var.max(0.0).sqrt();
    let z = if sd > 0.0 { (u1 - mean) / sd } else { 0.0 };
    let (p_greater, p_less) = match method {
        Method::Exact => exact_tails(n1, n2, u1),
        _ if sd == 0.0 => (1.0, 1.0),
        _ => (normal_sf((u1 - mean - 0.5) / sd), normal_cdf((u1 - mean + 0.5) / sd)),
    };
    let p_two_sided = match method {
        Method::Exact => (2.0 * p_greater.min(p_less)).min(1.0),
        _ if sd == 0.0 => 1.0,
        _ => (2.0 * normal_sf(((u1 - mean).abs() - 0.5) / sd)).min(1.0),
    };
    Ok(MannWhitney {
        u1,
        u2,
        z,
        p_two_sided: p_two_sided.clamp(0.0, 1.0),
        p_greater: p_greater.clamp(0.0, 1.0),
        p_less: p_less.clamp(0.0, 1.0),
        a12: u1 / (f1 * f2),
        method,
    })
}

/// The rank sum of `x` in the pooled sample (tied groups get their midrank) and the tie term
/// sum(t^3 - t) over tied groups.
fn rank_sum(x: &[f64], y: &[f64]) -> (f64, f64) {
    let mut pooled: Vec<(f64, bool)> = x.iter().map(|&v| (v, true)).chain(y.iter().map(|&v| (v, false))).collect();
    pooled.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut r1 = 0.0;
    let mut tie_sum = 0.0;
    let mut i = 0;
    while i < pooled.len() {
        let mut j = i + 1;
        while j < pooled.len() && pooled[j].0 == pooled[i].0 {
            j += 1;
        }
        // Ranks i+1 ..= j share the midrank.
        let midrank = (i + 1 + j) as f64 / 2.0;
        let from_x = pooled[i..j].iter().filter(|p| p.1).count();
        r1 += midrank * from_x as f64;
        let t = (j - i) as f64;
        tie_sum += t * t * t - t;
        i = j;
    }
    (r1, tie_sum)
}

/// P(U >= u) and P(U <= u) under the null, from the exact distribution of U for sizes (n1, n2).
fn exact_tails(n1: usize, n2: usize, u: f64) -> (f64, f64) {
    let counts = exact_counts(n1, n2);
    let total: f64 = counts.iter().sum();
    // Without ties u is an integer; round to guard against float noise in the rank sum.
    let u = u.round().max(0.0) as usize;
    let ge: f64 = counts.iter().skip(u).sum();
    let le: f64 = counts.iter().take(u + 1).sum();
    (ge / total, le / total)
}

/// c(n1, n2, u) for u in 0..=n1*n2: how many arrangements give U = u, by the recurrence
/// c(m, n, u) = c(m-1, n, u-n) + c(m, n-1, u), with c(0, n, 0) = c(m, 0, 0) = 1.
///
/// The distribution is the same for (n1, n2) and (n2, n1), so the smaller size is the outer loop;
/// counts are f64, exact up to 2^53 (C(108, 8) is about 4e11).
fn exact_counts(n1: usize, n2: usize) -> Vec<f64> {
    let (m, n) = if n1 <= n2 { (n1, n2) } else { (n2, n1) };
    // prev[j] holds c(i-1, j, .) and cur[j] builds c(i, j, .), for j in 0..=n.
    let mut prev: Vec<Vec<f64>> = (0..=n).map(|_| vec![1.0]).collect();
    for i in 1..=m {
        let mut cur: Vec<Vec<f64>> = Vec::with_capacity(n + 1);
        cur.push(vec![1.0]);
        for j in 1..=n {
            let mut c = vec![0.0; i * j + 1];
            for (u, slot) in c.iter_mut().enumerate() {
                let from_prev = if u >= j { prev[j].get(u - j).copied().unwrap_or(0.0) } else { 0.0 };
                let from_left = cur[j - 1].get(u).copied().unwrap_or(0.0);
                *slot = from_prev + from_left;
            }
            cur.push(c);
        }
        prev = cur;
    }
    prev.swap_remove(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(got: f64, want: f64, rel: f64) -> bool {
        ((got - want) / want).abs() < rel
    }

    const X: [f64; 5] = [19.0, 22.0, 16.0, 29.0, 24.0];
    const Y: [f64; 4] = [20.0, 11.0, 17.0, 12.0];

    #[test]
    fn scipy_example_exact() {
        let r = mann_whitney(&X, &Y, Method::Auto).unwrap();
        assert_eq!(r.method, Method::Exact);
        assert_eq!(r.u1, 17.0);
        assert_eq!(r.u2, 3.0);
        assert!(close(r.p_two_sided, 0.111111, 1e-5), "{r:?}");
        assert!(close(r.p_less, 0.968254, 1e-5), "{r:?}");
        assert!(close(r.p_greater, 0.055556, 1e-5), "{r:?}");
        assert!(close(r.a12, 17.0 / 20.0, 1e-12));
    }

    #[test]
    fn scipy_example_swapped_mirrors_the_tails() {
        // statrs gets exactly this case wrong (two-sided 1.0): the smaller sample comes first.
        let r = mann_whitney(&Y, &X, Method::Exact).unwrap();
        assert_eq!(r.u1, 3.0);
        assert_eq!(r.u2, 17.0);
        assert!(close(r.p_two_sided, 0.111111, 1e-5), "{r:?}");
        assert!(close(r.p_greater, 0.968254, 1e-5), "{r:?}");
        assert!(close(r.p_less, 0.055556, 1e-5), "{r:?}");
        assert!(close(r.a12, 3.0 / 20.0, 1e-12));
    }

    #[test]
    fn scipy_example_asymptotic() {
        let r = mann_whitney(&X, &Y, Method::Asymptotic).unwrap();
        assert!(close(r.p_two_sided, 0.11134688653314041, 1e-9), "{r:?}");
        let s = mann_whitney(&Y, &X, Method::Asymptotic).unwrap();
        assert!(close(s.p_two_sided, 0.11134688653314041, 1e-9), "{s:?}");
        assert!(close(r.p_greater, s.p_less, 1e-12));
        assert!(close(r.p_less, s.p_greater, 1e-12));
        assert!(close(r.p_greater, 0.11134688653314041 / 2.0, 1e-9), "{r:?}");
    }

    fn binary(wins: usize, n: usize) -> Vec<f64> {
        (0..n).map(|i| if i < wins { 1.0 } else { 0.0 }).collect()
    }

    #[test]
    fn binary_data_tie_corrected() {
        let (x, y) = (binary(26, 100), binary(48, 100));
        let r = mann_whitney(&x, &y, Method::Auto).unwrap();
        assert_eq!(r.method, Method::Asymptotic);
        assert_eq!(r.u1, 3900.0);
        assert!(close(r.p_two_sided, 1.315597e-3, 1e-6), "{r:?}");
        // The swapped order gives the same two-sided p and the mirrored statistic.
        let s = mann_whitney(&y, &x, Method::Auto).unwrap();
        assert_eq!(s.u1, 6100.0);
        assert!(close(s.p_two_sided, r.p_two_sided, 1e-12));
        assert!(close(s.p_greater, r.p_less, 1e-12));
    }

    #[test]
    fn binary_z_is_the_pooled_two_proportion_z_shrunk() {
        let (x, y) = (binary(26, 100), binary(48, 100));
        let r = mann_whitney(&x, &y, Method::Asymptotic).unwrap();
        assert!((r.z.abs() - 3.2140).abs() < 5e-5, "{}", r.z);
        assert!(r.z < 0.0);
        let p: f64 = 74.0 / 200.0;
        let two_prop = (0.48 - 0.26) / (p * (1.0 - p) * (2.0 / 100.0)).sqrt();
        assert!((r.z.abs() - two_prop * (199.0f64 / 200.0).sqrt()).abs() < 1e-9);
    }

    #[test]
    fn unbalanced_exact_from_the_recurrence() {
        let x: Vec<f64> = (0..6).map(|i| 0.1 + 1.37 * i as f64).collect();
        let y: Vec<f64> = (0..60).map(|j| 0.51 * j as f64).collect();
        let r = mann_whitney(&x, &y, Method::Auto).unwrap();
        assert_eq!(r.method, Method::Exact);
        assert_eq!(r.u1, 44.0);
        assert!(close(r.p_two_sided, 0.001131096, 1e-6), "{r:?}");
        let s = mann_whitney(&y, &x, Method::Auto).unwrap();
        assert_eq!(s.u1, 360.0 - 44.0);
        assert!(close(s.p_two_sided, r.p_two_sided, 1e-12));
        assert!(close(s.p_greater, r.p_less, 1e-12));
    }

    #[test]
    fn exact_counts_sum_to_the_binomial() {
        let c = exact_counts(4, 5);
        assert_eq!(c.len(), 21);
        assert_eq!(c.iter().sum::<f64>(), 126.0);
        assert_eq!(exact_counts(5, 4), c);
        // Symmetric around n1 n2 / 2.
        for u in 0..=20 {
            assert_eq!(c[u], c[20 - u]);
        }
    }

    #[test]
    fn exact_counts_match_brute_force_enumeration() {
        // Every way to pick which n1 of the ranks 0..n1+n2 belong to x, counting U for each.
        for (n1, n2) in [(1, 1), (2, 3), (3, 4), (4, 2), (5, 5)] {
            let n = n1 + n2;
            let mut want = vec![0.0; n1 * n2 + 1];
            for mask in 0u32..(1 << n) {
                if mask.count_ones() as usize != n1 {
                    continue;
                }
                // U = pairs (x, y) with x ranked above y.
                let mut u = 0;
                for i in 0..n {
                    for j in 0..n {
                        if mask & (1 << i) != 0 && mask & (1 << j) == 0 && i > j {
                            u += 1;
                        }
                    }
                }
                want[u] += 1.0;
            }
            assert_eq!(exact_counts(n1, n2), want, "sizes {n1}, {n2}");
        }
    }

    #[test]
    fn degenerate_inputs() {
        let same = [1.0, 1.0, 1.0];
        let r = mann_whitney(&same, &same, Method::Auto).unwrap();
        assert_eq!((r.p_two_sided, r.p_greater, r.p_less, r.z), (1.0, 1.0, 1.0, 0.0));
        assert_eq!(r.a12, 0.5);
        assert_eq!(mann_whitney(&[], &same, Method::Auto), Err(StatsError::EmptySample(0, 3)));
        assert_eq!(mann_whitney(&[f64::NAN], &same, Method::Auto), Err(StatsError::NaN));
        assert_eq!(mann_whitney(&[1.0, 2.0], &[2.0], Method::Exact), Err(StatsError::ExactWithTies));
    }
}
