// Compiles the importer's variadic logger (C varargs cannot be defined in stable Rust).
fn main() {
    println!("cargo:rerun-if-changed=src/cosim/logger_shim.c");
    cc::Build::new()
        .file("src/cosim/logger_shim.c")
        .warnings(true)
        .compile("clpv_logger_shim");
}
