//! The half-car's expected response in the frequency domain (`harness_paper::road_response`)
//! against the FMU's time-domain runs over many road samples.

mod common;

use std::collections::BTreeMap;

use harness_core::assess::assessment::{assess, AxisRecord};
use harness_core::fmu::{open, Assignment, Experiment, Session};
use harness_core::iso2631::{Axis, EvaluationOptions};
use harness_paper::model::PaperModel;
use harness_paper::road_response::road_response;

/// The quadratic mean over `seeds` road samples of `seconds`-long runs of the FMU on
/// `road_class` at `speed`: a_w of z (Wk) and x (Wd), and the largest fraction of the run a
/// tyre spent off the road.
fn time_domain(road_class: u8, speed: f64, seeds: i32, seconds: f64) -> ([f64; 2], f64) {
    let (a_w, _, contact_loss) = time_domain_moments(road_class, speed, seeds, seconds);
    (a_w, contact_loss)
}

/// As [`time_domain`], with the mean fourth power of the weighted accelerations (z, x),
/// (m/s²)⁴, from their VDVs: VDV⁴ / T of each run, averaged.
fn time_domain_moments(
    road_class: u8,
    speed: f64,
    seeds: i32,
    seconds: f64,
) -> ([f64; 2], [f64; 2], f64) {
    let fmu = open(common::packed_fmu()).unwrap();
    let recorded = [
        "seat_acceleration",
        "seat_acceleration_x",
        "front_contact_loss_fraction",
        "rear_contact_loss_fraction",
    ]
    .map(String::from);
    let mut session = Session::new(&fmu, &recorded).unwrap();
    let experiment = Experiment::new(0.0, seconds, 0.002).unwrap();
    let mut squares = [0.0; 2];
    let mut fourth_powers = [0.0; 2];
    let mut contact_loss = 0.0f64;
    for seed in 1..=seeds {
        let settings = [
            "model=half_car".to_string(),
            format!("road_class={road_class}"),
            format!("V={speed}"),
            format!("seed={seed}"),
        ];
        let assignments: Vec<Assignment> = settings
            .iter()
            .map(|setting| Assignment::parse(&fmu.info, setting).unwrap())
            .collect();
        let trace = session.run(&assignments, &experiment).unwrap();
        let records = [
            (Axis::Z, "seat_acceleration"),
            (Axis::X, "seat_acceleration_x"),
        ]
        .map(|(axis, name)| AxisRecord {
            axis,
            source: name.to_string(),
            samples: trace.column(name).unwrap(),
            weighting: None,
        });
        let assessment = assess(&records, 500.0, 8.0, &EvaluationOptions::default()).unwrap();
        for (index, axis) in ["z", "x"].into_iter().enumerate() {
            let summary = &assessment.axes[axis];
            squares[index] += summary.a_w.powi(2);
            fourth_powers[index] += summary.vdv.powi(4) / summary.duration_s;
        }
        for name in ["front_contact_loss_fraction", "rear_contact_loss_fraction"] {
            contact_loss = contact_loss.max(*trace.column(name).unwrap().last().unwrap());
        }
    }
    (
        squares.map(|sum| (sum / f64::from(seeds)).sqrt()),
        fourth_powers.map(|sum| sum / f64::from(seeds)),
        contact_loss,
    )
}

fn half_car(speed: f64) -> PaperModel {
    let fmu = open(common::packed_fmu()).unwrap();
    let values = BTreeMap::from([("model".to_string(), 2.0), ("V".to_string(), speed)]);
    PaperModel::from_values(&fmu.info, &values).unwrap()
}

