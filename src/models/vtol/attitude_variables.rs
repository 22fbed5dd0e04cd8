//! VtolAttitude.fmu's variables, one declaration each: the parameters (the law's gains and
//! limits), the inputs, the outputs, and for Model Exchange the continuous states and their
//! derivatives. `attitude_fmu.rs` makes the law an FMU over them.

use std::f64::consts::{FRAC_PI_2, PI};

use crate::{model_variables, variables};

const DEG: f64 = PI / 180.0;
const INF: f64 = f64::INFINITY;

variables! {
    /// The control law's gains and limits (fixed parameters), by axis in [`Gains`].
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Parameters {
        /// Roll-rate command (Euler rate) per rad of roll error
        roll_gain: f64 = parameter("1/s", 6.0).range(0.0, 1000.0),
        /// Pitch-rate command (Euler rate) per rad of pitch error
        pitch_gain: f64 = parameter("1/s", 6.0).range(0.0, 1000.0),
        /// Yaw-rate command (Euler rate) per rad of heading error
        yaw_gain: f64 = parameter("1/s", 4.0).range(0.0, 1000.0),
        /// Largest roll- and pitch-rate command
        tilt_rate_limit: f64 = parameter("rad/s", 3.0).range(0.0, 100.0),
        /// Largest yaw-rate command
        yaw_rate_limit: f64 = parameter("rad/s", 1.5).range(0.0, 100.0),
        /// Aileron-equivalent per rad/s of roll-rate error (roll damper)
        roll_rate_gain: f64 = parameter("s", 0.4).range(0.0, 100.0),
        /// Elevator-equivalent per rad/s of pitch-rate error (pitch damper)
        pitch_rate_gain: f64 = parameter("s", 0.4).range(0.0, 100.0),
        /// Rudder-equivalent per rad/s of yaw-rate error (yaw damper)
        yaw_rate_gain: f64 = parameter("s", 0.2).range(0.0, 100.0),
        /// Aileron-equivalent per rad s of integrated roll error
        roll_integral_gain: f64 = parameter("1/s", 1.0).range(0.0, 1000.0),
        /// Elevator-equivalent per rad s of integrated pitch error
        pitch_integral_gain: f64 = parameter("1/s", 1.0).range(0.0, 1000.0),
        /// Rudder-equivalent per rad s of integrated heading error
        yaw_integral_gain: f64 = parameter("1/s", 0.5).range(0.0, 1000.0),
        /// Largest deflection each attitude integrator may hold
        attitude_integral_limit: f64 = parameter("rad", 20.0 * DEG).range(0.0, FRAC_PI_2),
        /// Elevator-equivalent per m/s of body-x airspeed, minus aileron-equivalent per m/s of body-y airspeed, cancelling the inlet momentum drag's moment; 0.065 for the default DuctedFan in hover, 0: off
        momentum_drag_compensation: f64 = parameter("rad.s/m", 0.065).range(0.0, 10.0),
        /// Elevator-equivalent per rad/s of roll rate, minus aileron-equivalent per rad/s of pitch rate, cancelling the rotor's gyroscopic couple (I_th omega_th over the vane pair's moment per rad); 0.089 for the default DuctedFan in hover, 0: off
        gyro_decoupling: f64 = parameter("s", 0.089).range(0.0, 10.0),
        /// Minus rudder-equivalent per rad/s2 of rotor acceleration, cancelling the spin-up's reaction torque (I_th over the four vanes' yaw moment per rad); 8.9e-5 for the default DuctedFan in hover, 0: off
        spin_up_compensation: f64 = parameter("s2", 8.9e-5).range(0.0, 1.0),
        /// Time constant of the first-order motor model that estimates the rotor acceleration (the plant's motor_time_constant)
        motor_time_constant: f64 = parameter("s", 0.035).range(1e-4, 10.0),
        /// Climb-rate command per m of altitude error
        altitude_gain: f64 = parameter("1/s", 1.5).range(0.0, 1000.0),
        /// Largest climb-rate command
        climb_rate_max: f64 = parameter("m/s", 3.0).range(0.0, INF),
        /// Largest descent-rate command (positive)
        descent_rate_max: f64 = parameter("m/s", 2.0).range(0.0, INF),
        /// Vertical acceleration command per m/s of climb-rate error
        climb_rate_gain: f64 = parameter("1/s", 3.0).range(0.0, 1000.0),
        /// Vertical acceleration per m s of integrated altitude error
        altitude_integral_gain: f64 = parameter("1/s3", 0.5).range(0.0, 1000.0),
        /// Largest vertical acceleration the altitude integrator may hold
        altitude_integral_limit: f64 = parameter("m/s2", 3.0).range(0.0, INF),
        /// Largest vertical acceleration command, +- (at -g and below the rotor command is zero)
        vertical_accel_limit: f64 = parameter("m/s2", 10.0).range(0.0, 1000.0),
        /// Control-vane command limit, +-: the mixing keeps every vane within it, pitch and roll first
        vane_limit: f64 = parameter("rad", 25.0 * DEG).range(0.0, FRAC_PI_2),
        /// Smallest rotor speed command
        rotor_speed_min: f64 = parameter("rad/s", 0.0).range(0.0, INF),
        /// Largest rotor speed command (the plant's rotor_speed_max)
        rotor_speed_max: f64 = parameter("rad/s", 1400.0).range(0.0, INF),
        /// Largest rate of change of the rotor speed command: the spin-up's reaction torque yaws the body
        rotor_acceleration_limit: f64 = parameter("rad/s2", 2000.0).range(1e-6, INF),
        /// Tilt up to which the rotor speed is raised by 1/sqrt(cos phi cos theta) to hold altitude
        thrust_tilt_limit: f64 = parameter("rad", 45.0 * DEG).range(0.0, 85.0 * DEG),
        /// Gravity, for the thrust feed-forward
        gravity: f64 = parameter("m/s2", 9.80665).range(1e-3, 100.0),
    }

    /// What the controller is told and measures.
    #[derive(Clone, Copy, Debug, Default, PartialEq)]
    pub struct Inputs {
        /// Roll command (+ right side down)
        phi_cmd: f64 = input("rad", 0.0),
        /// Pitch command (+ nose up; a ducted fan pitched nose up moves backwards)
        theta_cmd: f64 = input("rad", 0.0),
        /// Heading command (the error is taken the short way round)
        psi_cmd: f64 = input("rad", 0.0),
        /// Altitude command (positive up)
        h_cmd: f64 = input("m", 0.0),
        /// Climb rate of the altitude command (feed-forward; 0 if not connected)
        climb_rate_cmd: f64 = input("m/s", 0.0),
        /// Roll angle
        phi: f64 = input("rad", 0.0),
        /// Pitch angle
        theta: f64 = input("rad", 0.0),
        /// Heading
        psi: f64 = input("rad", 0.0),
        /// Roll rate, body x
        p: f64 = input("rad/s", 0.0),
        /// Pitch rate, body y
        q: f64 = input("rad/s", 0.0),
        /// Yaw rate, body z
        r: f64 = input("rad/s", 0.0),
        /// Altitude (positive up)
        h: f64 = input("m", 0.0),
        /// Ground velocity down
        vel_d: f64 = input("m/s", 0.0),
        /// Airspeed (for the momentum-drag feed-forward; 0 if not connected: none)
        vt: f64 = input("m/s", 0.0),
        /// Angle of attack atan2(w, u)
        alpha: f64 = input("rad", 0.0),
        /// Sideslip angle
        beta: f64 = input("rad", 0.0),
        /// Rotor speed that hovers (feed-forward; connect the plant's trim_rotor_speed); must be positive
        trim_rotor_speed: f64 = input("rad/s", 1032.0),
        /// On the ground after a landing (connect the guidance's landed): the rotor command goes down to rotor_speed_min at the rate limit and the integrators are cleared
        landed: bool = boolean_input(false),
        /// Rotor speed at the start (connect the plant's rotor_speed): the rotor command's rate limit starts from it
        rotor_speed: f64 = input("rad/s", 0.0),
    }

    /// The commands for the plant and the loops' inner commands.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Outputs {
        /// Command of control vane 1: rudder - elevator
        vane1_cmd: f64 = output("rad"),
        /// Command of control vane 2: rudder - aileron
        vane2_cmd: f64 = output("rad"),
        /// Command of control vane 3: rudder + elevator
        vane3_cmd: f64 = output("rad"),
        /// Command of control vane 4: rudder + aileron
        vane4_cmd: f64 = output("rad"),
        /// Rotor speed command
        rotor_speed_cmd: f64 = output("rad/s"),
        /// Elevator-equivalent command delta_e as mixed (+ nose down)
        elevator_cmd: f64 = output("rad"),
        /// Aileron-equivalent command delta_a as mixed (+ roll left)
        aileron_cmd: f64 = output("rad"),
        /// Rudder-equivalent command delta_r as mixed (+ yaw left)
        rudder_cmd: f64 = output("rad"),
        /// Body roll-rate command P of the angle loops
        roll_rate_cmd: f64 = output("rad/s"),
        /// Body pitch-rate command Q of the angle loops
        pitch_rate_cmd: f64 = output("rad/s"),
        /// Body yaw-rate command R of the angle loops
        yaw_rate_cmd: f64 = output("rad/s"),
        /// Vertical acceleration command (up) of the altitude loop
        vertical_accel_cmd: f64 = output("m/s2"),
    }

    /// The continuous states of Model Exchange (`docs/control.md`).
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct States {
        /// Integral of the roll error times roll_integral_gain (enters the aileron-equivalent with a minus)
        roll_integral: f64 = state("rad"),
        /// Integral of the pitch error times pitch_integral_gain (enters the elevator-equivalent with a minus)
        pitch_integral: f64 = state("rad"),
        /// Integral of the heading error times yaw_integral_gain (enters the rudder-equivalent with a minus)
        yaw_integral: f64 = state("rad"),
        /// Integral of the altitude error times altitude_integral_gain (enters the vertical acceleration command)
        altitude_integral: f64 = state("m/s2"),
        /// The motor model's rotor speed (first-order lag of motor_time_constant behind the rotor command)
        rotor_speed_estimate: f64 = state("rad/s"),
    }

    /// The derivatives of the continuous states.
    #[derive(Clone, Copy, Debug, PartialEq)]
    pub struct Derivatives {
        /// Rate of roll_integral
        der_roll_integral: f64 = derivative("der(roll_integral)", "rad/s"),
        /// Rate of pitch_integral
        der_pitch_integral: f64 = derivative("der(pitch_integral)", "rad/s"),
        /// Rate of yaw_integral
        der_yaw_integral: f64 = derivative("der(yaw_integral)", "rad/s"),
        /// Rate of altitude_integral
        der_altitude_integral: f64 = derivative("der(altitude_integral)", "m/s3"),
        /// Rate of rotor_speed_estimate
        der_rotor_speed_estimate: f64 = derivative("der(rotor_speed_estimate)", "rad/s2"),
    }
}

model_variables! {
    /// VtolAttitude's variables, in value-reference order.
    pub const VARIABLES: Variables {
        parameters: Parameters,
        inputs: Inputs,
        outputs: Outputs,
        states: States,
        derivatives: Derivatives,
    }
}
