//! DuctedFan.fmu: the ducted-fan VTOL plant behind the FMI layer. Variables per
//! `INTERFACES.md`, SI units; rigid body, rotor, vane servos and ground contact integrated
//! together with RK4 at `solver_step`.
//!
//! Units the interface has no unit definition for (kg/m³, m², kg·m², N/m, ...) are stated in
//! the parameter's description instead.

use std::f64::consts::{FRAC_PI_2, PI};

use nalgebra::{Vector3, Vector4};

use super::dynamics::{self, Commands, Plant, State};
use super::params::{DuctedFanParams, Ground};
use super::trim::{self, HoverRequest};
use crate::fmi::blob::{Reader, Writer};
use crate::fmi::log::Severity;
use crate::fmi::{Log, Model, ModelInfo, Values, Variable};
use crate::math::attitude::Euler;
use crate::math::rigid_body::{self, Integrated, RigidBody, SAVED_BODY_LEN};
use crate::math::rk4::substeps;
use crate::model_variables;

const D: DuctedFanParams = DuctedFanParams::DEFAULT;
const INF: f64 = f64::INFINITY;
/// A hover trim farther than this from an equilibrium (m/s², rad/s²) is reported.
const TRIM_TOLERANCE: f64 = 1e-9;

model_variables! {
    pub enum V {
        // Parameters: environment, mass
        AirDensity = Variable::parameter("air_density", "kg/m3", D.air_density, "rho: air density (constant)").range(1e-6, INF),
        Gravity = Variable::parameter("gravity", "m/s2", D.gravity, "g: gravity").range(0.0, INF),
        Mass = Variable::parameter("mass", "kg", D.mass, "m: mass").range(1e-3, INF),
        InertiaX = Variable::parameter("inertia_x", "kg.m2", D.inertia_x, "I_x: roll moment of inertia about the c.g.").range(1e-9, INF),
        InertiaY = Variable::parameter("inertia_y", "kg.m2", D.inertia_y, "I_y: pitch moment of inertia about the c.g.").range(1e-9, INF),
        InertiaZ = Variable::parameter("inertia_z", "kg.m2", D.inertia_z, "I_z: yaw moment of inertia about the c.g., the rotor's included").range(1e-9, INF),
        // Rotor and duct
        ThrustCoefficient = Variable::parameter("thrust_coefficient", "N.s2/rad2", D.thrust_coefficient, "k_T: thrust Th = k_T omega_th^2").range(1e-12, INF),
        DuctArea = Variable::parameter("duct_area", "m2", D.duct_area, "S_d: duct (fan disk) area").range(1e-6, INF),
        DuctExitAreaRatio = Variable::parameter("duct_exit_area_ratio", "1", D.duct_exit_area_ratio, "sigma: exit-to-fan area ratio; duct velocity v_ad = k_v omega_th with k_v = sqrt(k_T/(rho sigma S_d))").range(1e-3, INF),
        RotorInertia = Variable::parameter("rotor_inertia", "kg.m2", D.rotor_inertia, "I_th: rotor (propeller and motor bell) inertia about its axis").range(0.0, INF),
        RotorSpeedMax = Variable::parameter("rotor_speed_max", "rad/s", D.rotor_speed_max, "Largest rotor speed; rotor_speed_cmd is saturated to 0..rotor_speed_max").range(0.0, INF),
        MotorTimeConstant = Variable::parameter("motor_time_constant", "s", D.motor_time_constant, "Time constant of the first-order rotor speed response").range(1e-4, INF),
        // Geometry, body axes from the c.g., z down
        InletZ = Variable::parameter("inlet_z", "m", D.inlet_z, "z_m: z of the duct inlet, where the momentum drag acts (negative: above the c.g.)"),
        VaneZ = Variable::parameter("vane_z", "m", D.vane_z, "z_v: z of the control vanes' centre of pressure (positive: below the c.g.)"),
        VaneArm = Variable::parameter("vane_arm", "m", D.vane_arm, "d_v: distance of each control vane's centre of pressure from the duct axis").range(0.0, INF),
        DragZ = Variable::parameter("drag_z", "m", D.drag_z, "z_d: z where the side body drag F_dx, F_dy acts"),
        // Control vanes
        VaneArea = Variable::parameter("vane_area", "m2", D.vane_area, "S_v: area of one control vane").range(0.0, INF),
        VaneLiftSlope = Variable::parameter("vane_lift_slope", "1/rad", D.vane_lift_slope, "c_Lvdelta: vane lift F_Lvi = 0.5 rho c_Lvdelta delta_i v_ad^2 S_v").range(0.0, INF),
        VaneDragSlope = Variable::parameter("vane_drag_slope", "1/rad", D.vane_drag_slope, "c_dvdelta: vane drag F_dvi = 0.5 rho (c_dv0 + c_dvdelta |delta_i|) v_ad^2 S_v").range(0.0, INF),
        VaneProfileDrag = Variable::parameter("vane_profile_drag", "1", D.vane_profile_drag, "c_dv0: zero-deflection drag coefficient of a vane (not in the paper's formula; params.json estimates 0.02)").range(0.0, INF),
        VaneLimit = Variable::parameter("vane_limit", "rad", D.vane_limit, "Control-vane deflection limit, +-; commands beyond it are saturated").range(0.0, FRAC_PI_2),
        VaneRateLimit = Variable::parameter("vane_rate_limit", "rad/s", D.vane_rate_limit, "Control-vane rate limit, +-").range(1e-6, INF),
        VaneTimeConstant = Variable::parameter("vane_time_constant", "s", D.vane_time_constant, "Time constant of the first-order vane servos").range(1e-4, INF),
        // Body drag
        DragAreaX = Variable::parameter("drag_area_x", "m2", D.drag_area_x, "S_x: body area projected on the yz plane").range(0.0, INF),
        DragAreaY = Variable::parameter("drag_area_y", "m2", D.drag_area_y, "S_y: body area projected on the zx plane").range(0.0, INF),
        DragAreaZ = Variable::parameter("drag_area_z", "m2", D.drag_area_z, "S_z: body area projected on the xy plane").range(0.0, INF),
        DragCoefficientX = Variable::parameter("drag_coefficient_x", "", D.drag_coefficient_x, "c_dx: body drag F_dx = -rho c_dx sign(U) |U|^1.3 S_x, U air-relative [m^0.7 s^-0.7]").range(0.0, INF),
        DragCoefficientY = Variable::parameter("drag_coefficient_y", "", D.drag_coefficient_y, "c_dy: body drag F_dy = -rho c_dy sign(V) |V|^1.3 S_y [m^0.7 s^-0.7]").range(0.0, INF),
        DragCoefficientZ = Variable::parameter("drag_coefficient_z", "", D.drag_coefficient_z, "c_dz: body drag F_dz = -rho c_dz sign(W) |W|^1.3 S_z [m^0.7 s^-0.7]").range(0.0, INF),
        // Ground and legs
        GroundOn = Variable::boolean_parameter("ground", D.ground.enabled, "true: ground contact at the four leg tips; false: no ground"),
        GroundHeight = Variable::parameter("ground_height", "m", D.ground.height, "Altitude of the ground surface (positive up)"),
        GroundStiffness = Variable::parameter("ground_stiffness", "N/m", D.ground.stiffness, "Normal stiffness of each leg").range(0.0, INF),
        GroundDamping = Variable::parameter("ground_damping", "N.s/m2", D.ground.damping, "Normal damping of each leg per metre of its depth d: normal force d (ground_stiffness + ground_damping d_dot), never pulling").range(0.0, INF),
        GroundFriction = Variable::parameter("ground_friction", "1", D.ground.friction, "Coulomb friction coefficient of the leg tips (regularized: mu N v/sqrt(v^2 + v_s^2))").range(0.0, INF),
        GroundSlipVelocity = Variable::parameter("ground_slip_velocity", "m/s", D.ground.slip_velocity, "v_s: slip speed of the friction regularization (below it friction is viscous)").range(1e-6, INF),
        LegRadius = Variable::parameter("leg_radius", "m", D.ground.leg_radius, "Radius of the four leg tips from the duct axis (at 45, 135, 225, 315 deg azimuth)").range(0.0, INF),
        LegDepth = Variable::parameter("leg_depth", "m", D.ground.leg_depth, "Distance of the leg tips below the c.g.").range(0.0, INF),
        // Initialization
        TrimMode = Variable::integer_parameter("trim_mode", 1, "Initialization: 0 start from the _0 state; 1 hover (level, at rest over the ground, rotor at the hover speed) at pos_n_0, pos_e_0, h_0, psi_0, or at rest on the legs if they reach the ground there").range(0.0, 1.0),
        PosN0 = Variable::parameter("pos_n_0", "m", 0.0, "Initial position north"),
        PosE0 = Variable::parameter("pos_e_0", "m", 0.0, "Initial position east"),
        H0 = Variable::parameter("h_0", "m", 0.0, "Initial altitude of the c.g. (positive up); with trim_mode 1 and the legs at or below the ground, the rest height on the legs is used instead"),
        Phi0 = Variable::parameter("phi_0", "rad", 0.0, "Initial roll angle (trim_mode 0)").range(-PI, PI),
        Theta0 = Variable::parameter("theta_0", "rad", 0.0, "Initial pitch angle (trim_mode 0)").range(-FRAC_PI_2, FRAC_PI_2),
        Psi0 = Variable::parameter("psi_0", "rad", 0.0, "Initial heading (kept by trim_mode 1)").range(-2.0 * PI, 2.0 * PI),
        U0 = Variable::parameter("u_0", "m/s", 0.0, "Initial body-x velocity relative to the air (trim_mode 0)"),
        V0 = Variable::parameter("v_0", "m/s", 0.0, "Initial body-y velocity relative to the air (trim_mode 0)"),
        W0 = Variable::parameter("w_0", "m/s", 0.0, "Initial body-z velocity relative to the air (trim_mode 0)"),
        P0 = Variable::parameter("p_0", "rad/s", 0.0, "Initial roll rate (trim_mode 0)"),
        Q0 = Variable::parameter("q_0", "rad/s", 0.0, "Initial pitch rate (trim_mode 0)"),
        R0 = Variable::parameter("r_0", "rad/s", 0.0, "Initial yaw rate (trim_mode 0)"),
        RotorSpeed0 = Variable::parameter("rotor_speed_0", "rad/s", 0.0, "Initial rotor speed (trim_mode 0, and trim_mode 1 on the ground); at most rotor_speed_max").range(0.0, INF),
        SolverStep = Variable::parameter("solver_step", "s", 0.001, "Largest internal RK4 step; each communication step is split into equal steps no longer than this (the ground contact needs about 1 ms)").range(1e-5, 0.01),
        // Inputs
        Vane1Cmd = Variable::input("vane1_cmd", "rad", 0.0, "Command of control vane 1 (at +y, lift +x), saturated by its servo"),
        Vane2Cmd = Variable::input("vane2_cmd", "rad", 0.0, "Command of control vane 2 (at +x, lift -y), saturated by its servo"),
        Vane3Cmd = Variable::input("vane3_cmd", "rad", 0.0, "Command of control vane 3 (at -y, lift -x), saturated by its servo"),
        Vane4Cmd = Variable::input("vane4_cmd", "rad", 0.0, "Command of control vane 4 (at -x, lift +y), saturated by its servo"),
        RotorSpeedCmd = Variable::input("rotor_speed_cmd", "rad/s", 0.0, "Rotor speed command, saturated to 0..rotor_speed_max"),
        WindN = Variable::input("wind_n", "m/s", 0.0, "Velocity of the air mass over the ground, north (a wind from the north is negative)"),
        WindE = Variable::input("wind_e", "m/s", 0.0, "Velocity of the air mass over the ground, east"),
        WindD = Variable::input("wind_d", "m/s", 0.0, "Velocity of the air mass over the ground, down"),
        // Outputs
        Vt = Variable::output("vt", "m/s", "Airspeed (magnitude of the air-relative velocity)"),
        Alpha = Variable::output("alpha", "rad", "Angle of attack atan2(w, u): 0 in edgewise flight, -90 deg climbing vertically, 0 at zero airspeed"),
        Beta = Variable::output("beta", "rad", "Sideslip angle atan2(v, sqrt(u^2 + w^2)); 0 at zero airspeed"),
        Phi = Variable::output("phi", "rad", "Roll angle (3-2-1 Euler)"),
        Theta = Variable::output("theta", "rad", "Pitch angle (3-2-1 Euler)"),
        Psi = Variable::output("psi", "rad", "Heading (3-2-1 Euler), in (-pi, pi]"),
        P = Variable::output("p", "rad/s", "Roll rate, body x"),
        Q = Variable::output("q", "rad/s", "Pitch rate, body y"),
        R = Variable::output("r", "rad/s", "Yaw rate, body z"),
        PosN = Variable::output("pos_n", "m", "Position north"),
        PosE = Variable::output("pos_e", "m", "Position east"),
        H = Variable::output("h", "m", "Altitude of the c.g. (positive up)"),
        VelN = Variable::output("vel_n", "m/s", "Ground velocity north"),
        VelE = Variable::output("vel_e", "m/s", "Ground velocity east"),
        VelD = Variable::output("vel_d", "m/s", "Ground velocity down"),
        U = Variable::output("u", "m/s", "Body-x velocity relative to the air"),
        Vb = Variable::output("v", "m/s", "Body-y velocity relative to the air"),
        W = Variable::output("w", "m/s", "Body-z velocity relative to the air"),
        Ax = Variable::output("ax", "m/s2", "Specific force at the c.g., body x (accelerometer)"),
        Ay = Variable::output("ay", "m/s2", "Specific force at the c.g., body y (accelerometer)"),
        Az = Variable::output("az", "m/s2", "Specific force at the c.g., body z (accelerometer; -g in hover and at rest)"),
        Vane1 = Variable::output("vane1", "rad", "Deflection of control vane 1"),
        Vane2 = Variable::output("vane2", "rad", "Deflection of control vane 2"),
        Vane3 = Variable::output("vane3", "rad", "Deflection of control vane 3"),
        Vane4 = Variable::output("vane4", "rad", "Deflection of control vane 4"),
        RotorSpeed = Variable::output("rotor_speed", "rad/s", "Rotor speed"),
        DuctVelocity = Variable::output("duct_velocity", "m/s", "Air velocity in the duct, v_ad = k_v rotor_speed"),
        Thrust = Variable::output("thrust", "N", "Rotor thrust k_T rotor_speed^2, along body -z"),
        GroundForce = Variable::output("ground_force", "N", "Total normal force of the ground on the legs (0 in the air)"),
        TrimRotorSpeed = Variable::discrete_output("trim_rotor_speed", "rad/s", "Hover rotor speed at the initial point (trim_mode 1, also when starting on the ground); with trim_mode 0 the rotor_speed_cmd start value"),
    }
}

