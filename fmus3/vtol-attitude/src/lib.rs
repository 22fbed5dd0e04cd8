//! VtolAttitude.fmu of FMI 3.0: the 75 fmi3 functions for the model of the FMI 2.0 VtolAttitude.fmu, and
//! nothing else.
#![allow(non_snake_case)] // the library is named after the model identifier, VtolAttitude
flightfmu::export_fmu3!(flightfmu::models::vtol::VtolAttitude);
