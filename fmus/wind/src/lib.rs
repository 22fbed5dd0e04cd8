//! Wind.fmu: the 34 fmi2 functions and the 10 of Model Exchange for the Wind model, and nothing else.
#![allow(non_snake_case)] // the library is named after the model identifier
flightfmu::export_fmu!(flightfmu::models::wind::Wind, model_exchange);
