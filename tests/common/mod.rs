//! A small FMI 2.0 importer for the tests: unpacks a `.fmu` from `dist/`, loads its binary
//! for the platform the test runs on and calls it through the C API exactly as a tool would.
#![allow(dead_code)]

pub mod closed_loop;

use std::ffi::{c_char, c_void, CStr, CString};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use flightfmu::fmi::fmi2::ffi::*;

type Instantiate = unsafe extern "C" fn(
    fmi2String,
    fmi2Type,
    fmi2String,
    fmi2String,
    *const fmi2CallbackFunctions,
    fmi2Boolean,
    fmi2Boolean,
) -> fmi2Component;
type Status0 = unsafe extern "C" fn(fmi2Component) -> fmi2Status;
type Setup = unsafe extern "C" fn(
    fmi2Component,
    fmi2Boolean,
    fmi2Real,
    fmi2Real,
    fmi2Boolean,
    fmi2Real,
) -> fmi2Status;
type GetReal = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *mut fmi2Real,
) -> fmi2Status;
type SetReal = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Real,
) -> fmi2Status;
type GetInt = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *mut fmi2Integer,
) -> fmi2Status;
type SetInt = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2Integer,
) -> fmi2Status;
type DoStep = unsafe extern "C" fn(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean) -> fmi2Status;
type GetState = unsafe extern "C" fn(fmi2Component, *mut fmi2FMUstate) -> fmi2Status;
type SetState = unsafe extern "C" fn(fmi2Component, fmi2FMUstate) -> fmi2Status;
type StateSize = unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut usize) -> fmi2Status;
type Serialize =
    unsafe extern "C" fn(fmi2Component, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status;
type Deserialize =
    unsafe extern "C" fn(fmi2Component, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status;
type RealStatus = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Real) -> fmi2Status;
type Free = unsafe extern "C" fn(fmi2Component);
type DirectionalDerivative = unsafe extern "C" fn(
    fmi2Component,
    *const fmi2ValueReference,
    usize,
    *const fmi2ValueReference,
    usize,
    *const fmi2Real,
    *mut fmi2Real,
) -> fmi2Status;
type DebugLogging =
    unsafe extern "C" fn(fmi2Component, fmi2Boolean, usize, *const fmi2String) -> fmi2Status;
type Status = unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Status) -> fmi2Status;
type BoolStatus =
    unsafe extern "C" fn(fmi2Component, fmi2StatusKind, *mut fmi2Boolean) -> fmi2Status;
type NewDiscreteStates = unsafe extern "C" fn(fmi2Component, *mut fmi2EventInfo) -> fmi2Status;
type CompletedStep = unsafe extern "C" fn(
    fmi2Component,
    fmi2Boolean,
    *mut fmi2Boolean,
    *mut fmi2Boolean,
) -> fmi2Status;
type SetTime = unsafe extern "C" fn(fmi2Component, fmi2Real) -> fmi2Status;
type SetStates = unsafe extern "C" fn(fmi2Component, *const fmi2Real, usize) -> fmi2Status;
type GetStates = unsafe extern "C" fn(fmi2Component, *mut fmi2Real, usize) -> fmi2Status;

/// The Model Exchange functions of an FMU that exports them.
pub struct ModelExchange {
    enter_event_mode: Status0,
    new_discrete_states: NewDiscreteStates,
    enter_continuous_time_mode: Status0,
    completed_integrator_step: CompletedStep,
    set_time: SetTime,
    set_continuous_states: SetStates,
    get_derivatives: GetStates,
    get_event_indicators: GetStates,
    get_continuous_states: GetStates,
    get_nominals: GetStates,
}

