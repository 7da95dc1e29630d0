//! `cargo +nightly fuzz run numdlb`: see smush_viewer::fuzz.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    let _ = smush_viewer::fuzz::run("numdlb", data);
});
