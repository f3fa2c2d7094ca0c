//! The full vehicle against the half-car it reduces to, the traces of the models that were
//! there before it, the tyres' contact and the seat's end-stops.

use seat_harvester::model::{
    FrontAxle, ModelKind, Output, ParallelTracks, Parameters, SeatAxes, Simulation,
};

/// FNV-1a over the bytes of the values: a digest whose algorithm is written here, so that it
/// cannot change under the test.
struct Digest(u64);

impl Digest {
    fn new() -> Digest {
        Digest(0xcbf2_9ce4_8422_2325)
    }

    fn add(&mut self, value: f64) {
        for byte in value.to_bits().to_le_bytes() {
            self.0 ^= u64::from(byte);
            self.0 = self.0.wrapping_mul(0x0100_0000_01b3);
        }
    }
}

/// The outputs the FMU had before the full vehicle, in their order.
const EARLIER_OUTPUTS: usize = 23;

/// The digests of the earlier outputs over 10 s on the grid plus 700 off-grid instants, and
/// of the fore-aft axis alone (with `seat_axes` inertial, as it was), from the release before
/// the full vehicle, the end-stops and the gated tyre contact.
#[test]
fn the_paper_model_and_the_half_car_in_contact_keep_their_traces_bit_for_bit() {
    let half_car = |road_class: u8| Parameters {
        model: ModelKind::HalfCar,
        road_class,
        ..Parameters::default()
    };
    let cases = [
        (
            "paper, Table II",
            Parameters::default(),
            0x9377_65a3_61d7_36cb_u64,
        ),
        (
            "paper, Table III",
            Parameters {
                seat_mass: 40.05,
                seat_stiffness: 18726.12,
                seat_damping: 19940.5,
                travel_speed: 2.48,
                ..Parameters::default()
            },
            0x15c9_c3df_ab7e_c441,
        ),
        ("half-car, class C", half_car(3), 0xb91a_87f3_92ee_62d3),
        ("half-car, class E", half_car(5), 0xd0b8_46fb_5224_38e9),
        (
            "half-car, class E, a soft seat",
            Parameters {
                seat_stiffness: 2000.0,
                seat_damping: 547.0,
                ..half_car(5)
            },
            0xce7f_0f80_2745_a18b,
        ),
    ];
    let fore_aft = [
        0x600f_98ab_9823_3825_u64,
        0x600f_98ab_9823_3825,
        0xd2d3_642e_4297_746f,
        0xf04c_4393_4c84_8367,
        0xa8ff_d75c_90ee_2606,
    ];
    for ((name, parameters, expected), expected_x) in cases.into_iter().zip(fore_aft) {
        let parameters = Parameters {
            seat_axes: SeatAxes::Inertial,
            ..parameters
        };
        let mut simulation = Simulation::new(parameters, 0.0).unwrap();
        let (mut digest, mut digest_x) = (Digest::new(), Digest::new());
        for n in 1..=5000u32 {
            simulation.advance_to(f64::from(n) * 0.002).unwrap();
            for &output in &Output::ALL[..EARLIER_OUTPUTS] {
                let value = simulation.output(output);
                if output == Output::SeatAccelerationX {
                    digest_x.add(value);
                } else {
                    digest.add(value);
                }
            }
        }
        assert_eq!(simulation.output(Output::SeatEndStopForce), 0.0, "{name}");
        let mut off_grid = Simulation::new(parameters, 0.0).unwrap();
        for n in 1..=700u32 {
            off_grid.advance_to(f64::from(n) * 0.0137).unwrap();
            digest.add(off_grid.output(Output::SeatAcceleration));
            digest.add(off_grid.output(Output::FrontTyreForce));
        }
        assert_eq!(digest.0, expected, "{name}: {:016x}", digest.0);
        assert_eq!(digest_x.0, expected_x, "{name}, x: {:016x}", digest_x.0);
    }
}

fn full_vehicle(road_class: u8) -> Parameters {
    Parameters {
        model: ModelKind::FullVehicle,
        road_class,
        ..Parameters::default()
    }
}