/// An unpacked FMU with its binary loaded.
pub struct Fmu {
    _library: libloading::Library,
    pub dir: PathBuf,
    pub guid: String,
    pub binary: PathBuf,
    variables: Vec<(String, u32)>,
    instantiate: Instantiate,
    free: Free,
    setup: Setup,
    enter_init: Status0,
    exit_init: Status0,
    terminate: Status0,
    reset: Status0,
    get_real: GetReal,
    set_real: SetReal,
    get_integer: GetInt,
    set_integer: SetInt,
    set_boolean: SetInt,
    do_step: DoStep,
    get_state: GetState,
    set_state: SetState,
    free_state: GetState,
    state_size: StateSize,
    serialize: Serialize,
    deserialize: Deserialize,
    real_status: RealStatus,
    debug_logging: DebugLogging,
    status: Status,
    boolean_status: BoolStatus,
    cancel_step: Status0,
    directional_derivative: DirectionalDerivative,
    /// The Model Exchange functions, when the library exports them.
    pub me: Option<ModelExchange>,
}

/// Saves the state of `instance`, flies on with `fly`, and checks that the same flight
/// follows from the state restored in memory and from it serialized into a fresh instance.
/// Returns that flight.
pub fn assert_state_restores<T: PartialEq + std::fmt::Debug>(
    fmu: &Fmu,
    instance: &mut Instance,
    mut fly: impl FnMut(&mut Instance) -> T,
) -> T {
    let saved = instance.get_state();
    let time = instance.time;
    let first = fly(instance);

    assert_eq!(instance.set_state(saved), fmi2OK);
    instance.time = time;
    assert_eq!(fly(instance), first, "fmi2SetFMUstate");

    let bytes = instance.serialize(saved);
    let mut other = fmu.instantiate("other");
    let restored = other.deserialize(&bytes).expect("deserialize");
    assert_eq!(other.set_state(restored), fmi2OK);
    other.time = time;
    assert_eq!(
        fly(&mut other),
        first,
        "serialized state, in another instance"
    );
    other.free_state(restored);
    instance.free_state(saved);
    first
}

/// `dist/<relative>`, which `cargo xtask dist` builds.
pub fn dist_file(relative: &str) -> PathBuf {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("dist")
        .join(relative);
    assert!(
        path.exists(),
        "{} is missing: run `cargo xtask dist` (or `cargo xtask test`) first",
        path.display()
    );
    path
}

pub fn dist_fmu(identifier: &str) -> PathBuf {
    dist_file(&format!("{identifier}.fmu"))
}

/// Unpacks the archive `archive` into `dir`, made anew.
pub fn unpack(archive: &Path, dir: &Path) {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(archive).unwrap()).unwrap();
    let _ = std::fs::remove_dir_all(dir);
    for i in 0..zip.len() {
        let mut entry = zip.by_index(i).unwrap();
        let path = dir.join(entry.name().unwrap().as_ref());
        std::fs::create_dir_all(path.parent().unwrap()).unwrap();
        let mut bytes = Vec::new();
        entry.read_to_end(&mut bytes).unwrap();
        std::fs::write(&path, bytes).unwrap();
    }
}

/// The value of attribute `name` in the XML element text `element`.
pub fn attribute<'a>(element: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = element.find(&key)? + key.len();
    Some(&element[start..start + element[start..].find('"')?])
}

