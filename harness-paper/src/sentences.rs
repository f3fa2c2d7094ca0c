//! The sentences of the reproduction report that state a result, each generated from the
//! result it states, so that no sentence can say more (or other) than the numbers beside it:
//! one seed is not "every seed", a design the compass search improved is not "confirmed", a
//! design above the paper's is not "below" it.

use serde::Serialize;

use crate::report::GaRun;

use harness_core::optimize::design::CONVERGED_WITHIN;

/// The ratio of ours to the paper's figure within which the two are said to agree in size.
const SAME_SIZE: (f64, f64) = (0.5, 2.0);

/// The report's sentences that state a result, each generated from it.
#[derive(Debug, Clone, Serialize)]
pub struct Sentences {
    pub ours_origin: String,
    pub confirmation: String,
    pub corner: String,
    pub paper_verdict: String,
    pub optimum_rms_row: String,
    pub optimum_design_row: String,
    pub frame_row: String,
    pub pitch_row: String,
    pub seat_row: String,
    pub soft_row: String,
    pub rigid_row: String,
    pub seeds_agree: String,
    pub half_car_check: String,
    pub expected_limits: String,
}

/// A GA seed's answer after its check: the compass search's design where it is better.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CheckedAnswer {
    pub seed: u64,
    pub objective: f64,
    /// Whether the compass search improved on the GA's answer (and by how much, relative).
    pub improved_by: Option<f64>,
    /// Whether every variable of the checked design lies on a bound.
    pub at_corner: bool,
    /// Whether the answer was checked at all.
    pub checked: bool,
}

impl CheckedAnswer {
    pub fn of(run: &GaRun) -> CheckedAnswer {
        let improved_by = match (run.check_objective, run.confirmed) {
            (Some(check), Some(false)) if check < run.objective => {
                Some(1.0 - check / run.objective)
            }
            _ => None,
        };
        CheckedAnswer {
            seed: run.seed,
            objective: run
                .check_objective
                .filter(|_| improved_by.is_some())
                .unwrap_or(run.objective),
            improved_by,
            at_corner: run.check_objective.is_some()
                && run.check_at_bounds.len() == run.values.len(),
            checked: run.check_objective.is_some(),
        }
    }
}

/// "seed 1", "seeds 1 and 2", "seeds 1, 2 and 3".
fn seeds_text(seeds: &[u64]) -> String {
    let names: Vec<String> = seeds.iter().map(u64::to_string).collect();
    match names.as_slice() {
        [] => "no seed".into(),
        [one] => format!("seed {one}"),
        [init @ .., last] => format!("seeds {} and {last}", init.join(", ")),
    }
}

fn percent(fraction: f64) -> String {
    let value = 100.0 * fraction;
    if value.abs() < 0.1 {
        format!("{value:.3} %")
    } else {
        format!("{value:.1} %")
    }
}

/// Where our optimum came from: "the compass search from seed 2's GA answer (4.8 % lower
/// than the GA's)", "seed 1's GA answer, confirmed by the compass search".
pub fn ours_origin(best: &CheckedAnswer) -> String {
    match (best.checked, best.improved_by) {
        (false, _) => format!(
            "seed {}'s GA answer, not checked by the compass search",
            best.seed
        ),
        (true, None) => format!(
            "seed {}'s GA answer, confirmed by the compass search",
            best.seed
        ),
        (true, Some(gain)) => format!(
            "the compass search's design from seed {}'s GA answer, {} lower than the GA's",
            best.seed,
            percent(gain)
        ),
    }
}

/// Whether the GA answers were confirmed, and what the compass search's gains mean.
pub fn confirmation(answers: &[CheckedAnswer]) -> String {
    let unchecked: Vec<u64> = answers
        .iter()
        .filter(|answer| !answer.checked)
        .map(|answer| answer.seed)
        .collect();
    let confirmed: Vec<u64> = answers
        .iter()
        .filter(|answer| answer.checked && answer.improved_by.is_none())
        .map(|answer| answer.seed)
        .collect();
    let mut parts = Vec::new();
    if !confirmed.is_empty() {
        let every = confirmed.len() == answers.len() && answers.len() > 1;
        parts.push(format!(
            "The compass search from the GA answer of {} finds no better design (within \
             0.01 %)",
            if every {
                format!("every seed ({})", seeds_text(&confirmed))
            } else {
                seeds_text(&confirmed)
            }
        ));
    }
    for answer in answers {
        if let Some(gain) = answer.improved_by {
            parts.push(format!(
                "the compass search from seed {}'s GA answer finds a design {} lower{}",
                answer.seed,
                percent(gain),
                if gain < CONVERGED_WITHIN {
                    ", a polish within what the GA's last generations move"
                } else {
                    ": that GA run had not converged"
                }
            ));
        }
    }
    if !unchecked.is_empty() {
        parts.push(format!("{} not checked", seeds_text(&unchecked)));
    }
    let mut text = parts.join("; ");
    if let Some(first) = text.get(0..1) {
        text = first.to_uppercase() + &text[1..];
    }
    text.push('.');
    text
}

