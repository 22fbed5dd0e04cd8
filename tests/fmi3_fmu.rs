//! The FMI 3.0 archives (`dist/fmi3/<Id>.fmu`) through their C API, as an importer calls
//! them: every FMU in Co-Simulation against its FMI 2.0 twin, bit for bit; Model Exchange
//! where the model provides it; the exact directional and adjoint derivatives of the plants
//! (the adjoint the transposed product); FMU states; and the functions of what an FMU lacks,
//! each refused with its reason in the log. `cargo xtask cross` runs this file under Wine and
//! qemu too (every `tests/*_fmu.rs`).

mod common;

use common::{attribute, dist_file, unpack};

use std::ffi::{c_void, CStr, CString};
use std::path::PathBuf;
use std::sync::Mutex;

use flightfmu::fmi::fmi3::ffi::*;
use flightfmu::fmi::{Causality, ModelInfo};
use flightfmu::models::FMUS;

type InstantiateCs = unsafe extern "C" fn(
    fmi3String,
    fmi3String,
    fmi3String,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    fmi3Boolean,
    *const fmi3ValueReference,
    usize,
    fmi3InstanceEnvironment,
    fmi3LogMessageCallback,
    fmi3IntermediateUpdateCallback,
) -> fmi3Instance;
type InstantiateMe = unsafe extern "C" fn(
    fmi3String,
    fmi3String,
    fmi3String,
    fmi3Boolean,
    fmi3Boolean,
    fmi3InstanceEnvironment,
    fmi3LogMessageCallback,
) -> fmi3Instance;
type InstantiateSe = unsafe extern "C" fn(
    fmi3String,
    fmi3String,
    fmi3String,
    fmi3Boolean,
    fmi3Boolean,
    fmi3InstanceEnvironment,
    fmi3LogMessageCallback,
    fmi3ClockUpdateCallback,
    fmi3LockPreemptionCallback,
    fmi3UnlockPreemptionCallback,
) -> fmi3Instance;
type Status0 = unsafe extern "C" fn(fmi3Instance) -> fmi3Status;
type EnterInit = unsafe extern "C" fn(
    fmi3Instance,
    fmi3Boolean,
    fmi3Float64,
    fmi3Float64,
    fmi3Boolean,
    fmi3Float64,
) -> fmi3Status;
type GetF64 = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *mut fmi3Float64,
    usize,
) -> fmi3Status;
type SetF64 = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *const fmi3Float64,
    usize,
) -> fmi3Status;
type GetF32 = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *mut fmi3Float32,
    usize,
) -> fmi3Status;
type GetClock = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *mut fmi3Clock,
) -> fmi3Status;
type DoStep = unsafe extern "C" fn(
    fmi3Instance,
    fmi3Float64,
    fmi3Float64,
    fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Float64,
) -> fmi3Status;
type Derivative = unsafe extern "C" fn(
    fmi3Instance,
    *const fmi3ValueReference,
    usize,
    *const fmi3ValueReference,
    usize,
    *const fmi3Float64,
    usize,
    *mut fmi3Float64,
    usize,
) -> fmi3Status;
type States = unsafe extern "C" fn(fmi3Instance, *mut fmi3Float64, usize) -> fmi3Status;
type SetStates = unsafe extern "C" fn(fmi3Instance, *const fmi3Float64, usize) -> fmi3Status;
type Count = unsafe extern "C" fn(fmi3Instance, *mut usize) -> fmi3Status;
type SetTime = unsafe extern "C" fn(fmi3Instance, fmi3Float64) -> fmi3Status;
type Update = unsafe extern "C" fn(
    fmi3Instance,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Float64,
) -> fmi3Status;
type Completed = unsafe extern "C" fn(
    fmi3Instance,
    fmi3Boolean,
    *mut fmi3Boolean,
    *mut fmi3Boolean,
) -> fmi3Status;
type GetState = unsafe extern "C" fn(fmi3Instance, *mut fmi3FMUState) -> fmi3Status;
type SetState = unsafe extern "C" fn(fmi3Instance, fmi3FMUState) -> fmi3Status;
type StateSize = unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut usize) -> fmi3Status;
type Serialize =
    unsafe extern "C" fn(fmi3Instance, fmi3FMUState, *mut fmi3Byte, usize) -> fmi3Status;