pub static INFO: ModelInfo = ModelInfo::new(
    "DuctedFan",
    "Ducted-fan VTOL plant of Yoshitani et al. (propeller at the top, fixed anti-torque vanes, four control vanes): vane lift and drag, body drag ~ V^1.3, momentum drag, rotor gyroscopics, motor and servo dynamics, ground contact, hover trim at initialization",
    V::VARIABLES,
    (0.0, 15.0, 0.01),
);

/// What stays fixed after initialization.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Config {
    plant: Plant,
    solver_step: f64,
}

impl Config {
    fn from(values: &Values) -> Self {
        let r = |v: V| values.real(v);
        let params = DuctedFanParams {
            air_density: r(V::AirDensity),
            gravity: r(V::Gravity),
            mass: r(V::Mass),
            inertia_x: r(V::InertiaX),
            inertia_y: r(V::InertiaY),
            inertia_z: r(V::InertiaZ),
            thrust_coefficient: r(V::ThrustCoefficient),
            duct_area: r(V::DuctArea),
            duct_exit_area_ratio: r(V::DuctExitAreaRatio),
            rotor_inertia: r(V::RotorInertia),
            rotor_speed_max: r(V::RotorSpeedMax),
            motor_time_constant: r(V::MotorTimeConstant),
            inlet_z: r(V::InletZ),
            vane_z: r(V::VaneZ),
            vane_arm: r(V::VaneArm),
            drag_z: r(V::DragZ),
            vane_area: r(V::VaneArea),
            vane_lift_slope: r(V::VaneLiftSlope),
            vane_drag_slope: r(V::VaneDragSlope),
            vane_profile_drag: r(V::VaneProfileDrag),
            vane_limit: r(V::VaneLimit),
            vane_rate_limit: r(V::VaneRateLimit),
            vane_time_constant: r(V::VaneTimeConstant),
            drag_area_x: r(V::DragAreaX),
            drag_area_y: r(V::DragAreaY),
            drag_area_z: r(V::DragAreaZ),
            drag_coefficient_x: r(V::DragCoefficientX),
            drag_coefficient_y: r(V::DragCoefficientY),
            drag_coefficient_z: r(V::DragCoefficientZ),
            ground: Ground {
                enabled: values.boolean(V::GroundOn),
                height: r(V::GroundHeight),
                stiffness: r(V::GroundStiffness),
                damping: r(V::GroundDamping),
                friction: r(V::GroundFriction),
                slip_velocity: r(V::GroundSlipVelocity),
                leg_radius: r(V::LegRadius),
                leg_depth: r(V::LegDepth),
            },
        };
        Config {
            plant: Plant::new(params),
            solver_step: r(V::SolverStep),
        }
    }
}