/// Whether the checked designs lie on a corner of the bounds, and, only when every one
/// does, why.
pub fn corner(answers: &[CheckedAnswer]) -> String {
    let checked: Vec<&CheckedAnswer> = answers.iter().filter(|answer| answer.checked).collect();
    let at_corner: Vec<u64> = checked
        .iter()
        .filter(|answer| answer.at_corner)
        .map(|answer| answer.seed)
        .collect();
    if checked.is_empty() {
        return "No GA answer was checked, so where the optimum lies within the bounds is not \
                known."
            .into();
    }
    let why = "In the published topology k2 and c2 join the seat to the ground, so the \
               stiffest and most damped seat moves least, and the lightest seat and the \
               fastest speed (its forcing frequency furthest above the frame's resonance) \
               finish the job.";
    match (at_corner.len(), checked.len()) {
        (0, _) => format!(
            "No checked design has every variable on a bound of Table III ({} checked).",
            seeds_text(&checked.iter().map(|answer| answer.seed).collect::<Vec<_>>())
        ),
        (1, 1) => format!(
            "The one seed's checked design ({}) has every variable on a bound of Table III, a \
             corner of the search box; more seeds would show whether others end there too. {why}",
            seeds_text(&at_corner)
        ),
        (all, count) if all == count => format!(
            "Every seed's checked design ({}) has every variable on a bound of Table III, a \
             corner of the search box. {why}",
            seeds_text(&at_corner)
        ),
        _ => format!(
            "The checked designs of {} have every variable on a bound of Table III; the \
             others do not (see the table).",
            seeds_text(&at_corner)
        ),
    }
}

/// The answer to "is the paper's optimum the true optimum within its bounds?".
pub fn paper_verdict(ours: f64, paper: f64, ours_values: &str) -> String {
    if ours < paper * (1.0 - 1e-4) {
        format!(
            "**Is the paper's optimum the true optimum within its bounds? No.** Our optimum, \
             {ours_values}, gives {ours:.4} m/s², {} below the {paper:.4} m/s² that the \
             paper's point gives in the same model.",
            percent(1.0 - ours / paper)
        )
    } else {
        format!(
            "**Is the paper's optimum the true optimum within its bounds? This run found \
             nothing better**: our best design, {ours_values}, gives {ours:.4} m/s² against \
             {paper:.4} m/s² at the paper's point ({} higher); a larger population, more \
             generations or more seeds may.",
            percent(ours / paper - 1.0)
        )
    }
}

/// The "difference and why" of the RMS at the optimum.
pub fn optimum_rms_row(ours: f64, published: f64) -> String {
    let change = ours / published - 1.0;
    if change < 0.0 {
        format!(
            "{} below the paper's: the paper's point is not the optimum of its own problem",
            percent(-change)
        )
    } else {
        format!(
            "{} above the paper's: this run did not reach the paper's optimum",
            percent(change)
        )
    }
}

/// The "difference and why" of the optimum's design.
pub fn optimum_design_row(best: &CheckedAnswer) -> String {
    if best.at_corner {
        "ours is a corner of the bounds (every variable on a bound; see below); the paper's \
         point is not"
            .into()
    } else if best.checked {
        "ours is not a corner of the bounds: see below".into()
    } else {
        "not checked by the compass search".into()
    }
}

/// How a figure of ours compares in size with the paper's: "agrees in size (ours 1.2 times
/// the paper's)" or "ours is 1000 times the paper's".
pub fn size_comparison(ours: f64, published: f64) -> String {
    let ratio = ours / published;
    if (SAME_SIZE.0..=SAME_SIZE.1).contains(&ratio) {
        format!("agrees in size (ours {ratio:.2} times the paper's)")
    } else {
        format!("ours is {} times the paper's", significant(ratio))
    }
}