impl Fmu {
    /// Unpacks `dist/<identifier>.fmu` into a directory of its own and loads it.
    pub fn load(identifier: &str, unpack_as: &str) -> Fmu {
        let dir =
            std::env::temp_dir().join(format!("flightfmu-test-{}-{unpack_as}", std::process::id()));
        unpack(&dist_fmu(identifier), &dir);
        let xml = std::fs::read_to_string(dir.join("modelDescription.xml")).unwrap();
        let guid = attribute(&xml, "guid").unwrap().to_string();
        let variables = xml
            .split("<ScalarVariable")
            .skip(1)
            .map(|e| {
                (
                    attribute(e, "name").unwrap().to_string(),
                    attribute(e, "valueReference").unwrap().parse().unwrap(),
                )
            })
            .collect();
        // This platform's library: the same tests run natively, under Wine and under qemu.
        let platform =
            flightfmu::fmi::Platform::running().expect("a platform the FMUs are built for");
        let binary = dir.join(platform.library(identifier));
        unsafe {
            let library = libloading::Library::new(&binary).unwrap();
            macro_rules! sym {
                ($name:literal) => {
                    *library.get($name).unwrap()
                };
            }
            macro_rules! me_sym {
                ($name:literal) => {
                    *library.get($name).ok()?
                };
            }
            let me = (|| {
                Some(ModelExchange {
                    enter_event_mode: me_sym!(b"fmi2EnterEventMode"),
                    new_discrete_states: me_sym!(b"fmi2NewDiscreteStates"),
                    enter_continuous_time_mode: me_sym!(b"fmi2EnterContinuousTimeMode"),
                    completed_integrator_step: me_sym!(b"fmi2CompletedIntegratorStep"),
                    set_time: me_sym!(b"fmi2SetTime"),
                    set_continuous_states: me_sym!(b"fmi2SetContinuousStates"),
                    get_derivatives: me_sym!(b"fmi2GetDerivatives"),
                    get_event_indicators: me_sym!(b"fmi2GetEventIndicators"),
                    get_continuous_states: me_sym!(b"fmi2GetContinuousStates"),
                    get_nominals: me_sym!(b"fmi2GetNominalsOfContinuousStates"),
                })
            })();
            Fmu {
                me,
                directional_derivative: sym!(b"fmi2GetDirectionalDerivative"),
                instantiate: sym!(b"fmi2Instantiate"),
                free: sym!(b"fmi2FreeInstance"),
                setup: sym!(b"fmi2SetupExperiment"),
                enter_init: sym!(b"fmi2EnterInitializationMode"),
                exit_init: sym!(b"fmi2ExitInitializationMode"),
                terminate: sym!(b"fmi2Terminate"),
                reset: sym!(b"fmi2Reset"),
                get_real: sym!(b"fmi2GetReal"),
                set_real: sym!(b"fmi2SetReal"),
                get_integer: sym!(b"fmi2GetInteger"),
                set_integer: sym!(b"fmi2SetInteger"),
                set_boolean: sym!(b"fmi2SetBoolean"),
                do_step: sym!(b"fmi2DoStep"),
                get_state: sym!(b"fmi2GetFMUstate"),
                set_state: sym!(b"fmi2SetFMUstate"),
                free_state: sym!(b"fmi2FreeFMUstate"),
                state_size: sym!(b"fmi2SerializedFMUstateSize"),
                serialize: sym!(b"fmi2SerializeFMUstate"),
                deserialize: sym!(b"fmi2DeSerializeFMUstate"),
                real_status: sym!(b"fmi2GetRealStatus"),
                debug_logging: sym!(b"fmi2SetDebugLogging"),
                status: sym!(b"fmi2GetStatus"),
                boolean_status: sym!(b"fmi2GetBooleanStatus"),
                cancel_step: sym!(b"fmi2CancelStep"),
                _library: library,
                dir,
                guid,
                binary,
                variables,
            }
        }
    }

    pub fn vr(&self, name: &str) -> u32 {
        self.variables
            .iter()
            .find(|(n, _)| n == name)
            .unwrap_or_else(|| panic!("no variable {name}"))
            .1
    }

