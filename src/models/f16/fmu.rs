//! F16.fmu: the F-16 plant ([`Aircraft`], the airframe, servos and engine as one state-space
//! function) as a [`Plant`]: its parameters, its trim outputs, where its variables sit, its
//! initialization (a trim) and the checks of a state. Variables per `docs/interfaces.md`, SI
//! units; [`PlantFmu`] integrates it with RK4 at `solver_step`.

use nalgebra::Vector3;

use super::dynamics::{Airframe, Controls};
pub use super::initialization::TrimOutputs;
use super::initialization::{initial_state, trimmed_state};
pub use super::params::Parameters;
use super::params::{MAX_ALTITUDE, MIN_AIRSPEED};
use super::state_space::{
    self, state_vector, wind, Aircraft, F16Derivatives, ServoStates, NU, NX, NY,
};
pub use super::state_space::{Inputs, Outputs};
use crate::blocks::plant::rigid_body::{
    RigidBodyDerivatives, RigidBodyOutputs, RigidBodyStates, WindInput,
};
use crate::blocks::plant::{plant_info, Plant, PlantFmu};
use crate::fmi::declare::Slot;
use crate::fmi::{Log, ModelInfo, Values};
use crate::math::control::Servo;
use crate::math::rigid_body::body_from_states;
use crate::model_variables;

model_variables! {
    /// F16's variables, in value-reference order.
    pub const VARIABLES: Variables {
        parameters: Parameters,
        inputs: Inputs,
        wind: WindInput,
        body: RigidBodyOutputs,
        outputs: Outputs,
        trim: TrimOutputs,
        // Model Exchange's states and derivatives, last: the value references before them
        // are those of the Co-Simulation-only FMU.
        body_states: RigidBodyStates,
        servos: ServoStates,
        body_derivatives: RigidBodyDerivatives,
        derivatives: F16Derivatives,
    }
}

pub static INFO: ModelInfo = plant_info::<Aircraft, NX, NU, NY>(ModelInfo::new(
    "F16",
    "Stevens & Lewis F-16 6-DOF nonlinear plant (NASA TP-1538 data) with servos, engine power lag, standard atmosphere, wind input and trim at initialization",
    Variables::ALL,
    (0.0, 60.0, 0.01),
));

const DEG: f64 = std::f64::consts::PI / 180.0;
/// The angles of attack the aerodynamic tables cover, deg (docs/data.md).
const ALPHA_TABLES: (f64, f64) = (-10.0, 45.0);

/// The F-16 FMU.
pub type F16 = PlantFmu<Aircraft, NX, NU, NY>;

impl Plant<NX, NU, NY> for Aircraft {
    const NAME: &'static str = "F-16";
    const INFO: &'static ModelInfo = &INFO;
    const STRUCTURE: fn() -> Vec<Vec<bool>> = state_space::structure;

    fn configure(values: &Values) -> Self {
        let p = VARIABLES.parameters.read(values);
        let servo = |bandwidth, limit, rate_limit| Servo {
            bandwidth,
            limit,
            rate_limit,
        };
        Aircraft {
            airframe: Airframe::new(p.xcg),
            actuators: p.actuators,
            servos: [
                servo(
                    p.elevator_bandwidth,
                    p.elevator_limit,
                    p.elevator_rate_limit,
                ),
                servo(p.aileron_bandwidth, p.aileron_limit, p.aileron_rate_limit),
                servo(p.rudder_bandwidth, p.rudder_limit, p.rudder_rate_limit),
            ],
        }
    }

    fn solver_step(values: &Values) -> f64 {
        VARIABLES.parameters.read(values).solver_step
    }

    fn start(&self, values: &Values) -> [f64; NX] {
        let p = VARIABLES.parameters.read(values);
        let s = initial_state(&p, &VARIABLES.wind.read(values).ned());
        state_vector(&s, &Vector3::zeros(), s.body.attitude.quaternion())
    }

    type Trim = TrimOutputs;
    const TRIM: Slot<TrimOutputs> = VARIABLES.trim;

    fn initialize(&self, values: &Values, log: &Log) -> Result<([f64; NX], TrimOutputs), String> {
        let p = VARIABLES.parameters.read(values);
        let wind_ned = VARIABLES.wind.read(values).ned();
        let (state, c) = if p.trim_mode == 0 {
            let u = VARIABLES.inputs.read(values);
            let controls = Controls {
                throttle: u.throttle_cmd,
                elevator: u.elevator_cmd,
                aileron: u.aileron_cmd,
                rudder: u.rudder_cmd,
            };
            (initial_state(&p, &wind_ned), controls)
        } else {
            trimmed_state(&p, self, &wind_ned, log)?
        };
        let deflections = [c.elevator, c.aileron, c.rudder];
        let surfaces = Vector3::from_fn(|i, _| self.servos[i].saturate(deflections[i]));
        let trim = TrimOutputs {
            trim_throttle: c.throttle,
            trim_elevator: c.elevator,
            trim_aileron: c.aileron,
            trim_rudder: c.rudder,
        };
        let x = state_vector(&state, &surfaces, state.body.attitude.quaternion());
        Ok((x, trim))
    }

