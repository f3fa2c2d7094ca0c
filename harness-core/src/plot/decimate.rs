//! Thinning long traces for drawing, without losing peaks.

/// Returns the points of `points` worth drawing on a plot `columns` pixels wide, where
/// `column(x)` is the pixel column of `x` (whatever the axis scale): if there are more than four
/// points per column, each run of consecutive points falling in one column is reduced to its
/// first, lowest, highest and last point (in their original order). The drawn line then looks
/// the same as the full one, extremes included. Shorter traces are returned whole.
pub(crate) fn min_max_per_column(
    points: &[(f64, f64)],
    columns: usize,
    column: impl Fn(f64) -> i64,
) -> Vec<(f64, f64)> {
    let columns = columns.max(1);
    if points.len() <= 4 * columns {
        return points.to_vec();
    }

    let mut out = Vec::with_capacity(4 * columns + 8);
    let mut i = 0;
    while i < points.len() {
        let c = column(points[i].0);
        let first = i;
        let (mut lowest, mut highest) = (i, i);
        i += 1;
        while i < points.len() && column(points[i].0) == c {
            if points[i].1 < points[lowest].1 {
                lowest = i;
            }
            if points[i].1 > points[highest].1 {
                highest = i;
            }
            i += 1;
        }
        let last = i - 1;
        let mut keep = [first, lowest, highest, last];
        keep.sort_unstable();
        let mut previous = usize::MAX;
        for k in keep {
            if k != previous {
                out.push(points[k]);
                previous = k;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The pixel column of `x` on a linear axis over `lo..hi`, `columns` pixels wide.
    fn linear(lo: f64, hi: f64, columns: usize) -> impl Fn(f64) -> i64 {
        move |x| ((x - lo) / (hi - lo) * columns as f64).floor() as i64
    }

    #[test]
    fn short_traces_are_untouched() {
        let p: Vec<_> = (0..10).map(|i| (i as f64, (i * i) as f64)).collect();
        assert_eq!(min_max_per_column(&p, 100, linear(0.0, 9.0, 100)), p);
    }

    #[test]
    fn long_traces_keep_extremes_and_ends() {
        let n = 100_000;
        let mut p: Vec<_> = (0..n)
            .map(|i| {
                let x = i as f64 / n as f64;
                (x, (x * 50.0).sin())
            })
            .collect();
        // A one-sample spike that would vanish with plain striding.
        p[54_321].1 = 7.0;
        p[12_345].1 = -9.0;
        let d = min_max_per_column(&p, 500, linear(0.0, 1.0, 500));
        assert!(d.len() <= 4 * 500 + 8, "{}", d.len());
        assert!(d.contains(&p[54_321]) && d.contains(&p[12_345]));
        assert_eq!(d.first(), p.first());
        assert_eq!(d.last(), p.last());
        // Order (in x) is preserved.
        assert!(d.windows(2).all(|w| w[0].0 <= w[1].0));
    }

    #[test]
    fn log_columns_thin_only_the_dense_end() {
        // 0.01..100 Hz in steps of 0.01: on a log axis most points fall in the last decade.
        let p: Vec<_> = (1..=10_000).map(|i| (i as f64 * 0.01, i as f64)).collect();
        let columns = 400;
        let column = |x: f64| ((x / 0.01).log10() / 4.0 * columns as f64).floor() as i64;
        let d = min_max_per_column(&p, columns, column);
        assert!(d.len() <= 4 * columns + 8, "{}", d.len());
        // The sparse first decade is kept whole.
        assert_eq!(d[..9], p[..9]);
        assert_eq!(d.last(), p.last());
    }
}
