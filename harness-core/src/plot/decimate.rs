//! Thinning long traces for drawing, without losing peaks.

/// Returns the points of `points` worth drawing on `columns` pixel columns spanning
/// `x_lo..x_hi`: if there are more than four points per column, each run of consecutive points
/// falling in one column is reduced to its first, lowest, highest and last point (in their
/// original order). The drawn line then looks the same as the full one, extremes included.
/// Shorter traces are returned whole.
pub(crate) fn min_max_per_column(
    points: &[(f64, f64)],
    x_lo: f64,
    x_hi: f64,
    columns: usize,
) -> Vec<(f64, f64)> {
    let columns = columns.max(1);
    if points.len() <= 4 * columns || x_hi.is_nan() || x_lo.is_nan() || x_hi <= x_lo {
        return points.to_vec();
    }
    let scale = columns as f64 / (x_hi - x_lo);
    let column = |x: f64| ((x - x_lo) * scale).floor() as i64;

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

    #[test]
    fn short_traces_are_untouched() {
        let p: Vec<_> = (0..10).map(|i| (i as f64, (i * i) as f64)).collect();
        assert_eq!(min_max_per_column(&p, 0.0, 9.0, 100), p);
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
        let d = min_max_per_column(&p, 0.0, 1.0, 500);
        assert!(d.len() <= 4 * 500 + 8, "{}", d.len());
        assert!(d.contains(&p[54_321]) && d.contains(&p[12_345]));
        assert_eq!(d.first(), p.first());
        assert_eq!(d.last(), p.last());
        // Order (in x) is preserved.
        assert!(d.windows(2).all(|w| w[0].0 <= w[1].0));
    }
}