fn significant(value: f64) -> String {
    harness_core::number_format::significant(value, 2)
}

/// The no-suspension case against the paper's words ("very small seat motion, but very high
/// RMS acceleration"): its peak seat motion against the baseline's, its RMS against the
/// baseline's.
pub fn rigid_row(rigid_peak: f64, baseline_peak: f64, rigid_rms: f64, baseline_rms: f64) -> String {
    let motion = if rigid_peak < 0.5 * baseline_peak {
        format!(
            "the motion agrees ({} of the baseline's peak)",
            percent(rigid_peak / baseline_peak)
        )
    } else {
        "the motion does not: it is not much smaller than the baseline's".into()
    };
    let acceleration = if rigid_rms < baseline_rms {
        format!(
            "the acceleration does not ({} of the baseline's): k2 ties the seat to the ground \
             (below)",
            percent(rigid_rms / baseline_rms)
        )
    } else {
        "the acceleration agrees: it is above the baseline's".into()
    };
    format!("{motion}; {acceleration}")
}

/// The seat's motion after settling (ours in m) against the paper's figure in "mm": read in
/// mm, and in m where that makes it about a thousand times smaller than ours.
pub fn seat_row(ours_m: f64, published_mm: f64) -> String {
    let in_mm = 1e3 * ours_m / published_mm;
    if (300.0..=3000.0).contains(&in_mm) {
        format!(
            "ours is {} times the paper's figure read in mm: the paper's unit is probably m, \
             not mm (read in m, it {})",
            significant(in_mm),
            size_comparison(ours_m, published_mm)
        )
    } else {
        size_comparison(1e3 * ours_m, published_mm)
    }
}

/// Whether the seeds' designs agree, or that one seed cannot say.
pub fn seeds_agree(seed_count: usize, agree: bool) -> String {
    match (seed_count, agree) {
        (0 | 1, _) => "One seed was run, so whether the seeds agree is not known: give more \
                       with --seeds (for example --seeds 1,2,3)."
            .into(),
        (_, true) => format!("All {seed_count} seeds find the same design (within 0.1 %)."),
        (_, false) => format!("The {seed_count} seeds' designs differ by more than 0.1 %."),
    }
}

/// The half-car GA's check, in words.
pub fn half_car_check(run: &GaRun) -> String {
    let answer = CheckedAnswer::of(run);
    match (run.check_objective, answer.improved_by) {
        (None, _) => "not run".into(),
        (Some(check), None) => format!("{check:.4} m/s², no better design"),
        (Some(check), Some(gain)) => format!(
            "{check:.4} m/s², a design {} lower{}",
            percent(gain),
            if gain < CONVERGED_WITHIN {
                ", a polish"
            } else {
                ": the GA had not converged"
            }
        ),
    }
}

