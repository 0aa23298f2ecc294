//! Rebuilds `renderer/src/bsdf/spongecake/spongecake_ms_table.bin`, the
//! per-order multiple-scattering albedos of [`renderer::bsdf::spongecake::tabulated`],
//! from the exact random walk (deterministic: one seed per cell).
//!
//! `cargo run --release -p renderer --example spongecake_ms_table [OUT] [WALKS]`
//! (OUT defaults to the committed file, WALKS to `TABLE_WALKS`).

use renderer::bsdf::spongecake::tabulated;
use std::io::Write;
use std::time::Instant;

fn main() -> std::io::Result<()> {
    let mut args = std::env::args().skip(1);
    let out = args.next().unwrap_or_else(|| {
        concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/src/bsdf/spongecake/spongecake_ms_table.bin"
        )
        .to_string()
    });
    let walks = match args.next() {
        Some(w) => w.parse().map_err(|e| {
            std::io::Error::new(std::io::ErrorKind::InvalidInput, format!("WALKS: {e}"))
        })?,
        None => tabulated::TABLE_WALKS,
    };
    let start = Instant::now();
    let values = tabulated::build_table(walks, |done| {
        if done % 20 == 0 {
            eprint!(
                "\r{done}/560 groups, {:.0} s",
                start.elapsed().as_secs_f64()
            );
        }
    });
    eprintln!(
        "\nbuilt {} values in {:.1} s",
        values.len(),
        start.elapsed().as_secs_f64()
    );
    // write beside, then rename: no half-written table
    let tmp = format!("{out}.tmp");
    std::fs::File::create(&tmp)?.write_all(&tabulated::table_bytes(&values, walks))?;
    std::fs::rename(&tmp, &out)?;
    eprintln!("wrote {out}");
    Ok(())
}