type Deserialize =
    unsafe extern "C" fn(fmi3Instance, *const fmi3Byte, usize, *mut fmi3FMUState) -> fmi3Status;
type Free = unsafe extern "C" fn(fmi3Instance);

/// An unpacked FMI 3.0 FMU with this platform's library loaded.
struct Fmu3 {
    library: libloading::Library,
    dir: PathBuf,
    xml: String,
    token: String,
}

impl Fmu3 {
    fn load(info: &'static ModelInfo) -> Fmu3 {
        let id = info.identifier;
        // A folder of its own for every load: the tests run in parallel, and a library file
        // written over while another test has it loaded would crash that test.
        static LOADS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = LOADS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir =
            std::env::temp_dir().join(format!("flightfmu-fmi3-{}-{id}-{n}", std::process::id()));
        unpack(&dist_file(&format!("fmi3/{id}.fmu")), &dir);
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
        let token = attribute(&xml, "instantiationToken").unwrap().to_string();
        let folder = match (std::env::consts::ARCH, std::env::consts::OS) {
            (arch, "macos") => format!("{arch}-darwin"),
            (arch, os) => format!("{arch}-{os}"),
        };
        let extension = flightfmu::fmi::Platform::running().unwrap().extension;
        let binary = dir.join(format!("binaries/{folder}/{id}.{extension}"));
        let library = unsafe { libloading::Library::new(&binary) }
            .unwrap_or_else(|e| panic!("{}: {e}", binary.display()));
        Fmu3 {
            library,
            dir,
            xml,
            token,
        }
    }

    fn sym<T: Copy>(&self, name: &str) -> T {
        unsafe { *self.library.get::<T>(name.as_bytes()).unwrap() }
    }

    /// (name, value reference) of every variable of the description, in its order.
    fn variables(&self) -> Vec<(String, u32)> {
        let variables = self.xml.split("<ModelVariables>").nth(1).unwrap();
        let variables = variables.split("</ModelVariables>").next().unwrap();
        variables
            .split('<')
            .filter(|e| attribute(e, "valueReference").is_some())
            .map(|e| {
                (
                    attribute(e, "name").unwrap().to_string(),
                    attribute(e, "valueReference").unwrap().parse().unwrap(),
                )
            })
            .collect()
    }

    fn instantiate(&self, me: bool) -> Result<Instance<'_>, Vec<String>> {
        self.instantiate_with(me, &self.token.clone())
    }

    fn instantiate_with(&self, me: bool, token: &str) -> Result<Instance<'_>, Vec<String>> {
        let messages = Box::new(Mutex::new(Vec::new()));
        let env = &*messages as *const Mutex<Vec<String>> as *mut c_void;
        let name = CString::new("fmi3test").unwrap();
        let token = CString::new(token).unwrap();
        let resources = CString::new(format!(
            "{}{}",
            self.dir.join("resources").display(),
            std::path::MAIN_SEPARATOR
        ))
        .unwrap();
        let c = unsafe {
            if me {
                let f: InstantiateMe = self.sym("fmi3InstantiateModelExchange");
                f(
                    name.as_ptr(),
                    token.as_ptr(),
                    resources.as_ptr(),
                    false,
                    true,
                    env,
                    Some(logger),
                )
            } else {
                let f: InstantiateCs = self.sym("fmi3InstantiateCoSimulation");
                let none = std::ptr::null();
                f(
                    name.as_ptr(),
                    token.as_ptr(),
                    resources.as_ptr(),
                    false,
                    true,
                    false,
                    false,
                    none,
                    0,
                    env,
                    Some(logger),
                    None,
                )
            }
        };
        if c.is_null() {
            return Err(messages.into_inner().unwrap());
        }
        Ok(Instance {
            fmu: self,
            c,
            messages,
            time: 0.0,
        })
    }
}

