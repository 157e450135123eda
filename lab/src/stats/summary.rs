//! Mean and standard error of a sample.

/// The mean of a sample with its standard error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Summary {
    /// Number of values.
    pub n: usize,
    /// Arithmetic mean (0 for an empty sample).
    pub mean: f64,
    /// Standard error of the mean: the sample standard deviation (n - 1 denominator) over sqrt(n);
    /// 0 when there are fewer than two values.
    pub std_err: f64,
}

impl Summary {
    /// Summarises `values`.
    pub fn of(values: &[f64]) -> Summary {
        let n = values.len();
        if n == 0 {
            return Summary { n, mean: 0.0, std_err: 0.0 };
        }
        let mean = values.iter().sum::<f64>() / n as f64;
        if n < 2 {
            return Summary { n, mean, std_err: 0.0 };
        }
        let ss: f64 = values.iter().map(|v| (v - mean) * (v - mean)).sum();
        let sd = (ss / (n - 1) as f64).sqrt();
        Summary { n, mean, std_err: sd / (n as f64).sqrt() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mean_and_standard_error() {
        let s = Summary::of(&[1.0, 2.0, 3.0, 4.0]);
        assert_eq!(s.n, 4);
        assert!((s.mean - 2.5).abs() < 1e-12);
        // sd = sqrt(5/3), se = sd / 2
        assert!((s.std_err - (5.0f64 / 3.0).sqrt() / 2.0).abs() < 1e-12);
        assert_eq!(Summary::of(&[]).mean, 0.0);
        assert_eq!(Summary::of(&[7.0]).std_err, 0.0);
    }

    #[test]
    fn win_rate_standard_error_is_the_binomial_one() {
        // 26 wins in 100: se = sqrt(p(1-p)/(n-1)) with the sample standard deviation.
        let v: Vec<f64> = (0..100).map(|i| if i < 26 { 1.0 } else { 0.0 }).collect();
        let s = Summary::of(&v);
        assert!((s.mean - 0.26).abs() < 1e-12);
        assert!((s.std_err - (0.26f64 * 0.74 / 99.0).sqrt()).abs() < 1e-12);
    }
}
