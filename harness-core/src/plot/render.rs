//! Drawing a validated figure with plotters, as PNG bytes or as an SVG document.

use plotters::coord::ranged1d::{AsRangedCoord, Ranged, ValueFormatter};
use plotters::coord::Shift;
use plotters::drawing::DrawingAreaErrorKind;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use plotters_backend::DrawingErrorKind;

use super::axis::{Axis, LIGHT_LINES, Y_PADDING};
use super::decimate::min_max_per_column;
use super::font::FAMILY;
use super::{Chart, Figure, PlotError, Series};

/// Tableau 10: distinct colours, readable on white, in a fixed order (series `i` always gets
/// colour `i mod 10`, so the same case has the same colour in every figure).
/// The colour of a reference level (a limit value): black, unlike any data curve.
const REFERENCE_COLOUR: RGBColor = RGBColor(0, 0, 0);

pub(crate) const PALETTE: [RGBColor; 10] = [
    RGBColor(31, 119, 180),
    RGBColor(255, 127, 14),
    RGBColor(44, 160, 44),
    RGBColor(214, 39, 40),
    RGBColor(148, 103, 189),
    RGBColor(140, 86, 75),
    RGBColor(227, 119, 194),
    RGBColor(127, 127, 127),
    RGBColor(188, 189, 34),
    RGBColor(23, 190, 207),
];
const MARKER_COLOUR: RGBColor = RGBColor(90, 90, 90);
const TEXT_COLOUR: RGBColor = RGBColor(30, 30, 30);

const TITLE_SIZE: f64 = 18.0;
const DESC_SIZE: f64 = 15.0;
const TICK_SIZE: f64 = 13.0;
const LEGEND_SIZE: f64 = 13.0;
const MARKER_SIZE: f64 = 12.0;
/// Rows of marker labels at the top of a chart.
const MARKER_ROWS: usize = 4;

/// Legend layout: the length of the line sample, the padding inside the box, and the gap
/// between the plotting area and the legend on its right.
const LEGEND_SAMPLE: u32 = 28;
const LEGEND_PADDING: u32 = 6;
const LEGEND_GAP: u32 = 12;

/// The RGB pixels (row-major, 3 bytes a pixel) of the figure.
pub(crate) fn render_rgb(figure: &Figure) -> Result<Vec<u8>, PlotError> {
    let (w, h) = (figure.width, figure.height);
    let mut rgb = vec![0u8; w as usize * h as usize * 3];
    {
        let root = BitMapBackend::with_buffer(&mut rgb, (w, h)).into_drawing_area();
        draw_figure(&root, figure)?;
        root.present().map_err(draw_error)?;
    }
    Ok(rgb)
}

/// The SVG document of the figure.
pub(crate) fn render_svg(figure: &Figure) -> Result<String, PlotError> {
    let mut svg = String::new();
    {
        let root =
            SVGBackend::with_string(&mut svg, (figure.width, figure.height)).into_drawing_area();
        draw_figure(&root, figure)?;
        root.present().map_err(draw_error)?;
    }
    Ok(svg)
}

fn draw_error<E: std::error::Error + Send + Sync>(e: DrawingAreaErrorKind<E>) -> PlotError {
    match e {
        DrawingAreaErrorKind::BackendError(DrawingErrorKind::FontError(f)) => {
            PlotError::Font(f.to_string())
        }
        other => PlotError::Draw(other.to_string()),
    }
}

/// A series to draw: its index (for its colour), itself, and its drawable segments.
type Drawn<'a> = (usize, &'a Series, Vec<Vec<(f64, f64)>>);