/// Whether the seats meet the design limits and which axis sets A(8), from the expected
/// values of Table II's seat (`baseline`) and the designed one.
pub fn expected_limits(
    baseline: &crate::expected_section::SeatResult,
    designed: Option<&crate::expected_section::SeatResult>,
    travel_limit: f64,
    sag_limit: f64,
) -> String {
    let breaks = |seat: &crate::expected_section::SeatResult| {
        let mut broken = Vec::new();
        if seat.expected_travel_3_sigma > travel_limit {
            broken.push("its travel");
        }
        if seat.sag > sag_limit {
            broken.push("its sag");
        }
        broken
    };
    let mut text = match breaks(baseline).as_slice() {
        [] => "Table II's seat meets both design limits".to_string(),
        [one] => format!("Table II's seat breaks one design limit ({one})"),
        _ => "Table II's seat breaks both design limits (its travel and its sag)".to_string(),
    };
    if let Some(designed) = designed {
        let change = designed.expected_a_v / baseline.expected_a_v - 1.0;
        let versus = if change >= 0.0 {
            format!("at an a_v {} higher", percent(change))
        } else {
            format!("at an a_v {} lower", percent(-change))
        };
        match breaks(designed).as_slice() {
            [] => text.push_str(&format!("; the designed seat meets them, {versus}")),
            broken => text.push_str(&format!(
                "; the designed seat breaks {}, {versus}",
                broken.join(" and ")
            )),
        }
    }
    text.push('.');
    let sets = |seat: &crate::expected_section::SeatResult| {
        if 1.4 * seat.expected_a_w_x > seat.expected_a_w_z {
            "x"
        } else {
            "z"
        }
    };
    text.push_str(&match sets(baseline) {
        "x" => format!(
            " The fore-aft axis sets A(8) of Table II's seat: 1.4·a_wx = {:.3} m/s² exceeds \
             a_wz = {:.3} m/s², and the seat's vertical suspension does not isolate it.",
            1.4 * baseline.expected_a_w_x,
            baseline.expected_a_w_z
        ),
        _ => format!(
            " The vertical axis sets A(8) of Table II's seat: a_wz = {:.3} m/s² exceeds \
             1.4·a_wx = {:.3} m/s².",
            baseline.expected_a_w_z,
            1.4 * baseline.expected_a_w_x
        ),
    });
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(seed: u64, objective: f64, check: Option<f64>, corner: bool) -> GaRun {
        GaRun {
            seed,
            values: ["m2", "k2"]
                .iter()
                .map(|name| crate::report::NamedValue {
                    name: name.to_string(),
                    value: 1.0,
                })
                .collect(),
            objective,
            violation: 0.0,
            feasible: true,
            evaluations: 10,
            wall_time_s: 0.1,
            check_objective: check,
            check_at_bounds: if corner {
                vec!["m2".into(), "k2".into()]
            } else {
                vec!["m2".into()]
            },
            confirmed: check.map(|check| check >= objective * (1.0 - 1e-4)),
        }
    }

    #[test]
    fn one_seed_is_not_every_seed() {
        let answers = [CheckedAnswer::of(&run(1, 0.3, Some(0.3), true))];
        let text = corner(&answers);
        assert!(
            text.starts_with("The one seed's checked design (seed 1)"),
            "{text}"
        );
        assert!(!text.contains("Every seed"), "{text}");
        assert!(seeds_agree(1, true).starts_with("One seed was run"));
        assert_eq!(
            seeds_agree(3, true),
            "All 3 seeds find the same design (within 0.1 %)."
        );
    }

    #[test]
    fn an_improved_answer_is_not_confirmed_and_a_polish_is_not_unconverged() {
        let answers = [
            CheckedAnswer::of(&run(1, 0.30, Some(0.30), true)),
            CheckedAnswer::of(&run(2, 0.30, Some(0.2999), true)),
            CheckedAnswer::of(&run(3, 0.46, Some(0.268), false)),
        ];
        let text = confirmation(&answers);
        assert!(
            text.starts_with(
                "The compass search from the GA answer of seed 1 finds no better design"
            ),
            "{text}"
        );
        assert!(
            text.contains("from seed 2's GA answer finds a design 0.033 % lower, a polish"),
            "{text}"
        );
        assert!(
            text.contains(
                "from seed 3's GA answer finds a design 41.7 % lower: that GA run had not converged"
            ),
            "{text}"
        );
        let corner_text = corner(&answers);
        assert!(
            corner_text
                .starts_with("The checked designs of seeds 1 and 2 have every variable on a bound"),
            "{corner_text}"
        );
        assert_eq!(
            ours_origin(&answers[2]),
            "the compass search's design from seed 3's GA answer, 41.7 % lower than the GA's"
        );
    }

    #[test]
    fn above_the_paper_is_not_below_it() {
        assert!(optimum_rms_row(0.4602, 0.2726).starts_with("68.8 % above the paper's"));
        assert!(optimum_rms_row(0.2680, 0.2726).starts_with("1.7 % below the paper's"));
        assert!(paper_verdict(0.4602, 0.2729, "x").contains("This run found nothing better"));
        assert!(paper_verdict(0.2680, 0.2729, "x").contains("No.**"));
    }

    #[test]
    fn the_seats_settled_motion_is_read_in_both_units() {
        let text = seat_row(0.00183, 0.002);
        assert!(
            text.starts_with("ours is 915 times the paper's figure read in mm"),
            "{text}"
        );
        assert!(
            text.ends_with("(read in m, it agrees in size (ours 0.92 times the paper's))"),
            "{text}"
        );
        assert_eq!(
            seat_row(0.000002, 0.002),
            "agrees in size (ours 1.00 times the paper's)"
        );
    }

    #[test]
    fn sizes_are_compared_by_their_ratio() {
        assert_eq!(
            size_comparison(0.061, 0.05),
            "agrees in size (ours 1.22 times the paper's)"
        );
        assert_eq!(
            size_comparison(0.01, 0.00001),
            "ours is 1000 times the paper's"
        );
    }
}
