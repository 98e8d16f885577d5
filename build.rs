//! With the `sim` feature (the co-simulation master and the `timbertruck` command), compiles
//! the importer's logger callback, which is C because FMI's logger is a variadic function.
//! The FMU's own library (no features) builds nothing here.

fn main() {
    println!("cargo:rerun-if-changed=src/importer/logger.c");
    #[cfg(feature = "sim")]
    cc::Build::new()
        .file("src/importer/logger.c")
        .warnings(true)
        .compile("timbertruck_sim_logger");
}
