//! VtolGuidance.fmu: the 34 fmi2 functions and the 10 of Model Exchange for the VTOL flight-path and velocity controller, and nothing else.
#![allow(non_snake_case)] // the library is named after the model identifier
flightfmu::export_fmu!(flightfmu::models::vtol::VtolGuidance, model_exchange);