fn commands(values: &Values) -> Commands {
    Commands {
        vanes: Vector4::new(
            values.real(V::Vane1Cmd),
            values.real(V::Vane2Cmd),
            values.real(V::Vane3Cmd),
            values.real(V::Vane4Cmd),
        ),
        rotor_speed: values.real(V::RotorSpeedCmd),
        wind_ned: Vector3::new(
            values.real(V::WindN),
            values.real(V::WindE),
            values.real(V::WindD),
        ),
    }
}

#[derive(Clone, Debug)]
pub struct DuctedFan {
    config: Config,
    state: Integrated<State>,
}

impl DuctedFan {
    /// Refuses a state the model cannot continue from, naming what is wrong.
    fn check(&self, x: &Integrated<State>) -> Result<(), String> {
        let s = &x.state;
        let finite = x.body_is_finite()
            && s.vanes.iter().all(|v| v.is_finite())
            && s.rotor_speed.is_finite();
        if !finite {
            return Err("the state is no longer finite (the vehicle diverged)".into());
        }
        let g = &self.config.plant.params.ground;
        let below = s.body.altitude() - g.height;
        if g.enabled && below < 0.0 {
            return Err(format!(
                "the c.g. is {:.3} m below the ground surface (ground_height {} m): the vehicle went through the ground (too hard a landing for ground_stiffness, or a solver_step too long for the contact)",
                -below, g.height
            ));
        }
        Ok(())
    }

