//! The numbers the paper publishes, in one place, for the report to set beside ours.

/// The reported optimum (Fig. 5): m2, k2, c2, V.
pub const OPTIMUM: [(&str, f64); 4] = [
    ("m2", 40.05),
    ("k2", 18726.12),
    ("c2", 19940.50),
    ("V", 2.48),
];

/// The c2 of the optimum as the conclusion prints it (Fig. 5 has 19940.50).
pub const OPTIMUM_C2_IN_CONCLUSION: f64 = 19440.5;

/// The RMS seat acceleration at the optimum, m/s².
pub const OPTIMUM_RMS: f64 = 0.2726;

/// The frame oscillation after optimisation: ±0.05 m, stable after 2 s.
pub const FRAME_OSCILLATION: f64 = 0.05;
pub const FRAME_SETTLING_TIME: f64 = 2.0;

/// The pitch after 10 s at the optimum: about 2 rad.
pub const PITCH_AT_OPTIMUM: f64 = 2.0;

/// The seat vibration after optimisation, as printed: from 0.01 mm to 0.002 mm after 2–3 s.
pub const SEAT_VIBRATION_FROM_MM: f64 = 0.01;
pub const SEAT_VIBRATION_TO_MM: f64 = 0.002;
pub const SEAT_SETTLING_TIME: f64 = 3.0;

/// The seat displacement at low seat stiffness (k2 = 3000 N/m): nearly ±0.25 m.
pub const SOFT_SEAT_DISPLACEMENT: f64 = 0.25;

/// The comfort threshold the paper applies: 0.315 m/s².
pub const COMFORT_THRESHOLD: f64 = 0.315;

/// Table III: the search space of the GA.
pub const TABLE_III: [&str; 4] = ["m2=40:80", "k2=2000:20000", "c2=500:20000", "V=0.5:2.5"];
