//! The bodies of the fuzz targets: `fuzz/fuzz_targets/*.rs` hand them libFuzzer's bytes, and
//! `tests/fuzz_corpus.rs` replays the checked-in corpus and every input that ever failed
//! through them on the stable toolchain.
//!
//! The FMUs are driven through the functions their exported `fmi2*` symbols call one to one
//! (`flightfmu::fmi::fmi2`, see `export_fmu!`), generic over the model: all eight models in one
//! binary without their symbols colliding, with the same C pointers and the same checks.
//!
//! What must never happen, and panics here (a crash for libFuzzer, a failure for the tests):
//! a panic inside an FMU (the layer would answer fmi2Fatal), a status that is not an
//! fmi2Status, fmi2Error or fmi2Warning without a message through the logger, a message that
//! is empty or not passed as data, a leak, a hang (libFuzzer's `-timeout`), an invalid memory
//! access (AddressSanitizer, in `cargo xtask fuzz`).
//!
//! Inputs are decoded by [`Bytes`]: past the end every read is zero, so every input is valid.
#![allow(clippy::missing_safety_doc)]

use std::cell::RefCell;
use std::ffi::{c_char, CStr, CString};

use flightfmu::fmi::fmi2::{self, ffi::*};
use flightfmu::fmi::log::CATEGORIES;
use flightfmu::fmi::{serialized, Causality, Model, Start, Variable};
use flightfmu::models::ductedfan::DuctedFan;
use flightfmu::models::f16::F16;
use flightfmu::models::fixedwing::path::Path;
use flightfmu::models::fixedwing::{FixedWingAutopilot, FixedWingGuidance};
use flightfmu::models::sensors::Sensors;
use flightfmu::models::vtol::mission::Mission;
use flightfmu::models::vtol::{VtolAttitude, VtolGuidance};
use flightfmu::models::wind::Wind;
use nalgebra::Vector3;

/// Runs `$body::<M>($args)` for the model chosen by `$index`.
macro_rules! on_model {
    ($index:expr, $body:ident ( $($arg:expr),* )) => {
        match $index % 8 {
            0 => $body::<F16>($($arg),*),
            1 => $body::<DuctedFan>($($arg),*),
            2 => $body::<FixedWingGuidance>($($arg),*),
            3 => $body::<FixedWingAutopilot>($($arg),*),
            4 => $body::<Sensors>($($arg),*),
            5 => $body::<Wind>($($arg),*),
            6 => $body::<VtolGuidance>($($arg),*),
            _ => $body::<VtolAttitude>($($arg),*),
        }
    };
}

// ---------------------------------------------------------------------------------------------
// Decoding the fuzzer's bytes

/// The fuzzer's bytes, read front to back; zeros once they run out.
pub struct Bytes<'a> {
    data: &'a [u8],
}

impl<'a> Bytes<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Bytes { data }
    }
    pub fn is_empty(&self) -> bool {
        self.data.is_empty()
    }
    pub fn take(&mut self, n: usize) -> &'a [u8] {
        let n = n.min(self.data.len());
        let (head, tail) = self.data.split_at(n);
        self.data = tail;
        head
    }
    pub fn rest(&mut self) -> &'a [u8] {
        self.take(self.data.len())
    }
    fn le<const N: usize>(&mut self) -> [u8; N] {
        let mut out = [0; N];
        let head = self.take(N);
        out[..head.len()].copy_from_slice(head);
        out
    }
    pub fn u8(&mut self) -> u8 {
        self.le::<1>()[0]
    }
    pub fn u16(&mut self) -> u16 {
        u16::from_le_bytes(self.le())
    }
    pub fn u32(&mut self) -> u32 {
        u32::from_le_bytes(self.le())
    }
    /// True one time in `n`.
    pub fn one_in(&mut self, n: u8) -> bool {
        self.u8().is_multiple_of(n)
    }
    pub fn bool(&mut self) -> bool {
        self.u8() & 1 == 1
    }
    /// An index below `n` (> 0).
    pub fn below(&mut self, n: usize) -> usize {
        self.u8() as usize % n
    }
    /// A number: mostly the awkward ones (NaN, infinities, signed zero, extremes), or any bits.
    pub fn f64(&mut self) -> f64 {
        const AWKWARD: [f64; 16] = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
            -0.0,
            f64::MAX,
            f64::MIN,
            f64::MIN_POSITIVE,
            f64::EPSILON,
            1e-300,
            -1e-300,
            1.0,
            -1.0,
            1e9,
            -1e9,
            0.5,
        ];
        let choice = self.u8();
        match choice {
            0..=15 => AWKWARD[choice as usize],
            16..=127 => f64::from_bits(u64::from_le_bytes(self.le())),
            // Plain numbers of every size, so that values pass the checks and reach the models.
            _ => (self.u16() as i16 as f64) * 10f64.powi(self.below(13) as i32 - 6),
        }
    }
    /// A value for `v`: inside its range most of the time, anything otherwise.
    pub fn real_for(&mut self, v: &Variable) -> f64 {
        let start = match v.start {
            Start::Real(r) => r,
            _ => 0.0,
        };
        let (lo, hi) = (v.min.max(-1e6), v.max.min(1e6));
        match self.u8() % 8 {
            0 => start,
            1 => lo,
            2 => hi,
            3..=5 => lo + (hi - lo) * (self.u16() as f64 / u16::MAX as f64),
            _ => self.f64(),
        }
    }
    pub fn integer_for(&mut self, v: &Variable) -> i32 {
        match self.u8() % 4 {
            0 => self.u32() as i32,
            _ => {
                let (lo, hi) = (v.min.max(-1000.0) as i64, v.max.min(1000.0) as i64);
                (lo + (self.u16() as i64 % (hi - lo + 1).max(1))) as i32
            }
        }
    }
    /// Bytes for a C string (no NUL inside), possibly not UTF-8.
    pub fn c_string(&mut self) -> CString {
        let n = self.u8() as usize;
        let bytes: Vec<u8> = self.take(n).iter().map(|&b| b.max(1)).collect();
        CString::new(bytes).expect("no NUL byte")
    }
}

