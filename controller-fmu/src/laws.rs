//! Semi-active damper control laws. A semi-active damper cannot push: it only sets its
//! coefficient c within [c_min, c_max], and its force on the seat is −c·v_rel with
//! v_rel = v_seat − v_mount. Each law names the force an ideal device would apply and asks
//! for the coefficient that comes closest to it:
//!
//! - **skyhook** (Karnopp, Crosby and Harwood, "Vibration control using semi-active force
//!   generators", ASME Journal of Engineering for Industry 96(2), 1974, 619–626): a damper
//!   c_sky between the seat and a fixed point in the sky, force −c_sky·v_seat. It can be
//!   produced when v_seat·v_rel > 0: continuously with c = c_sky·v_seat/v_rel, or on/off
//!   with c_max;
//! - **groundhook** (Valášek, Novák, Šika and Vaculín, "Extended ground-hook – new concept
//!   of semi-active control of truck's suspension", Vehicle System Dynamics 27(5–6), 1997,
//!   289–303): a damper c_gnd between the damper's lower end and the ground, force
//!   −c_gnd·v_mount on the lower end, whose damper force is +c·v_rel. It can be produced
//!   when −v_mount·v_rel > 0: c = −c_gnd·v_mount/v_rel, or c_max;
//! - **hybrid** (Goncalves and Ahmadian, "A hybrid control policy for semi-active vehicle
//!   suspensions", Shock and Vibration 10(1), 2003, 59–69): the blend α·skyhook +
//!   (1 − α)·groundhook of the two forces, each taken only where it can be produced.
//!
//! Where a law's force cannot be produced, the damper is set to c_min. The continuous
//! variants are clipped to [c_min, c_max] ("clipped" control).

/// Which law.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Law {
    Skyhook = 1,
    Groundhook = 2,
    Hybrid = 3,
}

/// On/off (c_min or c_max) or continuous (clipped) switching.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Switching {
    OnOff = 1,
    Continuous = 2,
}

/// The settings of a controller.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    pub law: Law,
    pub switching: Switching,
    /// c_sky, N·s/m.
    pub skyhook_gain: f64,
    /// c_gnd, N·s/m.
    pub groundhook_gain: f64,
    /// α of the hybrid law, from 0 (groundhook) to 1 (skyhook).
    pub hybrid_ratio: f64,
    /// The damper's range, N·s/m.
    pub minimum: f64,
    pub maximum: f64,
}

impl Settings {
    /// The coefficient to command for the seat's velocity `seat` and the velocity `mount`
    /// of the damper's lower end (m/s).
    pub fn command(&self, seat: f64, mount: f64) -> f64 {
        let relative = seat - mount;
        // What each hook asks of the damper where it can be produced: the force it names
        // divided by −v_rel, that is the coefficient, or None.
        let skyhook = (seat * relative > 0.0).then(|| match self.switching {
            Switching::OnOff => self.maximum,
            Switching::Continuous => self.skyhook_gain * seat / relative,
        });
        let groundhook = (-mount * relative > 0.0).then(|| match self.switching {
            Switching::OnOff => self.maximum,
            Switching::Continuous => -self.groundhook_gain * mount / relative,
        });
        let wanted = match self.law {
            Law::Skyhook => skyhook,
            Law::Groundhook => groundhook,
            Law::Hybrid => match (skyhook, groundhook) {
                (None, None) => None,
                (sky, ground) => Some(
                    self.hybrid_ratio * sky.unwrap_or(0.0)
                        + (1.0 - self.hybrid_ratio) * ground.unwrap_or(0.0),
                ),
            },
        };
        wanted
            .unwrap_or(self.minimum)
            .max(self.minimum)
            .min(self.maximum)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(found: f64, expected: f64) -> bool {
        (found - expected).abs() <= 1e-12 * expected.abs()
    }

    fn settings(law: Law, switching: Switching) -> Settings {
        Settings {
            law,
            switching,
            skyhook_gain: 3000.0,
            groundhook_gain: 2000.0,
            hybrid_ratio: 0.25,
            minimum: 100.0,
            maximum: 5000.0,
        }
    }

    #[test]
    fn skyhook_damps_the_seat_only_when_the_damper_can_pull_against_it() {
        let on_off = settings(Law::Skyhook, Switching::OnOff);
        // Seat moving up, faster than the mount: the damper's force −c·v_rel is downward.
        assert_eq!(on_off.command(0.2, 0.1), 5000.0);
        // Seat moving up, slower than the mount: the damper would push it up.
        assert_eq!(on_off.command(0.1, 0.2), 100.0);
        let continuous = settings(Law::Skyhook, Switching::Continuous);
        // c = 3000·0.2/0.5 = 1200: the force −1200·0.5 = −600 N = −c_sky·v_seat.
        assert!(close(continuous.command(0.2, -0.3), 1200.0));
        // Clipped at both ends.
        assert_eq!(continuous.command(0.2, 0.19), 5000.0);
        assert_eq!(continuous.command(0.01, -10.0), 100.0);
    }

    #[test]
    fn groundhook_damps_the_mount() {
        let continuous = settings(Law::Groundhook, Switching::Continuous);
        // Mount moving down, seat above it moving up: the damper's force on the mount,
        // +c·v_rel, is upward, against the mount's motion: c = 2000·0.1/0.4 = 500.
        assert!(close(continuous.command(0.3, -0.1), 500.0));
        assert_eq!(continuous.command(-0.3, -0.1), 100.0);
        let on_off = settings(Law::Groundhook, Switching::OnOff);
        assert_eq!(on_off.command(0.3, -0.1), 5000.0);
        assert_eq!(on_off.command(0.3, 0.1), 100.0);
    }

    #[test]
    fn hybrid_blends_the_two_where_each_applies() {
        let continuous = settings(Law::Hybrid, Switching::Continuous);
        // Both apply: 0.25·(3000·0.3/0.4) + 0.75·(2000·0.1/0.4) = 562.5 + 375.
        assert!(close(
            continuous.command(0.3, -0.1),
            0.25 * 2250.0 + 0.75 * 500.0
        ));
        // Only the skyhook applies: 0.25·(3000·0.3/0.2) = 1125.
        assert!(close(continuous.command(0.3, 0.1), 1125.0));
        // Only the groundhook applies: 0.75·(2000·0.3/0.2) = 2250.
        assert!(close(continuous.command(0.1, 0.3), 2250.0));
        // One of the two always applies while the damper moves, unless a velocity is 0.
        assert_eq!(continuous.command(0.0, 0.0), 100.0);
        let mut pure = continuous;
        pure.hybrid_ratio = 1.0;
        let skyhook = settings(Law::Skyhook, Switching::Continuous);
        for (seat, mount) in [(0.3, -0.1), (0.3, 0.1), (-0.2, 0.4), (0.05, 0.0)] {
            assert_eq!(pure.command(seat, mount), skyhook.command(seat, mount));
        }
    }

    #[test]
    fn at_rest_the_damper_is_soft() {
        for law in [Law::Skyhook, Law::Groundhook, Law::Hybrid] {
            for switching in [Switching::OnOff, Switching::Continuous] {
                assert_eq!(settings(law, switching).command(0.0, 0.0), 100.0);
            }
        }
    }
}
