//! The standard normal distribution function, accurate to about 1e-14 relative in both tails.

/// P(Z <= z) for a standard normal Z.
pub fn normal_cdf(z: f64) -> f64 {
    0.5 * erfc(-z / std::f64::consts::SQRT_2)
}

/// P(Z >= z) for a standard normal Z (the survival function), without cancellation in the upper tail.
pub fn normal_sf(z: f64) -> f64 {
    0.5 * erfc(z / std::f64::consts::SQRT_2)
}

/// The complementary error function.
///
/// A Taylor series for erf near 0, where it converges fast and cancels little, and a continued
/// fraction (evaluated with the modified Lentz method) in the tails, where the series would lose digits.
fn erfc(x: f64) -> f64 {
    if x.is_nan() {
        return f64::NAN;
    }
    if x < 0.0 {
        return 2.0 - erfc(-x);
    }
    if x < 2.0 {
        return 1.0 - erf_series(x);
    }
    if x > 27.0 {
        return 0.0;
    }
    erfc_continued_fraction(x)
}

fn erf_series(x: f64) -> f64 {
    // erf(x) = 2/sqrt(pi) * sum_n (-1)^n x^(2n+1) / (n! (2n+1))
    let x2 = x * x;
    let mut term = x;
    let mut sum = x;
    for n in 1..200 {
        term *= -x2 / n as f64;
        let add = term / (2 * n + 1) as f64;
        sum += add;
        if add.abs() < 1e-17 * sum.abs() {
            break;
        }
    }
    sum * 2.0 / std::f64::consts::PI.sqrt()
}

fn erfc_continued_fraction(x: f64) -> f64 {
    // erfc(x) = exp(-x^2)/sqrt(pi) * 1/(x + (1/2)/(x + 1/(x + (3/2)/(x + 2/(x + ...)))))
    let tiny = 1e-300;
    let mut f = x;
    let mut c = x;
    let mut d = 0.0;
    for k in 1..500 {
        let a = k as f64 / 2.0;
        d = x + a * d;
        if d.abs() < tiny {
            d = tiny;
        }
        c = x + a / c;
        if c.abs() < tiny {
            c = tiny;
        }
        d = 1.0 / d;
        let delta = c * d;
        f *= delta;
        if (delta - 1.0).abs() < 1e-16 {
            break;
        }
    }
    (-x * x).exp() / std::f64::consts::PI.sqrt() / f
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn matches_reference_values() {
        // Values from scipy.stats.norm.
        let cases = [
            (0.0, 0.5),
            (1.0, 0.8413447460685429),
            (-1.96, 0.024997895148220435),
            (1.6448536269514722, 0.95),
            (-3.0, 0.0013498980316300946),
            (-5.0, 2.866515718791939e-07),
            (2.5, 0.9937903346742238),
        ];
        for (z, want) in cases {
            let got = normal_cdf(z);
            assert!(((got - want) / want).abs() < 1e-12, "cdf({z}) = {got}, want {want}");
        }
        let sf8 = normal_sf(8.0);
        assert!(((sf8 - 6.22096057427178e-16) / 6.22096057427178e-16).abs() < 1e-10, "{sf8}");
        assert_eq!(normal_sf(40.0), 0.0);
        assert!((normal_sf(-40.0) - 1.0).abs() < 1e-15);
    }
}
