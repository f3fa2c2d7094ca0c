//! Cost of one 0.002 s step of a 10 s simulation (5000 steps, reading the seat
//! acceleration after each), through the FMU's C API against the same loop on the model
//! in-process, measured in one run; and the floor of the C API: the same loop of calls
//! that do no work (`fmi2GetReal` of no variables, twice per step), and of two bare calls
//! through a function pointer.
//!
//! The three loops are timed in turn, repetition after repetition, so that a slow spell of
//! the machine affects all three alike; each figure is the fastest repetition.
//!
//! Run: `cargo bench -p conformance-tests --bench step_cost`

use std::hint::black_box;
use std::time::{Duration, Instant};

use conformance_tests::{fmi2Status_fmi2OK, Instance};
use seat_harvester::model::{Output, Parameters, Simulation};

const STEPS: u64 = 5000;
const STEP: f64 = 0.002;
const REPETITIONS: usize = 300;

/// The figures of the version that stepped RK4 stage by stage, printed beside today's.
const BEFORE_IN_PROCESS: &str = "102–108";
const BEFORE_RATIO: &str = "1.21";

fn timed(run: impl FnOnce()) -> Duration {
    let start = Instant::now();
    run();
    start.elapsed()
}

fn in_process() {
    let mut simulation = Simulation::new(Parameters::default(), 0.0).unwrap();
    let mut sum = 0.0;
    for n in 0..STEPS {
        simulation.advance_to((n + 1) as f64 * STEP).unwrap();
        sum += simulation.output(Output::SeatAcceleration);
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

/// Two calls per step that pass the FMU's guard and state check and do nothing else.
fn empty_calls(instance: &Instance) {
    let binding = conformance_tests::binding();
    for _ in 0..STEPS {
        unsafe {
            for _ in 0..2 {
                assert_eq!(
                    binding.fmi2GetReal(
                        instance.component,
                        std::ptr::null(),
                        0,
                        std::ptr::null_mut()
                    ),
                    fmi2Status_fmi2OK
                );
            }
        }
    }
}

/// A C function that returns at once, called through a pointer as an importer calls the
/// FMU: the cost of the call itself.
extern "C" fn returns_at_once(component: *mut std::ffi::c_void) -> i32 {
    i32::from(component.is_null())
}

fn bare_calls() {
    let function: extern "C" fn(*mut std::ffi::c_void) -> i32 = black_box(returns_at_once);
    let component = black_box(std::ptr::dangling_mut::<std::ffi::c_void>());
    for _ in 0..STEPS {
        for _ in 0..2 {
            assert_eq!(black_box(function)(component), 0);
        }
    }
}

fn main() {
    let instance = Instance::new("benchmark");
    let floor_instance = Instance::new("floor");
    floor_instance.initialize(None);
    let mut fastest = [Duration::MAX; 4];
    for repetition in 0..=REPETITIONS {
        let times = [
            timed(in_process),
            timed(|| through_c_api(&instance)),
            timed(|| empty_calls(&floor_instance)),
            timed(bare_calls),
        ];
        // The first repetition warms the caches up and is not counted.
        if repetition > 0 {
            for (best, time) in fastest.iter_mut().zip(times) {
                *best = (*best).min(time);
            }
        }
    }
    let [model, c_api, floor, bare] = fastest;
    let per_step = |duration: Duration| duration.as_nanos() as f64 / STEPS as f64;
    println!("| measure | before | now |");
    println!("|---|---|---|");
    println!(
        "| model step, in-process (ns) | {BEFORE_IN_PROCESS} | {:.1} ({:.3} ms per 10 s run) |",
        per_step(model),
        model.as_secs_f64() * 1e3
    );
    println!(
        "| step through the C API (ns) | | {:.1} ({:.3} ms per 10 s run) |",
        per_step(c_api),
        c_api.as_secs_f64() * 1e3
    );
    println!(
        "| C API / in-process | {BEFORE_RATIO} | {:.3} (target at most 1.15) |",
        c_api.as_secs_f64() / model.as_secs_f64()
    );
    println!(
        "| floor: two calls that do nothing (ns per step) | | {:.1} |",
        per_step(floor)
    );
    println!(
        "| of which the calls themselves (two calls to a C function that returns at once) | | {:.1} |",
        per_step(bare)
    );
    println!(
        "| C API cost above model + floor (ns per step) | | {:.1} |",
        per_step(c_api) - per_step(model) - per_step(floor)
    );
}
