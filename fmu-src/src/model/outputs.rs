//! The quantities the model reports at an instant, one by one or all together.

/// One reported quantity.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    SeatAcceleration,
    SeatDisplacement,
    SeatVelocity,
    FrameDisplacement,
    FrameVelocity,
    FrameAcceleration,
    PitchAngle,
    PitchRate,
    PitchAcceleration,
    FrontWheelForce,
    RearWheelForce,
    SeatTravel,
    FrontRoadHeight,
    RearRoadHeight,
    FrontTyreForce,
    RearTyreForce,
    FrontContactLossFraction,
    RearContactLossFraction,
    FrontLongestAirborneTime,
    RearLongestAirborneTime,
    SeatAccelerationX,
    SeatMountVelocity,
    SeatDamperForce,
    SeatAccelerationY,
    RollAngle,
    RollRate,
    RollAcceleration,
    FrontLeftTyreForce,
    FrontRightTyreForce,
    RearLeftTyreForce,
    RearRightTyreForce,
    FrontLeftContact,
    FrontRightContact,
    RearLeftContact,
    RearRightContact,
    FrontRightRoadHeight,
    RearRightRoadHeight,
    SeatEndStopForce,
    FloorAccelerationX,
    FloorAccelerationY,
    FloorAccelerationZ,
    DiggingUnitAccelerationX,
    DiggingUnitAccelerationY,
    DiggingUnitAccelerationZ,
}

impl Output {
    pub const ALL: [Output; 44] = [
        Output::SeatAcceleration,
        Output::SeatDisplacement,
        Output::SeatVelocity,
        Output::FrameDisplacement,
        Output::FrameVelocity,
        Output::FrameAcceleration,
        Output::PitchAngle,
        Output::PitchRate,
        Output::PitchAcceleration,
        Output::FrontWheelForce,
        Output::RearWheelForce,
        Output::SeatTravel,
        Output::FrontRoadHeight,
        Output::RearRoadHeight,
        Output::FrontTyreForce,
        Output::RearTyreForce,
        Output::FrontContactLossFraction,
        Output::RearContactLossFraction,
        Output::FrontLongestAirborneTime,
        Output::RearLongestAirborneTime,
        Output::SeatAccelerationX,
        Output::SeatMountVelocity,
        Output::SeatDamperForce,
        Output::SeatAccelerationY,
        Output::RollAngle,
        Output::RollRate,
        Output::RollAcceleration,
        Output::FrontLeftTyreForce,
        Output::FrontRightTyreForce,
        Output::RearLeftTyreForce,
        Output::RearRightTyreForce,
        Output::FrontLeftContact,
        Output::FrontRightContact,
        Output::RearLeftContact,
        Output::RearRightContact,
        Output::FrontRightRoadHeight,
        Output::RearRightRoadHeight,
        Output::SeatEndStopForce,
        Output::FloorAccelerationX,
        Output::FloorAccelerationY,
        Output::FloorAccelerationZ,
        Output::DiggingUnitAccelerationX,
        Output::DiggingUnitAccelerationY,
        Output::DiggingUnitAccelerationZ,
    ];
}