// ---------------------------------------------------------------------------------------------
// The logger, and the checks of every answer

/// One message the FMU gave the logger.
#[derive(Clone, Debug)]
pub struct Message {
    pub status: fmi2Status,
    pub category: String,
    pub text: String,
}

thread_local! {
    static MESSAGES: RefCell<Vec<Message>> = const { RefCell::new(Vec::new()) };
}

type Logger6 = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    *const c_char,
);
type VariadicLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);

/// The FMUs call the logger with the format "%s" and one string; reading exactly that one
/// argument is what a C logger's vsnprintf would do.
unsafe extern "C" fn logger(
    _environment: fmi2ComponentEnvironment,
    instance_name: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    text: *const c_char,
) {
    assert!(
        !instance_name.is_null() && !category.is_null() && !format.is_null() && !text.is_null()
    );
    assert_eq!(
        CStr::from_ptr(format).to_bytes(),
        b"%s",
        "a message must be data, never the format"
    );
    let category = CStr::from_ptr(category).to_string_lossy().into_owned();
    assert!(
        CATEGORIES.iter().any(|c| *c == category),
        "unknown log category {category}"
    );
    let text = CStr::from_ptr(text).to_string_lossy().into_owned();
    assert!(!text.trim().is_empty(), "an empty message ({category})");
    assert!(status <= fmi2Fatal, "logged with status {status}");
    MESSAGES.with(|m| {
        m.borrow_mut().push(Message {
            status,
            category,
            text,
        })
    });
}

fn callbacks() -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        // SAFETY: the FMUs pass exactly one variadic argument, a C string (see `logger`).
        logger: Some(unsafe { std::mem::transmute::<Logger6, VariadicLogger>(logger) }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    }
}

fn take_messages() -> Vec<Message> {
    MESSAGES.with(|m| std::mem::take(&mut *m.borrow_mut()))
}

/// The checks of one answer of `function`. `logged`: whether the instance has a logger, so
/// that an error must come with its message.
fn check(function: &str, status: fmi2Status, logged: bool) -> fmi2Status {
    let messages = take_messages();
    assert!(
        status <= fmi2Fatal,
        "{function} returned {status}, not an fmi2Status"
    );
    assert_ne!(
        status, fmi2Fatal,
        "{function} returned fmi2Fatal (a panic in the FMU): {messages:?}"
    );
    if logged && (status == fmi2Error || status == fmi2Warning) {
        assert!(
            messages.iter().any(|m| m.status == status),
            "{function} returned {status} without a message: {messages:?}"
        );
    }
    status
}

/// Variables of `M` by type, for choosing value references that reach the models.
struct Variables {
    all: &'static [Variable],
    reals: Vec<u32>,
    integers: Vec<u32>,
    booleans: Vec<u32>,
    strings: Vec<u32>,
}

impl Variables {
    fn of<M: Model>() -> Self {
        let all = M::info().variables;
        let of_type = |t: &str| {
            (0..all.len() as u32)
                .filter(|&vr| all[vr as usize].start.type_name() == t)
                .collect::<Vec<u32>>()
        };
        Variables {
            all,
            reals: of_type("Real"),
            integers: of_type("Integer"),
            booleans: of_type("Boolean"),
            strings: of_type("String"),
        }
    }

    /// A value reference: of the wanted type mostly, any variable's, or any number.
    fn vr(&self, b: &mut Bytes, of_type: &[u32]) -> u32 {
        match b.u8() % 8 {
            0 => b.u32(),
            1 => b.below(self.all.len().max(1)) as u32,
            _ if of_type.is_empty() => b.u8() as u32,
            _ => of_type[b.below(of_type.len())],
        }
    }

    fn vrs(&self, b: &mut Bytes, of_type: &[u32]) -> Vec<u32> {
        let n = match b.u8() % 4 {
            0 => of_type.len(),
            _ => b.below(6),
        };
        (0..n)
            .map(|i| {
                if b.bool() {
                    of_type.get(i).copied().unwrap_or(0)
                } else {
                    self.vr(b, of_type)
                }
            })
            .collect()
    }

    fn variable(&self, vr: u32) -> Option<&'static Variable> {
        self.all.get(vr as usize)
    }
}

/// A pointer to `v`'s elements, or NULL when `null` (the FMU must refuse it for n > 0).
fn pointer<T>(v: &[T], null: bool) -> *const T {
    if null {
        std::ptr::null()
    } else {
        v.as_ptr()
    }
}

fn pointer_mut<T>(v: &mut [T], null: bool) -> *mut T {
    if null {
        std::ptr::null_mut()
    } else {
        v.as_mut_ptr()
    }
}

/// A string variable's value for the fuzzer: the file parameters get only "" or a path that
/// does not exist, so that no input makes the FMU read the machine's files (/dev/zero).
/// A typed fmi2Get* call `get`: the references `vrs` (their pointer NULL when the next byte
/// is 0) into `out` (NULL when `null`).
unsafe fn get<T>(
    get: GetFunction<T>,
    c: fmi2Component,
    b: &mut Bytes,
    vrs: &[u32],
    out: &mut [T],
    null: bool,
) -> fmi2Status {
    get(
        c,
        pointer(vrs, b.u8() == 0),
        vrs.len(),
        pointer_mut(out, null),
    )
}

