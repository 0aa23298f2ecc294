//! The Slurm example (`examples/slurm/`) on a real single-node Slurm:
//! `tests/slurm/cluster.sh` starts munged, slurmctld and slurmd in a private
//! folder, `examples/slurm/submit.sh` submits an array of 4 render tasks
//! (`--pass auto`) and the dependent merge job, and the merged image must
//! be byte for byte the file a single render writes.
//!
//! Where the daemons cannot start (no `slurm-wlm`/`munge` installed, not
//! root), the test says so on stderr (past the test harness's capture) and
//! passes; `.ci/run` installs the packages so CI runs it.

use sha2::{Digest, Sha256};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::{Duration, Instant};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Stops the daemons when the test ends, also on a panic.
struct Cluster {
    dir: PathBuf,
    conf: String,
}

impl Drop for Cluster {
    fn drop(&mut self) {
        let _ = Command::new("bash")
            .arg(root().join("tests/slurm/cluster.sh"))
            .arg("stop")
            .arg(&self.dir)
            .status();
    }
}

fn sha256(p: &Path) -> String {
    let d = Sha256::digest(std::fs::read(p).unwrap());
    d.iter().map(|b| format!("{b:02x}")).collect()
}

fn say(msg: &str) {
    // written to the process's stderr directly, so `cargo test` shows it
    let _ = writeln!(std::io::stderr(), "{msg}");
}

/// `(JobId, ArrayTaskId, JobState)` of every record of job `id` from
/// `scontrol show job` (an array has one record per task).
fn job_records(conf: &str, id: &str) -> Vec<(String, String, String)> {
    let out = Command::new("timeout")
        .args(["10", "scontrol", "-o", "show", "job", id])
        .env("SLURM_CONF", conf)
        .output()
        .unwrap();
    String::from_utf8_lossy(&out.stdout)
        .lines()
        .filter_map(|l| {
            let field = |k: &str| {
                l.split_whitespace()
                    .find_map(|f| f.strip_prefix(k))
                    .map(str::to_string)
            };
            Some((
                field("JobId=")?,
                field("ArrayTaskId=").unwrap_or_default(),
                field("JobState=")?,
            ))
        })
        .collect()
}

fn job_states(conf: &str, id: &str) -> Vec<String> {
    job_records(conf, id).into_iter().map(|r| r.2).collect()
}

fn wait_for(conf: &str, id: &str, what: &str, logs: &Path) {
    let start = Instant::now();
    loop {
        let states = job_states(conf, id);
        if !states.is_empty() && states.iter().all(|s| s == "COMPLETED") {
            return;
        }
        if let Some(bad) = states.iter().find(|s| {
            [
                "FAILED",
                "CANCELLED",
                "TIMEOUT",
                "NODE_FAIL",
                "OUT_OF_MEMORY",
            ]
            .contains(&s.as_str())
        }) {
            let mut log = String::new();
            for e in std::fs::read_dir(logs).unwrap().flatten() {
                if e.file_name().to_string_lossy().ends_with(".log") {
                    log += &std::fs::read_to_string(e.path()).unwrap_or_default();
                }
            }
            panic!("the {what} job {id} ended {bad}: {states:?}\n{log}");
        }
        assert!(
            start.elapsed() < Duration::from_secs(600),
            "the {what} job {id} did not finish in 10 minutes: {states:?}"
        );
        std::thread::sleep(Duration::from_millis(250));
    }
}