unsafe extern "C" fn logger(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let messages = &*(env as *const Mutex<Vec<String>>);
    let category = CStr::from_ptr(category).to_string_lossy();
    let text = CStr::from_ptr(message).to_string_lossy();
    messages
        .lock()
        .unwrap()
        .push(format!("[{status}] {category}: {text}"));
}

struct Instance<'a> {
    fmu: &'a Fmu3,
    c: fmi3Instance,
    messages: Box<Mutex<Vec<String>>>,
    time: f64,
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        let free: Free = self.fmu.sym("fmi3FreeInstance");
        unsafe { free(self.c) };
    }
}

impl Instance<'_> {
    fn last_message(&self) -> String {
        self.messages
            .lock()
            .unwrap()
            .last()
            .cloned()
            .unwrap_or_default()
    }
    fn call0(&self, name: &str) -> fmi3Status {
        let f: Status0 = self.fmu.sym(name);
        unsafe { f(self.c) }
    }
    fn initialize(&mut self) {
        let enter: EnterInit = self.fmu.sym("fmi3EnterInitializationMode");
        assert_eq!(
            unsafe { enter(self.c, false, 0.0, 0.0, true, 100.0) },
            fmi3OK,
            "{}",
            self.last_message()
        );
        assert_eq!(
            self.call0("fmi3ExitInitializationMode"),
            fmi3OK,
            "{}",
            self.last_message()
        );
    }
    fn get(&self, vrs: &[u32]) -> (fmi3Status, Vec<f64>) {
        let f: GetF64 = self.fmu.sym("fmi3GetFloat64");
        let mut out = vec![f64::NAN; vrs.len()];
        let s = unsafe { f(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len()) };
        (s, out)
    }
    fn set(&self, vr: u32, value: f64) -> fmi3Status {
        let f: SetF64 = self.fmu.sym("fmi3SetFloat64");
        unsafe { f(self.c, &vr, 1, &value, 1) }
    }
    fn step(&mut self, h: f64) {
        let f: DoStep = self.fmu.sym("fmi3DoStep");
        let (mut event, mut end, mut early, mut last) = (true, true, true, f64::NAN);
        let s = unsafe {
            f(
                self.c, self.time, h, true, &mut event, &mut end, &mut early, &mut last,
            )
        };
        assert_eq!(
            s,
            fmi3OK,
            "fmi3DoStep at {}: {}",
            self.time,
            self.last_message()
        );
        self.time += h;
        assert_eq!((event, end, early), (false, false, false));
        assert!(
            (last - self.time).abs() < 1e-12,
            "lastSuccessfulTime {last}"
        );
    }
    fn derivative(
        &self,
        name: &str,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        n_out: usize,
    ) -> Vec<f64> {
        let f: Derivative = self.fmu.sym(name);
        let mut out = vec![f64::NAN; n_out];
        let s = unsafe {
            f(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                seed.len(),
                out.as_mut_ptr(),
                out.len(),
            )
        };
        assert_eq!(s, fmi3OK, "{name}: {}", self.last_message());
        out
    }
    fn states(&self, name: &str, n: usize) -> Vec<f64> {
        let f: States = self.fmu.sym(name);
        let mut out = vec![f64::NAN; n];
        assert_eq!(
            unsafe { f(self.c, out.as_mut_ptr(), n) },
            fmi3OK,
            "{name}: {}",
            self.last_message()
        );
        out
    }
}

/// The Real outputs of a model (value references as in FMI 2.0).
fn real_outputs(info: &ModelInfo) -> Vec<u32> {
    (info.variables.iter().enumerate())
        .filter(|(_, v)| {
            v.causality == flightfmu::fmi::Causality::Output
                && matches!(v.start, flightfmu::fmi::Start::Real(_))
        })
        .map(|(i, _)| i as u32)
        .collect()
}