/// A typed fmi2Set* call `set`: `values` (NULL when `null`) to the references `vrs` (their
/// pointer NULL when the next byte is 0).
unsafe fn set<T>(
    set: SetFunction<T>,
    c: fmi2Component,
    b: &mut Bytes,
    vrs: &[u32],
    values: &[T],
    null: bool,
) -> fmi2Status {
    set(
        c,
        pointer(vrs, b.u8() == 0),
        vrs.len(),
        pointer(values, null),
    )
}

type GetFunction<T> =
    unsafe fn(fmi2Component, *const fmi2ValueReference, usize, *mut T) -> fmi2Status;
type SetFunction<T> =
    unsafe fn(fmi2Component, *const fmi2ValueReference, usize, *const T) -> fmi2Status;

fn string_value(v: Option<&Variable>, b: &mut Bytes) -> CString {
    match v {
        Some(v) if v.name.ends_with("_file") => {
            if b.bool() {
                CString::default()
            } else {
                c"/nonexistent/flightfmu-fuzz".into()
            }
        }
        _ => b.c_string(),
    }
}

// ---------------------------------------------------------------------------------------------
// An instance, made the way an importer makes one

unsafe fn instantiate<M: Model>(name: &str, logging_on: bool) -> fmi2Component {
    let functions = callbacks();
    let name = CString::new(name).unwrap();
    let guid = CString::new(M::info().guid()).unwrap();
    let c = fmi2::instantiate::<M>(
        name.as_ptr(),
        fmi2CoSimulation,
        guid.as_ptr(),
        c"file:///nonexistent".as_ptr(),
        &functions,
        fmi2False,
        logging_on as fmi2Boolean,
    );
    take_messages();
    assert!(
        !c.is_null(),
        "{} does not instantiate",
        M::info().identifier
    );
    c
}

/// Instantiated, initialized with the start values, stepping at t = 0.
unsafe fn initialized<M: Model>() -> fmi2Component {
    let c = instantiate::<M>("fuzz", false);
    assert_eq!(
        check(
            "fmi2SetupExperiment",
            fmi2::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0),
            true
        ),
        fmi2OK
    );
    assert_eq!(
        check(
            "fmi2EnterInitializationMode",
            fmi2::enter_initialization_mode::<M>(c),
            true
        ),
        fmi2OK
    );
    assert_eq!(
        check(
            "fmi2ExitInitializationMode",
            fmi2::exit_initialization_mode::<M>(c),
            true
        ),
        fmi2OK
    );
    c
}

/// The instance's time, if it is in a state where it can tell.
unsafe fn time_of<M: Model>(c: fmi2Component) -> Option<f64> {
    let mut t = f64::NAN;
    let status = fmi2::get_real_status::<M>(c, fmi2LastSuccessfulTime, &mut t);
    take_messages();
    (status == fmi2OK).then_some(t)
}

/// Reads every variable of every type; each read is answered by a status, strings are valid.
unsafe fn read_everything<M: Model>(c: fmi2Component) {
    let vars = Variables::of::<M>();
    let mut reals = vec![0.0; vars.reals.len()];
    check(
        "fmi2GetReal",
        fmi2::get_real::<M>(c, vars.reals.as_ptr(), reals.len(), reals.as_mut_ptr()),
        true,
    );
    let mut integers = vec![0; vars.integers.len()];
    check(
        "fmi2GetInteger",
        fmi2::get_integer::<M>(
            c,
            vars.integers.as_ptr(),
            integers.len(),
            integers.as_mut_ptr(),
        ),
        true,
    );
    let mut booleans = vec![0; vars.booleans.len()];
    check(
        "fmi2GetBoolean",
        fmi2::get_boolean::<M>(
            c,
            vars.booleans.as_ptr(),
            booleans.len(),
            booleans.as_mut_ptr(),
        ),
        true,
    );
    let mut strings = vec![std::ptr::null(); vars.strings.len()];
    if check(
        "fmi2GetString",
        fmi2::get_string::<M>(
            c,
            vars.strings.as_ptr(),
            strings.len(),
            strings.as_mut_ptr(),
        ),
        true,
    ) == fmi2OK
    {
        for s in strings {
            assert!(!s.is_null());
            let _ = CStr::from_ptr(s).to_bytes().len();
        }
    }
}

// ---------------------------------------------------------------------------------------------
// Target: fmi2DeSerializeFMUstate with arbitrary bytes

/// `fmi2DeSerializeFMUstate` on arbitrary bytes, for every model. The first byte picks the
/// model, the second what the rest is:
/// - 0: the whole serialized state, as an importer would pass it (tests the envelope);
/// - 1: the payload, sealed in a correct envelope here (tests what the models read);
/// - 2: edits (position, XOR byte) to a real state of the model after a few steps, resealed
///   or not.
///
/// What deserializes must serialize back to the same bytes, be settable and flown on.
pub fn deserialize_state(data: &[u8]) {
    let mut b = Bytes::new(data);
    let model = b.u8();
    on_model!(model, deserialize_one(&mut b))
}

fn deserialize_one<M: Model>(b: &mut Bytes) {
    let info = M::info();
    let logging_on = b.bool();
    unsafe {
        let blob = match b.u8() % 3 {
            0 => b.rest().to_vec(),
            1 => serialized::seal(info.identifier, info.guid(), b.rest()),
            _ => edited_real_state::<M>(b),
        };
        let c = instantiate::<M>("fuzz", logging_on);
        let mut state: fmi2FMUstate = std::ptr::null_mut();
        let status = fmi2::deserialize_fmu_state::<M>(
            c,
            blob.as_ptr() as *const fmi2Byte,
            blob.len(),
            &mut state,
        );
        if check("fmi2DeSerializeFMUstate", status, true) == fmi2OK {
            assert!(!state.is_null());
            assert_eq!(
                serialize_state::<M>(c, state),
                blob,
                "a deserialized state serializes back unchanged"
            );
            assert_eq!(
                check("fmi2SetFMUstate", fmi2::set_fmu_state::<M>(c, state), true),
                fmi2OK
            );
            fly_a_little::<M>(c, 5);
            assert_eq!(
                check(
                    "fmi2FreeFMUstate",
                    fmi2::free_fmu_state::<M>(c, &mut state),
                    true
                ),
                fmi2OK
            );
        }
        fmi2::free_instance::<M>(c);
    }
}