    fn write_outputs(&self, values: &mut Values, u: &Commands) {
        let x = &self.state.state;
        let e = dynamics::evaluate(x, u, &self.config.plant);
        rigid_body::write_standard_outputs(values, V::Vt, &x.body, &e.v_air, &e.specific_force);
        let outputs = [
            (V::Vane1, x.vanes[0]),
            (V::Vane2, x.vanes[1]),
            (V::Vane3, x.vanes[2]),
            (V::Vane4, x.vanes[3]),
            (V::RotorSpeed, x.rotor_speed),
            (V::DuctVelocity, e.duct_velocity),
            (V::Thrust, e.thrust),
            (V::GroundForce, e.ground_force),
        ];
        for (vr, value) in outputs {
            values.set_real(vr, value);
        }
    }

    /// The initial state from the `_0` parameters (trim_mode 0).
    fn initial_state(values: &Values, config: &Config, u: &Commands) -> State {
        let attitude = Euler::new(
            values.real(V::Phi0),
            values.real(V::Theta0),
            values.real(V::Psi0),
        )
        .to_quaternion();
        let v_air = Vector3::new(values.real(V::U0), values.real(V::V0), values.real(V::W0));
        State {
            body: RigidBody {
                pos_ned: Vector3::new(
                    values.real(V::PosN0),
                    values.real(V::PosE0),
                    -values.real(V::H0),
                ),
                vel_body: v_air + attitude.inverse_transform_vector(&u.wind_ned),
                attitude,
                omega: Vector3::new(values.real(V::P0), values.real(V::Q0), values.real(V::R0)),
            },
            rotor_speed: values.real(V::RotorSpeed0),
            vanes: u.vanes.map(|d| config.plant.servo.saturate(d)),
        }
    }