#[test]
fn every_fmu_keeps_its_variables_and_value_references_and_has_time_after_them() {
    for fmu in FMUS {
        let f = Fmu3::load(fmu.info);
        let mut expected: Vec<(String, u32)> =
            vec![("time".into(), fmu.info.variables.len() as u32)];
        expected.extend(
            (fmu.info.variables.iter().enumerate()).map(|(i, v)| (v.name.to_string(), i as u32)),
        );
        assert_eq!(f.variables(), expected, "{}", fmu.info.identifier);
        assert_eq!(f.xml.matches("causality=\"independent\"").count(), 1);
        assert!(f.xml.contains("fmiVersion=\"3.0\""));
        assert_ne!(f.token, fmu.info.guid(), "the token is FMI 3.0's own");
    }
}

#[test]
fn every_fmu_steps_in_co_simulation_as_its_fmi2_twin_does_to_the_bit() {
    for fmu in FMUS {
        let id = fmu.info.identifier;
        let f3 = Fmu3::load(fmu.info);
        let f2 = common::Fmu::load(id, &format!("fmi3-twin-{id}"));
        let mut i3 = f3.instantiate(false).unwrap();
        let mut i2 = f2.instantiate("twin");
        i3.initialize();
        i2.initialize(&[], &[]);
        let outputs = real_outputs(fmu.info);
        let h = fmu.info.step_size;
        for _ in 0..20 {
            let (s, y3) = i3.get(&outputs);
            assert_eq!(s, fmi3OK, "{id}: {}", i3.last_message());
            assert_eq!(y3, i2.get_many(&outputs), "{id} at t = {}", i3.time);
            i3.step(h);
            i2.step(h);
        }
        let time = fmu.info.variables.len() as u32;
        assert_eq!(i3.get(&[time]).1, vec![i3.time], "{id}: time");
        assert_eq!(i3.call0("fmi3Terminate"), fmi3OK);
    }
}

#[test]
fn the_model_exchange_fmus_give_the_derivatives_of_their_fmi2_twins_and_integrate() {
    for fmu in FMUS.iter().filter(|f| f.info.model_exchange) {
        let id = fmu.info.identifier;
        let f3 = Fmu3::load(fmu.info);
        let f2 = common::Fmu::load(id, &format!("fmi3-me-twin-{id}"));
        let mut i3 = f3.instantiate(true).unwrap();
        let mut i2 = f2.instantiate_me("twin");
        i3.initialize();
        i2.initialize(&[], &[]);
        let count: Count = f3.sym("fmi3GetNumberOfContinuousStates");
        let mut n = usize::MAX;
        assert_eq!(unsafe { count(i3.c, &mut n) }, fmi3OK);
        assert_eq!(n, fmu.info.continuous_states().len(), "{id}");
        let events: Count = f3.sym("fmi3GetNumberOfEventIndicators");
        let mut ni = usize::MAX;
        assert_eq!(unsafe { events(i3.c, &mut ni) }, fmi3OK);
        assert_eq!(ni, 0);
        let update: Update = f3.sym("fmi3UpdateDiscreteStates");
        let mut flags = [true; 5];
        let mut next = f64::NAN;
        let [a, b, c, d, e] = &mut flags;
        assert_eq!(unsafe { update(i3.c, a, b, c, d, e, &mut next) }, fmi3OK);
        assert_eq!(flags, [false; 5]);
        assert_eq!(i3.call0("fmi3EnterContinuousTimeMode"), fmi3OK);
        i2.start_continuous_time();
        let x = i3.states("fmi3GetContinuousStates", n);
        assert_eq!(x, i2.continuous_states(n).1, "{id}");
        let dx = i3.states("fmi3GetContinuousStateDerivatives", n);
        assert_eq!(dx, i2.derivatives(n).1, "{id}");
        assert_eq!(
            i3.states("fmi3GetNominalsOfContinuousStates", n),
            i2.nominals(n).1
        );
        // One explicit Euler step of 1 ms, as an integrator takes it.
        let set_time: SetTime = f3.sym("fmi3SetTime");
        let set_states: SetStates = f3.sym("fmi3SetContinuousStates");
        let completed: Completed = f3.sym("fmi3CompletedIntegratorStep");
        let x1: Vec<f64> = x.iter().zip(&dx).map(|(x, d)| x + 1e-3 * d).collect();
        assert_eq!(unsafe { set_time(i3.c, 1e-3) }, fmi3OK);
        assert_eq!(
            unsafe { set_states(i3.c, x1.as_ptr(), n) },
            fmi3OK,
            "{}",
            i3.last_message()
        );
        let (mut enter, mut end) = (true, true);
        assert_eq!(
            unsafe { completed(i3.c, true, &mut enter, &mut end) },
            fmi3OK
        );
        assert_eq!((enter, end), (false, false));
        assert_eq!(i3.states("fmi3GetContinuousStates", n), x1);
        let (s, y) = i3.get(&real_outputs(fmu.info));
        assert_eq!(s, fmi3OK, "{id}: {}", i3.last_message());
        assert!(y.iter().all(|v| v.is_finite()), "{id}: {y:?}");
        assert_eq!(i3.call0("fmi3Terminate"), fmi3OK);
    }
}