/// A real state of `M` after a few steps, with the edits of `b` applied.
unsafe fn edited_real_state<M: Model>(b: &mut Bytes) -> Vec<u8> {
    let info = M::info();
    let c = initialized::<M>();
    fly_a_little::<M>(c, b.below(4));
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    assert_eq!(
        check(
            "fmi2GetFMUstate",
            fmi2::get_fmu_state::<M>(c, &mut state),
            true
        ),
        fmi2OK
    );
    let mut bytes = serialize_state::<M>(c, state);
    fmi2::free_instance::<M>(c); // frees the state too
    let reseal = b.bool();
    let mut payload = serialized::open(info.identifier, info.guid(), &bytes)
        .expect("our own state opens")
        .to_vec();
    let target = if reseal { &mut payload } else { &mut bytes };
    while !b.is_empty() {
        let at = b.u16() as usize;
        let xor = b.u8();
        if !target.is_empty() {
            let n = target.len();
            target[at % n] ^= xor;
        }
    }
    if reseal {
        serialized::seal(info.identifier, info.guid(), &payload)
    } else {
        bytes
    }
}

unsafe fn serialize_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    assert_eq!(
        check(
            "fmi2SerializedFMUstateSize",
            fmi2::serialized_fmu_state_size::<M>(c, state, &mut size),
            true
        ),
        fmi2OK
    );
    let mut bytes = vec![0u8; size];
    let status =
        fmi2::serialize_fmu_state::<M>(c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size);
    assert_eq!(check("fmi2SerializeFMUstate", status, true), fmi2OK);
    bytes
}

/// Up to `steps` steps of 0.01 s from wherever the instance is, and everything read.
unsafe fn fly_a_little<M: Model>(c: fmi2Component, steps: usize) {
    for _ in 0..steps {
        let Some(t) = time_of::<M>(c) else { break };
        if check("fmi2DoStep", fmi2::do_step::<M>(c, t, 0.01, fmi2True), true) != fmi2OK {
            break;
        }
    }
    read_everything::<M>(c);
}

// ---------------------------------------------------------------------------------------------
// Target: random sequences of FMI calls

/// Random sequences of every FMI 2.0 function (Co-Simulation's, and Model Exchange's, which a
/// Co-Simulation-only model and a Co-Simulation instance must refuse) with random arguments,
/// on every model, its instances made for either interface: up to three instances at once (and NULL), FMU states shared between them,
/// arbitrary value references, values, NaNs, times and step sizes, NULL arrays. The first
/// byte picks the model; then each call is a byte (the function) and its arguments.
pub fn fmi_calls(data: &[u8]) {
    let mut b = Bytes::new(data);
    let model = b.u8();
    on_model!(model, calls(&mut b))
}

const INSTANCES: usize = 3;
const STATES: usize = 4;
const LONG_STEP: f64 = 10.0;
const MAX_LONG_STEPS: usize = 2;

/// What the harness knows of the instances and states it holds.
struct World {
    instances: [fmi2Component; INSTANCES],
    /// Whether each instance was given a logger (an error must then come with a message).
    logged: [bool; INSTANCES],
    /// The time each instance is at, as far as the harness knows.
    time: [f64; INSTANCES],
    states: [fmi2FMUstate; STATES],
    /// Which instance made each state (and frees it with itself).
    owner: [usize; STATES],
    last_serialized: Vec<u8>,
    /// Steps longer than [`LONG_STEP`] asked so far.
    long_steps: usize,
}

impl World {
    /// The instance `b` picks: one of the slots (maybe empty, NULL) or NULL outright.
    fn pick(&self, b: &mut Bytes) -> (usize, fmi2Component, bool) {
        let i = b.below(INSTANCES + 1);
        if i == INSTANCES {
            (i, std::ptr::null_mut(), false)
        } else {
            (
                i,
                self.instances[i],
                self.logged[i] && !self.instances[i].is_null(),
            )
        }
    }
}

fn calls<M: Model>(b: &mut Bytes) {
    let vars = Variables::of::<M>();
    let mut w = World {
        instances: [std::ptr::null_mut(); INSTANCES],
        logged: [false; INSTANCES],
        time: [0.0; INSTANCES],
        states: [std::ptr::null_mut(); STATES],
        owner: [0; STATES],
        last_serialized: Vec::new(),
        long_steps: 0,
    };
    unsafe {
        // Start with one instance, as importers do; the input can make more or free it.
        w.instances[0] = instantiate::<M>("fuzz", false);
        w.logged[0] = true;
        for _ in 0..256 {
            if b.is_empty() {
                break;
            }
            call::<M>(b, &vars, &mut w);
        }
        for c in w.instances {
            fmi2::free_instance::<M>(c); // frees their states too; NULL is ignored
        }
    }
    take_messages();
}

