//! The vane servos and the motor: first-order lags (README: servos τ 0.03 s, ±25°, 350°/s;
//! motor τ 0.035 s, 0 ≤ ω ≤ ω_max). A command beyond a limit is saturated, as the hardware
//! would, not refused.

/// One control-vane servo. Angles in rad, rates in rad/s, time in s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Servo {
    pub time_constant: f64,
    /// Deflection limit, ±.
    pub limit: f64,
    /// Rate limit, ±.
    pub rate_limit: f64,
}

impl Servo {
    /// The command the servo can follow.
    #[inline]
    pub fn saturate(&self, command: f64) -> f64 {
        command.clamp(-self.limit, self.limit)
    }

    /// Deflection rate toward `command` from `position`.
    #[inline]
    pub fn rate(&self, position: f64, command: f64) -> f64 {
        ((self.saturate(command) - position) / self.time_constant)
            .clamp(-self.rate_limit, self.rate_limit)
    }
}

/// The motor's speed loop, seen from the rotor: a first-order lag to the saturated command.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Motor {
    pub time_constant: f64,
    /// Largest rotor speed, rad/s (the smallest is 0: the motor does not reverse).
    pub speed_max: f64,
}

impl Motor {
    #[inline]
    pub fn saturate(&self, command: f64) -> f64 {
        command.clamp(0.0, self.speed_max)
    }

    /// Rotor acceleration ω̇_th, rad/s², toward `command`.
    #[inline]
    pub fn rate(&self, speed: f64, command: f64) -> f64 {
        (self.saturate(command) - speed) / self.time_constant
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const VANE: Servo = Servo {
        time_constant: 0.03,
        limit: 0.4363,
        rate_limit: 6.11,
    };

    #[test]
    fn small_vane_errors_follow_the_first_order_lag() {
        assert!((VANE.rate(0.0, 0.01) - 0.01 / 0.03).abs() < 1e-12);
    }

    #[test]
    fn large_vane_errors_move_at_the_rate_limit() {
        assert_eq!(VANE.rate(0.0, 0.3), 6.11);
        assert_eq!(VANE.rate(0.1, -0.3), -6.11);
    }

    #[test]
    fn vane_commands_beyond_the_limit_settle_at_the_limit() {
        assert_eq!(VANE.rate(0.4363, 1.0), 0.0);
        assert!(VANE.rate(0.4363, -1.0) < 0.0);
    }

    #[test]
    fn the_motor_neither_reverses_nor_exceeds_its_top_speed() {
        let motor = Motor {
            time_constant: 0.035,
            speed_max: 1400.0,
        };
        assert_eq!(motor.rate(0.0, -100.0), 0.0);
        assert_eq!(motor.rate(1400.0, 2000.0), 0.0);
        assert!((motor.rate(1000.0, 1035.0) - 1000.0).abs() < 1e-9);
    }
}
