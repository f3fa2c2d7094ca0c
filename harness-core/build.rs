//! Compiles the FMI 2.0 logger callback (a variadic C function, which Rust cannot define).

fn main() {
    println!("cargo:rerun-if-changed=src/fmu/logger.c");
    cc::Build::new()
        .file("src/fmu/logger.c")
        .warnings(true)
        .extra_warnings(true)
        .compile("harness_fmi2_logger");
}
