//! The full vehicle's expected response in the frequency domain
//! (`harness_paper::full_vehicle_response`, independent of the FMU's code) against the FMU's
//! time-domain runs over many road samples, axis by axis.

mod common;

use std::collections::BTreeMap;

use harness_core::assess::assessment::{assess, AxisRecord};
use harness_core::fmu::{open, Assignment, Experiment, Session};
use harness_core::iso2631::{Axis, EvaluationOptions};
use harness_paper::model::PaperModel;
use harness_paper::road_response::road_response;

const AXES: [(Axis, &str, &str); 3] = [
    (Axis::X, "x", "seat_acceleration_x"),
    (Axis::Y, "y", "seat_acceleration_y"),
    (Axis::Z, "z", "seat_acceleration"),
];

/// The quadratic mean of a_w (x, y, z) over `seeds` runs of `seconds` of the full vehicle on
/// `road_class` at `speed`, and the largest fraction of a run an axle's tyre spent off the
/// road.
fn time_domain(
    road_class: u8,
    speed: f64,
    seeds: std::ops::RangeInclusive<i32>,
    seconds: f64,
) -> ([f64; 3], f64) {
    let fmu = open(common::packed_fmu()).unwrap();
    let mut recorded: Vec<String> = AXES.iter().map(|(_, _, name)| name.to_string()).collect();
    recorded
        .extend(["front_contact_loss_fraction", "rear_contact_loss_fraction"].map(String::from));
    let mut session = Session::new(&fmu, &recorded).unwrap();
    let experiment = Experiment::new(0.0, seconds, 0.002).unwrap();
    let mut squares = [0.0; 3];
    let mut contact_loss = 0.0f64;
    let count = seeds.clone().count() as f64;
    for seed in seeds {
        let settings = [
            "model=full_vehicle".to_string(),
            format!("road_class={road_class}"),
            format!("V={speed}"),
            format!("seed={seed}"),
        ];
        let assignments: Vec<Assignment> = settings
            .iter()
            .map(|setting| Assignment::parse(&fmu.info, setting).unwrap())
            .collect();
        let trace = session.run(&assignments, &experiment).unwrap();
        let records = AXES.map(|(axis, _, name)| AxisRecord {
            axis,
            source: name.to_string(),
            samples: trace.column(name).unwrap(),
            weighting: None,
        });
        let assessment = assess(&records, 500.0, 8.0, &EvaluationOptions::default()).unwrap();
        for (index, (_, axis, _)) in AXES.iter().enumerate() {
            squares[index] += assessment.axes[*axis].a_w.powi(2);
        }
        for name in ["front_contact_loss_fraction", "rear_contact_loss_fraction"] {
            contact_loss = contact_loss.max(*trace.column(name).unwrap().last().unwrap());
        }
    }
    (squares.map(|sum| (sum / count).sqrt()), contact_loss)
}

fn full_vehicle(speed: f64) -> PaperModel {
    let fmu = open(common::packed_fmu()).unwrap();
    let values = BTreeMap::from([("model".to_string(), 3.0), ("V".to_string(), speed)]);
    PaperModel::from_values(&fmu.info, &values).unwrap()
}

/// Table II's seat on classes C and E at two speeds each where the tyres keep contact: the
/// expected a_w of each axis agrees with the quadratic mean of 20 runs of 60 s on road
/// samples of their own within 3 %.
#[test]
fn each_axis_expected_is_the_mean_of_many_road_samples() {
    let cases = [
        (3u8, 5.0 / 3.6, 1001),
        (3, 2.5, 2001),
        (5, 0.8, 3001),
        (5, 5.0 / 3.6, 4001),
    ];
    for (road_class, speed, first_seed) in cases {
        let expected = road_response(&full_vehicle(speed), road_class, speed).unwrap();
        let expected = [expected.a_w_x, expected.a_w_y, expected.a_w_z];
        let (measured, contact_loss) =
            time_domain(road_class, speed, first_seed..=first_seed + 19, 60.0);
        assert_eq!(contact_loss, 0.0, "class {road_class} at {speed} m/s");
        for (index, (_, axis, _)) in AXES.iter().enumerate() {
            let ratio = measured[index] / expected[index];
            eprintln!(
                "class {road_class} at {speed:.3} m/s, {axis}: expected {:.4} m/s2, 20 runs {:.4} \
                 m/s2 ({:+.2} %)",
                expected[index],
                measured[index],
                100.0 * (ratio - 1.0)
            );
            assert!(
                (ratio - 1.0).abs() < 0.03,
                "class {road_class} at {speed} m/s, {axis}: {} against {}",
                measured[index],
                expected[index]
            );
        }
    }
}
