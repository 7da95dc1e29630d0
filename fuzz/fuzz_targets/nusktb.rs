//! `cargo +nightly fuzz run nusktb`: see smush_viewer::fuzz.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = smush_viewer::fuzz::run("nusktb", data);
});