/// The points of `series` that have a place on both axes, split where one has none (x or y ≤ 0
/// on a log axis).
fn segments(series: &Series, x: &Axis, y: &Axis) -> Vec<Vec<(f64, f64)>> {
    let mut out = Vec::new();
    if series.bars.is_some() {
        // One segment per bar drawn.
        return series
            .x
            .iter()
            .zip(&series.y)
            .filter(|(&px, &py)| x.holds(px) && y.holds(py))
            .map(|(&px, &py)| vec![(px, py)])
            .collect();
    }
    let mut current = Vec::new();
    for (&px, &py) in series.x.iter().zip(&series.y) {
        if x.holds(px) && y.holds(py) {
            current.push((px, py));
        } else if !current.is_empty() {
            out.push(std::mem::take(&mut current));
        }
    }
    if !current.is_empty() {
        out.push(current);
    }
    out
}

/// The x and y axes of chart number `index`, or why it has nothing to draw.
pub(crate) fn chart_axes(index: usize, chart: &Chart) -> Result<(Axis, Axis), PlotError> {
    let on_x = |v: f64| !chart.log_x || v > 0.0;
    let on_y = |v: f64| !chart.log_y || v > 0.0;
    let (mut x_min, mut x_max) = (f64::INFINITY, f64::NEG_INFINITY);
    let (mut y_min, mut y_max) = (f64::INFINITY, f64::NEG_INFINITY);
    let mut any_point = false;
    for s in &chart.series {
        for (index, (&x, &y)) in s.x.iter().zip(&s.y).enumerate() {
            any_point = true;
            if !on_x(x) || !on_y(y) {
                continue;
            }
            let (lower, upper) = s.bars.as_ref().map_or((x, x), |bars| bars[index]);
            x_min = x_min.min(lower);
            x_max = x_max.max(upper);
            y_min = y_min.min(y);
            y_max = y_max.max(y);
            if let Some(&(low, high)) = s.intervals.as_ref().and_then(|all| all.get(index)) {
                for end in [low, high]
                    .into_iter()
                    .filter(|&end| end.is_finite() && on_y(end))
                {
                    y_min = y_min.min(end);
                    y_max = y_max.max(end);
                }
            }
        }
    }
    if !any_point {
        return Err(PlotError::EmptyChart {
            chart: index,
            title: chart.title.clone(),
        });
    }
    if x_min > x_max {
        return Err(PlotError::NoPositiveValues {
            chart: index,
            title: chart.title.clone(),
        });
    }
    for (x, _) in chart.markers.iter().filter(|(x, _)| on_x(*x)) {
        x_min = x_min.min(*x);
        x_max = x_max.max(*x);
    }
    // Bars stand on zero on a linear axis: the range holds it.
    if !chart.log_y && chart.series.iter().any(|series| series.bars.is_some()) {
        y_min = y_min.min(0.0);
        y_max = y_max.max(0.0);
    }
    if let Some((lower, upper)) = chart.x_range.filter(|(lower, upper)| {
        lower < upper && on_x(*lower) && lower.is_finite() && upper.is_finite()
    }) {
        (x_min, x_max) = (lower, upper);
    }
    if let Some((lower, upper)) = chart.y_range.filter(|(lower, upper)| {
        !chart.log_y && lower < upper && lower.is_finite() && upper.is_finite()
    }) {
        (y_min, y_max) = (lower, upper);
    }
    let x = Axis::tight(x_min, x_max, chart.log_x);
    let y = Axis::padded(y_min, y_max, chart.log_y, Y_PADDING);
    Ok((x, y))
}

fn text_size(text: &str, size: f64) -> (u32, u32) {
    (FAMILY, size)
        .into_font()
        .box_size(text)
        .unwrap_or((text.chars().count() as u32 * size as u32 / 2, size as u32))
}

/// `text` cut (with an ellipsis) to fit `width` pixels.
fn fit_text(text: &str, size: f64, width: u32) -> String {
    if text_size(text, size).0 <= width {
        return text.to_string();
    }
    let chars: Vec<char> = text.chars().collect();
    for keep in (0..chars.len()).rev() {
        let candidate: String = chars[..keep].iter().collect::<String>() + "…";
        if text_size(&candidate, size).0 <= width {
            return candidate;
        }
    }
    String::new()
}

