//! Links the C++ runtime: image_dds's BC encoder (intel_tex_2) ships C++ objects but does not
//! link libstdc++ itself. The versioned name is used because only the runtime (not the `-dev`
//! symlink `libstdc++.so`) is installed on most machines.
fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if std::env::var("CARGO_CFG_TARGET_OS").as_deref() == Ok("linux")
        && std::env::var("CARGO_CFG_TARGET_ENV").as_deref() == Ok("gnu")
    {
        println!("cargo:rustc-link-lib=dylib:+verbatim=libstdc++.so.6");
    }
}
