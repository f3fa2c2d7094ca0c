//! What only the half-car has: its static deflections under gravity, its tyres, and its
//! grid steps with the tyres' contact.

use super::contact::{AirborneSteps, Contact};
use super::dynamics::{LinearSystem, State, FRAME_DISPLACEMENT, PITCH_ANGLE, SEAT_DISPLACEMENT};
use super::end_stops::EndStops;
use super::excitation::{WheelForces, WheelInput};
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
/// both tyres are on the road and the seat inside its free stroke at the step's start and
/// end; otherwise the step taken stage by stage with the tyres' and the end-stops' true
/// forces (a loss of contact or an end-stop hit shorter than a step, between its ends, is
/// not seen). Counts the step's end off the road. Kept out of the paper model's step loop.
#[inline(never)]
pub(crate) fn with_contact(
    system: &LinearSystem,
    (contact, end_stops): (&Contact, Option<&EndStops>),
    airborne: &mut AirborneSteps,
    (state, linear): (State, State),
    inputs: [WheelInput; 3],
    (step, seat_position): (f64, f64),
) -> State {
    let free = |state: &State| {
        end_stops.is_none_or(|stops| stops.is_free(seat_travel(state, seat_position)))
    };
    let next = if contact.in_contact(&state, inputs[0])
        && contact.in_contact(&linear, inputs[2])
        && free(&state)
        && free(&linear)
    {
        linear
    } else {
        rk4_staged_by(system, state, inputs, step, |state, input| {
            true_forces(contact, end_stops, state, input, seat_position)
        })
    };
    airborne.count(contact.tyre_forces(&next, inputs[2]));
    next
}

/// The forces of the linear equations for the tyres' and the end-stops' true forces: the
/// wheel forces, and the end-stops' force on the seat.
pub(crate) fn true_forces(
    contact: &Contact,
    end_stops: Option<&EndStops>,
    state: &State,
    input: WheelInput,
    seat_position: f64,
) -> (WheelForces, f64) {
    let seat_force = end_stops.map_or(0.0, |stops| {
        stops.force(
            seat_travel(state, seat_position),
            seat_travel_rate(state, seat_position),
        )
    });
    (contact.effective_forces(state, input), seat_force)
}

/// The half-car seat's travel on its suspension, z2 − (z1 + ls·θ1), m.
pub(crate) fn seat_travel(state: &State, seat_position: f64) -> f64 {
    let q = &state.displacement;
    q[SEAT_DISPLACEMENT] - (q[FRAME_DISPLACEMENT] + seat_position * q[PITCH_ANGLE])
}

/// The rate of [`seat_travel`], m/s.
pub(crate) fn seat_travel_rate(state: &State, seat_position: f64) -> f64 {
    let v = &state.velocity;
    v[SEAT_DISPLACEMENT] - (v[FRAME_DISPLACEMENT] + seat_position * v[PITCH_ANGLE])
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
    if parameters.model == ModelKind::Paper {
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