    fn hover_state(
        values: &Values,
        config: &Config,
        u: &Commands,
        log: &Log,
    ) -> Result<(State, f64), String> {
        let request = HoverRequest {
            pos_ned: Vector3::new(
                values.real(V::PosN0),
                values.real(V::PosE0),
                -values.real(V::H0),
            ),
            psi: values.real(V::Psi0),
            // The hover trim has its vanes neutral, whatever the commands are at
            // initialization (they move the vanes from there): the initial state does not
            // depend on how a master initializes a closed loop.
            vanes: Vector4::zeros(),
            rotor_speed_on_ground: values.real(V::RotorSpeed0),
            wind_ned: u.wind_ned,
        };
        let t = trim::hover(&request, &config.plant).map_err(|e| format!("hover trim: {e}"))?;
        let p = &config.plant.params;
        let rpm = t.rotor_speed * 30.0 / PI;
        if t.on_ground {
            log.event(&format!(
                "hover trim: on the ground at h = {:.4} m (ground_height {} m), each leg compressed {:.2} mm, rotor at {:.1} rad/s; the hover rotor speed here is {:.3} rad/s ({rpm:.0} rpm)",
                t.state.body.altitude(), p.ground.height, t.leg_compression * 1e3, t.state.rotor_speed, t.rotor_speed
            ));
        } else {
            log.event(&format!(
                "hover trim at h = {:.3} m: rotor speed {:.3} rad/s ({rpm:.0} rpm), thrust {:.4} N, duct velocity {:.3} m/s; residual {:.1e}",
                t.state.body.altitude(), t.rotor_speed, p.thrust_coefficient * t.rotor_speed.powi(2),
                config.plant.duct_velocity_gain * t.rotor_speed, t.residual
            ));
        }
        if t.rotor_speed > p.rotor_speed_max {
            log.message(Severity::Warning, &format!(
                "hovering needs rotor speed {:.1} rad/s, beyond rotor_speed_max {} rad/s: the vehicle cannot hold its altitude",
                t.rotor_speed, p.rotor_speed_max
            ));
        } else if !t.on_ground && t.residual > TRIM_TOLERANCE {
            log.message(Severity::Warning, &format!(
                "the level hover trim is not an equilibrium here (largest acceleration {:.3e}): a horizontal wind needs a tilt the trim does not solve for",
                t.residual
            ));
        }
        Ok((t.state, t.rotor_speed))
    }

    /// Integrates from `time` over `step` with the inputs in `values` held, in equal RK4
    /// steps no longer than `solver_step`; on `Err` the state is unchanged.
    pub fn advance(&mut self, time: f64, step: f64, values: &Values) -> Result<(), String> {
        let u = commands(values);
        let (n, h) = substeps(step, self.config.solver_step);
        let plant = &self.config.plant;
        let mut x = self.state;
        for i in 0..n {
            x = x.step(h, |x| dynamics::evaluate(x, &u, plant).derivative);
            self.check(&x)
                .map_err(|m| format!("at t = {:.6} s: {m}", time + (i + 1) as f64 * h))?;
        }
        self.state = x;
        Ok(())
    }
}

