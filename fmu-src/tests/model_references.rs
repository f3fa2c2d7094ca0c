//! The model against references derived independently of its code: RK4's order of
//! convergence, the analytic frequency response of the linear system, the closed-form
//! pitch, and the determinism of the random terrain.

use nalgebra::{Matrix2, Vector2};
use num_complex::Complex64;
use seat_harvester::model::excitation::RandomSequence;
use seat_harvester::model::{ModelKind, Parameters, Simulation};

fn sinusoid_only() -> Parameters {
    Parameters {
        random_amplitude: 0.0,
        ..Parameters::default()
    }
}

fn run_to(parameters: Parameters, stop_time: f64) -> Simulation {
    let mut simulation = Simulation::new(parameters, 0.0).unwrap();
    simulation.advance_to(stop_time).unwrap();
    simulation
}

fn state_vector(simulation: &Simulation) -> Vec<f64> {
    let state = simulation.planar_state().unwrap();
    state
        .displacement
        .iter()
        .chain(state.velocity.iter())
        .copied()
        .collect()
}

#[test]
fn rk4_converges_with_fourth_order() {
    // Differences between successive halvings of the step shrink by 2^4 = 16.
    let steps = [0.01, 0.005, 0.0025];
    let finals: Vec<Vec<f64>> = steps
        .iter()
        .map(|&step| {
            state_vector(&run_to(
                Parameters {
                    solver_step: step,
                    ..sinusoid_only()
                },
                2.0,
            ))
        })
        .collect();
    let difference = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).powi(2))
            .sum::<f64>()
            .sqrt()
    };
    let coarse = difference(&finals[0], &finals[1]);
    let fine = difference(&finals[1], &finals[2]);
    let ratio = coarse / fine;
    eprintln!("RK4 convergence ratio {ratio:.3}");
    assert!(
        (14.0..18.0).contains(&ratio),
        "convergence ratio {ratio} (coarse {coarse}, fine {fine})"
    );
}

/// Least-squares amplitude of a sinusoid of angular frequency `omega` (plus offset).
fn fitted_amplitude(times: &[f64], values: &[f64], omega: f64) -> f64 {
    let rows = times.len();
    let design = nalgebra::DMatrix::from_fn(rows, 3, |row, column| match column {
        0 => (omega * times[row]).sin(),
        1 => (omega * times[row]).cos(),
        _ => 1.0,
    });
    let observed = nalgebra::DVector::from_column_slice(values);
    let coefficients = design.svd(true, true).solve(&observed, 1e-14).unwrap();
    coefficients[0].hypot(coefficients[1])
}

#[test]
fn steady_state_seat_acceleration_matches_the_frequency_response() {
    let parameters = sinusoid_only();
    let omega = parameters.angular_frequency();
    let phase = omega * parameters.wheel_delay;
    // Heave and seat decouple from pitch (eqs 6–9): solve (K − ω²M + iωC) X = F on [z1, z2].
    let (m1, m2) = (parameters.frame_mass, parameters.seat_mass);
    let (k1, c1, k2, c2) = (
        parameters.frame_stiffness,
        parameters.frame_damping,
        parameters.seat_stiffness,
        parameters.seat_damping,
    );
    let i = Complex64::i();
    let w = Complex64::from(omega);
    let dynamic = Matrix2::new(
        k1 - w * w * m1 + i * w * c1,
        -k1 - i * w * c1,
        -k1 - i * w * c1,
        k1 + k2 - w * w * m2 + i * w * (c1 + c2),
    );
    let heave_force = parameters.sinusoid_amplitude * (Complex64::from(1.0) + (i * phase).exp());
    let response = dynamic.try_inverse().unwrap() * Vector2::new(heave_force, Complex64::from(0.0));
    let expected_amplitude = omega * omega * response[1].norm();

    // 200 s lets the slowest mode (decay rate about 0.6 1/s) die out below 1e-40.
    let mut simulation = Simulation::new(parameters, 0.0).unwrap();
    let step = parameters.solver_step;
    let (mut times, mut accelerations) = (Vec::new(), Vec::new());
    for n in 1..=100_000u64 {
        let time = n as f64 * step;
        simulation.advance_to(time).unwrap();
        if n > 100_000 - 7200 {
            times.push(time);
            accelerations.push(simulation.outputs().seat_acceleration);
        }
    }
    let measured = fitted_amplitude(&times, &accelerations, omega);
    let relative = (measured - expected_amplitude).abs() / expected_amplitude;
    eprintln!("steady-state seat acceleration amplitude {measured} m/s2, analytic {expected_amplitude}, relative {relative:e}");
    // The README states 3.8e-9 (RK4's truncation at dt = 0.002 s); allowed: 2.6 times that.
    assert!(
        relative < 1e-8,
        "amplitude {measured} vs analytic {expected_amplitude}: relative {relative:e}"
    );
}