fn draw_figure<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    figure: &Figure,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    root.fill(&WHITE).map_err(draw_error)?;
    let panels = root.split_evenly((figure.charts.len(), 1));
    let mut layouts = Vec::with_capacity(panels.len());
    for (index, (panel, chart)) in panels.iter().zip(&figure.charts).enumerate() {
        layouts.push(layout(index, chart, panel.dim_in_pixel())?);
    }
    // The panels of one figure share their plotting area's left and right edges: the widest
    // y-label area and the widest legend column of any panel serve them all, so that their
    // x axes line up.
    let y_area = layouts
        .iter()
        .map(|(layout, _)| layout.y_area)
        .max()
        .unwrap_or(0);
    let legend_column = layouts
        .iter()
        .filter_map(|(_, legend)| legend.as_ref().map(|legend| legend.width))
        .max()
        .unwrap_or(0);
    for (panel, (mut layout, legend)) in panels.iter().zip(layouts) {
        layout.y_area = y_area;
        draw_chart(panel, &layout, legend.as_ref(), legend_column)?;
    }
    Ok(())
}

/// What a chart needs besides its coordinates: axes, tick label counts and label areas, and
/// the series to draw.
struct Layout<'a> {
    chart: &'a Chart,
    x: Axis,
    y: Axis,
    x_labels: usize,
    y_labels: usize,
    x_area: u32,
    y_area: u32,
    top: u32,
    drawn: Vec<Drawn<'a>>,
}

/// The legend: each shown entry's colour index and text, then a line for those left out.
struct Legend {
    /// Colour index, text, and whether the entry is a reference level.
    entries: Vec<(usize, String, bool)>,
    more: Option<String>,
    width: u32,
}

/// The layout of chart number `index` in a panel of `panel_w` × `panel_h` pixels, and its
/// legend when it has more than one series to draw.
fn layout(
    index: usize,
    chart: &Chart,
    (panel_w, panel_h): (u32, u32),
) -> Result<(Layout<'_>, Option<Legend>), PlotError> {
    let (x, y) = chart_axes(index, chart)?;
    let drawn: Vec<Drawn> = chart
        .series
        .iter()
        .enumerate()
        .map(|(i, s)| (i, s, segments(s, &x, &y)))
        .filter(|(_, _, segs)| !segs.is_empty())
        .collect();

    let top = if chart.title.is_empty() { 10 } else { 0 };
    let caption_h = if chart.title.is_empty() {
        0
    } else {
        TITLE_SIZE as u32 + 12
    };
    let x_area = TICK_SIZE as u32
        + 14
        + if chart.x_label.is_empty() {
            0
        } else {
            DESC_SIZE as u32 + 6
        };
    let plot_h = panel_h.saturating_sub(x_area + caption_h + 12 + top);
    let legend = (drawn.len() > 1).then(|| legend(&drawn, panel_w, plot_h));
    let legend_w = legend.as_ref().map_or(0, |l| l.width);

    let plot_w = panel_w.saturating_sub(legend_w + 110);
    let x_labels = (plot_w / 80).clamp(3, 12) as usize;
    let y_labels = (plot_h / 32).clamp(3, 10) as usize;
    let y_format = y.formatter(y_labels);
    let widest_y_label = y
        .label_values(y_labels)
        .iter()
        .map(|v| text_size(&y_format(v), TICK_SIZE).0)
        .max()
        .unwrap_or(0);
    let y_area = widest_y_label
        + 14
        + if chart.y_label.is_empty() {
            0
        } else {
            DESC_SIZE as u32 + 8
        };
    let layout = Layout {
        chart,
        x,
        y,
        x_labels,
        y_labels,
        x_area,
        y_area,
        top,
        drawn,
    };
    Ok((layout, legend))
}