unsafe fn call<M: Model>(b: &mut Bytes, vars: &Variables, w: &mut World) {
    let function = b.u8() % 44;
    let (i, c, logged) = w.pick(b);
    let check = |f: &str, status: fmi2Status| check(f, status, logged);
    let null = b.one_in(16); // an array argument NULL
    match function {
        0 => {
            assert!(!CStr::from_ptr(fmi2::get_types_platform())
                .to_bytes()
                .is_empty());
            assert_eq!(CStr::from_ptr(fmi2::get_version()).to_bytes(), b"2.0");
        }
        1 => instantiate_call::<M>(b, w, i),
        2 => {
            if i < INSTANCES {
                fmi2::free_instance::<M>(c);
                take_messages();
                w.instances[i] = std::ptr::null_mut();
                for s in 0..STATES {
                    if w.owner[s] == i {
                        w.states[s] = std::ptr::null_mut(); // freed with its instance
                    }
                }
            }
        }
        3 => {
            let names: Vec<CString> = (0..b.below(4))
                .map(|_| match b.u8() % 4 {
                    0 => b.c_string(),
                    _ => CString::new(CATEGORIES[b.below(CATEGORIES.len())]).unwrap(),
                })
                .collect();
            let pointers: Vec<fmi2String> = names.iter().map(|s| s.as_ptr()).collect();
            let on = b.bool() as fmi2Boolean;
            check(
                "fmi2SetDebugLogging",
                fmi2::set_debug_logging::<M>(c, on, pointers.len(), pointer(&pointers, null)),
            );
        }
        4 => {
            let (tolerance, start, stop_defined, stop) =
                (b.f64(), b.f64(), b.u8() as fmi2Boolean, b.f64());
            if check(
                "fmi2SetupExperiment",
                fmi2::setup_experiment::<M>(
                    c,
                    b.u8() as fmi2Boolean,
                    tolerance,
                    start,
                    stop_defined,
                    stop,
                ),
            ) == fmi2OK
            {
                w.time[i] = start;
            }
        }
        5 => {
            check(
                "fmi2EnterInitializationMode",
                fmi2::enter_initialization_mode::<M>(c),
            );
        }
        6 => {
            check(
                "fmi2ExitInitializationMode",
                fmi2::exit_initialization_mode::<M>(c),
            );
        }
        7 => {
            check("fmi2Terminate", fmi2::terminate::<M>(c));
        }
        8 => {
            if check("fmi2Reset", fmi2::reset::<M>(c)) == fmi2OK {
                w.time[i] = 0.0;
            }
        }
        9 => {
            let vrs = vars.vrs(b, &vars.reals);
            let mut out = vec![0.0; vrs.len()];
            check(
                "fmi2GetReal",
                get(fmi2::get_real::<M>, c, b, &vrs, &mut out, null),
            );
        }
        10 => {
            let vrs = vars.vrs(b, &vars.integers);
            let mut out = vec![0; vrs.len()];
            check(
                "fmi2GetInteger",
                get(fmi2::get_integer::<M>, c, b, &vrs, &mut out, null),
            );
        }
        11 => {
            let vrs = vars.vrs(b, &vars.booleans);
            let mut out = vec![0; vrs.len()];
            check(
                "fmi2GetBoolean",
                get(fmi2::get_boolean::<M>, c, b, &vrs, &mut out, null),
            );
        }
        12 => {
            let vrs = vars.vrs(b, &vars.strings);
            let mut out = vec![std::ptr::null(); vrs.len()];
            if check(
                "fmi2GetString",
                get(fmi2::get_string::<M>, c, b, &vrs, &mut out, null),
            ) == fmi2OK
            {
                for s in out {
                    let _ = CStr::from_ptr(s).to_bytes().len();
                }
            }
        }
        13 => {
            let vrs = vars.vrs(b, &vars.reals);
            let values: Vec<f64> = vrs
                .iter()
                .map(|&vr| match vars.variable(vr) {
                    Some(v) => b.real_for(v),
                    None => b.f64(),
                })
                .collect();
            check(
                "fmi2SetReal",
                set(fmi2::set_real::<M>, c, b, &vrs, &values, null),
            );
        }
        14 => {
            let vrs = vars.vrs(b, &vars.integers);
            let values: Vec<i32> = vrs
                .iter()
                .map(|&vr| match vars.variable(vr) {
                    Some(v) => b.integer_for(v),
                    None => b.u32() as i32,
                })
                .collect();
            check(
                "fmi2SetInteger",
                set(fmi2::set_integer::<M>, c, b, &vrs, &values, null),
            );
        }
        15 => {
            let vrs = vars.vrs(b, &vars.booleans);
            let values: Vec<i32> = vrs
                .iter()
                .map(|_| {
                    if b.bool() {
                        b.u32() as i32
                    } else {
                        b.below(2) as i32
                    }
                })
                .collect();
            check(
                "fmi2SetBoolean",
                set(fmi2::set_boolean::<M>, c, b, &vrs, &values, null),
            );
        }
        16 => {
            let vrs = vars.vrs(b, &vars.strings);
            let strings: Vec<CString> = vrs
                .iter()
                .map(|&vr| string_value(vars.variable(vr), b))
                .collect();
            let pointers: Vec<fmi2String> = strings
                .iter()
                .map(|s| {
                    if b.u8() == 0 {
                        std::ptr::null()
                    } else {
                        s.as_ptr()
                    }
                })
                .collect();
            check(
                "fmi2SetString",
                set(fmi2::set_string::<M>, c, b, &vrs, &pointers, null),
            );
        }
        17 => {
            let s = b.below(STATES);
            let slot: *mut fmi2FMUstate = if null {
                std::ptr::null_mut()
            } else {
                &mut w.states[s]
            };
            let was_empty = w.states[s].is_null();
            if check("fmi2GetFMUstate", fmi2::get_fmu_state::<M>(c, slot)) == fmi2OK && was_empty {
                w.owner[s] = i;
            }
        }
        18 => {
            let s = b.below(STATES + 1);
            let state = w.states.get(s).copied().unwrap_or(std::ptr::null_mut());
            if check("fmi2SetFMUstate", fmi2::set_fmu_state::<M>(c, state)) == fmi2OK {
                if let Some(t) = time_of::<M>(c) {
                    w.time[i] = t;
                }
            }
        }
        19 => {
            let s = b.below(STATES);
            let slot: *mut fmi2FMUstate = if null {
                std::ptr::null_mut()
            } else {
                &mut w.states[s]
            };
            check("fmi2FreeFMUstate", fmi2::free_fmu_state::<M>(c, slot));
        }
        20 => {
            let state = w.states[b.below(STATES)];
            let mut size = 0usize;
            let out: *mut usize = if null {
                std::ptr::null_mut()
            } else {
                &mut size
            };
            check(
                "fmi2SerializedFMUstateSize",
                fmi2::serialized_fmu_state_size::<M>(c, state, out),
            );
        }
        21 => {
            let state = w.states[b.below(STATES)];
            let mut size = 0usize;
            fmi2::serialized_fmu_state_size::<M>(c, state, &mut size);
            take_messages();
            if b.one_in(4) {
                size = b.u16() as usize;
            }
            let mut bytes = vec![0u8; size];
            let status = fmi2::serialize_fmu_state::<M>(
                c,
                state,
                pointer_mut(&mut bytes, null) as *mut fmi2Byte,
                size,
            );
            if check("fmi2SerializeFMUstate", status) == fmi2OK {
                w.last_serialized = bytes;
            }
        }
        22 => {
            let mut bytes = match b.u8() % 4 {
                0 => {
                    let n = b.u8() as usize;
                    b.take(n).to_vec()
                }
                _ => w.last_serialized.clone(),
            };
            for _ in 0..b.below(3) {
                let (at, xor) = (b.u16() as usize, b.u8());
                if let Some(byte) = bytes.len().checked_sub(1).map(|n| at % (n + 1)) {
                    bytes[byte] ^= xor;
                }
            }
            let s = b.below(STATES);
            let slot: *mut fmi2FMUstate = if b.u8() == 0 {
                std::ptr::null_mut()
            } else {
                &mut w.states[s]
            };
            let was_empty = w.states[s].is_null();
            let status = fmi2::deserialize_fmu_state::<M>(
                c,
                pointer(&bytes, null) as *const fmi2Byte,
                bytes.len(),
                slot,
            );
            if check("fmi2DeSerializeFMUstate", status) == fmi2OK && was_empty {
                w.owner[s] = i;
            }
        }
        23 => {
            let (unknowns, knowns) = (vars.vrs(b, &vars.reals), vars.vrs(b, &vars.reals));
            let dv_known = vec![b.f64(); knowns.len()];
            let mut dv_unknown = vec![0.0; unknowns.len()];
            check(
                "fmi2GetDirectionalDerivative",
                fmi2::get_directional_derivative::<M>(
                    c,
                    (unknowns.as_ptr(), unknowns.len()),
                    (knowns.as_ptr(), knowns.len()),
                    dv_known.as_ptr(),
                    dv_unknown.as_mut_ptr(),
                ),
            );
        }
        24 => {
            let vrs = vars.vrs(b, &vars.reals);
            let order = vec![b.u32() as i32; vrs.len()];
            let values = vec![b.f64(); vrs.len()];
            check(
                "fmi2SetRealInputDerivatives",
                fmi2::set_real_input_derivatives::<M>(
                    c,
                    vrs.as_ptr(),
                    vrs.len(),
                    order.as_ptr(),
                    values.as_ptr(),
                ),
            );
        }
        25 => {
            let vrs = vars.vrs(b, &vars.reals);
            let order = vec![b.u32() as i32; vrs.len()];
            let mut values = vec![0.0; vrs.len()];
            check(
                "fmi2GetRealOutputDerivatives",
                fmi2::get_real_output_derivatives::<M>(
                    c,
                    vrs.as_ptr(),
                    vrs.len(),
                    order.as_ptr(),
                    values.as_mut_ptr(),
                ),
            );
        }
        26..=28 => {
            let t = w.time.get(i).copied().unwrap_or(0.0);
            let current = if b.one_in(8) { b.f64() } else { t };
            let mut step = match b.u8() % 8 {
                0 => b.f64(),
                1 => 1.0,
                2 => 0.1,
                3 => 0.001,
                _ => 0.01,
            };
            // A long step costs the plants up to a second of computing (ten under the
            // sanitizer); two per input keep every input within libFuzzer's timeout.
            if step.abs() > LONG_STEP {
                if w.long_steps >= MAX_LONG_STEPS {
                    step = 0.01;
                } else {
                    w.long_steps += 1;
                }
            }
            if check(
                "fmi2DoStep",
                fmi2::do_step::<M>(c, current, step, b.u8() as fmi2Boolean),
            ) == fmi2OK
            {
                w.time[i] = current + step;
            }
        }
        29 => {
            check("fmi2CancelStep", fmi2::cancel_step::<M>(c));
        }
        30 => {
            let mut v = 0;
            let out: *mut fmi2Status = if null { std::ptr::null_mut() } else { &mut v };
            check("fmi2GetStatus", fmi2::get_status::<M>(c, b.u32(), out));
        }
        31 => {
            let mut v = 0.0;
            let out: *mut f64 = if null { std::ptr::null_mut() } else { &mut v };
            check(
                "fmi2GetRealStatus",
                fmi2::get_real_status::<M>(c, b.u32() % 5, out),
            );
        }
        32 => {
            let (mut integer, mut boolean) = (0, 0);
            let kind = b.u32() % 5;
            check(
                "fmi2GetIntegerStatus",
                fmi2::get_integer_status::<M>(
                    c,
                    kind,
                    if null {
                        std::ptr::null_mut()
                    } else {
                        &mut integer
                    },
                ),
            );
            check(
                "fmi2GetBooleanStatus",
                fmi2::get_boolean_status::<M>(
                    c,
                    kind,
                    if null {
                        std::ptr::null_mut()
                    } else {
                        &mut boolean
                    },
                ),
            );
        }
        33 => {
            let mut v: fmi2String = std::ptr::null();
            let out: *mut fmi2String = if null { std::ptr::null_mut() } else { &mut v };
            check(
                "fmi2GetStringStatus",
                fmi2::get_string_status::<M>(c, b.u32(), out),
            );
        }
        _ => model_exchange_call::<M>(b, w, i, c, logged, null, function - 34),
    }
}

