//! `fabricgen render --pass/--tile/--crop`, `fabricgen merge`, and
//! interrupted, checkpointed and resumed renders, through the command line:
//! every way of splitting or interrupting a render must write the same
//! EXR file, byte for byte, as one uninterrupted render; merge must refuse
//! what does not belong together, saying why.

use renderer::render_file::{self, Contents};
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

fn dir(name: &str) -> PathBuf {
    let d = Path::new(env!("CARGO_TARGET_TMPDIR"))
        .join("render_split")
        .join(name);
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A small scene with a Gaussian filter (splats cross tile and part seams)
/// and an odd film size.
fn scene(d: &Path, spp: u32, size: (u32, u32)) -> PathBuf {
    let path = d.join("scene.xml");
    let xml = format!(
        r#"<scene version="3.0.0">
    <default name="r" value="0.5"/>
    <integrator type="path"><integer name="max_depth" value="4"/></integrator>
    <sensor type="perspective"><float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 2, 4" target="0, 0.3, 0" up="0, 1, 0"/></transform>
        <sampler type="independent"><integer name="sample_count" value="{spp}"/></sampler>
        <film type="hdrfilm"><integer name="width" value="{}"/><integer name="height" value="{}"/>
            <rfilter type="gaussian"/></film>
    </sensor>
    <shape type="disk"><transform name="to_world"><scale x="0.6" y="0.3"/><rotate x="1" angle="90"/><translate y="2"/></transform>
        <emitter type="area"><rgb name="radiance" value="8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform></shape>
    <shape type="sphere"><point name="center" x="0" y="0.5" z="0"/><float name="radius" value="$r"/>
        <bsdf type="plastic"/></shape>
</scene>"#,
        size.0, size.1
    );
    std::fs::write(&path, xml).unwrap();
    path
}

fn fabricgen(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .args(args)
        .stdin(Stdio::null())
        .output()
        .unwrap()
}

fn ok(args: &[&str]) -> String {
    let o = fabricgen(args);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert!(o.status.success(), "fabricgen {args:?}: {err}");
    err
}

fn fails(args: &[&str]) -> String {
    let o = fabricgen(args);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(
        o.status.code(),
        Some(1),
        "fabricgen {args:?} should fail: {err}"
    );
    err
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn bytes(p: &Path) -> Vec<u8> {
    std::fs::read(p).unwrap_or_else(|e| panic!("{}: {e}", p.display()))
}

#[test]
fn passes_tiles_and_crops_merge_to_the_single_render_for_every_sampler() {
    let d = dir("merge");
    let sc = scene(&d, 8, (37, 29));
    for sampler in [
        "independent",
        "stratified",
        "multijitter",
        "ldsampler",
        "zsobol",
    ] {
        let single = d.join(format!("{sampler}.exr"));
        let common = ["--sampler", sampler, "--spp", "16", "--seed", "3", "-q"];
        let render = |extra: &[&str], out: &Path| {
            let mut a = vec!["render", s(&sc), "-o", s(out)];
            a.extend_from_slice(&common);
            a.extend_from_slice(extra);
            ok(&a);
        };
        render(&[], &single);
        // the file of a single render does not depend on the thread count
        let one = d.join(format!("{sampler}-t1.exr"));
        render(&["-t", "1"], &one);
        assert_eq!(bytes(&one), bytes(&single), "{sampler}: -t 1");

        // three passes
        let passes: Vec<PathBuf> = (1..=3)
            .map(|k| {
                let p = d.join(format!("{sampler}-pass{k}.exr"));
                render(&["--pass", &format!("{k}/3")], &p);
                p
            })
            .collect();
        let merged = d.join(format!("{sampler}-merged.exr"));
        let mut a = vec!["merge"];
        a.extend(passes.iter().map(|p| s(p)));
        a.extend(["-o", s(&merged), "-q"]);
        ok(&a);
        assert_eq!(bytes(&merged), bytes(&single), "{sampler}: passes");

        // a band of rows split again in passes, and two crops
        let parts = [
            ("tile1-pass1", vec!["--tile", "1/2", "--pass", "1/2"]),
            ("tile1-pass2", vec!["--tile", "1/2", "--pass", "2/2"]),
            ("crop-left", vec!["--crop", "0,14,20,15"]),
            ("crop-right", vec!["--crop", "20,14,17,15"]),
        ];
        let files: Vec<PathBuf> = parts
            .iter()
            .map(|(name, extra)| {
                let p = d.join(format!("{sampler}-{name}.exr"));
                render(extra, &p);
                p
            })
            .collect();
        let merged = d.join(format!("{sampler}-merged-tiles.exr"));
        let mut a = vec!["merge"];
        a.extend(files.iter().map(|p| s(p)));
        a.extend(["-o", s(&merged), "-q"]);
        ok(&a);
        assert_eq!(bytes(&merged), bytes(&single), "{sampler}: tiles and crops");
    }

    // the header says what the part is
    let f = render_file::read(&d.join("zsobol-pass2.exr")).unwrap();
    assert_eq!(f.info.spp, 16);
    assert_eq!(f.info.seed, 3);
    assert!(f.info.identity.starts_with("sha256:"));
    let Contents::Part(part, state) = f.contents else {
        panic!("a part")
    };
    assert_eq!(part.samples, 5..10);
    assert!(state.is_complete(&renderer::render::Job {
        kind: renderer::sampler::SamplerKind::ZSobol,
        spp: 16,
        seed: 3,
        samples: 5..10,
        region: part.region,
    }));
}

#[test]
fn merge_refuses_parts_of_other_renders_and_bad_sets() {
    let d = dir("refuse");
    let sc = scene(&d, 4, (20, 12));
    let part = |name: &str, extra: &[&str]| {
        let p = d.join(format!("{name}.exr"));
        let mut a = vec!["render", s(&sc), "-o", s(&p), "-q"];
        a.extend_from_slice(extra);
        ok(&a);
        p
    };
    let p1 = part("p1", &["--pass", "1/2"]);
    let p2 = part("p2", &["--pass", "2/2"]);
    let out = d.join("out.exr");
    let merge = |parts: &[&Path]| {
        let mut a = vec!["merge"];
        a.extend(parts.iter().map(|p| s(p)));
        a.extend(["-o", s(&out)]);
        fails(&a)
    };
    let seed = part("seed", &["--pass", "2/2", "--seed", "9"]);
    let e = merge(&[&p1, &seed]);
    assert!(e.contains("seed.exr") && e.contains("its seed is 9"), "{e}");
    let spp = part("spp", &["--pass", "2/2", "--spp", "8"]);
    let e = merge(&[&p1, &spp]);
    assert!(e.contains("sample count is 8"), "{e}");
    let define = part("define", &["--pass", "2/2", "-D", "r=0.4"]);
    let e = merge(&[&p1, &define]);
    assert!(e.contains("scene identity"), "{e}");
    let e = merge(&[&p1]);
    assert!(e.contains("no part holds samples 2..4"), "{e}");
    let e = merge(&[&p1, &p2, &p2]);
    assert!(e.contains("both hold samples 2..4"), "{e}");
    let single = d.join("single.exr");
    ok(&["render", s(&sc), "-o", s(&single), "-q"]);
    let e = merge(&[&p1, &single]);
    assert!(
        e.contains("single.exr is a finished image, not a part"),
        "{e}"
    );
    // an edited scene: another identity, even with the same options
    std::fs::write(&sc, std::fs::read_to_string(&sc).unwrap() + "\n").unwrap();
    let edited = part("edited", &["--pass", "2/2"]);
    let e = merge(&[&p1, &edited]);
    assert!(
        e.contains("edited.exr") && e.contains("scene identity"),
        "{e}"
    );
    assert!(!out.exists(), "nothing is written when merge refuses");
    // merge never writes a file it reads
    let e = fails(&["merge", s(&p1), s(&p2), "-o", s(&p2)]);
    assert!(
        e.contains("refusing to write") && e.contains("a part"),
        "{e}"
    );
    // splits that cannot be made
    let e = fails(&["render", s(&sc), "--pass", "5/8", "-o", s(&out)]);
    assert!(e.contains("at most 4 passes"), "{e}");
    let e = fails(&["render", s(&sc), "--pass", "1/2", "-o", s(&d.join("p.png"))]);
    assert!(e.contains("a part of a split render is an EXR"), "{e}");
    let e = fails(&["render", s(&sc), "--crop", "10,0,20,4", "-o", s(&out)]);
    assert!(e.contains("not inside the film's crop window"), "{e}");
    let o = Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .args(["render", s(&sc), "--pass", "auto", "-o", s(&out)])
        .env_remove("SLURM_ARRAY_TASK_ID")
        .env_remove("JOB_COMPLETION_INDEX")
        .output()
        .unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(
        !o.status.success() && e.contains("SLURM_ARRAY_TASK_ID"),
        "{e}"
    );
}

#[test]
fn slurm_and_kubernetes_task_indices_choose_the_share() {
    let d = dir("auto");
    let sc = scene(&d, 4, (16, 10));
    let run = |env: &[(&str, &str)], out: &Path| {
        let o = Command::new(env!("CARGO_BIN_EXE_fabricgen"))
            .args(["render", s(&sc), "--pass", "auto", "-o", s(out)])
            .env_remove("SLURM_ARRAY_TASK_ID")
            .env_remove("JOB_COMPLETION_INDEX")
            .envs(env.iter().copied())
            .output()
            .unwrap();
        let err = String::from_utf8_lossy(&o.stderr).into_owned();
        assert!(o.status.success(), "{err}");
        let Contents::Part(p, _) = render_file::read(out).unwrap().contents else {
            panic!("a part")
        };
        (p.samples, err)
    };
    let slurm = [
        ("SLURM_ARRAY_TASK_ID", "2"),
        ("SLURM_ARRAY_TASK_MIN", "1"),
        ("SLURM_ARRAY_TASK_COUNT", "2"),
    ];
    let (samples, err) = run(&slurm, &d.join("slurm.exr"));
    assert_eq!(samples, 2..4);
    assert!(
        err.contains("--pass 2/2 (from Slurm array task 2)"),
        "{err}"
    );
    let k8s = [("JOB_COMPLETION_INDEX", "0"), ("FABRICGEN_TASK_COUNT", "4")];
    let (samples, _) = run(&k8s, &d.join("k8s.exr"));
    assert_eq!(samples, 0..1);
}

/// Starts a render, waits for its first checkpoint, sends `signal`; returns
/// the exit status, or `None` when the render finished first (too fast).
fn interrupt(args: &[&str], state: &Path, signal: &str) -> Option<(Option<i32>, String)> {
    let _ = std::fs::remove_file(state);
    let mut child = Command::new(env!("CARGO_BIN_EXE_fabricgen"))
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let start = Instant::now();
    while !state.exists() {
        if let Some(status) = child.try_wait().unwrap() {
            panic!("the render ended before its first checkpoint: {status}");
        }
        assert!(start.elapsed() < Duration::from_secs(120), "no checkpoint");
        std::thread::sleep(Duration::from_millis(5));
    }
    let kill = Command::new("kill")
        .args([&format!("-{signal}"), &child.id().to_string()])
        .status()
        .unwrap();
    assert!(kill.success());
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr).into_owned();
    if out.status.success() {
        return None;
    }
    Some((out.status.code(), err))
}

#[test]
fn interrupted_and_killed_renders_resume_to_the_same_file() {
    let d = dir("resume");
    // long enough that a signal lands during the render on any machine:
    // on a fast one the spp is raised and the render tried again
    for spp in [256u32, 1024, 4096] {
        let sc = scene(&d, spp, (32, 24));
        let single = d.join("single.exr");
        ok(&["render", s(&sc), "-o", s(&single), "-q", "-t", "1"]);
        let mut too_fast = false;
        for (signal, code) in [("INT", Some(130)), ("TERM", Some(143)), ("KILL", None)] {
            let out = d.join(format!("{signal}.exr"));
            let args = [
                "render",
                s(&sc),
                "-o",
                s(&out),
                "-t",
                "1",
                "--checkpoint-every",
                "0.0005",
            ];
            let Some((status, err)) = interrupt(&args, &out, signal) else {
                too_fast = true;
                break;
            };
            assert_eq!(status, code, "SIG{signal}: {err}");
            let f = render_file::read(&out).unwrap();
            let Contents::Part(part, state) = f.contents else {
                panic!("SIG{signal}: the state is a part")
            };
            assert_eq!(part.samples, 0..spp);
            let total = 32 * 24 * spp as u64;
            assert!(state.samples_done() < total, "SIG{signal}: not complete");
            if signal != "KILL" {
                assert!(
                    err.contains("interrupted: wrote")
                        && err.contains(&format!("of {total} samples")),
                    "{err}"
                );
            }
            // resume in place, to the full count: the same bytes
            let e = ok(&[
                "render",
                s(&sc),
                "-o",
                s(&out),
                "--resume",
                s(&out),
                "-t",
                "2",
            ]);
            assert!(e.contains("resuming with"), "{e}");
            assert_eq!(bytes(&out), bytes(&single), "SIG{signal}: resumed");
        }
        if too_fast {
            continue;
        }
        // resume refuses another render's state
        let cut = d.join("cut.exr");
        let cut_is_part = interrupt(
            &[
                "render",
                s(&sc),
                "-o",
                s(&cut),
                "-t",
                "1",
                "--checkpoint-every",
                "0.0005",
            ],
            &cut,
            "INT",
        )
        .is_some();
        let e = fails(&[
            "render",
            s(&sc),
            "--seed",
            "4",
            "--resume",
            s(&cut),
            "-o",
            s(&d.join("x.exr")),
        ]);
        assert!(
            e.contains("is not a state of this render: its seed is 0"),
            "{e}"
        );
        if cut_is_part {
            let e = fails(&[
                "render",
                s(&sc),
                "--pass",
                "1/2",
                "--resume",
                s(&cut),
                "-o",
                s(&d.join("x.exr")),
            ]);
            assert!(e.contains("give it the same --pass"), "{e}");
        }
        let e = fails(&[
            "render",
            s(&sc),
            "--resume",
            s(&single),
            "-o",
            s(&d.join("x.exr")),
        ]);
        assert!(e.contains("is a finished image"), "{e}");
        return;
    }
    panic!("every render finished before a signal could interrupt it");
}
