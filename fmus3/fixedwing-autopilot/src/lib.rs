//! FixedWingAutopilot.fmu of FMI 3.0: the 75 fmi3 functions for the model of the FMI 2.0 FixedWingAutopilot.fmu, and
//! nothing else.
#![allow(non_snake_case)] // the library is named after the model identifier, FixedWingAutopilot
flightfmu::export_fmu3!(flightfmu::models::fixedwing::FixedWingAutopilot);
