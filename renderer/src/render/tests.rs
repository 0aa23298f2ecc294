//! The determinism contract of [`super`], tested: any split of the samples
//! or the pixels, any interruption, merges to the single render's bits.

use super::*;
use crate::merge::{self, Part};
use crate::render_file::PartInfo;
use std::sync::atomic::AtomicU64;

/// A small scene with a Gaussian filter (a 2-pixel border, so splats cross
/// tile and region seams) and a film that is no multiple of the tile size.
fn scene() -> Scene {
    let xml = r#"<scene version="3.0.0">
    <integrator type="path"><integer name="max_depth" value="3"/></integrator>
    <sensor type="perspective"><float name="fov" value="40"/>
        <transform name="to_world"><lookat origin="0, 2, 4" target="0, 0.3, 0" up="0, 1, 0"/></transform>
        <film type="hdrfilm"><integer name="width" value="37"/><integer name="height" value="29"/>
            <rfilter type="gaussian"/></film>
    </sensor>
    <shape type="disk"><transform name="to_world"><scale x="0.6" y="0.3"/><rotate x="1" angle="90"/><translate y="2"/></transform>
        <emitter type="area"><rgb name="radiance" value="8"/></emitter></shape>
    <shape type="rectangle"><transform name="to_world"><scale value="2"/><rotate x="1" angle="-90"/></transform></shape>
    <shape type="sphere"><point name="center" x="0" y="0.5" z="0"/><float name="radius" value="0.5"/>
        <bsdf type="roughconductor"/></shape>
</scene>"#;
    crate::loader::load_scene_str(xml, "split.xml".as_ref(), &[])
        .unwrap()
        .scene
}

fn kinds() -> Vec<SamplerKind> {
    let mut k: Vec<SamplerKind> = SamplerKind::NAMES
        .iter()
        .map(|n| SamplerKind::from_name(n).unwrap())
        .collect();
    k.push(SamplerKind::Stratified { jitter: false });
    k
}

fn part(scene: &Scene, full: &Job, samples: Range<u32>, region: Rect) -> (PartInfo, RenderState) {
    let job = Job {
        samples: samples.clone(),
        region,
        ..full.clone()
    };
    let state = run(
        scene,
        &job,
        RenderState::new(scene, &job),
        &Control::default(),
    );
    assert!(state.is_complete(&job));
    (PartInfo { samples, region }, state)
}

fn merged(
    scene: &Scene,
    full: &Job,
    parts: &[(PartInfo, RenderState)],
) -> Result<Vec<Sums>, String> {
    let list: Vec<Part> = parts
        .iter()
        .enumerate()
        .map(|(i, (p, s))| Part {
            name: format!("part{i}"),
            part: p,
            state: s,
        })
        .collect();
    merge::merge(scene.film.crop_size, full.spp, &list).map_err(|e| e.0)
}

fn bits(img: &Image) -> Vec<[u32; 3]> {
    img.pixels
        .iter()
        .map(|p| p.to_array().map(f32::to_bits))
        .collect()
}

#[test]
fn passes_and_tiles_merge_to_the_single_render_for_every_sampler() {
    let scene = scene();
    let (w, h) = scene.film.crop_size;
    for kind in kinds() {
        let full = Job::full(&scene, kind, 16, 9);
        let n = full.spp;
        let single = run(
            &scene,
            &full,
            RenderState::new(&scene, &full),
            &Control::default(),
        );
        let image = single.develop();
        let all = Rect::new(0, 0, w, h);

        // samples split in three uneven passes
        let a = n / 3;
        let passes: Vec<_> = [0..a, a..a + 1, a + 1..n]
            .into_iter()
            .map(|s| part(&scene, &full, s, all))
            .collect();
        let m = merged(&scene, &full, &passes).unwrap();
        assert!(m == single.sums, "{}: passes", kind.name());
        assert_eq!(
            bits(&merge::develop((w, h), &m)),
            bits(&image),
            "{}",
            kind.name()
        );

        // pixels split in a band and two boxes whose seams cut tiles, the
        // band's samples split again
        let top = 11;
        let left = 21;
        let parts = vec![
            part(&scene, &full, 0..n / 2, Rect::new(0, 0, w, top)),
            part(&scene, &full, n / 2..n, Rect::new(0, 0, w, top)),
            part(&scene, &full, 0..n, Rect::new(0, top, left, h - top)),
            part(&scene, &full, 0..n, Rect::new(left, top, w - left, h - top)),
        ];
        let m = merged(&scene, &full, &parts).unwrap();
        assert!(m == single.sums, "{}: tiles", kind.name());

        // the comparison can fail: a pass of another seed differs
        let other = Job {
            seed: 10,
            ..full.clone()
        };
        let mut wrong = passes.clone();
        wrong[1] = part(&scene, &other, a..a + 1, all);
        assert!(merged(&scene, &full, &wrong).unwrap() != single.sums);
    }
}