    /// A Model Exchange instance.
    pub fn instantiate_me(&self, name: &str) -> Instance<'_> {
        self.instantiate_with(name, fmi2ModelExchange, &self.guid)
            .expect("fmi2Instantiate returned NULL")
    }

    pub fn instantiate(&self, name: &str) -> Instance<'_> {
        self.instantiate_with(name, fmi2CoSimulation, &self.guid)
            .expect("fmi2Instantiate returned NULL")
    }

    /// Whether fmi2Instantiate returns an instance with `callbacks` as given (freed again).
    pub fn instantiates_with(&self, callbacks: *const fmi2CallbackFunctions) -> bool {
        let (name, guid, resources) = (
            CString::new("raw").unwrap(),
            CString::new(self.guid.as_str()).unwrap(),
            CString::new("file:///tmp").unwrap(),
        );
        let c = unsafe {
            (self.instantiate)(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                resources.as_ptr(),
                callbacks,
                0,
                0,
            )
        };
        unsafe { (self.free)(c) };
        !c.is_null()
    }

    /// Instantiates with the given type and GUID; `Err` holds the logged messages.
    pub fn instantiate_with(
        &self,
        name: &str,
        fmu_type: fmi2Type,
        guid: &str,
    ) -> Result<Instance<'_>, Vec<String>> {
        let messages = Box::new(Mutex::new(Vec::new()));
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(unsafe { std::mem::transmute::<Logger6, VariadicLogger>(logger) }),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: &*messages as *const Mutex<Vec<String>> as *mut c_void,
        });
        let (name, guid, resources) = (
            CString::new(name).unwrap(),
            CString::new(guid).unwrap(),
            CString::new("file:///tmp").unwrap(),
        );
        let c = unsafe {
            (self.instantiate)(
                name.as_ptr(),
                fmu_type,
                guid.as_ptr(),
                resources.as_ptr(),
                &*callbacks,
                0,
                0,
            )
        };
        if c.is_null() {
            return Err(messages.into_inner().unwrap());
        }
        Ok(Instance {
            fmu: self,
            c,
            messages,
            _callbacks: callbacks,
            time: 0.0,
        })
    }
}

type VariadicLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);
type Logger6 = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    *const c_char,
);

/// The FMU always logs with the format "%s" and the message as its one argument, so a
/// function taking that argument as a sixth parameter receives it: x86-64 System V, Windows
/// x64 and Linux AArch64 pass variadic and fixed integer arguments alike (Apple's arm64 does
/// not, but macOS binaries are not run here).
unsafe extern "C" fn logger(
    env: fmi2ComponentEnvironment,
    _name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    arg: *const c_char,
) {
    let messages = &*(env as *const Mutex<Vec<String>>);
    let format = CStr::from_ptr(format).to_string_lossy();
    assert_eq!(
        format, "%s",
        "messages must be passed as data, not as the format"
    );
    let text = CStr::from_ptr(arg).to_string_lossy();
    let category = CStr::from_ptr(category).to_string_lossy();
    messages
        .lock()
        .unwrap()
        .push(format!("[{status}] {category}: {text}"));
}

pub struct Instance<'a> {
    fmu: &'a Fmu,
    pub c: fmi2Component,
    messages: Box<Mutex<Vec<String>>>,
    _callbacks: Box<fmi2CallbackFunctions>,
    pub time: f64,
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        unsafe { (self.fmu.free)(self.c) }
    }
}