impl Model for DuctedFan {
    fn info() -> &'static ModelInfo {
        &INFO
    }

    fn new() -> Self {
        let values = Values::start(V::VARIABLES);
        let config = Config::from(&values);
        let u = commands(&values);
        DuctedFan {
            config,
            state: Integrated::new(Self::initial_state(&values, &config, &u)),
        }
    }

    fn initialize(&mut self, _time: f64, values: &mut Values, log: &Log) -> Result<(), String> {
        let config = Config::from(values);
        let u = commands(values);
        let p = &config.plant.params;
        let rotor_speed_0 = values.real(V::RotorSpeed0);
        if rotor_speed_0 > p.rotor_speed_max {
            return Err(format!(
                "rotor_speed_0 = {rotor_speed_0} rad/s is above rotor_speed_max = {} rad/s",
                p.rotor_speed_max
            ));
        }
        let (state, trim_rotor_speed) = if values.integer(V::TrimMode) == 0 {
            (
                Self::initial_state(values, &config, &u),
                values.real(V::RotorSpeedCmd),
            )
        } else {
            Self::hover_state(values, &config, &u, log)?
        };
        let candidate = DuctedFan {
            config,
            state: Integrated::new(state),
        };
        candidate
            .check(&candidate.state)
            .map_err(|m| format!("the initial state: {m}"))?;
        *self = candidate;
        values.set_real(V::TrimRotorSpeed, trim_rotor_speed);
        self.write_outputs(values, &u);
        Ok(())
    }

    fn do_step(&mut self, time: f64, step: f64, values: &mut Values) -> Result<(), String> {
        self.advance(time, step, values)?;
        self.write_outputs(values, &commands(values));
        Ok(())
    }

    fn save(&self, out: &mut Writer) {
        let x = &self.state.state;
        let mut numbers = self.state.save_body().to_vec();
        numbers.extend(x.vanes.iter());
        numbers.push(x.rotor_speed);
        out.f64s(&numbers);
    }

    fn load(&mut self, input: &mut Reader, values: &Values) -> Result<(), String> {
        let config = Config::from(values);
        let n = input.f64s(SAVED_BODY_LEN + 5)?;
        let (body, own) = n.split_at(SAVED_BODY_LEN);
        if own.iter().any(|v| !v.is_finite()) {
            return Err("the saved ducted-fan state holds a non-finite number".into());
        }
        let body = rigid_body::load_body(body.try_into().expect("split at its length"))?;
        let rotor_speed = own[4];
        if rotor_speed < 0.0 {
            return Err(format!(
                "the saved rotor speed {rotor_speed} rad/s is negative"
            ));
        }
        self.config = config;
        self.state = Integrated::new(State {
            body,
            vanes: Vector4::new(own[0], own[1], own[2], own[3]),
            rotor_speed,
        });
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::Value;

    fn values_with(reals: &[(V, f64)], integers: &[(V, i32)], booleans: &[(V, bool)]) -> Values {
        let mut values = Values::start(V::VARIABLES);
        for &(v, x) in reals {
            values.store(v as usize, Value::Real(x));
        }
        for &(v, x) in integers {
            values.store(v as usize, Value::Integer(x));
        }
        for &(v, x) in booleans {
            values.store(v as usize, Value::Boolean(x));
        }
        values
    }

    fn initialized(values: &mut Values) -> DuctedFan {
        let mut model = DuctedFan::new();
        model.initialize(0.0, values, &Log::silent()).unwrap();
        model
    }

    /// Steps `seconds` at 0.01 s, calling `control` before each step.
    fn fly(
        model: &mut DuctedFan,
        values: &mut Values,
        time: &mut f64,
        seconds: f64,
        mut control: impl FnMut(&mut Values),
    ) {
        for _ in 0..(seconds / 0.01).round() as usize {
            control(values);
            model.do_step(*time, 0.01, values).unwrap();
            *time += 0.01;
        }
    }

    #[test]
    fn the_rigid_body_outputs_are_declared_in_their_order() {
        rigid_body::check_standard_outputs(V::VARIABLES, V::Vt).unwrap();
    }

    #[test]
    fn the_default_start_rests_on_the_ground_with_the_rotor_stopped() {
        let mut values = values_with(&[], &[], &[]);
        let mut model = initialized(&mut values);
        let h0 = values.real(V::H);
        let g = D.ground;
        let compression = D.mass * D.gravity / (4.0 * g.stiffness);
        assert!((h0 - (g.leg_depth - compression)).abs() < 1e-12, "{h0}");
        assert!((values.real(V::GroundForce) - D.mass * D.gravity).abs() < 1e-9);
        assert!((values.real(V::Az) + D.gravity).abs() < 1e-9);
        assert!((values.real(V::TrimRotorSpeed) - 1032.0).abs() < 1.0);
        let mut t = 0.0;
        fly(&mut model, &mut values, &mut t, 10.0, |_| {});
        assert!((values.real(V::H) - h0).abs() < 1e-12);
        assert_eq!(values.real(V::PosN), 0.0);
    }

    /// On the ground with the rotor at `rotor`, as a takeoff would start.
    fn on_the_ground(rotor: f64) -> (DuctedFan, Values) {
        let mut values = values_with(
            &[
                (V::RotorSpeed0, rotor),
                (V::RotorSpeedCmd, rotor),
                (V::PosN0, 5.0),
                (V::PosE0, -3.0),
                (V::Psi0, 0.6),
                (V::GroundHeight, 12.0),
                (V::H0, 12.0),
            ],
            &[],
            &[],
        );
        let model = initialized(&mut values);
        (model, values)
    }

    #[test]
    fn resting_on_the_ground_below_hover_speed_stays_put_without_sinking_or_drifting() {
        let (mut model, mut values) = on_the_ground(900.0);
        let h0 = values.real(V::H);
        assert!(h0 < 12.0 + D.ground.leg_depth && h0 > 12.0 + D.ground.leg_depth - 0.01);
        let mut t = 0.0;
        let mut lowest = h0;
        fly(&mut model, &mut values, &mut t, 20.0, |v| {
            lowest = lowest.min(v.real(V::H))
        });
        println!(
            "at rest with the rotor at 900 rad/s: h {h0:.6} m -> {:.6} m",
            values.real(V::H)
        );
        assert!(
            (values.real(V::H) - h0).abs() < 1e-9,
            "sank {} m",
            h0 - values.real(V::H)
        );
        assert!(h0 - lowest < 1e-9);
        assert!(
            (values.real(V::PosN) - 5.0).abs() < 1e-9 && (values.real(V::PosE) + 3.0).abs() < 1e-9
        );
        assert!((values.real(V::Psi) - 0.6).abs() < 1e-9);
        assert!(values.real(V::Phi).abs() < 1e-12 && values.real(V::Theta).abs() < 1e-12);
    }

    #[test]
    fn a_disturbed_vehicle_on_the_ground_settles_back_level_on_its_legs() {
        // dropped from 5 cm with a tilt and a sideways push
        let mut values = values_with(
            &[
                (V::H0, D.ground.leg_depth + 0.05),
                (V::Theta0, 0.05),
                (V::Phi0, -0.03),
                (V::U0, 0.3),
                (V::V0, -0.2),
            ],
            &[(V::TrimMode, 0)],
            &[],
        );
        let mut model = initialized(&mut values);
        let mut t = 0.0;
        let mut lowest = f64::INFINITY;
        fly(&mut model, &mut values, &mut t, 5.0, |v| {
            lowest = lowest.min(v.real(V::H))
        });
        let rest = D.ground.leg_depth - D.mass * D.gravity / (4.0 * D.ground.stiffness);
        assert!(
            (values.real(V::H) - rest).abs() < 1e-4,
            "{}",
            values.real(V::H)
        );
        assert!(lowest > rest - 0.02, "bottomed at {lowest}");
        assert!(values.real(V::Theta).abs() < 1e-4 && values.real(V::Phi).abs() < 1e-4);
        let speed = values.real(V::VelN).hypot(values.real(V::VelE));
        assert!(speed < 1e-4, "still sliding at {speed} m/s");
    }

    #[test]
    fn speeding_the_rotor_up_on_the_ground_takes_off_straight_up() {
        let (mut model, mut values) = on_the_ground(0.0);
        let h0 = values.real(V::H);
        let hover = values.real(V::TrimRotorSpeed);
        let mut t = 0.0;
        fly(&mut model, &mut values, &mut t, 1.0, |_| {});
        assert!(
            (values.real(V::H) - h0).abs() < 1e-9,
            "moved before the rotor spun up"
        );
        // the rotor command ramps up at 400 rad/s per second to 1.1 x hover, then holds
        let mut lift_off = None;
        let mut command = 0.0f64;
        fly(&mut model, &mut values, &mut t, 6.0, |v| {
            command = (command + 4.0).min(1.1 * hover);
            v.store(V::RotorSpeedCmd as usize, Value::Real(command));
            if lift_off.is_none() && v.real(V::GroundForce) == 0.0 {
                lift_off = Some(v.real(V::RotorSpeed));
            }
        });
        let climbed = values.real(V::H) - h0;
        let lift_off = lift_off.expect("never lifted off");
        println!("takeoff: lifted off at rotor speed {lift_off:.1} rad/s ({:.3} x hover), {climbed:.2} m up after 6 s", lift_off / hover);
        assert!(climbed > 5.0, "climbed only {climbed} m");
        // the legs let go once the thrust carries the weight (the motor and the legs lag a little)
        assert!(
            lift_off > hover * 0.99 && lift_off < hover * 1.03,
            "{lift_off}"
        );
        assert_eq!(values.real(V::GroundForce), 0.0);
        // straight up: no drift, no tilt, and the spin-up's yaw reaction is all that turns it
        assert!(
            (values.real(V::PosN) - 5.0).abs() < 1e-6 && (values.real(V::PosE) + 3.0).abs() < 1e-6
        );
        assert!(values.real(V::Phi).abs() < 1e-9 && values.real(V::Theta).abs() < 1e-9);
    }

    #[test]
    fn a_controlled_descent_lands_softly_and_comes_to_rest() {
        // hover 2 m above the legs' reach, descend at 0.5 m/s, cut the rotor at touchdown
        let ground = 3.0;
        let mut values = values_with(
            &[
                (V::GroundHeight, ground),
                (V::H0, ground + D.ground.leg_depth + 2.0),
            ],
            &[],
            &[],
        );
        let mut model = initialized(&mut values);
        let hover = values.real(V::TrimRotorSpeed);
        let mut t = 0.0;
        let mut touched = false;
        let (mut peak_force, mut touchdown_speed) = (0.0f64, 0.0);
        let mut lifted_again = false;
        fly(&mut model, &mut values, &mut t, 12.0, |v| {
            let climb = -v.real(V::VelD);
            let force = v.real(V::GroundForce);
            if force > 0.0 && !touched {
                touched = true;
                touchdown_speed = climb;
            }
            if touched && force == 0.0 {
                lifted_again = true;
            }
            peak_force = peak_force.max(force);
            let command = if touched {
                0.5 * hover
            } else {
                hover * (1.0 + 0.1 * (-0.5 - climb))
            };
            v.store(V::RotorSpeedCmd as usize, Value::Real(command));
        });
        let weight = D.mass * D.gravity;
        let rest = ground + D.ground.leg_depth
            - (weight - D.thrust_coefficient * (0.5 * hover).powi(2)) / (4.0 * D.ground.stiffness);
        println!("landing: touchdown at {touchdown_speed:.3} m/s, peak leg load {:.2} weight, rest h {:.5} m (expected {rest:.5})", peak_force / weight, values.real(V::H));
        assert!(touched);
        assert!((touchdown_speed + 0.5).abs() < 0.05, "{touchdown_speed}");
        assert!(!lifted_again, "bounced");
        // the legs' energy at 0.5 m/s over about 12 mm of travel: v √(4 k m) = 2 weights
        assert!(peak_force < 2.5 * weight, "hard landing: {peak_force} N");
        assert!((values.real(V::H) - rest).abs() < 1e-5);
        assert!(values.real(V::VelD).abs() < 1e-5);
        assert!(values.real(V::PosN).abs() < 1e-9 && values.real(V::PosE).abs() < 1e-9);
    }

    #[test]
    fn thirty_seconds_of_hover_hold_position() {
        let mut values = values_with(
            &[(V::GroundHeight, -10.0), (V::Psi0, -2.0), (V::PosN0, 100.0)],
            &[],
            &[],
        );
        let mut model = initialized(&mut values);
        let trim = values.real(V::TrimRotorSpeed);
        values.store(V::RotorSpeedCmd as usize, Value::Real(trim));
        let mut t = 0.0;
        fly(&mut model, &mut values, &mut t, 30.0, |_| {});
        let drift = (values.real(V::PosN) - 100.0)
            .abs()
            .max(values.real(V::PosE).abs())
            .max(values.real(V::H).abs());
        assert!(drift < 1e-6, "{drift}");
        assert!((values.real(V::Psi) + 2.0).abs() < 1e-9);
    }

    #[test]
    fn through_the_ground_is_an_error_that_leaves_the_state_as_it_was() {
        // falling from 50 m onto legs with the rotor stopped and a tiny stiffness
        let mut values = values_with(
            &[
                (V::H0, 50.0),
                (V::GroundStiffness, 10.0),
                (V::GroundDamping, 0.0),
            ],
            &[(V::TrimMode, 0)],
            &[],
        );
        let mut model = initialized(&mut values);
        let mut t = 0.0;
        let error = loop {
            let before = model.state;
            match model.do_step(t, 0.01, &mut values) {
                Ok(()) => t += 0.01,
                Err(e) => {
                    assert_eq!(model.state, before);
                    break e;
                }
            }
            assert!(t < 10.0, "never hit the ground");
        };
        assert!(error.contains("below the ground"), "{error}");
    }

    #[test]
    fn a_diverging_state_is_an_error_not_a_panic() {
        let mut values = values_with(&[(V::H0, 10.0), (V::R0, 1e300)], &[(V::TrimMode, 0)], &[]);
        let mut model = initialized(&mut values);
        let e = model.do_step(0.0, 0.01, &mut values).unwrap_err();
        assert!(e.contains("finite"), "{e}");
    }

    #[test]
    fn rotor_speed_0_above_the_maximum_is_refused() {
        let mut values = values_with(&[(V::RotorSpeed0, 1500.0)], &[], &[]);
        let e = DuctedFan::new()
            .initialize(0.0, &mut values, &Log::silent())
            .unwrap_err();
        assert!(e.contains("rotor_speed_max"), "{e}");
    }

    #[test]
    fn saved_state_round_trips() {
        let mut values = values_with(
            &[(V::H0, 10.0), (V::Q0, 0.2), (V::Vane1Cmd, 0.1)],
            &[(V::TrimMode, 0)],
            &[],
        );
        let mut model = initialized(&mut values);
        model.do_step(0.0, 0.05, &mut values).unwrap();
        let mut w = Writer::default();
        model.save(&mut w);
        let bytes = w.into_bytes();
        let mut other = DuctedFan::new();
        other.load(&mut Reader::new(&bytes), &values).unwrap();
        assert_eq!(other.state, model.state);
        assert_eq!(other.config, model.config);
    }
}
