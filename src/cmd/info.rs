//! `fabricgen info`: version and where the conventions are documented.

/// Prints the version and the documentation pointers.
pub fn run() -> anyhow::Result<()> {
    println!("fabricgen {}", env!("CARGO_PKG_VERSION"));
    println!("conventions: see the `Conventions` sections of the renderer and fabric crate docs");
    Ok(())
}