#[test]
fn a_co_simulation_only_fmu_refuses_model_exchange_and_none_has_scheduled_execution() {
    for fmu in FMUS {
        let f = Fmu3::load(fmu.info);
        if !fmu.info.model_exchange {
            let messages = f.instantiate(true).err().expect("no ME instance");
            assert!(
                messages
                    .iter()
                    .any(|m| m.contains("implements Co-Simulation only")),
                "{messages:?}"
            );
        }
        let se: InstantiateSe = f.sym("fmi3InstantiateScheduledExecution");
        let messages = Box::new(Mutex::new(Vec::<String>::new()));
        let env = &*messages as *const Mutex<Vec<String>> as *mut c_void;
        let (name, token) = (
            CString::new("se").unwrap(),
            CString::new(f.token.as_str()).unwrap(),
        );
        let c = unsafe {
            se(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                env,
                Some(logger),
                None,
                None,
                None,
            )
        };
        assert!(c.is_null());
        let messages = messages.into_inner().unwrap();
        assert!(
            messages[0].contains("not Scheduled Execution"),
            "{messages:?}"
        );
        // Without a logger the instance works, silently.
        let cs: InstantiateCs = f.sym("fmi3InstantiateCoSimulation");
        let c = unsafe {
            cs(
                name.as_ptr(),
                token.as_ptr(),
                std::ptr::null(),
                false,
                false,
                false,
                false,
                std::ptr::null(),
                0,
                std::ptr::null_mut(),
                None,
                None,
            )
        };
        assert!(
            !c.is_null(),
            "{}: no instance without a logger",
            fmu.info.identifier
        );
        let free: Free = f.sym("fmi3FreeInstance");
        unsafe { free(c) };
        let wrong = f.instantiate_with(false, "{00000000-0000-0000-0000-000000000000}");
        assert!(wrong.err().unwrap()[0].contains("does not match"));
    }
}