/// Table II's seat on class E at Table II's speed: the expected a_w (z, Wk) agrees with the
/// quadratic mean of 20 runs of 60 s on different road samples within 3 %, and so does the
/// fore-aft a_w (x, Wd) within 5 %.
#[test]
fn the_expected_seat_vibration_is_the_mean_of_many_road_samples() {
    let speed = 5.0 / 3.6;
    let expected = road_response(&half_car(speed), 5, speed).unwrap();
    let ([z, x], contact_loss) = time_domain(5, speed, 20, 60.0);
    eprintln!(
        "class E at {speed:.3} m/s: a_wz expected {:.4}, 20 runs {z:.4}; a_wx expected {:.4}, \
         20 runs {x:.4}; contact lost at most {contact_loss:.4} of a run, expected {:?}",
        expected.a_w_z, expected.a_w_x, expected.contact_loss_probability
    );
    assert!(
        (z / expected.a_w_z - 1.0).abs() < 0.03,
        "a_wz: {z} against {}",
        expected.a_w_z
    );
    assert!(
        (x / expected.a_w_x - 1.0).abs() < 0.05,
        "a_wx: {x} against {}",
        expected.a_w_x
    );
}

/// On expected values the half-car's seat design does not depend on a road sample: three GA
/// seeds find the same k2 and c2 (within 1 %) and the same expected a_v (within 0.1 %).
#[test]
fn the_expected_value_design_is_the_same_from_three_ga_seeds() {
    use harness_core::optimize::GaOptions;
    use harness_paper::expected_design::{design_on_expected_values, DesignLimits};
    let designs = design_on_expected_values(
        &half_car(5.0 / 3.6),
        5,
        ["k2=2000:50000", "c2=500:20000"],
        DesignLimits {
            travel: 0.025,
            sag: 0.05,
        },
        &GaOptions {
            population_size: 20,
            generations: 40,
            ..GaOptions::default()
        },
        &[1, 2, 3],
    )
    .unwrap();
    for design in &designs {
        eprintln!(
            "seed {}: k2 {:.1} N/m, c2 {:.1} N.s/m, a_v {:.4} m/s² (a_wz {:.4}), travel 3σ {:.4} m, sag {:.4} m",
            design.seed,
            design.k2,
            design.c2,
            design.response.vibration_total_value(),
            design.response.a_w_z,
            3.0 * design.response.seat_travel_rms,
            design.sag
        );
    }
    let first = &designs[0];
    for design in &designs[1..] {
        assert!((design.k2 / first.k2 - 1.0).abs() < 0.01, "{design:?}");
        assert!((design.c2 / first.c2 - 1.0).abs() < 0.01, "{design:?}");
        let ratio =
            design.response.vibration_total_value() / first.response.vibration_total_value();
        assert!((ratio - 1.0).abs() < 1e-3, "{design:?}");
    }
}

/// Three points of `harness guidance` (8 h a day, Table II's seat) against the FMU in the
/// time domain: the A(8) of 12 runs of 60 s on different road samples (their quadratic mean)
/// within 5 % of the guidance's expected A(8), at speeds near the class's action-value
/// crossing.
#[test]
fn three_points_of_the_speed_guidance_hold_in_the_time_domain() {
    use harness_paper::guidance::{guidance, GuidanceSettings};
    for (road_class, speed) in [(3u8, 1.25), (4, 0.9), (5, 0.7)] {
        let settings = GuidanceSettings {
            hours: 8.0,
            other_tasks: Vec::new(),
            speeds: vec![speed],
            kurtosis: harness_paper::guidance::GAUSSIAN_KURTOSIS,
        };
        let classes = guidance(&half_car(speed), &settings).unwrap();
        let expected = classes[usize::from(road_class) - 1].points[0];
        let ([z, x], contact_loss) = time_domain(road_class, speed, 12, 60.0);
        let a8 = (1.4 * x).max(z);
        eprintln!(
            "class {road_class} at {speed} m/s: A(8) expected {:.4}, time domain {a8:.4} \
             (a_wz {z:.4}, a_wx {x:.4}); contact lost at most {contact_loss}",
            expected.a8
        );
        assert!(
            (a8 / expected.a8 - 1.0).abs() < 0.05,
            "class {road_class} at {speed} m/s: {a8} against {}",
            expected.a8
        );
    }
}