#[test]
fn pitch_of_the_sinusoid_matches_its_closed_form() {
    let parameters = sinusoid_only();
    let omega = parameters.angular_frequency();
    let phase = omega * parameters.wheel_delay;
    let (l1, l2) = (
        parameters.front_wheel_distance,
        parameters.rear_wheel_distance,
    );
    let scale = parameters.sinusoid_amplitude / parameters.frame_pitch_inertia;
    // θ'' = (l1 As sin ωt − l2 As sin(ωt + φ)) / I1 from rest, integrated twice.
    let closed_form = |t: f64| {
        scale
            * (l1 * (t / omega - (omega * t).sin() / (omega * omega))
                - l2 * (t * phase.cos() / omega
                    - ((omega * t + phase).sin() - phase.sin()) / (omega * omega)))
    };
    let mut simulation = Simulation::new(parameters, 0.0).unwrap();
    let mut worst: f64 = 0.0;
    for n in 1..=5000u64 {
        let time = n as f64 * 0.002;
        simulation.advance_to(time).unwrap();
        let expected = closed_form(time);
        worst = worst.max((simulation.outputs().pitch_angle - expected).abs());
    }
    let scale_of_pitch = closed_form(10.0).abs();
    eprintln!("worst pitch error {worst:e} rad; pitch at 10 s {scale_of_pitch} rad");
    // The README states 4.5e-11 rad over 10 s; allowed: 2.2 times that.
    assert!(worst < 1e-10, "worst pitch error {worst:e} rad");
}

#[test]
fn pitch_of_the_random_force_is_its_exact_double_sum() {
    // With As = 0 the pitch is driven by a force constant over each interval, which RK4
    // integrates exactly: θ(t_N) = Σ_k a_k Δt (t_N − t_k − Δt/2).
    let parameters = Parameters {
        sinusoid_amplitude: 0.0,
        random_amplitude: 500.0,
        ..Parameters::default()
    };
    let step = parameters.solver_step;
    let offset = 50u64;
    let mut front = RandomSequence::new(parameters.seed);
    let mut rear = RandomSequence::new(parameters.seed);
    let steps = 2500u64;
    let end = steps as f64 * step;
    let mut expected = 0.0;
    for k in 0..steps {
        let front_force = parameters.random_amplitude * (2.0 * front.value(k) - 1.0);
        let rear_force = parameters.random_amplitude * (2.0 * rear.value(k + offset) - 1.0);
        let angular_acceleration = (parameters.front_wheel_distance * front_force
            - parameters.rear_wheel_distance * rear_force)
            / parameters.frame_pitch_inertia;
        expected += angular_acceleration * step * (end - k as f64 * step - 0.5 * step);
    }
    let mut simulation = run_to(parameters, end);
    let pitch = simulation.outputs().pitch_angle;
    eprintln!("random-force pitch {pitch} rad vs exact sum {expected}");
    // RK4 is exact here: what remains is the rounding of 2500 steps (1.5e-14 relative).
    let relative = (pitch - expected).abs() / expected.abs();
    assert!(
        relative < 5e-14,
        "pitch {pitch} vs {expected}: relative {relative:e}"
    );
}

fn seat_trace(parameters: Parameters) -> Vec<u64> {
    let mut simulation = Simulation::new(parameters, 0.0).unwrap();
    (1..=1000)
        .map(|n| {
            simulation.advance_to(n as f64 * 0.002).unwrap();
            simulation.outputs().seat_acceleration.to_bits()
        })
        .collect()
}

#[test]
fn the_same_seed_gives_the_same_bits_and_another_seed_other_ones() {
    let first = seat_trace(Parameters::default());
    assert_eq!(first, seat_trace(Parameters::default()));
    let other = seat_trace(Parameters {
        seed: 2,
        ..Parameters::default()
    });
    assert_ne!(first, other);
}