impl<'a> Instance<'a> {
    pub fn messages(&self) -> Vec<String> {
        self.messages.lock().unwrap().clone()
    }
    pub fn last_message(&self) -> String {
        self.messages().last().cloned().unwrap_or_default()
    }
    pub fn setup(&mut self, start: f64) -> fmi2Status {
        self.time = start;
        unsafe { (self.fmu.setup)(self.c, 0, 0.0, start, 0, 0.0) }
    }
    pub fn enter_init(&self) -> fmi2Status {
        unsafe { (self.fmu.enter_init)(self.c) }
    }
    pub fn exit_init(&self) -> fmi2Status {
        unsafe { (self.fmu.exit_init)(self.c) }
    }
    pub fn terminate(&self) -> fmi2Status {
        unsafe { (self.fmu.terminate)(self.c) }
    }
    pub fn reset(&mut self) -> fmi2Status {
        self.time = 0.0;
        unsafe { (self.fmu.reset)(self.c) }
    }
    /// Setup, initialization with `parameters` set in initialization mode.
    pub fn initialize(&mut self, parameters: &[(&str, f64)], integers: &[(&str, i32)]) {
        assert_eq!(self.setup(0.0), fmi2OK);
        assert_eq!(self.enter_init(), fmi2OK);
        for (name, value) in parameters {
            assert_eq!(
                self.set_real(name, *value),
                fmi2OK,
                "{name}: {}",
                self.last_message()
            );
        }
        for (name, value) in integers {
            assert_eq!(
                self.set_integer(name, *value),
                fmi2OK,
                "{name}: {}",
                self.last_message()
            );
        }
        assert_eq!(self.exit_init(), fmi2OK, "{:?}", self.messages());
    }
    pub fn get_real_status(&self, vr: u32) -> (fmi2Status, f64) {
        let mut v = f64::NAN;
        let status = unsafe { (self.fmu.get_real)(self.c, &vr, 1, &mut v) };
        (status, v)
    }
    pub fn get(&self, name: &str) -> f64 {
        let (status, v) = self.get_real_status(self.fmu.vr(name));
        assert_eq!(status, fmi2OK, "get {name}: {}", self.last_message());
        v
    }
    pub fn get_many(&self, vrs: &[u32]) -> Vec<f64> {
        let mut out = vec![0.0; vrs.len()];
        assert_eq!(
            unsafe { (self.fmu.get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) },
            fmi2OK
        );
        out
    }
    pub fn set_real(&self, name: &str, value: f64) -> fmi2Status {
        self.set_real_vr(self.fmu.vr(name), value)
    }
    pub fn set_real_vr(&self, vr: u32, value: f64) -> fmi2Status {
        unsafe { (self.fmu.set_real)(self.c, &vr, 1, &value) }
    }
    pub fn set_integer(&self, name: &str, value: i32) -> fmi2Status {
        let vr = self.fmu.vr(name);
        unsafe { (self.fmu.set_integer)(self.c, &vr, 1, &value) }
    }
    pub fn set_boolean(&self, name: &str, value: bool) -> fmi2Status {
        let vr = self.fmu.vr(name);
        let v = value as fmi2Boolean;
        unsafe { (self.fmu.set_boolean)(self.c, &vr, 1, &v) }
    }
    pub fn get_integer(&self, name: &str) -> (fmi2Status, i32) {
        let vr = self.fmu.vr(name);
        let mut v = -1;
        let status = unsafe { (self.fmu.get_integer)(self.c, &vr, 1, &mut v) };
        (status, v)
    }
    pub fn raw_get_real(&self, vr: *const u32, n: usize, value: *mut f64) -> fmi2Status {
        unsafe { (self.fmu.get_real)(self.c, vr, n, value) }
    }
    pub fn do_step_at(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (self.fmu.do_step)(self.c, t, h, 1) }
    }
    /// One step from the current time; panics unless fmi2OK.
    pub fn step(&mut self, h: f64) {
        let status = self.do_step_at(self.time, h);
        assert_eq!(
            status,
            fmi2OK,
            "fmi2DoStep at {}: {}",
            self.time,
            self.last_message()
        );
        self.time += h;
    }
    pub fn last_successful_time(&self) -> f64 {
        let mut t = f64::NAN;
        assert_eq!(
            unsafe { (self.fmu.real_status)(self.c, fmi2LastSuccessfulTime, &mut t) },
            fmi2OK
        );
        t
    }
    pub fn last_successful_time_status(&self) -> fmi2Status {
        let mut t = f64::NAN;
        unsafe { (self.fmu.real_status)(self.c, fmi2LastSuccessfulTime, &mut t) }
    }
    pub fn set_debug_logging(&self, on: bool, categories: &[&str]) -> fmi2Status {
        let names: Vec<CString> = categories
            .iter()
            .map(|c| CString::new(*c).unwrap())
            .collect();
        let pointers: Vec<fmi2String> = names.iter().map(|c| c.as_ptr()).collect();
        unsafe {
            (self.fmu.debug_logging)(self.c, on as fmi2Boolean, pointers.len(), pointers.as_ptr())
        }
    }
    pub fn do_step_status(&self) -> fmi2Status {
        let mut s = 99;
        unsafe { (self.fmu.status)(self.c, fmi2DoStepStatus, &mut s) }
    }
    pub fn terminated_status(&self) -> (fmi2Status, fmi2Boolean) {
        let mut b = 7;
        let status = unsafe { (self.fmu.boolean_status)(self.c, fmi2Terminated, &mut b) };
        (status, b)
    }
    pub fn cancel_step(&self) -> fmi2Status {
        unsafe { (self.fmu.cancel_step)(self.c) }
    }
    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { (self.fmu.get_state)(self.c, &mut s) }, fmi2OK);
        s
    }
    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        unsafe { (self.fmu.set_state)(self.c, s) }
    }
    pub fn free_state(&self, mut s: fmi2FMUstate) {
        assert_eq!(unsafe { (self.fmu.free_state)(self.c, &mut s) }, fmi2OK);
        assert!(s.is_null());
    }
    /// fmi2FreeFMUstate as it is, for tests of what it refuses.
    pub unsafe fn raw_free_state(&self, s: &mut fmi2FMUstate) -> fmi2Status {
        (self.fmu.free_state)(self.c, s)
    }
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut size = 0usize;
        assert_eq!(
            unsafe { (self.fmu.state_size)(self.c, s, &mut size) },
            fmi2OK
        );
        let mut bytes = vec![0u8; size];
        assert_eq!(
            unsafe { (self.fmu.serialize)(self.c, s, bytes.as_mut_ptr() as *mut fmi2Byte, size) },
            fmi2OK
        );
        bytes
    }
    fn me(&self) -> &ModelExchange {
        self.fmu
            .me
            .as_ref()
            .expect("the FMU exports the Model Exchange functions")
    }
    pub fn enter_event_mode(&self) -> fmi2Status {
        unsafe { (self.me().enter_event_mode)(self.c) }
    }
    pub fn new_discrete_states(&self) -> (fmi2Status, fmi2EventInfo) {
        let mut info = fmi2EventInfo {
            newDiscreteStatesNeeded: 7,
            terminateSimulation: 7,
            nominalsOfContinuousStatesChanged: 7,
            valuesOfContinuousStatesChanged: 7,
            nextEventTimeDefined: 7,
            nextEventTime: f64::NAN,
        };
        let status = unsafe { (self.me().new_discrete_states)(self.c, &mut info) };
        (status, info)
    }
    pub fn enter_continuous_time_mode(&self) -> fmi2Status {
        unsafe { (self.me().enter_continuous_time_mode)(self.c) }
    }
    /// (status, enterEventMode, terminateSimulation)
    pub fn completed_integrator_step(&self) -> (fmi2Status, fmi2Boolean, fmi2Boolean) {
        let (mut event, mut end) = (7, 7);
        let status =
            unsafe { (self.me().completed_integrator_step)(self.c, 1, &mut event, &mut end) };
        (status, event, end)
    }
    pub fn set_time(&mut self, time: f64) -> fmi2Status {
        self.time = time;
        unsafe { (self.me().set_time)(self.c, time) }
    }
    pub fn set_continuous_states(&self, x: &[f64]) -> fmi2Status {
        unsafe { (self.me().set_continuous_states)(self.c, x.as_ptr(), x.len()) }
    }
    fn get_vector(&self, get: GetStates, n: usize) -> (fmi2Status, Vec<f64>) {
        let mut v = vec![f64::NAN; n];
        let status = unsafe { get(self.c, v.as_mut_ptr(), n) };
        (status, v)
    }
    /// fmi2GetDirectionalDerivative: the derivatives of `unknowns` along `seed` on `knowns`.
    pub fn directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> (fmi2Status, Vec<f64>) {
        let mut out = vec![f64::NAN; unknowns.len()];
        let status = unsafe {
            (self.fmu.directional_derivative)(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                out.as_mut_ptr(),
            )
        };
        (status, out)
    }
    pub fn continuous_states(&self, n: usize) -> (fmi2Status, Vec<f64>) {
        self.get_vector(self.me().get_continuous_states, n)
    }
    pub fn derivatives(&self, n: usize) -> (fmi2Status, Vec<f64>) {
        self.get_vector(self.me().get_derivatives, n)
    }
    pub fn nominals(&self, n: usize) -> (fmi2Status, Vec<f64>) {
        self.get_vector(self.me().get_nominals, n)
    }
    pub fn event_indicators(&self, n: usize) -> (fmi2Status, Vec<f64>) {
        self.get_vector(self.me().get_event_indicators, n)
    }
    /// Leaves initialization mode and the first event mode as an ME importer does: the
    /// event iteration (none needed), then Continuous-Time Mode.
    pub fn start_continuous_time(&self) {
        let (status, info) = self.new_discrete_states();
        assert_eq!(status, fmi2OK, "{}", self.last_message());
        assert_eq!(info.newDiscreteStatesNeeded, fmi2False);
        assert_eq!(info.terminateSimulation, fmi2False);
        assert_eq!(info.nextEventTimeDefined, fmi2False);
        assert_eq!(self.enter_continuous_time_mode(), fmi2OK);
    }

    pub fn deserialize(&self, bytes: &[u8]) -> Result<fmi2FMUstate, fmi2Status> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        match unsafe {
            (self.fmu.deserialize)(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut s,
            )
        } {
            status if status == fmi2OK => Ok(s),
            status => Err(status),
        }
    }
}