/// Draws the chart of `layout` in `panel`, with `legend` (if any) in a column
/// `legend_column` pixels wide on its right (kept empty when the chart has no legend).
fn draw_chart<DB: DrawingBackend>(
    panel: &DrawingArea<DB, Shift>,
    layout: &Layout,
    legend: Option<&Legend>,
    legend_column: u32,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let (x, y) = (layout.x, layout.y);
    let panel_w = panel.dim_in_pixel().0;
    // The legend, when there is one, has a column right of the plotting area, never over the
    // data.
    let (plot_panel, legend_panel) = panel.split_horizontally(panel_w - legend_column);
    let y_labels = layout.y_labels;
    let x_labels = layout.x_labels;
    let plot_top = match (x.log, y.log) {
        (false, false) => draw_on(&plot_panel, layout, x.lo..x.hi, y.lo..y.hi),
        (false, true) => draw_on(&plot_panel, layout, x.lo..x.hi, y.log_coord(y_labels)),
        (true, false) => draw_on(&plot_panel, layout, x.log_coord(x_labels), y.lo..y.hi),
        (true, true) => draw_on(
            &plot_panel,
            layout,
            x.log_coord(x_labels),
            y.log_coord(y_labels),
        ),
    }?;
    if let Some(legend) = legend {
        let offset = plot_top - legend_panel.get_pixel_range().1.start;
        draw_legend(&legend_panel, legend, offset.max(0) as u32)?;
    }
    Ok(())
}

/// The legend of `drawn` for a panel `panel_w` wide whose plotting area is about `plot_h`
/// high: as many rows as fit, the rest summed up in a last row; labels cut to at most 30 % of
/// the panel width.
fn legend(drawn: &[Drawn], panel_w: u32, plot_h: u32) -> Legend {
    let text_w = (panel_w * 3 / 10).saturating_sub(LEGEND_SAMPLE + 2 * LEGEND_PADDING);
    let row_h = LEGEND_SIZE * 1.25;
    let fits = ((plot_h.saturating_sub(2 * LEGEND_PADDING)) as f64 / row_h) as usize;
    let shown = if drawn.len() <= fits.max(1) {
        drawn.len()
    } else {
        fits.max(2) - 1
    };
    let entries: Vec<(usize, String, bool)> = drawn
        .iter()
        .take(shown)
        .map(|(i, s, _)| (*i, fit_text(&s.label, LEGEND_SIZE, text_w), s.reference))
        .collect();
    let more = (shown < drawn.len()).then(|| format!("… {} more", drawn.len() - shown));
    let widest = entries
        .iter()
        .map(|(_, l, _)| l)
        .chain(&more)
        .map(|l| text_size(l, LEGEND_SIZE).0)
        .max()
        .unwrap_or(0);
    Legend {
        entries,
        more,
        width: widest + LEGEND_SAMPLE + 2 * LEGEND_PADDING + LEGEND_GAP + 8,
    }
}

