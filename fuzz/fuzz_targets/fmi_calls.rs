#![no_main]
libfuzzer_sys::fuzz_target!(|data: &[u8]| flightfmu_fuzz::fmi_calls(data));
