//! Loads every WIF file of the test corpus (`fabric/data/wif`) and computes
//! its drawdown, and prints the mean time per file. Run with
//! `cargo bench -p fabric --bench wif_load`.

use std::hint::black_box;
use std::path::PathBuf;
use std::time::Instant;

fn main() {
    let dir = PathBuf::from(concat!(env!("CARGO_MANIFEST_DIR"), "/data/wif"));
    let entries = std::fs::read_dir(&dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    let mut files: Vec<(String, Vec<u8>)> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.extension().is_some_and(|x| x == "wif"))
        .filter_map(|p| {
            Some((
                p.file_name()?.to_string_lossy().into_owned(),
                std::fs::read(&p).ok()?,
            ))
        })
        .collect();
    files.sort();
    let bytes: usize = files.iter().map(|(_, b)| b.len()).sum();

    // parse + drawdown from bytes in memory (the I/O is measured separately)
    let run = || {
        let mut cells = 0usize;
        for (_, b) in &files {
            let w = fabric::wif::read_bytes(black_box(b)).expect("every corpus file loads");
            if let Ok(d) = w.drawdown() {
                cells += d.cells.len();
            }
        }
        black_box(cells)
    };
    let cells = run(); // warm-up
    let rounds = 50;
    let t = Instant::now();
    for _ in 0..rounds {
        run();
    }
    let per_file = t.elapsed().as_secs_f64() / (rounds * files.len()) as f64;

    // the same including reading the files from disk
    let t = Instant::now();
    for _ in 0..rounds {
        for e in std::fs::read_dir(&dir).into_iter().flatten().flatten() {
            let p = e.path();
            if p.extension().is_some_and(|x| x == "wif") {
                if let Ok(w) = fabric::wif::read_file(&p) {
                    let _ = black_box(w.drawdown());
                }
            }
        }
    }
    let per_file_io = t.elapsed().as_secs_f64() / (rounds * files.len()) as f64;

    // parse only
    let t = Instant::now();
    for _ in 0..rounds {
        for (_, b) in &files {
            black_box(fabric::wif::read_bytes(black_box(b)).expect("loads"));
        }
    }
    let parse_only = t.elapsed().as_secs_f64() / (rounds * files.len()) as f64;

    // the slowest file
    let (mut worst, mut worst_name) = (0.0, "");
    for (name, b) in &files {
        let t = Instant::now();
        for _ in 0..10 {
            let w = fabric::wif::read_bytes(black_box(b)).expect("loads");
            let _ = black_box(w.drawdown());
        }
        let s = t.elapsed().as_secs_f64() / 10.0;
        if s > worst {
            (worst, worst_name) = (s, name);
        }
    }

    println!(
        "wif_load: {} files, {} KiB, {} drawdown cells per pass, {rounds} passes",
        files.len(),
        bytes / 1024,
        cells
    );
    println!(
        "  parse + drawdown (from memory): {:.1} us per file (mean)",
        per_file * 1e6
    );
    println!(
        "  read file + parse + drawdown:   {:.1} us per file (mean)",
        per_file_io * 1e6
    );
    println!(
        "  parse only:                     {:.1} us per file (mean)",
        parse_only * 1e6
    );
    println!("  slowest file: {worst_name}, {:.1} us", worst * 1e6);
}