/// Draws the chart of `layout` on coordinates `x_spec` × `y_spec` (a linear range or a log
/// coordinate each); returns the top pixel row of the plotting area.
fn draw_on<DB, X, Y>(
    panel: &DrawingArea<DB, Shift>,
    layout: &Layout,
    x_spec: X,
    y_spec: Y,
) -> Result<i32, PlotError>
where
    DB: DrawingBackend,
    DB::ErrorType: 'static,
    X: AsRangedCoord<Value = f64>,
    Y: AsRangedCoord<Value = f64>,
    X::CoordDescType: Ranged<ValueType = f64> + ValueFormatter<f64>,
    Y::CoordDescType: Ranged<ValueType = f64> + ValueFormatter<f64>,
{
    let Layout {
        chart, x, y, top, ..
    } = *layout;

    let mut builder = ChartBuilder::on(panel);
    builder
        .margin_top(6 + top)
        .margin_bottom(4)
        .margin_left(6)
        .margin_right(16)
        .x_label_area_size(layout.x_area)
        .y_label_area_size(layout.y_area);
    if !chart.title.is_empty() {
        builder.caption(
            &chart.title,
            (FAMILY, TITLE_SIZE).into_font().color(&TEXT_COLOUR),
        );
    }
    let mut ctx = builder
        .build_cartesian_2d(x_spec, y_spec)
        .map_err(draw_error)?;

    let own_ticks = !chart.x_ticks.is_empty();
    let axis_format = x.formatter(layout.x_labels);
    // A chart with ticks of its own draws them below; the axis's are left blank.
    let x_format = |value: &f64| {
        if own_ticks {
            String::new()
        } else {
            axis_format(value)
        }
    };
    let y_format = y.formatter(layout.y_labels);
    let mut mesh = ctx.configure_mesh();
    if own_ticks {
        mesh.disable_x_mesh()
            .set_tick_mark_size(LabelAreaPosition::Bottom, 0);
    }
    mesh.x_labels(layout.x_labels)
        .y_labels(layout.y_labels)
        .x_label_formatter(&x_format)
        .y_label_formatter(&y_format)
        .x_desc(chart.x_label.as_str())
        .y_desc(chart.y_label.as_str())
        .label_style((FAMILY, TICK_SIZE).into_font().color(&TEXT_COLOUR))
        .axis_desc_style((FAMILY, DESC_SIZE).into_font().color(&TEXT_COLOUR))
        .bold_line_style(BLACK.mix(0.13))
        .light_line_style(BLACK.mix(0.045))
        .max_light_lines(LIGHT_LINES)
        .axis_style(BLACK.mix(0.7))
        .draw()
        .map_err(draw_error)?;

    if own_ticks {
        draw_x_ticks(panel, &ctx, layout)?;
    }

    // Markers behind the data.
    let markers: Vec<&(f64, String)> = chart.markers.iter().filter(|(m, _)| x.holds(*m)).collect();
    for (m, _) in &markers {
        ctx.draw_series(DashedLineSeries::new(
            vec![(*m, y.lo), (*m, y.hi)],
            5,
            4,
            MARKER_COLOUR.stroke_width(1),
        ))
        .map_err(draw_error)?;
    }

    let columns = ctx.plotting_area().dim_in_pixel().0 as usize;
    for (i, series, segs) in &layout.drawn {
        let colour = PALETTE[i % PALETTE.len()];
        if let Some(bars) = &series.bars {
            let rectangles = bars
                .iter()
                .zip(&series.y)
                .filter(|((lower, upper), &value)| {
                    x.holds(*lower) && x.holds(*upper) && y.holds(value)
                })
                .map(|((lower, upper), &value)| {
                    // A bar beyond a chart's y range ends at its edge.
                    let value = if y.log {
                        value
                    } else {
                        value.clamp(y.lo, y.hi)
                    };
                    // From zero where the axis holds it (a bar of a negative or zero value
                    // then points the right way), else from the bottom (a log axis).
                    let base = if y.holds(0.0) { 0.0 } else { y.lo };
                    Rectangle::new([(*lower, base), (*upper, value)], colour.mix(0.85).filled())
                });
            ctx.draw_series(rectangles).map_err(draw_error)?;
            draw_intervals(&mut ctx, series, &x, &y)?;
            continue;
        }
        for seg in segs {
            if seg.len() == 1 {
                ctx.draw_series(std::iter::once(Circle::new(seg[0], 2, colour.filled())))
                    .map_err(draw_error)?;
            } else {
                let pts = min_max_per_column(seg, columns, |px| {
                    i64::from(ctx.backend_coord(&(px, y.lo)).0)
                });
                if series.reference {
                    ctx.draw_series(DashedLineSeries::new(
                        pts,
                        10,
                        6,
                        REFERENCE_COLOUR.stroke_width(2),
                    ))
                    .map_err(draw_error)?;
                } else {
                    ctx.draw_series(LineSeries::new(pts, colour.stroke_width(1)))
                        .map_err(draw_error)?;
                }
            }
        }
        draw_intervals(&mut ctx, series, &x, &y)?;
    }

    // Marker labels on top, on a light box, each in the first row where it overlaps no
    // label already placed (at most four rows; a label that finds no room is left out, its
    // line stays).
    let (x_pixels, y_pixels) = ctx.plotting_area().get_pixel_range();
    let mut placed: Vec<Vec<(i32, i32)>> = vec![Vec::new(); MARKER_ROWS];
    let mut order: Vec<&&(f64, String)> = markers
        .iter()
        .filter(|(_, label)| !label.is_empty())
        .collect();
    order.sort_by(|a, b| a.0.total_cmp(&b.0));
    for (m, label) in order.into_iter().map(|marker| (&marker.0, &marker.1)) {
        let (tw, th) = text_size(label, MARKER_SIZE);
        let (px, _) = ctx.backend_coord(&(*m, y.hi));
        let right_side = px + 4 + tw as i32 + 2 < x_pixels.end;
        let (dx, anchor) = if right_side {
            (4, HPos::Left)
        } else {
            (-4, HPos::Right)
        };
        let (bx0, bx1) = if right_side {
            (dx - 2, dx + tw as i32 + 2)
        } else {
            (dx - tw as i32 - 2, dx + 2)
        };
        let span = (px + bx0 - 3, px + bx1 + 3);
        let Some(row) = placed.iter().position(|row| {
            row.iter()
                .all(|(start, end)| span.1 <= *start || span.0 >= *end)
        }) else {
            continue;
        };
        placed[row].push(span);
        let dy = 4 + row as i32 * (th as i32 + 5);
        let style = (FAMILY, MARKER_SIZE)
            .into_font()
            .color(&MARKER_COLOUR)
            .pos(Pos::new(anchor, VPos::Top));
        let element = EmptyElement::at((*m, y.hi))
            + Rectangle::new(
                [(bx0, dy - 2), (bx1, dy + th as i32 + 2)],
                WHITE.mix(0.85).filled(),
            )
            + Text::new(label.clone(), (dx, dy), style);
        ctx.draw_series(std::iter::once(element))
            .map_err(draw_error)?;
    }
    Ok(y_pixels.start)
}