/// One of the 10 Model Exchange functions (`function` 0..=9), with random arguments: state
/// vectors of the right length or not, NaNs, huge numbers, NULL arrays.
unsafe fn model_exchange_call<M: Model>(
    b: &mut Bytes,
    w: &mut World,
    i: usize,
    c: fmi2Component,
    logged: bool,
    null: bool,
    function: u8,
) {
    let check = |f: &str, status: fmi2Status| check(f, status, logged);
    let states = M::info().continuous_states().len();
    // mostly the right length, sometimes any
    let n = if b.one_in(8) { b.below(40) } else { states };
    match function {
        0 => {
            check("fmi2EnterEventMode", fmi2::enter_event_mode::<M>(c));
        }
        1 => {
            let mut info = fmi2EventInfo::default();
            let out: *mut fmi2EventInfo = if null {
                std::ptr::null_mut()
            } else {
                &mut info
            };
            if check(
                "fmi2NewDiscreteStates",
                fmi2::new_discrete_states::<M>(c, out),
            ) == fmi2OK
            {
                assert_eq!(
                    info,
                    fmi2EventInfo::default(),
                    "no events, no discrete states"
                );
            }
        }
        2 => {
            check(
                "fmi2EnterContinuousTimeMode",
                fmi2::enter_continuous_time_mode::<M>(c),
            );
        }
        3 => {
            let (mut event, mut end) = (7, 7);
            let status = fmi2::completed_integrator_step::<M>(
                c,
                b.u8() as fmi2Boolean,
                if null {
                    std::ptr::null_mut()
                } else {
                    &mut event
                },
                &mut end,
            );
            if check("fmi2CompletedIntegratorStep", status) == fmi2OK {
                assert_eq!((event, end), (fmi2False, fmi2False));
            }
        }
        4 => {
            let t = w.time.get(i).copied().unwrap_or(0.0);
            let time = match b.u8() % 4 {
                0 => b.f64(),
                _ => t + 0.001 * b.below(20) as f64,
            };
            if check("fmi2SetTime", fmi2::set_time::<M>(c, time)) == fmi2OK && i < INSTANCES {
                w.time[i] = time;
            }
        }
        5 => {
            // the current states, some of them disturbed (or arbitrary numbers)
            let mut x = vec![0.0; states];
            fmi2::get_continuous_states::<M>(c, x.as_mut_ptr(), states);
            take_messages();
            x.resize(n, 0.0);
            for _ in 0..b.below(4) {
                let k = b.below(n.max(1));
                if let Some(v) = x.get_mut(k) {
                    *v = match b.u8() % 4 {
                        0 => b.f64(),
                        1 => *v * (1.0 + 0.01 * b.u8() as f64),
                        _ => *v + b.u8() as f64 - 128.0,
                    };
                }
            }
            check(
                "fmi2SetContinuousStates",
                fmi2::set_continuous_states::<M>(c, pointer(&x, null), n),
            );
        }
        6..=9 => {
            let mut out = vec![f64::NAN; n];
            let p = pointer_mut(&mut out, null);
            let (name, status) = match function {
                6 => ("fmi2GetDerivatives", fmi2::get_derivatives::<M>(c, p, n)),
                7 => (
                    "fmi2GetEventIndicators",
                    fmi2::get_event_indicators::<M>(c, p, n.min(b.below(2))),
                ),
                8 => (
                    "fmi2GetContinuousStates",
                    fmi2::get_continuous_states::<M>(c, p, n),
                ),
                _ => (
                    "fmi2GetNominalsOfContinuousStates",
                    fmi2::get_nominals_of_continuous_states::<M>(c, p, n),
                ),
            };
            if check(name, status) == fmi2OK && function != 7 {
                assert!(
                    out.iter().all(|v| v.is_finite()),
                    "{name} answered fmi2OK with {out:?}"
                );
            }
        }
        _ => unreachable!("10 Model Exchange functions"),
    }
}

