//! The FMI 2.0 C API (Co-Simulation and Model Exchange), written once for every model.

pub mod api;
mod events;
pub mod info;
pub mod instance;
pub mod logger;
pub mod model_exchange;
mod read_plan;
pub mod serial;
mod steady;
mod structure;
pub mod types;

pub use info::{ModelInfo, SharedInfo};
pub use instance::{Instance, Phase, Snapshot};

/// Exports the 44 functions of the FMI 2.0 common, Co-Simulation and Model Exchange API for one model.
/// A model's cdylib crate consists of this one line: `vdfmu::export_fmu!(vdfmu::models::ride::QuarterCar2Dof);`
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        mod fmi2_exports {
            #![allow(non_snake_case, clippy::missing_safety_doc)]
            use $crate::fmi2::api;
            use $crate::fmi2::types::*;
            use $crate::libc::size_t;
            type M = $model;

            /// The model's table, shared by its live instances and freed with the last of them.
            static INFO: $crate::fmi2::SharedInfo<M> = $crate::fmi2::SharedInfo::new();

            fn info() -> ::std::sync::Arc<$crate::fmi2::ModelInfo<M>> {
                INFO.get()
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> fmi2String {
                api::types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> fmi2String {
                api::version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: size_t,
                categories: *const fmi2String,
            ) -> fmi2Status {
                api::set_debug_logging::<M>(c, on, n, categories)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                kind: fmi2Type,
                guid: fmi2String,
                resources: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                let c = match ::std::panic::catch_unwind(info) {
                    Ok(info) => api::instantiate::<M>(
                        info, name, kind, guid, resources, functions, visible, logging_on,
                    ),
                    Err(_) => ::std::ptr::null_mut(),
                };
                if c.is_null() {
                    let _ = ::std::panic::catch_unwind(|| INFO.release());
                }
                c
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                api::free_instance::<M>(c);
                let _ = ::std::panic::catch_unwind(|| INFO.release());
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tolerance_defined: fmi2Boolean,
                tolerance: fmi2Real,
                start: fmi2Real,
                stop_defined: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                api::setup_experiment::<M>(c, tolerance_defined, tolerance, start, stop_defined, stop)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                api::simple::<M>(c, "fmi2EnterInitializationMode", |i| i.enter_initialization_mode())
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                api::simple::<M>(c, "fmi2ExitInitializationMode", |i| i.exit_initialization_mode())
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                api::simple::<M>(c, "fmi2Terminate", |i| i.terminate())
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                api::simple::<M>(c, "fmi2Reset", |i| i.reset())
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                api::get_real::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                api::get_integer::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                api::get_boolean::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                v: *mut fmi2String,
            ) -> fmi2Status {
                api::get_string::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                v: *const fmi2Real,
            ) -> fmi2Status {
                api::set_real::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                api::set_integer::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                api::set_boolean::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: size_t,
                v: *const fmi2String,
            ) -> fmi2Status {
                api::set_string::<M>(c, vr, n, v)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                api::get_fmu_state::<M>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
                api::set_fmu_state::<M>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                api::free_fmu_state::<M>(c, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                state: fmi2FMUstate,
                size: *mut size_t,
            ) -> fmi2Status {
                api::serialized_size::<M>(c, state, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                state: fmi2FMUstate,
                bytes: *mut fmi2Byte,
                size: size_t,
            ) -> fmi2Status {
                api::serialize::<M>(c, state, bytes, size)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                bytes: *const fmi2Byte,
                size: size_t,
                state: *mut fmi2FMUstate,
            ) -> fmi2Status {
                api::deserialize::<M>(c, bytes, size, state)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _unknown: *const fmi2ValueReference,
                _nu: size_t,
                _known: *const fmi2ValueReference,
                _nk: size_t,
                _dv_known: *const fmi2Real,
                _dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                api::unsupported::<M>(
                    c,
                    "fmi2GetDirectionalDerivative",
                    "providesDirectionalDerivative is false",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: size_t,
                _order: *const fmi2Integer,
                _v: *const fmi2Real,
            ) -> fmi2Status {
                api::unsupported::<M>(
                    c,
                    "fmi2SetRealInputDerivatives",
                    "canInterpolateInputs is false; inputs are held over each step",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: size_t,
                _order: *const fmi2Integer,
                _v: *mut fmi2Real,
            ) -> fmi2Status {
                api::unsupported::<M>(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder is 0")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                current: fmi2Real,
                h: fmi2Real,
                _no_prior_state: fmi2Boolean,
            ) -> fmi2Status {
                api::do_step::<M>(c, current, h)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                api::unsupported::<M>(c, "fmi2CancelStep", "fmi2DoStep always completes synchronously")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                _kind: fmi2StatusKind,
                _value: *mut fmi2Status,
            ) -> fmi2Status {
                api::unsupported::<M>(c, "fmi2GetStatus", "fmi2DoStep never returns fmi2Pending")
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Real,
            ) -> fmi2Status {
                api::get_real_status::<M>(c, kind, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                _kind: fmi2StatusKind,
                _value: *mut fmi2Integer,
            ) -> fmi2Status {
                api::unsupported::<M>(
                    c,
                    "fmi2GetIntegerStatus",
                    "there is no Integer status in FMI 2.0 co-simulation",
                )
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                value: *mut fmi2Boolean,
            ) -> fmi2Status {
                api::get_boolean_status::<M>(c, kind, value)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                api::simple::<M>(c, "fmi2EnterEventMode", |i| i.enter_event_mode())
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                info: *mut fmi2EventInfo,
            ) -> fmi2Status {
                api::new_discrete_states::<M>(c, info)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                api::simple::<M>(c, "fmi2EnterContinuousTimeMode", |i| i.enter_continuous_time_mode())
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                _no_set_fmu_state_prior: fmi2Boolean,
                enter_event_mode: *mut fmi2Boolean,
                terminate_simulation: *mut fmi2Boolean,
            ) -> fmi2Status {
                api::completed_integrator_step::<M>(c, enter_event_mode, terminate_simulation)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, time: fmi2Real) -> fmi2Status {
                api::set_time::<M>(c, time)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                x: *const fmi2Real,
                nx: size_t,
            ) -> fmi2Status {
                api::set_continuous_states::<M>(c, x, nx)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                dx: *mut fmi2Real,
                nx: size_t,
            ) -> fmi2Status {
                api::get_array::<M>(c, "fmi2GetDerivatives", dx, nx, |i, v| i.get_derivatives(v))
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                indicators: *mut fmi2Real,
                ni: size_t,
            ) -> fmi2Status {
                api::get_array::<M>(c, "fmi2GetEventIndicators", indicators, ni, |i, v| {
                    i.get_event_indicators(v)
                })
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                x: *mut fmi2Real,
                nx: size_t,
            ) -> fmi2Status {
                api::get_array::<M>(c, "fmi2GetContinuousStates", x, nx, |i, v| i.get_continuous_states(v))
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                nominals: *mut fmi2Real,
                nx: size_t,
            ) -> fmi2Status {
                api::get_array::<M>(c, "fmi2GetNominalsOfContinuousStates", nominals, nx, |i, v| {
                    i.get_nominals(v)
                })
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                _kind: fmi2StatusKind,
                _value: *mut fmi2String,
            ) -> fmi2Status {
                api::unsupported::<M>(c, "fmi2GetStringStatus", "fmi2DoStep never returns fmi2Pending")
            }
        }
    };
}
