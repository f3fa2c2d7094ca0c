//! What only the half-car has: its static deflections under gravity, its tyres, and its
//! grid steps with the tyres' contact.

use super::contact::{AirborneSteps, Contact};
use super::dynamics::{LinearSystem, State, FRAME_DISPLACEMENT, PITCH_ANGLE, SEAT_DISPLACEMENT};
use super::excitation::WheelForces;
use super::parameters::{ModelKind, Parameters};
use super::propagator::rk4_staged_by;

/// The half-car's static deflections under gravity (compression positive), m.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct StaticDeflections {
    pub front_tyre: f64,
    pub rear_tyre: f64,
    pub seat: f64,
}

/// The grid step of the half-car from `state` whose linear map gives `linear`: that, when
/// both tyres are on the road at the step's start and end; otherwise the step taken stage by
/// stage with the tyres' true forces (a loss of contact shorter than a step, between its
/// ends, is not seen). Counts the step's end off the road. Kept out of the paper model's
/// step loop.
#[inline(never)]
pub(crate) fn with_contact(
    system: &LinearSystem,
    contact: &Contact,
    airborne: &mut AirborneSteps,
    (state, linear): (State, State),
    forces: [WheelForces; 3],
    step: f64,
) -> State {
    let next = if contact.in_contact(&state, forces[0]) && contact.in_contact(&linear, forces[2]) {
        linear
    } else {
        rk4_staged_by(system, state, forces, step, |state, forces| {
            contact.effective_forces(state, forces)
        })
    };
    airborne.count(contact.tyre_forces(&next, forces[2]));
    next
}

/// The half-car's tyres, from its parameters and static deflections.
pub(crate) fn contact_of(
    parameters: &Parameters,
    deflections: &StaticDeflections,
) -> Option<Contact> {
    Contact::new(parameters, [deflections.front_tyre, deflections.rear_tyre])
}

/// The half-car's static deflections (zero for the paper's model, which carries no weight).
pub(crate) fn static_deflections(
    parameters: &Parameters,
    system: &LinearSystem,
) -> StaticDeflections {
    if parameters.model != ModelKind::HalfCar {
        return StaticDeflections::default();
    }
    let Some(q) = system.static_displacement(parameters.gravity) else {
        return StaticDeflections::default();
    };
    let frame_at = |x: f64| q[FRAME_DISPLACEMENT] + x * q[PITCH_ANGLE];
    StaticDeflections {
        front_tyre: -frame_at(parameters.front_wheel_distance),
        rear_tyre: -frame_at(-parameters.rear_wheel_distance),
        seat: -(q[SEAT_DISPLACEMENT] - frame_at(parameters.seat_position)),
    }
}