/// An importer's integrator for Model Exchange: one classical RK4 step of `h` from `t` of the
/// instance's continuous states (`n` of them), in Continuous-Time Mode, the inputs as they
/// are set; the states and time set to the step's end and the step completed.
pub fn me_rk4_step(instance: &mut Instance, n: usize, t: f64, h: f64) {
    let f = |instance: &mut Instance, t: f64, x: &[f64]| {
        assert_eq!(instance.set_time(t), fmi2OK);
        assert_eq!(
            instance.set_continuous_states(x),
            fmi2OK,
            "{}",
            instance.last_message()
        );
        let (status, dx) = instance.derivatives(n);
        assert_eq!(status, fmi2OK, "{}", instance.last_message());
        dx
    };
    let (status, x) = instance.continuous_states(n);
    assert_eq!(status, fmi2OK);
    let along =
        |k: &[f64], s: f64| -> Vec<f64> { x.iter().zip(k).map(|(x, k)| x + s * k).collect() };
    let k1 = f(instance, t, &x);
    let k2 = f(instance, t + 0.5 * h, &along(&k1, 0.5 * h));
    let k3 = f(instance, t + 0.5 * h, &along(&k2, 0.5 * h));
    let k4 = f(instance, t + h, &along(&k3, h));
    let end: Vec<f64> = (0..n)
        .map(|i| x[i] + h / 6.0 * (k1[i] + 2.0 * (k2[i] + k3[i]) + k4[i]))
        .collect();
    assert_eq!(instance.set_time(t + h), fmi2OK);
    assert_eq!(instance.set_continuous_states(&end), fmi2OK);
    let (status, event, end_simulation) = instance.completed_integrator_step();
    assert_eq!(
        (status, event, end_simulation),
        (fmi2OK, fmi2False, fmi2False)
    );
}

