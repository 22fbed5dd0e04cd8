//! Control-surface servos: a first-order lag with position and rate limits, as in Stevens &
//! Lewis chapter 4 (20.2 rad/s). Not part of the book's airframe routine.

/// One servo. Angles in rad, rates in rad/s.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Servo {
    /// Reciprocal time constant, 1/s.
    pub bandwidth: f64,
    /// Deflection limit, ± rad; a command beyond it is saturated, as a real servo would.
    pub limit: f64,
    /// Rate limit, ± rad/s.
    pub rate_limit: f64,
}

impl Servo {
    /// The command the servo can follow.
    pub fn saturate(&self, command: f64) -> f64 {
        command.clamp(-self.limit, self.limit)
    }

    /// Deflection rate toward `command` from `position`.
    #[inline]
    pub fn rate(&self, position: f64, command: f64) -> f64 {
        (self.bandwidth * (self.saturate(command) - position))
            .clamp(-self.rate_limit, self.rate_limit)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const ELEVATOR: Servo = Servo {
        bandwidth: 20.2,
        limit: 0.436,
        rate_limit: 1.047,
    };

    #[test]
    fn small_errors_follow_the_first_order_lag() {
        assert!((ELEVATOR.rate(0.0, 0.01) - 0.202).abs() < 1e-12);
    }

    #[test]
    fn large_errors_move_at_the_rate_limit() {
        assert_eq!(ELEVATOR.rate(0.0, 0.3), 1.047);
        assert_eq!(ELEVATOR.rate(0.0, -0.3), -1.047);
    }

    #[test]
    fn commands_beyond_the_limit_settle_at_the_limit() {
        assert_eq!(ELEVATOR.rate(0.436, 1.0), 0.0);
        assert!(ELEVATOR.rate(0.436, -1.0) < 0.0);
    }
}
