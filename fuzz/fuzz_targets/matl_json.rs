//! `cargo +nightly fuzz run matl_json`: see smush_viewer::fuzz.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = smush_viewer::fuzz::run("matl_json", data);
});