/// Every output at one instant.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    pub seat_displacement: f64,
    pub seat_velocity: f64,
    pub seat_acceleration: f64,
    pub frame_displacement: f64,
    pub frame_velocity: f64,
    pub frame_acceleration: f64,
    pub pitch_angle: f64,
    pub pitch_rate: f64,
    pub pitch_acceleration: f64,
    pub front_wheel_force: f64,
    pub rear_wheel_force: f64,
    /// Seat displacement relative to its mounting on the frame: z2 − z1 for the paper's
    /// model, z2 − (z1 + ls·θ1) for the half-car, m.
    pub seat_travel: f64,
    pub front_road_height: f64,
    pub rear_road_height: f64,
    /// The half-car's tyre forces, max(0, T) with the static load (compression positive), N.
    pub front_tyre_force: f64,
    pub rear_tyre_force: f64,
    /// The fraction of the run's grid steps so far with the tyre off the road.
    pub front_contact_loss_fraction: f64,
    pub rear_contact_loss_fraction: f64,
    /// The longest interval so far with the tyre off the road, s.
    pub front_longest_airborne_time: f64,
    pub rear_longest_airborne_time: f64,
    /// The seat's fore-aft acceleration from the frame's pitch, −hs·θ̈1, and with
    /// `seat_axes` tilting the gravity component g·θ1 (half_car, full_vehicle), m/s².
    pub seat_acceleration_x: f64,
    /// The velocity of the seat damper's lower end: the ground for the paper's model (0),
    /// the frame at the seat mounting, z1' + ls·θ1', for the half-car, m/s.
    pub seat_mount_velocity: f64,
    /// The seat damper's force on the seat, −c2·(z2' − the mounting's velocity), N.
    pub seat_damper_force: f64,
    /// The seat's lateral acceleration (to the left) from the frame's roll, −hs·φ̈1, and with `seat_axes` tilting the gravity component g·φ1 (full_vehicle), m/s².
    pub seat_acceleration_y: f64,
    /// The frame's roll angle φ1, the left side up positive (full_vehicle), rad.
    pub roll_angle: f64,
    /// The frame's roll rate φ̇1 (full_vehicle), rad/s.
    pub roll_rate: f64,
    /// The frame's roll acceleration φ̈1 (full_vehicle), rad/s².
    pub roll_acceleration: f64,
    /// The front left tyre's force on the road, static load included, never negative (full_vehicle), N.
    pub front_left_tyre_force: f64,
    /// The front right tyre's force (full_vehicle), N.
    pub front_right_tyre_force: f64,
    /// The rear left tyre's force (full_vehicle), N.
    pub rear_left_tyre_force: f64,
    /// The rear right tyre's force (full_vehicle), N.
    pub rear_right_tyre_force: f64,
    /// 1 while the front left tyre presses on the road, 0 while it is off it (full_vehicle).
    pub front_left_contact: f64,
    /// 1 while the front right tyre presses on the road (full_vehicle).
    pub front_right_contact: f64,
    /// 1 while the rear left tyre presses on the road (full_vehicle).
    pub rear_left_contact: f64,
    /// 1 while the rear right tyre presses on the road (full_vehicle).
    pub rear_right_contact: f64,
    /// The road's height under the front right tyre, on the right track (full_vehicle; `front_road_height` is the left track's), m.
    pub front_right_road_height: f64,
    /// The road's height under the rear right tyre (full_vehicle), m.
    pub rear_right_road_height: f64,
    /// The end-stops' force on the seat, up positive: zero inside the free stroke (half_car, full_vehicle), N.
    pub seat_end_stop_force: f64,
    /// The frame's acceleration at the seat mounting, the floor a seat test measures
    /// (ISO 10326-1): fore-aft −hf·θ̈1 (+ g·θ1 tilting), lateral −hf·φ̈1 (+ g·φ1), vertical
    /// z̈1 + ls·θ̈1 + ys·φ̈1 (the paper's model: its frame's z̈1, no horizontal axes), m/s².
    pub floor_acceleration_x: f64,
    pub floor_acceleration_y: f64,
    pub floor_acceleration_z: f64,
    /// The same at the second frame point (xd, yd, hd), the digging unit, m/s².
    pub digging_unit_acceleration_x: f64,
    pub digging_unit_acceleration_y: f64,
    pub digging_unit_acceleration_z: f64,
}