/// fmi2Instantiate with arguments good and bad, into slot `i` (freeing what was there).
unsafe fn instantiate_call<M: Model>(b: &mut Bytes, w: &mut World, i: usize) {
    let i = i % INSTANCES;
    let name = match b.u8() % 4 {
        0 => b.c_string(),
        _ => c"fuzz".into(),
    };
    let guid = match b.u8() % 4 {
        0 => b.c_string(),
        _ => CString::new(M::info().guid()).unwrap(),
    };
    let fmu_type = match b.u8() % 8 {
        0 => b.u32(),
        1..=3 => fmi2ModelExchange,
        _ => fmi2CoSimulation,
    };
    let functions = callbacks();
    let with_functions = !b.one_in(8);
    let with_name = !b.one_in(16);
    let c = fmi2::instantiate::<M>(
        if with_name {
            name.as_ptr()
        } else {
            std::ptr::null()
        },
        fmu_type,
        if b.one_in(16) {
            std::ptr::null()
        } else {
            guid.as_ptr()
        },
        std::ptr::null(),
        if with_functions {
            &functions
        } else {
            std::ptr::null()
        },
        b.u8() as fmi2Boolean,
        b.u8() as fmi2Boolean,
    );
    let messages = take_messages();
    if c.is_null() {
        if with_functions {
            assert!(
                messages.iter().any(|m| m.status == fmi2Error),
                "fmi2Instantiate refused without a message"
            );
        }
        return;
    }
    fmi2::free_instance::<M>(w.instances[i]);
    for s in 0..STATES {
        if w.owner[s] == i && !w.instances[i].is_null() {
            w.states[s] = std::ptr::null_mut();
        }
    }
    w.instances[i] = c;
    w.logged[i] = with_functions;
    w.time[i] = 0.0;
}