#[test]
fn what_an_fmu_lacks_is_refused_with_its_reason_and_calls_out_of_order_too() {
    let f = Fmu3::load(FMUS[0].info);
    let mut i = f.instantiate(false).unwrap();
    let f32_get: GetF32 = f.sym("fmi3GetFloat32");
    let mut v = 0.0f32;
    assert_eq!(unsafe { f32_get(i.c, &0, 1, &mut v, 1) }, fmi3Error);
    assert!(
        i.last_message()
            .contains("this FMU has no Float32 variables"),
        "{}",
        i.last_message()
    );
    assert_eq!(
        unsafe { f32_get(i.c, std::ptr::null(), 0, &mut v, 0) },
        fmi3OK
    );
    let clock: GetClock = f.sym("fmi3GetClock");
    let mut tick = false;
    assert_eq!(unsafe { clock(i.c, &0, 1, &mut tick) }, fmi3Error);
    assert!(i.last_message().contains("no clocks"));
    assert_eq!(i.call0("fmi3EnterConfigurationMode"), fmi3Error);
    assert!(i.last_message().contains("no structural parameters"));
    assert_eq!(i.call0("fmi3EnterStepMode"), fmi3Error);
    let step: DoStep = f.sym("fmi3DoStep");
    let (mut a, mut b, mut c, mut t) = (false, false, false, 0.0);
    assert_eq!(
        unsafe { step(i.c, 0.0, 0.01, true, &mut a, &mut b, &mut c, &mut t) },
        fmi3Error
    );
    assert!(
        i.last_message()
            .contains("not allowed in state Instantiated"),
        "{}",
        i.last_message()
    );
    assert_eq!(i.call0("fmi3EnterEventMode"), fmi3Error);
    assert!(i.last_message().contains("hasEventMode = false"));
    // A value out of its range names the variable and the range.
    let (vr, v) = (FMUS[0].info.variables.iter().enumerate())
        .find(|(_, v)| v.causality == flightfmu::fmi::Causality::Parameter && v.max.is_finite())
        .unwrap();
    assert_eq!(i.set(vr as u32, v.max + 1.0), fmi3Error);
    assert!(i.last_message().contains(v.name) && i.last_message().contains("valid range"));
    i.initialize();
    assert_eq!(
        i.set(FMUS[0].info.variables.len() as u32, 1.0),
        fmi3Error,
        "time cannot be set"
    );
    let states: States = f.sym("fmi3GetContinuousStates");
    let mut x = [0.0; 1];
    assert_eq!(unsafe { states(i.c, x.as_mut_ptr(), 1) }, fmi3Error);
    assert!(
        i.last_message()
            .contains("a function of ModelExchange only"),
        "{}",
        i.last_message()
    );
}

#[test]
fn the_plants_adjoint_derivative_is_the_transposed_directional_one() {
    for fmu in FMUS
        .iter()
        .filter(|f| f.info.provides_directional_derivative)
    {
        let id = fmu.info.identifier;
        let f = Fmu3::load(fmu.info);
        let mut i = f.instantiate(false).unwrap();
        // A breeze along all three axes, as tests/ductedfan_fmu.rs flies it: at rest, with an
        // air velocity component of 0, the ducted fan's body drag |u|^1.3 has partials that
        // are not all finite.
        for (wind, v) in [("wind_n", -2.0), ("wind_e", 1.5), ("wind_d", 0.7)] {
            let input = fmu
                .info
                .variable(wind)
                .filter(|(_, x)| x.causality == Causality::Input);
            if let Some((vr, _)) = input {
                assert_eq!(i.set(vr as u32, v), fmi3OK, "{id}: {}", i.last_message());
            }
        }
        i.initialize();
        i.step(fmu.info.step_size);
        let states = fmu.info.continuous_states();
        let mut unknowns: Vec<u32> = states.iter().map(|&(_, d)| d as u32).collect();
        unknowns.extend(real_outputs(fmu.info));
        let mut knowns: Vec<u32> = states.iter().map(|&(s, _)| s as u32).collect();
        knowns.extend(
            (fmu.info.variables.iter().enumerate())
                .filter(|(_, v)| {
                    v.causality == flightfmu::fmi::Causality::Input
                        && matches!(v.start, flightfmu::fmi::Start::Real(_))
                })
                .map(|(k, _)| k as u32),
        );
        // J column by column.
        let columns: Vec<Vec<f64>> = (0..knowns.len())
            .map(|j| {
                let mut e = vec![0.0; knowns.len()];
                e[j] = 1.0;
                i.derivative(
                    "fmi3GetDirectionalDerivative",
                    &unknowns,
                    &knowns,
                    &e,
                    unknowns.len(),
                )
            })
            .collect();
        let seed: Vec<f64> = (0..unknowns.len())
            .map(|k| ((k * 7919) % 13) as f64 - 6.0)
            .collect();
        let adjoint = i.derivative(
            "fmi3GetAdjointDerivative",
            &unknowns,
            &knowns,
            &seed,
            knowns.len(),
        );
        for (j, column) in columns.iter().enumerate() {
            let expected: f64 = column.iter().zip(&seed).map(|(c, s)| c * s).sum();
            let scale = column.iter().map(|c| c.abs()).sum::<f64>().max(1.0) * 6.0;
            assert!(
                (adjoint[j] - expected).abs() <= 1e-12 * scale,
                "{id}: adjoint[{j}] = {} but (Jᵀ seed)[{j}] = {expected}",
                adjoint[j]
            );
        }
        // Wind's field depends on no state and no input (docs/model-exchange.md): J = 0.
        assert!(
            id == "Wind" || columns.iter().flatten().any(|c| *c != 0.0),
            "{id}: J is not zero"
        );
        // And the directional derivative along a combination is that combination of columns.
        let seed: Vec<f64> = (0..knowns.len()).map(|j| (j % 5) as f64 - 2.0).collect();
        let along = i.derivative(
            "fmi3GetDirectionalDerivative",
            &unknowns,
            &knowns,
            &seed,
            unknowns.len(),
        );
        for (k, value) in along.iter().enumerate() {
            let expected: f64 = columns.iter().zip(&seed).map(|(c, s)| c[k] * s).sum();
            assert!(
                (value - expected).abs() <= 1e-9 * expected.abs().max(1.0),
                "{id}: {k}"
            );
        }
    }
}