impl Fmu {
    /// The names of the continuous states, in the state vector's order (the `derivative`
    /// attributes of the description).
    /// ModelStructure's `<Outputs>` and `<Derivatives>`: each unknown's value reference and
    /// the value references it declares it depends on (`None`: no attribute, on everything).
    pub fn declared_dependencies(&self) -> Vec<(u32, Option<Vec<u32>>)> {
        let xml = std::fs::read_to_string(self.dir.join("modelDescription.xml")).unwrap();
        let structure =
            &xml[xml.find("<ModelStructure>").unwrap()..xml.find("<InitialUnknowns>").unwrap()];
        structure
            .split("<Unknown")
            .skip(1)
            .map(|e| {
                let vr = attribute(e, "index").unwrap().parse::<u32>().unwrap() - 1;
                let on = attribute(e, "dependencies").map(|d| {
                    d.split_whitespace()
                        .map(|i| i.parse::<u32>().unwrap() - 1)
                        .collect()
                });
                (vr, on)
            })
            .collect()
    }

    pub fn state_names(&self) -> Vec<String> {
        let xml = std::fs::read_to_string(self.dir.join("modelDescription.xml")).unwrap();
        let variables: Vec<&str> = xml.split("<ScalarVariable").skip(1).collect();
        variables
            .iter()
            .filter_map(|e| attribute(e, "derivative"))
            .map(|i| {
                let state = variables[i.parse::<usize>().unwrap() - 1];
                attribute(state, "name").unwrap().to_string()
            })
            .collect()
    }
}

