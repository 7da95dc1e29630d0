//! `cargo +nightly fuzz run presets`: see smush_viewer::fuzz.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = smush_viewer::fuzz::run("presets", data);
});