/// The guidance figure draws the EU values as reference levels (black, dashed), not as two
/// more curves among the classes', and its speeds in km/h; its table gives each speed in
/// both units.
#[test]
fn the_guidance_figure_and_table_read_as_an_operator_reads_them() {
    use harness_paper::guidance::{figure, guidance, markdown_table, GuidanceSettings};
    let settings = GuidanceSettings {
        hours: 8.0,
        other_tasks: Vec::new(),
        speeds: vec![0.5, 1.0, 1.5],
        kurtosis: harness_paper::guidance::GAUSSIAN_KURTOSIS,
    };
    let classes = guidance(&half_car(1.0), &settings).unwrap();
    let drawn = figure(&classes, &settings);
    let references = |chart: &harness_core::plot::Chart| -> Vec<String> {
        chart
            .series
            .iter()
            .filter(|series| series.reference)
            .map(|series| series.label.clone())
            .collect()
    };
    assert_eq!(
        references(&drawn.charts[0]),
        ["EU action value 0.5 m/s²", "EU limit value 1.15 m/s²"]
    );
    assert_eq!(
        references(&drawn.charts[1]),
        ["EU action value 9.1 m/s^1.75", "EU limit value 21 m/s^1.75"]
    );
    let chart = &drawn.charts[0];
    assert!(
        chart
            .series
            .iter()
            .filter(|series| !series.reference)
            .count()
            == 8
    );
    assert!(chart.x_label.contains("km/h"));
    assert_eq!(chart.series[0].x, [1.8, 3.6, 5.4]);
    let table = markdown_table(&classes, &settings);
    assert!(
        table.contains("m/s (") && table.contains(" km/h)"),
        "{table}"
    );
}

/// `guidance --hours 4` on classes C and E: the speed is the lower of A(8)'s and the VDV's,
/// and under 6 h a day the VDV sets it. Each measure's speed checked in the time domain,
/// independently of the frequency domain and of its Gaussian VDV: the FMU run on 12 road
/// samples of 60 s at that speed gives A(8) for 4 h within 5 % of 0.5 m/s² at A(8)'s speed,
/// and the VDV for 4 h from the runs' own fourth powers, (E[a⁴]·4 h)^¼, within 5 % of
/// 9.1 m/s^1.75 at the VDV's.
#[test]
fn the_guidance_speeds_for_a8_and_for_vdv_hold_in_the_time_domain() {
    use harness_paper::guidance::{guidance, GuidanceSettings, Measure, GAUSSIAN_KURTOSIS};
    let settings = GuidanceSettings {
        hours: 4.0,
        other_tasks: Vec::new(),
        speeds: (0..59).map(|index| 0.1 + 0.05 * f64::from(index)).collect(),
        kurtosis: GAUSSIAN_KURTOSIS,
    };
    let classes = guidance(&half_car(1.0), &settings).unwrap();
    let seconds = 4.0 * 3600.0;
    for road_class in [3u8, 5] {
        let limit = classes[usize::from(road_class) - 1].below_action;
        let (by_a8, by_vdv) = (limit.by_a8.unwrap(), limit.by_vdv.unwrap());
        assert_eq!(limit.set_by, Measure::Vdv, "class {road_class}: {limit:?}");
        assert_eq!(limit.speed, Some(by_vdv.min(by_a8)));
        let ([z, x], _, _) = time_domain_moments(road_class, by_a8, 12, 60.0);
        let a8 = (1.4 * x).max(z) * (4.0f64 / 8.0).sqrt();
        let (_, [z4, x4], _) = time_domain_moments(road_class, by_vdv, 12, 60.0);
        let vdv = ((1.4f64.powi(4) * x4).max(z4) * seconds).powf(0.25);
        eprintln!(
            "class {road_class}, 4 h: A(8) {a8:.4} m/s² at {by_a8:.3} m/s, VDV {vdv:.3} \
             m/s^1.75 at {by_vdv:.3} m/s (time domain)"
        );
        assert!(
            (a8 / 0.5 - 1.0).abs() < 0.05,
            "class {road_class}: A(8) {a8}"
        );
        assert!(
            (vdv / 9.1 - 1.0).abs() < 0.05,
            "class {road_class}: VDV {vdv}"
        );
    }
}