#[test]
fn outputs_do_not_depend_on_the_communication_steps() {
    // Communication steps of 0.0013 s (off the 0.002 s grid) and 0.01 s meet 0.002 s steps
    // at the multiples of 0.026 s and 0.01 s.
    let reference: Vec<(f64, u64)> = {
        let mut simulation = Simulation::new(Parameters::default(), 0.0).unwrap();
        (1..=1000)
            .map(|n| {
                let time = n as f64 * 0.002;
                simulation.advance_to(time).unwrap();
                (time, simulation.outputs().seat_acceleration.to_bits())
            })
            .collect()
    };
    for (step, every) in [(0.0013, 20u64), (0.01, 1)] {
        let mut simulation = Simulation::new(Parameters::default(), 0.0).unwrap();
        let mut time = 0.0;
        let mut compared = 0;
        for n in 1..=(2.0_f64 / step).round() as u64 {
            // As an importer would: the previous time plus the step.
            let target = time + step;
            simulation.advance_to(target).unwrap();
            time = target;
            if n % every == 0 {
                let index = (target / 0.002).round() as usize - 1;
                let (reference_time, bits) = reference[index];
                assert!((reference_time - target).abs() < 1e-12);
                assert_eq!(
                    f64::from_bits(bits),
                    simulation.outputs().seat_acceleration,
                    "step {step} at t = {target}"
                );
                compared += 1;
            }
        }
        assert!(compared >= 70, "{compared} shared instants for step {step}");
    }
}

#[test]
fn off_grid_outputs_lie_between_the_neighbouring_grid_points() {
    let mut on_grid = Simulation::new(Parameters::default(), 0.0).unwrap();
    on_grid.advance_to(1.0).unwrap();
    let before = on_grid.outputs().seat_displacement;
    on_grid.advance_to(1.002).unwrap();
    let after = on_grid.outputs().seat_displacement;
    let mut off_grid = Simulation::new(Parameters::default(), 0.0).unwrap();
    off_grid.advance_to(1.001).unwrap();
    let middle = off_grid.outputs().seat_displacement;
    assert!(
        (middle - before) * (after - middle) > 0.0,
        "{before} {middle} {after}"
    );
}

#[test]
fn a_restored_snapshot_continues_bit_for_bit() {
    let mut simulation = Simulation::new(Parameters::default(), 0.0).unwrap();
    simulation.advance_to(1.2345).unwrap();
    let bytes = simulation.to_bytes();
    simulation.advance_to(3.0).unwrap();
    let mut restored = Simulation::from_bytes(&bytes).unwrap();
    restored.advance_to(3.0).unwrap();
    assert_eq!(simulation.outputs(), restored.outputs());
    assert!(Simulation::from_bytes(&bytes[1..]).is_err());
    let mut corrupted = bytes.clone();
    corrupted[0] ^= 0xff;
    assert!(Simulation::from_bytes(&corrupted).is_err());
}

/// The byte offset of the start time in a simulation's snapshot: after the tag and one f64
/// per parameter; the step count, the grid state and the time follow it.
const START_TIME_OFFSET: usize = 8 + 8 * seat_harvester::model::ParameterId::COUNT;
const STEP_COUNT_OFFSET: usize = START_TIME_OFFSET + 8;
const TIME_OFFSET: usize = STEP_COUNT_OFFSET + 8 + 6 * 8;

fn put(bytes: &mut [u8], offset: usize, value: [u8; 8]) {
    bytes[offset..offset + 8].copy_from_slice(&value);
}

#[test]
fn a_snapshot_whose_time_does_not_follow_from_its_start_and_step_count_is_refused() {
    let mut simulation = Simulation::new(Parameters::default(), 0.0).unwrap();
    simulation.advance_to(1.0).unwrap();
    let genuine = simulation.to_bytes();
    for start in [-1e150, -1e7, -1.0, 1e-3, f64::NAN, 1e308] {
        let mut bytes = genuine.clone();
        put(&mut bytes, START_TIME_OFFSET, start.to_le_bytes());
        let error = Simulation::from_bytes(&bytes).unwrap_err().to_string();
        assert!(error.contains("invalid"), "start {start}: {error}");
    }
    for count in [0, 499, 501, 1 << 53, u64::MAX] {
        let mut bytes = genuine.clone();
        put(&mut bytes, STEP_COUNT_OFFSET, count.to_le_bytes());
        let error = Simulation::from_bytes(&bytes).unwrap_err().to_string();
        assert!(error.contains("n = "), "count {count}: {error}");
    }
    // Start, time and step count consistent at t = -1e7 s: accepted, and the next 2 ms is
    // one internal step.
    let mut bytes = genuine.clone();
    put(&mut bytes, START_TIME_OFFSET, (-1e7f64).to_le_bytes());
    put(&mut bytes, STEP_COUNT_OFFSET, 0u64.to_le_bytes());
    put(&mut bytes, TIME_OFFSET, (-1e7f64).to_le_bytes());
    let mut restored = Simulation::from_bytes(&bytes).unwrap();
    restored.advance_to(-1e7 + 0.002).unwrap();
    let after = restored.to_bytes();
    let step_count = u64::from_le_bytes(
        after[STEP_COUNT_OFFSET..STEP_COUNT_OFFSET + 8]
            .try_into()
            .unwrap(),
    );
    assert_eq!(
        step_count, 1,
        "the next 2 ms took {step_count} internal steps"
    );
    // At -1e150 s no start, time and step count are consistent: dt is below the rounding.
    put(&mut bytes, START_TIME_OFFSET, (-1e150f64).to_le_bytes());
    put(&mut bytes, TIME_OFFSET, (-1e150f64).to_le_bytes());
    let error = Simulation::from_bytes(&bytes).unwrap_err().to_string();
    assert!(error.contains("too small"), "{error}");
    assert!(Simulation::new(Parameters::default(), -1e150).is_err());
}

