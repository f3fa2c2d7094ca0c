//! Cost of one 0.002 s step of a 10 s simulation (5000 steps, reading the seat
//! acceleration after each), through the FMU's C API against the same loop on the model
//! in-process, measured in one run. Each figure is the fastest of several repetitions.
//!
//! Run: `cargo bench -p conformance-tests --bench step_cost`

use std::hint::black_box;
use std::time::{Duration, Instant};

use conformance_tests::{fmi2Status_fmi2OK, Instance};
use seat_harvester::model::{Parameters, Simulation};

const STEPS: u64 = 5000;
const STEP: f64 = 0.002;
const REPETITIONS: usize = 30;

fn fastest(mut run: impl FnMut()) -> Duration {
    run();
    (0..REPETITIONS)
        .map(|_| {
            let start = Instant::now();
            run();
            start.elapsed()
        })
        .min()
        .unwrap()
}

fn in_process() {
    let mut simulation = Simulation::new(Parameters::default(), 0.0).unwrap();
    let mut sum = 0.0;
    for n in 0..STEPS {
        simulation.advance_to((n + 1) as f64 * STEP).unwrap();
        sum += simulation.outputs().seat_acceleration;
    }
    black_box(sum);
}

fn through_c_api(instance: &Instance) {
    assert_eq!(instance.reset(), fmi2Status_fmi2OK);
    instance.initialize(None);
    let binding = conformance_tests::binding();
    let reference = Instance::reference("seat_acceleration");
    let mut sum = 0.0;
    for n in 0..STEPS {
        let mut value = 0.0;
        unsafe {
            assert_eq!(
                binding.fmi2DoStep(instance.component, n as f64 * STEP, STEP, 1),
                fmi2Status_fmi2OK
            );
            assert_eq!(
                binding.fmi2GetReal(instance.component, &reference, 1, &mut value),
                fmi2Status_fmi2OK
            );
        }
        sum += value;
    }
    black_box(sum);
}

fn main() {
    let instance = Instance::new("benchmark");
    let baseline = fastest(in_process);
    let c_api = fastest(|| through_c_api(&instance));
    let per_step = |duration: Duration| duration.as_nanos() as f64 / STEPS as f64;
    println!(
        "in-process model loop: {:8.1} ns/step ({:.3} ms per 10 s run)",
        per_step(baseline),
        baseline.as_secs_f64() * 1e3
    );
    println!(
        "through the C API:     {:8.1} ns/step ({:.3} ms per 10 s run)",
        per_step(c_api),
        c_api.as_secs_f64() * 1e3
    );
    println!(
        "ratio C API / in-process: {:.3} (target at most 1.3)",
        c_api.as_secs_f64() / baseline.as_secs_f64()
    );
}