/// The whiskers of `series`'s intervals: a black vertical line from each interval's low to
/// its high end at the point's x (clipped to the axis), with caps a quarter of a bar wide.
fn draw_intervals<DB, X, Y>(
    ctx: &mut ChartContext<DB, Cartesian2d<X, Y>>,
    series: &Series,
    x: &Axis,
    y: &Axis,
) -> Result<(), PlotError>
where
    DB: DrawingBackend,
    DB::ErrorType: 'static,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let Some(intervals) = &series.intervals else {
        return Ok(());
    };
    let style = BLACK.stroke_width(1);
    for (index, (&centre, &(low, high))) in series.x.iter().zip(intervals).enumerate() {
        if !(x.holds(centre) && low.is_finite() && high.is_finite()) {
            continue;
        }
        let (low, high) = (low.max(y.lo), high.min(y.hi));
        if low > high {
            continue;
        }
        ctx.draw_series(std::iter::once(PathElement::new(
            vec![(centre, low), (centre, high)],
            style,
        )))
        .map_err(draw_error)?;
        if let Some(&(lower, upper)) = series.bars.as_ref().and_then(|bars| bars.get(index)) {
            let half = 0.125 * (upper - lower);
            for end in [low, high] {
                ctx.draw_series(std::iter::once(PathElement::new(
                    vec![(centre - half, end), (centre + half, end)],
                    style,
                )))
                .map_err(draw_error)?;
            }
        }
    }
    Ok(())
}

