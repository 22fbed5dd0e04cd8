//! DuctedFan.fmu: the 34 fmi2 functions for the ducted-fan VTOL plant, and nothing else.
#![allow(non_snake_case)] // the library is named after the model identifier, DuctedFan
flightfmu::export_fmu!(flightfmu::models::ductedfan::DuctedFan);