#[test]
fn an_fmu_state_restores_in_memory_and_serialized_in_another_instance() {
    for fmu in FMUS {
        let id = fmu.info.identifier;
        let f = Fmu3::load(fmu.info);
        let mut i = f.instantiate(false).unwrap();
        i.initialize();
        let h = fmu.info.step_size;
        i.step(h);
        let get_state: GetState = f.sym("fmi3GetFMUState");
        let set_state: SetState = f.sym("fmi3SetFMUState");
        let free_state: GetState = f.sym("fmi3FreeFMUState");
        let size: StateSize = f.sym("fmi3SerializedFMUStateSize");
        let serialize: Serialize = f.sym("fmi3SerializeFMUState");
        let deserialize: Deserialize = f.sym("fmi3DeserializeFMUState");
        let mut state: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(unsafe { get_state(i.c, &mut state) }, fmi3OK);
        let outputs = real_outputs(fmu.info);
        let fly = |i: &mut Instance| {
            let start = i.time;
            for _ in 0..5 {
                i.step(h);
            }
            i.time = start;
            i.get(&outputs).1
        };
        let t0 = i.time;
        let first = fly(&mut i);
        i.time = t0;
        assert_eq!(unsafe { set_state(i.c, state) }, fmi3OK);
        assert_eq!(fly(&mut i), first, "{id}: fmi3SetFMUState");
        let mut n = 0;
        assert_eq!(unsafe { size(i.c, state, &mut n) }, fmi3OK);
        let mut bytes = vec![0u8; n];
        assert_eq!(
            unsafe { serialize(i.c, state, bytes.as_mut_ptr(), n) },
            fmi3OK
        );
        let mut other = f.instantiate(false).unwrap();
        let mut restored: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(
            unsafe { deserialize(other.c, bytes.as_ptr(), n, &mut restored) },
            fmi3OK,
            "{}",
            other.last_message()
        );
        assert_eq!(unsafe { set_state(other.c, restored) }, fmi3OK);
        other.time = t0;
        assert_eq!(
            fly(&mut other),
            first,
            "{id}: serialized, in another instance"
        );
        bytes[n / 2] ^= 1;
        let mut bad: fmi3FMUState = std::ptr::null_mut();
        assert_eq!(
            unsafe { deserialize(other.c, bytes.as_ptr(), n, &mut bad) },
            fmi3Error
        );
        assert!(
            other.last_message().contains("refused"),
            "{}",
            other.last_message()
        );
        assert_eq!(unsafe { free_state(other.c, &mut restored) }, fmi3OK);
        assert_eq!(unsafe { free_state(i.c, &mut state) }, fmi3OK);
    }
}