/// The largest |a − b| over a trace, relative to the largest |b|.
fn relative_difference(a: &[f64], b: &[f64]) -> f64 {
    let scale = b
        .iter()
        .fold(0.0f64, |largest, value| largest.max(value.abs()));
    let difference = a
        .iter()
        .zip(b)
        .fold(0.0f64, |largest, (x, y)| largest.max((x - y).abs()));
    if scale == 0.0 {
        difference
    } else {
        difference / scale
    }
}

fn traces(parameters: Parameters, outputs: &[Output], steps: u32) -> Vec<Vec<f64>> {
    let mut simulation = Simulation::new(parameters, 0.0).unwrap();
    let mut traces = vec![Vec::new(); outputs.len()];
    for n in 1..=steps {
        simulation
            .advance_to(f64::from(n) * parameters.solver_step)
            .unwrap();
        for (trace, &output) in traces.iter_mut().zip(outputs) {
            trace.push(simulation.output(output));
        }
    }
    traces
}

/// With both tracks the same road and the seat on the centre line nothing makes the frame
/// roll: the roll stays zero, and heave, pitch and the seat are the half-car's with each
/// axle's two tyres taken together, to 1e-9 of each trace's largest value; on a road rough
/// enough to lift the tyres and hit the end-stops too.
#[test]
fn on_identical_tracks_the_full_vehicle_is_the_half_car() {
    let compared = [
        Output::SeatAcceleration,
        Output::SeatAccelerationX,
        Output::SeatTravel,
        Output::FrameAcceleration,
        Output::PitchAngle,
        Output::FrontTyreForce,
        Output::RearTyreForce,
        Output::SeatEndStopForce,
    ];
    for (road_class, travel_speed, seat_stiffness) in [
        (3, 5.0 / 3.6, 10_000.0),
        (5, 5.0 / 3.6, 2000.0),
        (6, 2.5, 10_000.0),
    ] {
        let full = Parameters {
            tracks: ParallelTracks::Identical,
            travel_speed,
            seat_stiffness,
            ..full_vehicle(road_class)
        };
        let half = Parameters {
            model: ModelKind::HalfCar,
            ..full
        };
        let steps = 30_000;
        let mut outputs = compared.to_vec();
        outputs.extend([Output::RollAngle, Output::SeatAccelerationY]);
        let full_traces = traces(full, &outputs, steps);
        let half_traces = traces(half, &compared, steps);
        for (index, output) in compared.iter().enumerate() {
            let difference = relative_difference(&full_traces[index], &half_traces[index]);
            eprintln!("class {road_class}, {output:?}: {difference:e}");
            assert!(
                difference < 1e-9,
                "class {road_class}, {output:?}: {difference:e}"
            );
        }
        for trace in &full_traces[compared.len()..] {
            assert!(trace.iter().all(|&value| value == 0.0));
        }
        if road_class == 6 {
            let (front, rear) = (&full_traces[5], &full_traces[6]);
            assert!(front.iter().chain(rear).any(|&force| force == 0.0));
        }
    }
}

/// On an isotropic road the tracks differ, so the frame rolls and the seat moves sideways.
/// The rear tyres carry different forces; the front ones, on a pivoting axle (the default),
/// the same, and on a rigid axle different ones.
#[test]
fn on_an_isotropic_road_the_frame_rolls() {
    let outputs = [
        Output::RollAngle,
        Output::SeatAccelerationY,
        Output::FrontLeftTyreForce,
        Output::FrontRightTyreForce,
        Output::RearLeftTyreForce,
        Output::RearRightTyreForce,
        Output::FrontRoadHeight,
        Output::FrontRightRoadHeight,
    ];
    let rms =
        |trace: &[f64]| (trace.iter().map(|v| v * v).sum::<f64>() / trace.len() as f64).sqrt();
    let differs = |a: &[f64], b: &[f64]| a.iter().zip(b).any(|(x, y)| x != y);
    let pivoting = traces(full_vehicle(5), &outputs, 5000);
    assert!(
        rms(&pivoting[0]) > 1e-4,
        "roll r.m.s. {} rad",
        rms(&pivoting[0])
    );
    assert!(
        rms(&pivoting[1]) > 0.01,
        "y r.m.s. {} m/s2",
        rms(&pivoting[1])
    );
    assert_eq!(pivoting[2], pivoting[3]);
    assert!(differs(&pivoting[4], &pivoting[5]));
    assert!(differs(&pivoting[6], &pivoting[7]));
    let rigid = Parameters {
        front_axle: FrontAxle::Rigid,
        ..full_vehicle(5)
    };
    let rigid = traces(rigid, &outputs, 5000);
    assert!(differs(&rigid[2], &rigid[3]));
}