// ---------------------------------------------------------------------------------------------
// Targets: the path and mission parsers

/// FixedWingGuidance's path parser on arbitrary text; a path that parses is then queried
/// everywhere and flown by the guidance FMU for a few steps.
pub fn path_text(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    match Path::parse(&text) {
        Err(message) => assert!(
            message.contains("path"),
            "the message does not say what is wrong: {message}"
        ),
        Ok(path) => {
            let length = path.length();
            assert!(length.is_finite() && length >= 0.0, "path length {length}");
            for s in [0.0, length / 3.0, length, 2.0 * length + 1.0, -1.0] {
                let _ = path.at(s);
            }
            let mut b = Bytes::new(data);
            let x = Vector3::new(b.f64(), b.f64(), b.f64());
            let _ = path.project(&x, b.f64().abs(), 500.0);
            fly_text::<FixedWingGuidance>("path", &text);
        }
    }
}

/// VtolGuidance's mission parser on arbitrary text; a mission that parses is flown by the
/// guidance FMU for a few steps.
pub fn mission_text(data: &[u8]) {
    let text = String::from_utf8_lossy(data);
    match Mission::parse(&text) {
        Err(message) => assert!(
            message.contains("line"),
            "the message names no line: {message}"
        ),
        Ok(_) => fly_text::<VtolGuidance>("mission", &text),
    }
}

/// Sets the string parameter `name` to `text`, initializes and steps: a status every time.
fn fly_text<M: Model>(name: &str, text: &str) {
    let (vr, _) = M::info()
        .variable(name)
        .expect("the model has the parameter");
    let vr = vr as u32;
    let Ok(text) = CString::new(text) else { return };
    unsafe {
        let c = instantiate::<M>("fuzz", false);
        let p = text.as_ptr();
        check("fmi2SetString", fmi2::set_string::<M>(c, &vr, 1, &p), true);
        check(
            "fmi2SetupExperiment",
            fmi2::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0),
            true,
        );
        check(
            "fmi2EnterInitializationMode",
            fmi2::enter_initialization_mode::<M>(c),
            true,
        );
        if check(
            "fmi2ExitInitializationMode",
            fmi2::exit_initialization_mode::<M>(c),
            true,
        ) == fmi2OK
        {
            for k in 0..20 {
                if check(
                    "fmi2DoStep",
                    fmi2::do_step::<M>(c, k as f64 * 0.5, 0.5, fmi2True),
                    true,
                ) != fmi2OK
                {
                    break;
                }
            }
        }
        read_everything::<M>(c);
        fmi2::free_instance::<M>(c);
    }
    take_messages();
}

// ---------------------------------------------------------------------------------------------
// Target: the trims

/// The trims at initialization (F16's steady flights, DuctedFan's hover) with arbitrary
/// parameters and inputs: initialization ends, with a trim or an error that says why; a
/// trimmed aircraft has finite outputs and flies on (or stops with a message).
pub fn trim(data: &[u8]) {
    let mut b = Bytes::new(data);
    if b.bool() {
        trim_one::<F16>(&mut b)
    } else {
        trim_one::<DuctedFan>(&mut b)
    }
}

fn trim_one<M: Model>(b: &mut Bytes) {
    let vars = Variables::of::<M>();
    unsafe {
        let c = instantiate::<M>("fuzz", false);
        check(
            "fmi2SetupExperiment",
            fmi2::setup_experiment::<M>(c, 0, 0.0, 0.0, 0, 0.0),
            true,
        );
        check(
            "fmi2EnterInitializationMode",
            fmi2::enter_initialization_mode::<M>(c),
            true,
        );
        for (vr, v) in vars.all.iter().enumerate() {
            if !matches!(v.causality, Causality::Parameter | Causality::Input) || b.one_in(2) {
                continue;
            }
            let vr = vr as u32;
            let status = match v.start {
                Start::Real(_) => {
                    let x = b.real_for(v);
                    fmi2::set_real::<M>(c, &vr, 1, &x)
                }
                Start::Integer(_) => {
                    let x = b.integer_for(v);
                    fmi2::set_integer::<M>(c, &vr, 1, &x)
                }
                Start::Boolean(_) => {
                    let x = b.u8() as i32;
                    fmi2::set_boolean::<M>(c, &vr, 1, &x)
                }
                Start::String(_) => continue,
            };
            check("fmi2Set*", status, true);
        }
        let status = fmi2::exit_initialization_mode::<M>(c);
        let messages = MESSAGES.with(|m| m.borrow().clone());
        if check("fmi2ExitInitializationMode", status, true) == fmi2OK {
            let mut reals = vec![0.0; vars.reals.len()];
            assert_eq!(
                check(
                    "fmi2GetReal",
                    fmi2::get_real::<M>(c, vars.reals.as_ptr(), reals.len(), reals.as_mut_ptr()),
                    true
                ),
                fmi2OK
            );
            for (vr, x) in vars.reals.iter().zip(&reals) {
                assert!(
                    x.is_finite(),
                    "{} = {x} after a trim",
                    vars.all[*vr as usize].name
                );
            }
            fly_a_little::<M>(c, 10);
        } else {
            assert!(
                messages
                    .iter()
                    .any(|m| m.text.contains("initialization failed")),
                "a trim that failed must say why: {messages:?}"
            );
        }
        fmi2::free_instance::<M>(c);
    }
}

/// A target's body: it panics on what must never happen.
pub type Target = fn(&[u8]);

/// Every target by name, for the corpus replay.
pub const TARGETS: &[(&str, Target)] = &[
    ("deserialize_state", deserialize_state),
    ("fmi_calls", fmi_calls),
    ("path_text", path_text),
    ("mission_text", mission_text),
    ("trim", trim),
];
