//! `export_fmu3!(Model)`: the 75 `fmi3*` functions that `fmi3Functions.h` declares, each a
//! one-line call into the generic functions of `common.rs`, `cosimulation.rs` and
//! `model_exchange.rs`. FMI 3.0 asks for all of them whatever the interfaces: those of what
//! the model lacks (Model Exchange of a Co-Simulation-only model, Scheduled Execution, clocks,
//! the types it has no variable of) return fmi3Error with the reason in the log
//! (`tests/binaries.rs` checks every library's exports).

#[macro_export]
macro_rules! export_fmu3 {
    ($model:ty) => {
        mod fmi3_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
            use $crate::fmi::fmi3;
            use $crate::fmi::fmi3::ffi::*;
            use $crate::fmi::Value;
            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const fmi3Char {
                fmi3::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: fmi3Instance,
                on: fmi3Boolean,
                n: usize,
                categories: *const fmi3String,
            ) -> fmi3Status {
                fmi3::set_debug_logging::<M>(c, on, n, categories)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: fmi3String,
                token: fmi3String,
                resources: fmi3String,
                _visible: fmi3Boolean,
                on: fmi3Boolean,
                environment: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                let interface = fmi3::Interface::ModelExchange;
                fmi3::instantiate::<M>(interface, (name, token, resources, on), (environment, log))
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                resources: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                _event_mode_used: fmi3Boolean,
                _early_return_allowed: fmi3Boolean,
                _required_intermediate: *const fmi3ValueReference,
                _n_required_intermediate: usize,
                env: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                _intermediate_update: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                let (interface, logger) = (fmi3::Interface::CoSimulation, (env, log_message));
                fmi3::instantiate::<M>(interface, (name, token, resources, logging_on), logger)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                instance_name: fmi3String,
                _token: fmi3String,
                _resources: fmi3String,
                _visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                environment: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
                _clock_update: fmi3ClockUpdateCallback,
                _lock: fmi3LockPreemptionCallback,
                _unlock: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                let logger = (environment, log);
                fmi3::instantiate_scheduled_execution::<M>(instance_name, logging_on, logger)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
                fmi3::free_instance::<M>(c)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: fmi3Instance,
                tol_set: fmi3Boolean,
                tol: fmi3Float64,
                start: fmi3Float64,
                stop_set: fmi3Boolean,
                stop: fmi3Float64,
            ) -> fmi3Status {
                fmi3::enter_initialization_mode::<M>(c, tol_set, tol, start, stop_set, stop)
            }
            // The functions of the instance alone.
            $crate::fmi3_instance_functions! {
                fmi3ExitInitializationMode => exit_initialization_mode,
                fmi3EnterEventMode => enter_event_mode,
                fmi3Terminate => terminate,
                fmi3Reset => reset,
                fmi3EvaluateDiscreteStates => evaluate_discrete_states,
                fmi3EnterContinuousTimeMode => enter_continuous_time_mode,
                fmi3EnterStepMode => enter_step_mode,
            }
            // fmi3Get* and fmi3Set*: the four types this FMU's variables have, and the others.
            $crate::fmi3_get_set!(fmi3GetFloat64, get, *mut fmi3Float64, fmi3::read_float64);
            $crate::fmi3_get_set!(fmi3GetInt32, get, *mut fmi3Int32, fmi3::read_int32);
            $crate::fmi3_get_set!(fmi3GetBoolean, get, *mut fmi3Boolean, fmi3::read_boolean);
            $crate::fmi3_get_set!(fmi3GetString, get, *mut fmi3String, fmi3::read_string);
            $crate::fmi3_get_set!(fmi3SetFloat64, set, *const fmi3Float64, |v| Ok(Value::Real(v)));
            $crate::fmi3_get_set!(fmi3SetInt32, set, *const fmi3Int32, |v| Ok(Value::Integer(v)));
            $crate::fmi3_get_set!(fmi3SetBoolean, set, *const fmi3Boolean, |b| {
                Ok(Value::Boolean(b))
            });
            $crate::fmi3_get_set!(fmi3SetString, set, *const fmi3String, |p| fmi3::string_value(p));
            $crate::fmi3_get_set!(none fmi3GetFloat32, *mut fmi3Float32, "Float32");
            $crate::fmi3_get_set!(none fmi3GetInt8, *mut fmi3Int8, "Int8");
            $crate::fmi3_get_set!(none fmi3GetUInt8, *mut fmi3UInt8, "UInt8");
            $crate::fmi3_get_set!(none fmi3GetInt16, *mut fmi3Int16, "Int16");
            $crate::fmi3_get_set!(none fmi3GetUInt16, *mut fmi3UInt16, "UInt16");
            $crate::fmi3_get_set!(none fmi3GetUInt32, *mut fmi3UInt32, "UInt32");
            $crate::fmi3_get_set!(none fmi3GetInt64, *mut fmi3Int64, "Int64");
            $crate::fmi3_get_set!(none fmi3GetUInt64, *mut fmi3UInt64, "UInt64");
            $crate::fmi3_get_set!(none fmi3SetFloat32, *const fmi3Float32, "Float32");
            $crate::fmi3_get_set!(none fmi3SetInt8, *const fmi3Int8, "Int8");
            $crate::fmi3_get_set!(none fmi3SetUInt8, *const fmi3UInt8, "UInt8");
            $crate::fmi3_get_set!(none fmi3SetInt16, *const fmi3Int16, "Int16");
            $crate::fmi3_get_set!(none fmi3SetUInt16, *const fmi3UInt16, "UInt16");
            $crate::fmi3_get_set!(none fmi3SetUInt32, *const fmi3UInt32, "UInt32");
            $crate::fmi3_get_set!(none fmi3SetInt64, *const fmi3Int64, "Int64");
            $crate::fmi3_get_set!(none fmi3SetUInt64, *const fmi3UInt64, "UInt64");
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _sizes: *mut usize,
                _values: *mut fmi3Binary,
                _n_values: usize,
            ) -> fmi3Status {
                fmi3::no_variables_of_type::<M>(c, "fmi3GetBinary", "Binary", vr, nvr)
            }
            $crate::fmi3_not_provided!(NO_CLOCKS: fmi3GetClock(
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _values: *mut fmi3Clock,
            ));
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                _sizes: *const usize,
                _values: *const fmi3Binary,
                _n_values: usize,
            ) -> fmi3Status {
                fmi3::no_variables_of_type::<M>(c, "fmi3SetBinary", "Binary", vr, nvr)
            }
            $crate::fmi3_not_provided!(NO_CLOCKS: fmi3SetClock(
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _values: *const fmi3Clock,
            ));
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: fmi3Instance,
                _vr: fmi3ValueReference,
                _n: *mut usize,
            ) -> fmi3Status {
                fmi3::not_provided::<M>(
                    c,
                    "fmi3GetNumberOfVariableDependencies",
                    fmi3::NO_DEPENDENCIES,
                )
            }
            $crate::fmi3_not_provided!(NO_DEPENDENCIES: fmi3GetVariableDependencies(
                _dependent: fmi3ValueReference,
                _element_of_dependent: *mut usize,
                _independents: *mut fmi3ValueReference,
                _element_of_independents: *mut usize,
                _kinds: *mut fmi3DependencyKind,
                _n: usize,
            ));
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(
                c: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                fmi3::get_fmu_state::<M>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(
                c: fmi3Instance,
                state: fmi3FMUState,
            ) -> fmi3Status {
                fmi3::set_fmu_state::<M>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                c: fmi3Instance,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                fmi3::free_fmu_state::<M>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: fmi3Instance,
                state: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                fmi3::serialized_fmu_state_size::<M>(c, state, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: fmi3Instance,
                state: fmi3FMUState,
                bytes: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                fmi3::serialize_fmu_state::<M>(c, state, bytes, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: fmi3Instance,
                bytes: *const fmi3Byte,
                size: usize,
                state: *mut fmi3FMUState,
            ) -> fmi3Status {
                fmi3::deserialize_fmu_state::<M>(c, bytes, size, state)
            }
            $crate::fmi3_derivative!(fmi3GetDirectionalDerivative, false);
            $crate::fmi3_derivative!(fmi3GetAdjointDerivative, true);
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status {
                fmi3::not_provided::<M>(c, "fmi3EnterConfigurationMode", fmi3::NO_CONFIGURATION)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status {
                fmi3::not_provided::<M>(c, "fmi3ExitConfigurationMode", fmi3::NO_CONFIGURATION)
            }
            $crate::fmi3_not_provided!(NO_CLOCKS: fmi3GetIntervalDecimal(
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _intervals: *mut fmi3Float64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ));
            $crate::fmi3_not_provided!(NO_CLOCKS: fmi3GetIntervalFraction(
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ));
            $crate::fmi3_not_provided!(NO_CLOCKS: fmi3GetShiftDecimal(
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _shifts: *mut fmi3Float64,
            ));
            $crate::fmi3_not_provided!(NO_CLOCKS: fmi3GetShiftFraction(
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64,
            ));
            $crate::fmi3_not_provided!(NO_CLOCKS: fmi3SetIntervalDecimal(
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _intervals: *const fmi3Float64,
            ));
            $crate::fmi3_not_provided!(NO_CLOCKS: fmi3SetIntervalFraction(
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64,
            ));
            $crate::fmi3_not_provided!(NO_CLOCKS: fmi3SetShiftDecimal(
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _shifts: *const fmi3Float64,
            ));
            $crate::fmi3_not_provided!(NO_CLOCKS: fmi3SetShiftFraction(
                _vr: *const fmi3ValueReference,
                _nvr: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64,
            ));
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                c: fmi3Instance,
                update: *mut fmi3Boolean,
                terminate: *mut fmi3Boolean,
                nominals: *mut fmi3Boolean,
                values: *mut fmi3Boolean,
                next_defined: *mut fmi3Boolean,
                next: *mut fmi3Float64,
            ) -> fmi3Status {
                fmi3::update_discrete_states::<M>(
                    c,
                    update,
                    terminate,
                    nominals,
                    values,
                    next_defined,
                    next,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                c: fmi3Instance,
                no_prior: fmi3Boolean,
                enter_event_mode: *mut fmi3Boolean,
                terminate: *mut fmi3Boolean,
            ) -> fmi3Status {
                fmi3::completed_integrator_step::<M>(c, no_prior, enter_event_mode, terminate)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(c: fmi3Instance, time: fmi3Float64) -> fmi3Status {
                fmi3::set_time::<M>(c, time)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                c: fmi3Instance,
                x: *const fmi3Float64,
                nx: usize,
            ) -> fmi3Status {
                fmi3::set_continuous_states::<M>(c, x, nx)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                c: fmi3Instance,
                dx: *mut fmi3Float64,
                n: usize,
            ) -> fmi3Status {
                fmi3::get_continuous_state_derivatives::<M>(c, dx, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                c: fmi3Instance,
                z: *mut fmi3Float64,
                n: usize,
            ) -> fmi3Status {
                fmi3::get_event_indicators::<M>(c, z, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                c: fmi3Instance,
                x: *mut fmi3Float64,
                n: usize,
            ) -> fmi3Status {
                fmi3::get_continuous_states::<M>(c, x, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                c: fmi3Instance,
                nominals: *mut fmi3Float64,
                n: usize,
            ) -> fmi3Status {
                fmi3::get_nominals_of_continuous_states::<M>(c, nominals, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                c: fmi3Instance,
                n: *mut usize,
            ) -> fmi3Status {
                fmi3::get_number_of_event_indicators::<M>(c, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                c: fmi3Instance,
                n: *mut usize,
            ) -> fmi3Status {
                fmi3::get_number_of_continuous_states::<M>(c, n)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                nvr: usize,
                orders: *const fmi3Int32,
                values: *mut fmi3Float64,
                n_values: usize,
            ) -> fmi3Status {
                fmi3::get_output_derivatives::<M>(c, vr, nvr, orders, values, n_values)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: fmi3Instance,
                t: fmi3Float64,
                h: fmi3Float64,
                no_prior: fmi3Boolean,
                event_handling_needed: *mut fmi3Boolean,
                terminate: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut fmi3Float64,
            ) -> fmi3Status {
                fmi3::do_step::<M>(
                    c,
                    t,
                    h,
                    no_prior,
                    event_handling_needed,
                    terminate,
                    early_return,
                    last_successful_time,
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                c: fmi3Instance,
                clock: fmi3ValueReference,
                time: fmi3Float64,
            ) -> fmi3Status {
                fmi3::activate_model_partition::<M>(c, clock, time)
            }
        }
    };
}

/// One of the two derivative functions of `export_fmu3!`, whose C signatures are the same:
/// `fmi3GetDirectionalDerivative` (`adjoint` false) and `fmi3GetAdjointDerivative` (true).
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_derivative {
    ($name:ident, $adjoint:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            unknowns: *const fmi3ValueReference,
            n_unknowns: usize,
            knowns: *const fmi3ValueReference,
            n_knowns: usize,
            seed: *const fmi3Float64,
            n_seed: usize,
            sensitivity: *mut fmi3Float64,
            n_sensitivity: usize,
        ) -> fmi3Status {
            let unknowns = (unknowns, n_unknowns);
            let knowns = (knowns, n_knowns);
            let arrays = (seed, n_seed, sensitivity, n_sensitivity);
            fmi3::derivative::<M>(c, $adjoint, unknowns, knowns, arrays)
        }
    };
}

/// The get and set functions of `export_fmu3!` of one type, whose C signatures differ in the
/// type only (`$values`, the array's): of a type this FMU has variables of, `fmi3::get` or
/// `fmi3::set` (`$convert` turns a value into C's or C's into a value); `none` of one it has
/// not.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_get_set {
    ($name:ident, $function:ident, $values:ty, $convert:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: $values,
            n_values: usize,
        ) -> fmi3Status {
            let name = stringify!($name);
            fmi3::$function::<M, _>(c, name, vr, nvr, values, n_values, $convert)
        }
    };
    (none $name:ident, $values:ty, $type_name:literal) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: $values,
            _n_values: usize,
        ) -> fmi3Status {
            fmi3::no_variables_of_type::<M>(c, stringify!($name), $type_name, vr, nvr)
        }
    };
}

/// The functions of `export_fmu3!` that take the instance alone: `$name => $function` exports
/// `fmi3::$function` as `$name`.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_instance_functions {
    ($($name:ident => $function:ident,)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $name(c: fmi3Instance) -> fmi3Status {
                fmi3::$function::<M>(c)
            }
        )*
    };
}

/// A function of `export_fmu3!` for what this FMU does not have (clocks, configuration):
/// fmi3Error with the reason `fmi3::$reason`, whatever the arguments.
#[doc(hidden)]
#[macro_export]
macro_rules! fmi3_not_provided {
    ($reason:ident: $name:ident($($argument:ident: $type:ty),* $(,)?)) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi3Instance, $($argument: $type),*) -> fmi3Status {
            fmi3::not_provided::<M>(c, stringify!($name), fmi3::$reason)
        }
    };
}