/// A measured task enters the guidance as `assess --json` reports it: the road record of the
/// example day (6 min of it, with shocks: crest factor above 9) taken from its JSON moves A(8)'s
/// speeds exactly as the same a_w typed per axis does, and the VDV's speeds lower, since
/// its own fourth powers exceed a Gaussian ride's.
#[test]
fn a_measured_task_brings_its_own_dose() {
    let folder = tempfile::tempdir().unwrap();
    let road = common::workspace_root().join("examples/records/day/road_in_g.csv");
    let (success, json, stderr) = common::harness(&[
        "assess",
        road.to_str().unwrap(),
        "--columns",
        "X,Y,Z",
        "--hours",
        "0.1",
        "--json",
    ]);
    assert!(success, "{stderr}");
    let measured = folder.path().join("road.json");
    std::fs::write(&measured, &json).unwrap();
    let assessment: serde_json::Value = serde_json::from_str(&json).unwrap();
    let a_w = |axis: &str| assessment["axes"][axis]["a_w"].as_f64().unwrap();
    let typed = format!("x={},y={},z={}:0.1", a_w("x"), a_w("y"), a_w("z"));
    let out = folder.path().join("guidance");
    let guidance = |task: &[&str]| -> serde_json::Value {
        let mut arguments = vec![
            "guidance",
            "--hours",
            "4",
            "--out",
            out.to_str().unwrap(),
            "--json",
        ];
        arguments.extend_from_slice(task);
        let (success, stdout, stderr) = common::harness(&arguments);
        assert!(success, "{stderr}");
        serde_json::from_str(&stdout).unwrap()
    };
    let from_file = guidance(&["--task-from", measured.to_str().unwrap()]);
    let from_values = guidance(&["--task", &typed]);
    let alone = guidance(&[]);
    let speed = |report: &serde_json::Value, class: usize, measure: &str| {
        report["classes"][class]["below_action"][measure]
            .as_f64()
            .unwrap()
    };
    for class in [2, 4] {
        let (file_a8, typed_a8) = (
            speed(&from_file, class, "by_a8"),
            speed(&from_values, class, "by_a8"),
        );
        assert!((file_a8 / typed_a8 - 1.0).abs() < 1e-9, "class {class}");
        assert!(file_a8 < speed(&alone, class, "by_a8"), "class {class}");
        let (file_vdv, typed_vdv) = (
            speed(&from_file, class, "by_vdv"),
            speed(&from_values, class, "by_vdv"),
        );
        assert!(
            file_vdv < typed_vdv,
            "class {class}: {file_vdv} against {typed_vdv}"
        );
    }
    // A file that is not an assessment is refused, naming it.
    std::fs::write(folder.path().join("other.json"), "{\"a\": 1}").unwrap();
    let (success, _, stderr) = common::harness(&[
        "guidance",
        "--task-from",
        folder.path().join("other.json").to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!success && stderr.contains("not an assessment"), "{stderr}");
}

/// `guidance --sensitivity`: each assumption at both ends of its range. The answers as
/// modelled are the guidance's own; the physics sets the directions (a higher seat above
/// the pitch axis raises the fore-aft 1.4·a_w,x and leaves a_w,z; a shorter contact patch
/// filters less of the road, so a_w,z rises and the speeds fall); an assumption that moves
/// an answer by more than 20 % is warned of, in the text and the JSON; the figure is written.
#[test]
fn the_weight_of_each_assumption_is_stated() {
    let folder = tempfile::tempdir().unwrap();
    let out = folder.path().join("guidance");
    let (success, stdout, stderr) = common::harness(&[
        "guidance",
        "--sensitivity",
        "--out",
        out.to_str().unwrap(),
        "--json",
    ]);
    assert!(success, "{stderr}");
    let report: serde_json::Value = serde_json::from_str(&stdout).unwrap();
    let sensitivity = &report["sensitivity"];
    let names: Vec<&str> = sensitivity["swings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|swing| swing["name"].as_str().unwrap())
        .collect();
    assert_eq!(names, ["hs", "Lc", "I1", "kt", "ct"]);
    for (index, class) in [2usize, 3, 4].into_iter().enumerate() {
        assert_eq!(
            sensitivity["nominal"]["speeds"][index],
            report["classes"][class]["below_action"]["speed"]
        );
    }
    let swing = |name: &str| {
        sensitivity["swings"]
            .as_array()
            .unwrap()
            .iter()
            .find(|swing| swing["name"] == name)
            .unwrap()
            .clone()
    };
    let value = |swing: &serde_json::Value, end: &str, key: &str| swing[end][key].as_f64().unwrap();
    let hs = swing("hs");
    assert!(value(&hs, "at_high", "k_a_w_x") > value(&hs, "at_low", "k_a_w_x"));
    assert!((value(&hs, "at_high", "a_w_z") / value(&hs, "at_low", "a_w_z") - 1.0).abs() < 1e-9);
    let contact = swing("Lc");
    assert!(value(&contact, "at_low", "a_w_z") > value(&contact, "at_high", "a_w_z"));
    let speed = |swing: &serde_json::Value, end: &str| swing[end]["speeds"][2].as_f64().unwrap();
    assert!(speed(&contact, "at_low") < speed(&contact, "at_high"));
    let warnings: Vec<&str> = report["assumption_warnings"]
        .as_array()
        .unwrap()
        .iter()
        .map(|warning| warning.as_str().unwrap())
        .collect();
    assert!(
        warnings
            .iter()
            .any(|warning| warning.starts_with("Lc over 0.15–0.35 m moves")),
        "{warnings:?}"
    );
    for file in [
        "sensitivity.md",
        "sensitivity.json",
        "sensitivity.png",
        "sensitivity.svg",
    ] {
        assert!(out.join(file).is_file(), "{file}");
    }
    let (success, text, _) = common::harness(&["guidance", "--out", out.to_str().unwrap()]);
    assert!(
        success && text.contains("warning: an assumption weighs on the answer: Lc over"),
        "{text}"
    );
}

/// The weight of each assumption on the seat's design: at each end of each range the design
/// found again is at least as good there as the design as modelled (the search starts from
/// it), and at the low end of Lc it agrees with a GA run from scratch on the changed machine
/// (expected a_v within 0.1 %).
#[test]
fn the_design_found_again_at_each_assumption_end_is_the_optimum_there() {
    use harness_core::optimize::GaOptions;
    use harness_paper::design_sensitivity::design_sensitivity;
    use harness_paper::expected_design::{design_on_expected_values, DesignLimits};
    let model = half_car(5.0 / 3.6);
    let bounds = ["k2=2000:50000", "c2=500:20000"];
    let limits = DesignLimits {
        travel: 0.025,
        sag: 0.05,
    };
    let options = GaOptions {
        population_size: 20,
        generations: 40,
        ..GaOptions::default()
    };
    let design = design_on_expected_values(&model, 5, bounds, limits, &options, &[1])
        .unwrap()
        .remove(0);
    let sensitivity = design_sensitivity(&model, 5, bounds, limits, &design).unwrap();
    assert_eq!(sensitivity.swings.len(), 5);
    for swing in &sensitivity.swings {
        for end in [&swing.at_low, &swing.at_high] {
            eprintln!("{} at {}: {end:?}", swing.name, end.value);
            assert!(
                end.a_v <= end.modelled_design_a_v * (1.0 + 1e-12),
                "{}: {end:?}",
                swing.name
            );
        }
    }
    let lc = sensitivity
        .swings
        .iter()
        .find(|swing| swing.name == "Lc")
        .unwrap();
    let changed = harness_paper::sensitivity::with_value(&model, "Lc", lc.at_low.value);
    let fresh = design_on_expected_values(&changed, 5, bounds, limits, &options, &[2])
        .unwrap()
        .remove(0);
    let fresh_a_v = fresh.response.vibration_total_value();
    assert!(
        (lc.at_low.a_v / fresh_a_v - 1.0).abs() < 1e-3,
        "{} against {fresh_a_v}",
        lc.at_low.a_v
    );
    assert!(sensitivity.markdown().contains("| Lc | low | 0.15 m |"));
}