/// A restored full vehicle continues as the original, bit for bit.
#[test]
fn a_restored_full_vehicle_continues_bit_for_bit() {
    let parameters = Parameters {
        seat_lateral_position: 0.3,
        ..full_vehicle(6)
    };
    let mut original = Simulation::new(parameters, 0.0).unwrap();
    original.advance_to(2.0).unwrap();
    original.advance_to(2.0011).unwrap();
    let mut restored = Simulation::from_bytes(&original.to_bytes()).unwrap();
    for n in 1..=2000u32 {
        let time = 2.002 + f64::from(n) * 0.002;
        original.advance_to(time).unwrap();
        restored.advance_to(time).unwrap();
        for output in Output::ALL {
            assert_eq!(
                original.output(output).to_bits(),
                restored.output(output).to_bits(),
                "{output:?} at {time} s"
            );
        }
    }
    // A fresh run is at rest at its start; one whose state was moved there is not.
    let fresh = Simulation::new(parameters, 0.0).unwrap();
    assert!(fresh.is_at_rest_at_start());
    let mut moved = fresh.to_bytes();
    let grid_state = 8 + 8 * seat_harvester::model::ParameterId::ALL.len() + 8 + 8;
    moved[grid_state..grid_state + 8].copy_from_slice(&0.01f64.to_le_bytes());
    let state = grid_state + 8 * 8 + 8;
    moved[state..state + 8].copy_from_slice(&0.01f64.to_le_bytes());
    assert!(!Simulation::from_bytes(&moved)
        .unwrap()
        .is_at_rest_at_start());
    // A full vehicle's bytes with another model's parameters are refused.
    let mut bytes = original.to_bytes();
    let model_offset = 8 + 8 * 16;
    bytes[model_offset..model_offset + 8].copy_from_slice(&2.0f64.to_le_bytes());
    assert!(Simulation::from_bytes(&bytes).is_err());
}

/// The seat's end-stops: a soft seat on a rough road travels beyond its free stroke without
/// them (148 mm against a 50 mm stroke for the half-car on class G, measured); with them
/// the travel stays within 20 mm of the stroke (68 mm), and the stops push only beyond it,
/// against the travel.
#[test]
fn the_end_stops_hold_the_seat_near_its_free_stroke() {
    for model in [ModelKind::HalfCar, ModelKind::FullVehicle] {
        let soft = Parameters {
            model,
            road_class: 7,
            seat_stiffness: 2000.0,
            seat_damping: 300.0,
            ..Parameters::default()
        };
        let outputs = [Output::SeatTravel, Output::SeatEndStopForce];
        let free = Parameters {
            end_stop_stiffness: 0.0,
            ..soft
        };
        let without = traces(free, &outputs, 10_000);
        let with = traces(soft, &outputs, 10_000);
        let largest = |trace: &[f64]| trace.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let stroke = soft.seat_free_stroke;
        eprintln!(
            "{model:?}: largest travel {:.4} m without stops, {:.4} m with",
            largest(&without[0]),
            largest(&with[0])
        );
        assert!(largest(&without[0]) > stroke + 0.03);
        assert!(largest(&with[0]) < stroke + 0.02);
        assert!(largest(&without[1]) == 0.0);
        let mut hits = 0;
        for (travel, force) in with[0].iter().zip(&with[1]) {
            if travel.abs() <= stroke {
                assert_eq!(*force, 0.0);
            } else {
                assert!(force * travel <= 0.0, "{force} N at {travel} m");
                hits += usize::from(*force != 0.0);
            }
        }
        assert!(hits > 0);
    }
}