    fn check(&self, x: &[f64; NX], u: &[f64; NU]) -> Result<(), String> {
        let (body, _) = body_from_states(x);
        let vt = body.air_velocity(&wind(u)).norm();
        if vt < MIN_AIRSPEED {
            return Err(format!(
                "airspeed {vt:.3} m/s: the F-16 model is defined only above {MIN_AIRSPEED} m/s"
            ));
        }
        let h = body.altitude();
        if h > MAX_ALTITUDE {
            return Err(format!(
                "altitude {h:.0} m is above the model's atmosphere ({MAX_ALTITUDE} m)"
            ));
        }
        Ok(())
    }

    /// The structural load-factor limits (parameters) and the angle-of-attack range of the
    /// aerodynamic tables (docs/data.md: beyond it the tables are extrapolated).
    fn outside_limits(&self, values: &Values) -> Vec<(&'static str, String)> {
        let parameter = |p| values.real(VARIABLES.parameters.vr(p));
        let (max, min) = (
            parameter(Parameters::nz_limit_max),
            parameter(Parameters::nz_limit_min),
        );
        let nz = values.real(VARIABLES.outputs.vr(Outputs::nz));
        let alpha = values.real(VARIABLES.body.vr(RigidBodyOutputs::alpha)) / DEG;
        let mut outside = Vec::new();
        if !(min..=max).contains(&nz) {
            outside.push(("load factor", format!("the load factor {nz:.2} g is beyond the structural limits {min:+} g .. {max:+} g (nz_limit_min, nz_limit_max)")));
        }
        if !(ALPHA_TABLES.0..=ALPHA_TABLES.1).contains(&alpha) {
            outside.push(("angle of attack", format!("the angle of attack {alpha:.1} deg is outside the aerodynamic tables ({} .. {} deg): their values are extrapolated", ALPHA_TABLES.0, ALPHA_TABLES.1)));
        }
        outside
    }

    /// The servos, then the power.
    const SAVED: &'static [usize] = &[14, 15, 16, 13];

    fn check_model_exchange(&self) -> Result<(), String> {
        if self.actuators {
            return Ok(());
        }
        Err("actuators = false is not available in Model Exchange: without servos the deflections, and with them ax, ay, az and nz, would follow the commands directly, a feedthrough this FMU's model structure (shared with Co-Simulation, where no output follows an input at the same communication point) does not declare; use actuators = true (a bare airframe's model: the servo states' columns of the Jacobian)".into())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_state_vector_is_the_declared_states_in_order() {
        // the map checks the names of the declared continuous states against the plant's
        crate::blocks::plant::map_of::<Aircraft, NX, NU, NY>();
        crate::blocks::plant::assert_saved_is_every_own_state::<Aircraft, NX, NU, NY>();
    }

    #[test]
    fn a_saved_state_is_the_rigid_body_then_the_servos_then_the_power() {
        // the layout FMU states have had since format 4: position NED, ground velocity,
        // quaternion (i, j, k, w), rates, the three servos, the power
        use crate::fmi::Model;
        let mut values = Values::start(Variables::ALL);
        let h_0 = VARIABLES.parameters.vr(Parameters::h_0);
        values.set_real(h_0, 1000.0);
        let mut f16 = F16::new();
        f16.initialize(0.0, &mut values, &Log::silent()).unwrap();
        let x = *f16.state();
        let saved = f16.save();
        assert_eq!(saved[2], -1000.0);
        assert_eq!(&saved[6..10], &[x[7], x[8], x[9], x[6]]);
        assert_eq!(&saved[13..], &[x[14], x[15], x[16], x[13]]);
        let mut back = F16::new();
        back.load(saved, &values).unwrap();
        assert_eq!(back.state(), &x);
    }

    #[test]
    fn an_excursion_beyond_the_structural_limit_warns_once_when_it_begins() {
        use crate::fmi::Model;
        let mut values = Values::start(Variables::ALL);
        let vr = |p| VARIABLES.parameters.vr(p);
        values.set_real(vr(Parameters::vt_0), 250.0);
        values.set_real(vr(Parameters::nz_limit_max), 3.0);
        let mut f16 = F16::new();
        f16.initialize(0.0, &mut values, &Log::silent()).unwrap();
        let elevator = VARIABLES.inputs.vr(Inputs::elevator_cmd);
        let trim = values.real(VARIABLES.trim.vr(TrimOutputs::trim_elevator));
        let mut flight = |values: &mut Values, from: f64, seconds: f64, pull: f64| {
            values.set_real(elevator, trim - pull);
            let mut warnings = vec![];
            for k in 0..(seconds / 0.01) as usize {
                f16.do_step(from + k as f64 * 0.01, 0.01, values).unwrap();
                warnings.extend(f16.take_warnings());
            }
            warnings
        };
        // Level flight: inside every limit.
        assert!(flight(&mut values, 0.0, 1.0, 0.0).is_empty());
        // A hard pull at 250 m/s goes past 3 g: one warning, however long it lasts.
        let pulled = flight(&mut values, 1.0, 1.0, 0.1);
        assert_eq!(pulled.len(), 1, "{pulled:?}");
        assert!(
            pulled[0].contains("beyond the structural limits") && pulled[0].contains("+3 g"),
            "{}",
            pulled[0]
        );
    }

    #[test]
    fn without_actuators_model_exchange_is_refused() {
        use crate::fmi::Model;
        let mut values = Values::start(Variables::ALL);
        values.set_boolean(VARIABLES.parameters.vr(Parameters::actuators), false);
        let mut f16 = F16::new();
        f16.initialize(0.0, &mut values, &Log::silent()).unwrap();
        let err = f16.check_model_exchange(&values).unwrap_err();
        assert!(err.contains("actuators = false"), "{err}");
    }
}
