//! Builds Google's Draco decoder (third_party/draco, the decoder's sources only, Apache-2.0)
//! and sinew's C interface to it (native/draco_shim.cc) when the `draco` feature is on, as the
//! meshopt crate builds meshoptimizer: with the `cc` crate and the system's C++ compiler, no
//! cmake.

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    if std::env::var_os("CARGO_FEATURE_DRACO").is_none() {
        return;
    }
    let out = std::path::PathBuf::from(std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"));
    // What Draco's cmake would write for a decoder with mesh and point cloud compression.
    let features = out.join("draco");
    std::fs::create_dir_all(&features).expect("OUT_DIR is writable");
    std::fs::write(
        features.join("draco_features.h"),
        "#ifndef DRACO_FEATURES_H_\n#define DRACO_FEATURES_H_\n\
         #define DRACO_MESH_COMPRESSION_SUPPORTED\n#define DRACO_NORMAL_ENCODING_SUPPORTED\n\
         #define DRACO_STANDARD_EDGEBREAKER_SUPPORTED\n#define DRACO_PREDICTIVE_EDGEBREAKER_SUPPORTED\n\
         #define DRACO_POINT_CLOUD_COMPRESSION_SUPPORTED\n#define DRACO_BACKWARDS_COMPATIBILITY_SUPPORTED\n\
         #endif\n",
    )
    .expect("OUT_DIR is writable");
    let list = std::fs::read_to_string("third_party/draco/sources.txt").expect("third_party/draco/sources.txt");
    let mut build = cc::Build::new();
    build
        .cpp(true)
        .std("c++17")
        .include(&out)
        .include("third_party/draco/src")
        .flag_if_supported("-w")
        // As Draco's own Release build: its DCHECKs are asserts, which must not abort sinew
        // on a malformed file (the decoder returns errors for those) nor slow it down.
        .define("NDEBUG", None)
        .opt_level(3)
        .file("native/draco_shim.cc");
    for f in list.lines().filter(|l| !l.trim().is_empty()) {
        build.file(format!("third_party/draco/{}", f.trim()));
    }
    build.compile("sinew_draco");
    println!("cargo:rerun-if-changed=native/draco_shim.cc");
    println!("cargo:rerun-if-changed=third_party/draco");
}