#[test]
fn a_step_beyond_max_steps_per_call_is_refused_before_any_work() {
    let parameters = Parameters {
        max_steps_per_call: 100,
        ..Parameters::default()
    };
    let mut simulation = Simulation::new(parameters, 0.0).unwrap();
    simulation.advance_to(0.2).unwrap();
    let before = simulation.to_bytes();
    let error = simulation.advance_to(0.402).unwrap_err().to_string();
    for part in ["0.202", "101 internal steps", "max_steps_per_call = 100"] {
        assert!(error.contains(part), "{error}");
    }
    assert_eq!(
        simulation.to_bytes(),
        before,
        "a refused step changed the run"
    );
    simulation.advance_to(0.4).unwrap();
    // dt = 1e-300 s: a 2 ms step needs 2e297 internal steps, refused at once.
    let parameters = Parameters {
        solver_step: 1e-300,
        ..Parameters::default()
    };
    let mut simulation = Simulation::new(parameters, 0.0).unwrap();
    let error = simulation.advance_to(0.002).unwrap_err().to_string();
    assert!(error.contains("2e297 internal steps"), "{error}");
    assert_eq!(simulation.time(), 0.0);
}

#[test]
fn a_blowing_up_system_is_reported_not_continued() {
    // A tiny seat mass with a huge stiffness is unstable for RK4 at dt = 0.002 s.
    let parameters = Parameters {
        seat_mass: 1e-6,
        seat_stiffness: 1e9,
        ..Parameters::default()
    };
    let mut simulation = Simulation::new(parameters, 0.0).unwrap();
    let error = simulation.advance_to(10.0).unwrap_err();
    assert!(error.to_string().contains("non-finite"), "{error}");
}

#[test]
fn the_committed_model_description_is_the_generated_one() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../modelDescription.xml");
    let committed =
        std::fs::read_to_string(&path).expect("modelDescription.xml at the workspace root");
    assert!(
        committed == seat_harvester::model_description::generate(),
        "modelDescription.xml is out of date: run `cargo xtask model-description`"
    );
}

#[test]
fn the_model_page_shows_the_variable_table() {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../docs/src/model/fmu.md");
    let page = std::fs::read_to_string(&path).expect("the guide's model page");
    assert!(
        page.contains(&seat_harvester::variables::markdown_table()),
        "the variable table of docs/src/model/fmu.md is out of date: paste `cargo xtask variable-table`"
    );
}

/// Outputs are evaluated when asked for: reading them at every instant, or only at some and
/// in another order, gives the same bits, on and off the grid, for both models.
#[test]
fn outputs_read_at_some_instants_equal_those_read_at_every_instant() {
    use seat_harvester::model::Output;
    for model in [ModelKind::Paper, ModelKind::HalfCar] {
        let parameters = Parameters {
            model,
            ..Parameters::default()
        };
        let mut every = Simulation::new(parameters, 0.0).unwrap();
        let mut some = Simulation::new(parameters, 0.0).unwrap();
        for n in 1..=3000u32 {
            // Grid points, with an instant between grid points every 13th request.
            let time = if n % 13 == 0 {
                f64::from(n) * 0.002 - 0.0007
            } else {
                f64::from(n) * 0.002
            };
            every.advance_to(time).unwrap();
            some.advance_to(time).unwrap();
            let all = every.outputs();
            if n % 7 == 0 || n % 13 == 0 {
                for output in Output::ALL.into_iter().rev() {
                    assert_eq!(
                        some.output(output).to_bits(),
                        all.get(output).to_bits(),
                        "{model:?}, t = {time} s, {output:?}"
                    );
                }
            }
        }
    }
}
