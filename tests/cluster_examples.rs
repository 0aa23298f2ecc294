//! The scheduler examples stay consistent: the Slurm scripts parse (they
//! run for real in `slurm_array.rs`), and the Kubernetes manifest gives
//! each pod the number of completions (Kubernetes tells a pod only its
//! index), renders with `--pass auto`, and merges only after the render Job.

use std::path::PathBuf;
use std::process::Command;

fn example(rel: &str) -> (PathBuf, String) {
    let p = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("examples")
        .join(rel);
    let text = std::fs::read_to_string(&p).unwrap_or_else(|e| panic!("{}: {e}", p.display()));
    (p, text)
}

#[test]
fn slurm_scripts_parse_and_render_with_the_task_index() {
    for f in [
        "slurm/render.sbatch",
        "slurm/merge.sbatch",
        "slurm/submit.sh",
    ] {
        let (p, _) = example(f);
        let o = Command::new("bash").arg("-n").arg(&p).output().unwrap();
        assert!(
            o.status.success(),
            "{f}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    let (_, render) = example("slurm/render.sbatch");
    assert!(
        render.contains("auto")
            && render.contains("--resume")
            && render.contains("--checkpoint-every")
    );
    let (_, submit) = example("slurm/submit.sh");
    assert!(submit.contains("--dependency=\"afterok:$render\""));
}

/// The value after `key:` on the first line that has it, below `from`.
fn value_after(text: &str, from: usize, key: &str) -> Option<String> {
    text[from..].lines().find_map(|l| {
        let l = l.trim().trim_start_matches("- ");
        l.strip_prefix(key)
            .and_then(|r| r.strip_prefix(':'))
            .map(|v| {
                v.split('#')
                    .next()
                    .unwrap()
                    .trim()
                    .trim_matches('"')
                    .to_string()
            })
    })
}

#[test]
fn kubernetes_manifest_counts_its_completions() {
    let (_, y) = example("kubernetes/render-indexed-job.yaml");
    let docs: Vec<&str> = y.split("\n---\n").collect();
    let render = docs
        .iter()
        .find(|d| d.contains("name: fabricgen-render") && d.contains("kind: Job"))
        .expect("the render Job");
    assert_eq!(
        value_after(render, 0, "completionMode").as_deref(),
        Some("Indexed")
    );
    let completions = value_after(render, 0, "completions").expect("completions");
    let at = render
        .find("FABRICGEN_TASK_COUNT")
        .expect("FABRICGEN_TASK_COUNT");
    let count = value_after(render, at, "value").expect("its value");
    assert_eq!(
        count, completions,
        "FABRICGEN_TASK_COUNT must equal completions"
    );
    assert!(render.contains("--pass auto") && render.contains("--resume"));
    let merge = docs
        .iter()
        .find(|d| d.contains("name: fabricgen-merge") && d.contains("kind: Job"))
        .expect("the merge Job");
    assert!(merge.contains("job/fabricgen-render") && merge.contains("--for=condition=complete"));
    assert!(merge.contains("fabricgen merge"));
    assert!(docs
        .iter()
        .any(|d| d.contains("kind: Role") && d.contains("\"watch\"")));
}