#[test]
fn float_sums_would_depend_on_the_split() {
    // Why the sums are exact: the sample-weighted mean of two passes'
    // float images is not, bit for bit, the single render.
    let scene = scene();
    let full = Job::full(&scene, SamplerKind::Independent, 12, 1);
    let all = scene.film.crop_rect();
    let single = run(
        &scene,
        &full,
        RenderState::new(&scene, &full),
        &Control::default(),
    )
    .develop();
    let (_, a) = part(&scene, &full, 0..5, all);
    let (_, b) = part(&scene, &full, 5..12, all);
    let (a, b) = (a.develop(), b.develop());
    let mean: Vec<[u32; 3]> = a
        .pixels
        .iter()
        .zip(&b.pixels)
        .map(|(x, y)| ((*x * 5.0 + *y * 7.0) / 12.0).to_array().map(f32::to_bits))
        .collect();
    let same = mean
        .iter()
        .zip(bits(&single))
        .filter(|(m, s)| **m == *s)
        .count();
    assert!(
        same < mean.len(),
        "every float mean matched the single render"
    );
}

#[test]
fn merge_refuses_gaps_overlaps_and_incomplete_parts() {
    let scene = scene();
    let full = Job::full(&scene, SamplerKind::ZSobol, 8, 0);
    let all = scene.film.crop_rect();
    let p0 = part(&scene, &full, 0..4, all);
    let p1 = part(&scene, &full, 4..8, all);
    let e = merged(&scene, &full, std::slice::from_ref(&p0)).unwrap_err();
    assert!(e.contains("no part holds samples 4..8"), "{e}");
    let e = merged(&scene, &full, &[p0.clone(), p1.clone(), p1.clone()]).unwrap_err();
    assert!(e.contains("part1 and part2 both hold samples 4..8"), "{e}");
    let half = part(&scene, &full, 4..8, Rect::new(0, 0, all.w, 10));
    let e = merged(&scene, &full, &[p0.clone(), half]).unwrap_err();
    assert!(
        e.contains("no part holds samples 4..8 of pixels 0..37 × 10..29"),
        "{e}"
    );
    let mut cut = p1.clone();
    cut.1.done[17] = 3;
    let e = merged(&scene, &full, &[p0, cut]).unwrap_err();
    assert!(
        e.contains("part1 is incomplete: pixel (17, 0) has 3 of its 4 samples"),
        "{e}"
    );
}

#[test]
fn interrupted_and_checkpointed_renders_resume_to_the_same_bits() {
    let scene = scene();
    for kind in kinds() {
        let full = Job::full(&scene, kind, 20, 4);
        let single = run(
            &scene,
            &full,
            RenderState::new(&scene, &full),
            &Control::default(),
        );

        // stop in the middle of a round: the tiles finished so far keep
        // their samples, the others have fewer
        let stop = AtomicBool::new(false);
        let done = AtomicU64::new(0);
        let total = scene.film.crop_rect().area() * full.spp as u64;
        let progress = |n: u64| {
            if done.fetch_add(n, Ordering::Relaxed) + n > total / 2 {
                stop.store(true, Ordering::Relaxed);
            }
        };
        let snapshots = Mutex::new(Vec::new());
        let keep = |s: &RenderState| snapshots.lock().unwrap().push(s.clone());
        let control = Control {
            stop: Some(&stop),
            progress: Some(&progress),
            checkpoint: Some(Checkpoint {
                every: Duration::ZERO,
                write: &keep,
            }),
            clamped: None,
        };
        let cut = run(&scene, &full, RenderState::new(&scene, &full), &control);
        assert!(!cut.is_complete(&full), "{}", kind.name());
        assert!(cut.samples_done() >= total / 2 && cut.samples_done() < total);
        let resumed = run(&scene, &full, cut, &Control::default());
        assert!(resumed.is_complete(&full));
        assert!(resumed == single, "{}: resumed", kind.name());

        // every checkpoint is a consistent state that resumes to the same bits
        let snaps = snapshots.into_inner().unwrap();
        assert!(
            snaps.len() >= 3,
            "{}: {} checkpoints",
            kind.name(),
            snaps.len()
        );
        for s in [&snaps[0], &snaps[snaps.len() / 2], &snaps[snaps.len() - 1]] {
            assert!(!s.is_complete(&full) || s == &single);
            let r = run(&scene, &full, s.clone(), &Control::default());
            assert!(r == single, "{}: from a checkpoint", kind.name());
        }
    }
}

#[test]
fn a_constant_scene_develops_to_its_radiance_exactly_enough() {
    // Independent check of the exact sums' development: a white furnace
    // (constant environment, no shapes) is the environment's radiance in
    // every pixel, whatever the filter weights.
    let xml = r#"<scene version="3.0.0">
    <sensor type="perspective"><film type="hdrfilm"><integer name="width" value="19"/><integer name="height" value="7"/>
        <rfilter type="tent"/></film></sensor>
    <emitter type="constant"><rgb name="radiance" value="0.25, 1.5, 3"/></emitter>
</scene>"#;
    let s = crate::loader::load_scene_str(xml, "furnace.xml".as_ref(), &[])
        .unwrap()
        .scene;
    let img = render_with(&s, SamplerKind::Independent, 5, 0, &|_| {});
    for p in &img.pixels {
        assert!(
            (*p - glam::Vec3::new(0.25, 1.5, 3.0)).abs().max_element() < 1e-6,
            "{p}"
        );
    }
}