#[test]
fn slurm_array_of_four_merges_to_the_single_render() {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join("slurm_array");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let start = Command::new("timeout")
        .args(["180", "bash"])
        .arg(root().join("tests/slurm/cluster.sh"))
        .arg("start")
        .arg(dir.join("cluster"))
        .output()
        .unwrap();
    if start.status.code() == Some(77) {
        say(&format!(
            "SKIPPED slurm_array_of_four_merges_to_the_single_render: {}",
            String::from_utf8_lossy(&start.stderr).trim()
        ));
        return;
    }
    assert!(
        start.status.success(),
        "cluster.sh start: {}",
        String::from_utf8_lossy(&start.stderr)
    );
    let cluster = Cluster {
        dir: dir.join("cluster"),
        conf: String::from_utf8_lossy(&start.stdout).trim().to_string(),
    };

    let scene = dir.join("scene.xml");
    std::fs::write(
        &scene,
        r#"<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="5"/></integrator>
    <sensor type="perspective"><float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 2, 4" target="0, 0.3, 0" up="0, 1, 0"/></transform>
        <sampler type="zsobol"><integer name="sample_count" value="32"/></sampler>
        <film type="hdrfilm"><integer name="width" value="48"/><integer name="height" value="36"/>
            <rfilter type="gaussian"/></film>
    </sensor>
    <shape type="disk"><transform name="to_world"><scale x="0.6" y="0.3"/><rotate x="1" angle="90"/><translate y="2"/></transform>
        <emitter type="area"><rgb name="radiance" value="8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform></shape>
    <shape type="sphere"><point name="center" x="0" y="0.5" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="roughconductor"/></shape>
</scene>"#,
    )
    .unwrap();

    let submit = Command::new("timeout")
        .args(["120", "bash"])
        .arg(root().join("examples/slurm/submit.sh"))
        .args(["scene.xml", "4", "parts", "merged.exr"])
        .current_dir(&dir)
        .env("SLURM_CONF", &cluster.conf)
        .env("FABRICGEN", env!("CARGO_BIN_EXE_fabricgen"))
        .env("RENDER_ARGS", "--seed 5")
        .output()
        .unwrap();
    let out = String::from_utf8_lossy(&submit.stdout).into_owned();
    assert!(
        submit.status.success(),
        "submit.sh: {out}{}",
        String::from_utf8_lossy(&submit.stderr)
    );
    let id = |what: &str| {
        out.lines()
            .find_map(|l| l.strip_prefix(&format!("{what} ")))
            .unwrap_or_else(|| panic!("no {what} job id in {out:?}"))
            .trim()
            .to_string()
    };
    let (render, merge) = (id("render"), id("merge"));
    wait_for(&cluster.conf, &render, "render array", &dir);
    wait_for(&cluster.conf, &merge, "merge", &dir);

    // each task rendered its own quarter of the samples, from the environment
    let mut shares = Vec::new();
    for k in 1..=4 {
        let f = renderer::render_file::read(&dir.join(format!("parts/part-{k}.exr"))).unwrap();
        let renderer::render_file::Contents::Part(p, _) = f.contents else {
            panic!("part {k} is a part")
        };
        shares.push(p.samples);
    }
    assert_eq!(shares, [0..8, 8..16, 16..24, 24..32]);

    let single = dir.join("single.exr");
    let r = Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .args(["render", "scene.xml", "--seed", "5", "-q", "-o"])
        .arg(&single)
        .current_dir(&dir)
        .output()
        .unwrap();
    assert!(r.status.success(), "{}", String::from_utf8_lossy(&r.stderr));
    let merged = dir.join("merged.exr");
    let (hm, hs) = (sha256(&merged), sha256(&single));
    let mut tasks = job_records(&cluster.conf, &render);
    tasks.sort_by(|a, b| a.1.cmp(&b.1));
    let tasks: Vec<String> = tasks
        .iter()
        .map(|(job, task, state)| format!("{render}_{task} = job {job} {state}"))
        .collect();
    say(&format!(
        "slurm: render array job {render} ({}), merge job {merge} (afterok); merged.exr sha256 {hm}, single.exr sha256 {hs}",
        tasks.join(", ")
    ));
    assert_eq!(
        std::fs::read(&merged).unwrap(),
        std::fs::read(&single).unwrap(),
        "the merged image is the single render's file"
    );
}