/// The exact Jacobian of a Model Exchange instance at its current point, column by column from
/// fmi2GetDirectionalDerivative (the unknowns: every `der(x)`, then `outputs`; the knowns: every
/// continuous state, then `inputs`), against fourth-order central differences through
/// fmi2SetContinuousStates, fmi2SetReal, fmi2GetDerivatives and fmi2GetReal, each known
/// stepped by `step(j)`. The largest relative difference (an entry far below its row's scale
/// held to 1e-3 of the row's largest) and where it is; the instance is left where it was.
pub fn directional_derivatives_against_differences(
    instance: &Instance,
    fmu: &Fmu,
    inputs: &[&str],
    outputs: &[&str],
    step: impl Fn(usize) -> f64,
) -> (f64, String) {
    let states = fmu.state_names();
    let n = states.len();
    let knowns: Vec<u32> = (states.iter().map(|s| fmu.vr(s)))
        .chain(inputs.iter().map(|i| fmu.vr(i)))
        .collect();
    let unknowns: Vec<u32> = (states.iter().map(|s| fmu.vr(&format!("der({s})"))))
        .chain(outputs.iter().map(|o| fmu.vr(o)))
        .collect();
    let names: Vec<String> = (states.iter().map(|s| format!("der({s})")))
        .chain(outputs.iter().map(|o| o.to_string()))
        .collect();
    let (status, x0) = instance.continuous_states(n);
    assert_eq!(status, fmi2OK, "{}", instance.last_message());
    let u0: Vec<f64> = inputs.iter().map(|i| instance.get(i)).collect();
    let output_vrs = &unknowns[n..];
    let evaluate = |j: usize, dz: f64| -> Vec<f64> {
        let (mut x, mut u) = (x0.clone(), u0.clone());
        if j < n {
            x[j] += dz;
        } else {
            u[j - n] += dz;
        }
        assert_eq!(instance.set_continuous_states(&x), fmi2OK);
        for (i, v) in inputs.iter().zip(&u) {
            assert_eq!(instance.set_real(i, *v), fmi2OK);
        }
        let (status, mut f) = instance.derivatives(n);
        assert_eq!(status, fmi2OK, "{}", instance.last_message());
        f.extend(instance.get_many(output_vrs));
        f
    };
    let mut exact = vec![vec![0.0; knowns.len()]; unknowns.len()];
    let mut differences = exact.clone();
    for (j, &known) in knowns.iter().enumerate() {
        evaluate(j, 0.0);
        let (status, column) = instance.directional_derivative(&unknowns, &[known], &[1.0]);
        assert_eq!(status, fmi2OK, "{}", instance.last_message());
        let h = step(j);
        let (a2, a1, b1, b2) = (
            evaluate(j, 2.0 * h),
            evaluate(j, h),
            evaluate(j, -h),
            evaluate(j, -2.0 * h),
        );
        for i in 0..unknowns.len() {
            exact[i][j] = column[i];
            differences[i][j] = (8.0 * (a1[i] - b1[i]) - (a2[i] - b2[i])) / (12.0 * h);
        }
    }
    evaluate(0, 0.0);
    let mut worst = (0.0, String::new());
    for (i, (e, d)) in exact.iter().zip(&differences).enumerate() {
        let floor = 1e-3 * e.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for j in 0..knowns.len() {
            let difference = (e[j] - d[j]).abs();
            let relative = if difference == 0.0 {
                0.0
            } else {
                difference / e[j].abs().max(floor)
            };
            if relative > worst.0 {
                let known = if j < n {
                    states[j].as_str()
                } else {
                    inputs[j - n]
                };
                worst = (relative, format!("d {} / d {known}", names[i]));
            }
        }
    }
    worst
}