impl Outputs {
    /// The outputs from a function giving each one.
    pub fn from_fn(mut value: impl FnMut(Output) -> f64) -> Outputs {
        Outputs {
            seat_displacement: value(Output::SeatDisplacement),
            seat_velocity: value(Output::SeatVelocity),
            seat_acceleration: value(Output::SeatAcceleration),
            frame_displacement: value(Output::FrameDisplacement),
            frame_velocity: value(Output::FrameVelocity),
            frame_acceleration: value(Output::FrameAcceleration),
            pitch_angle: value(Output::PitchAngle),
            pitch_rate: value(Output::PitchRate),
            pitch_acceleration: value(Output::PitchAcceleration),
            front_wheel_force: value(Output::FrontWheelForce),
            rear_wheel_force: value(Output::RearWheelForce),
            seat_travel: value(Output::SeatTravel),
            front_road_height: value(Output::FrontRoadHeight),
            rear_road_height: value(Output::RearRoadHeight),
            front_tyre_force: value(Output::FrontTyreForce),
            rear_tyre_force: value(Output::RearTyreForce),
            front_contact_loss_fraction: value(Output::FrontContactLossFraction),
            rear_contact_loss_fraction: value(Output::RearContactLossFraction),
            front_longest_airborne_time: value(Output::FrontLongestAirborneTime),
            rear_longest_airborne_time: value(Output::RearLongestAirborneTime),
            seat_acceleration_x: value(Output::SeatAccelerationX),
            seat_mount_velocity: value(Output::SeatMountVelocity),
            seat_damper_force: value(Output::SeatDamperForce),
            seat_acceleration_y: value(Output::SeatAccelerationY),
            roll_angle: value(Output::RollAngle),
            roll_rate: value(Output::RollRate),
            roll_acceleration: value(Output::RollAcceleration),
            front_left_tyre_force: value(Output::FrontLeftTyreForce),
            front_right_tyre_force: value(Output::FrontRightTyreForce),
            rear_left_tyre_force: value(Output::RearLeftTyreForce),
            rear_right_tyre_force: value(Output::RearRightTyreForce),
            front_left_contact: value(Output::FrontLeftContact),
            front_right_contact: value(Output::FrontRightContact),
            rear_left_contact: value(Output::RearLeftContact),
            rear_right_contact: value(Output::RearRightContact),
            front_right_road_height: value(Output::FrontRightRoadHeight),
            rear_right_road_height: value(Output::RearRightRoadHeight),
            seat_end_stop_force: value(Output::SeatEndStopForce),
            floor_acceleration_x: value(Output::FloorAccelerationX),
            floor_acceleration_y: value(Output::FloorAccelerationY),
            floor_acceleration_z: value(Output::FloorAccelerationZ),
            digging_unit_acceleration_x: value(Output::DiggingUnitAccelerationX),
            digging_unit_acceleration_y: value(Output::DiggingUnitAccelerationY),
            digging_unit_acceleration_z: value(Output::DiggingUnitAccelerationZ),
        }
    }

    pub fn get(&self, output: Output) -> f64 {
        match output {
            Output::SeatAcceleration => self.seat_acceleration,
            Output::SeatDisplacement => self.seat_displacement,
            Output::SeatVelocity => self.seat_velocity,
            Output::FrameDisplacement => self.frame_displacement,
            Output::FrameVelocity => self.frame_velocity,
            Output::FrameAcceleration => self.frame_acceleration,
            Output::PitchAngle => self.pitch_angle,
            Output::PitchRate => self.pitch_rate,
            Output::PitchAcceleration => self.pitch_acceleration,
            Output::FrontWheelForce => self.front_wheel_force,
            Output::RearWheelForce => self.rear_wheel_force,
            Output::SeatTravel => self.seat_travel,
            Output::FrontRoadHeight => self.front_road_height,
            Output::RearRoadHeight => self.rear_road_height,
            Output::FrontTyreForce => self.front_tyre_force,
            Output::RearTyreForce => self.rear_tyre_force,
            Output::FrontContactLossFraction => self.front_contact_loss_fraction,
            Output::RearContactLossFraction => self.rear_contact_loss_fraction,
            Output::FrontLongestAirborneTime => self.front_longest_airborne_time,
            Output::RearLongestAirborneTime => self.rear_longest_airborne_time,
            Output::SeatAccelerationX => self.seat_acceleration_x,
            Output::SeatMountVelocity => self.seat_mount_velocity,
            Output::SeatDamperForce => self.seat_damper_force,
            Output::SeatAccelerationY => self.seat_acceleration_y,
            Output::RollAngle => self.roll_angle,
            Output::RollRate => self.roll_rate,
            Output::RollAcceleration => self.roll_acceleration,
            Output::FrontLeftTyreForce => self.front_left_tyre_force,
            Output::FrontRightTyreForce => self.front_right_tyre_force,
            Output::RearLeftTyreForce => self.rear_left_tyre_force,
            Output::RearRightTyreForce => self.rear_right_tyre_force,
            Output::FrontLeftContact => self.front_left_contact,
            Output::FrontRightContact => self.front_right_contact,
            Output::RearLeftContact => self.rear_left_contact,
            Output::RearRightContact => self.rear_right_contact,
            Output::FrontRightRoadHeight => self.front_right_road_height,
            Output::RearRightRoadHeight => self.rear_right_road_height,
            Output::SeatEndStopForce => self.seat_end_stop_force,
            Output::FloorAccelerationX => self.floor_acceleration_x,
            Output::FloorAccelerationY => self.floor_acceleration_y,
            Output::FloorAccelerationZ => self.floor_acceleration_z,
            Output::DiggingUnitAccelerationX => self.digging_unit_acceleration_x,
            Output::DiggingUnitAccelerationY => self.digging_unit_acceleration_y,
            Output::DiggingUnitAccelerationZ => self.digging_unit_acceleration_z,
        }
    }
}
