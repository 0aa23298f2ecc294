//! `fabricgen`: render Mitsuba 3 scenes, compare images, work with weaving
//! drafts and the procedural yarn model, and generate fabrics from prompts.

use clap::{CommandFactory, FromArgMatches, Subcommand};
use std::process::ExitCode;

mod cmd;

/// FabricGen-rs: a physically based path tracer for procedural woven fabric.
#[derive(clap::Parser)]
#[command(name = "fabricgen", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Render a Mitsuba 3 XML scene to EXR (linear) or PNG (sRGB).
    Render(cmd::render::RenderArgs),
    /// Merge the parts of a split render (render --pass/--tile/--crop) into
    /// the image a single render gives, bit for bit.
    Merge(cmd::merge::MergeArgs),
    /// Compare with Mitsuba 3 (SCENE.xml --mitsuba) or two images: a
    /// noise-aware verdict (consistent or differs), figures and a report.
    Compare(cmd::compare::CompareArgs),
    /// Print the version and the crates' conventions.
    Info,
    /// Print a weaving draft (spec or WIF file), its rules report and floats;
    /// optionally draw it as PNG and write it as WIF.
    Draft(cmd::draft::DraftArgs),
    /// Write the normal, tangent, height and yarn-id maps of the procedural
    /// woven model (EXR and PNG) for a draft.
    Maps(cmd::maps::MapsArgs),
    /// Generate a fabric from a text prompt (and a photo): draft.wif,
    /// params.json, albedo.png and scene.xml; --render renders its close-up.
    Generate(cmd::generate::GenerateArgs),
    /// Draft similarity bench: cosine similarity of Fourier spectra of
    /// generated drafts against real drafts of the same family.
    Similarity(cmd::similarity::SimilarityArgs),
}

fn main() -> ExitCode {
    // An option given twice takes its last value (`--spp 64 --spp 1`), as in
    // most command-line tools; `-D` collects every define (the last wins).
    let matches = Cli::command()
        .mut_subcommands(|s| s.args_override_self(true))
        .get_matches();
    let cli = Cli::from_arg_matches(&matches).unwrap_or_else(|e| e.exit());
    let result = match &cli.command {
        Command::Render(a) => cmd::render::run(a),
        Command::Merge(a) => cmd::merge::run(a),
        Command::Compare(a) => match cmd::compare::run(a) {
            Ok(code) => return code,
            Err(e) => Err(e),
        },
        Command::Info => cmd::info::run(),
        Command::Draft(args) => cmd::draft::run(args),
        Command::Maps(args) => cmd::maps::run(args),
        Command::Generate(args) => cmd::generate::run(args),
        Command::Similarity(args) => cmd::similarity::run(args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            if let Some(i) = e.downcast_ref::<cmd::render::Interrupted>() {
                // the render said what it wrote; exit as the signal asks (130, 143)
                return ExitCode::from((128 + i.signal).clamp(1, 255) as u8);
            }
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}