/// The chart's own x ticks of `layout`: a mark below the axis at each, and the labels that
/// fit (the powers of ten first, then the others from left to right, each where it
/// overlaps no label already placed).
fn draw_x_ticks<DB, X, Y>(
    panel: &DrawingArea<DB, Shift>,
    ctx: &ChartContext<DB, Cartesian2d<X, Y>>,
    layout: &Layout,
) -> Result<(), PlotError>
where
    DB: DrawingBackend,
    DB::ErrorType: 'static,
    X: Ranged<ValueType = f64>,
    Y: Ranged<ValueType = f64>,
{
    let Layout { chart, x, y, .. } = *layout;
    let (base_x, base_y) = panel.get_base_pixel();
    let bottom = ctx.plotting_area().get_pixel_range().1.end - base_y;
    let ticks: Vec<(i32, &str, bool)> = chart
        .x_ticks
        .iter()
        .filter(|(value, _)| x.holds(*value))
        .map(|(value, label)| {
            let power_of_ten = value.log10().fract().abs() < 1e-9;
            let (pixel, _) = ctx.backend_coord(&(*value, y.lo));
            (pixel - base_x, label.as_str(), power_of_ten)
        })
        .collect();
    let axis_style = BLACK.mix(0.7);
    for (pixel, _, _) in &ticks {
        panel
            .draw(&PathElement::new(
                vec![(*pixel, bottom), (*pixel, bottom + 5)],
                axis_style.stroke_width(1),
            ))
            .map_err(draw_error)?;
    }
    let mut order: Vec<&(i32, &str, bool)> = ticks.iter().collect();
    order.sort_by_key(|(pixel, _, power_of_ten)| (!power_of_ten, *pixel));
    let mut placed: Vec<(i32, i32)> = Vec::new();
    let style = (FAMILY, TICK_SIZE)
        .into_font()
        .color(&TEXT_COLOUR)
        .pos(Pos::new(HPos::Center, VPos::Top));
    for (pixel, label, _) in order {
        let half = text_size(label, TICK_SIZE).0 as i32 / 2 + 3;
        let span = (pixel - half, pixel + half);
        if placed
            .iter()
            .any(|(start, end)| span.0 < *end && span.1 > *start)
        {
            continue;
        }
        placed.push(span);
        panel
            .draw(&Text::new(
                label.to_string(),
                (*pixel, bottom + 7),
                style.clone(),
            ))
            .map_err(draw_error)?;
    }
    Ok(())
}

/// Draws `legend` in `area`, `top` pixels down: plotters' series labels, on a chart of its
/// own so that the box stays beside the data rather than over it.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    legend: &Legend,
    top: u32,
) -> Result<(), PlotError>
where
    DB::ErrorType: 'static,
{
    let mut ctx = ChartBuilder::on(area)
        .margin_top(top)
        .margin_left(LEGEND_GAP)
        .build_cartesian_2d(0.0..1.0, 0.0..1.0)
        .map_err(draw_error)?;
    for (i, text, reference) in &legend.entries {
        let (colour, width) = if *reference {
            (REFERENCE_COLOUR, 3)
        } else {
            (PALETTE[i % PALETTE.len()], 2)
        };
        ctx.draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
            .map_err(draw_error)?
            .label(text.as_str())
            .legend(move |(lx, ly)| {
                PathElement::new(
                    vec![(lx, ly), (lx + LEGEND_SAMPLE as i32 - 6, ly)],
                    colour.stroke_width(width),
                )
            });
    }
    if let Some(more) = &legend.more {
        ctx.draw_series(std::iter::empty::<Circle<(f64, f64), i32>>())
            .map_err(draw_error)?
            .label(more.as_str());
    }
    ctx.configure_series_labels()
        .position(SeriesLabelPosition::Coordinate(0, 0))
        .margin(LEGEND_PADDING)
        .legend_area_size(LEGEND_SAMPLE)
        .label_font((FAMILY, LEGEND_SIZE).into_font().color(&TEXT_COLOUR))
        .background_style(WHITE.filled())
        .border_style(BLACK.mix(0.3))
        .draw()
        .map_err(draw_error)
}
