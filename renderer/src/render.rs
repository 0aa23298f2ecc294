//! The render loop: which samples of which pixels are rendered, in rounds
//! of tiles, with exact sums that make every split of the work give the
//! same image, bit for bit.
//!
//! # The determinism contract
//! Sample `s` of pixel `p` is a pure function of `(seed, p, s)`: every
//! sampler is seeded per pixel *and* per sample ([`crate::sampler`]), the
//! camera ray and the path depend only on that sampler, and the pixel's
//! film position is the pixel's own. Its splats are added to exact
//! fixed-point sums ([`crate::film::exact`]), where the order of addition
//! cannot change the result. Hence the image depends on the *set* of
//! `(p, s)` rendered and on nothing else: not on the thread count, the tile
//! order, how the samples are split into passes (`render --pass K/N`) or
//! the pixels into regions (`--tile K/N`, `--crop`), nor on whether the
//! render was interrupted and resumed. A single render of `spp` samples is
//! **defined** as the sum over all `(p, s)` with `s < spp`; `merge` of parts
//! that together cover each pixel's `0..spp` exactly once adds the same
//! integers and so gives the same bits. This holds for every sampler
//! (none needs the samples of a pixel in sequence; the sample count that
//! shapes the stratified samplers' point sets is the *total* `spp` of the
//! [`Job`], not the share's).
//!
//! # Work units
//! A [`Job`] names its share of each pixel's sample indices
//! ([`Job::samples`]) and its pixels ([`Job::region`], crop-relative). The
//! region is cut into [`TILE_SIZE`] tiles; the samples into rounds of
//! [`ROUND_SPP`] indices. Round after round, every tile renders its pixels'
//! next indices in parallel (rayon), then adds its sums to the state under
//! a lock and records the samples done per pixel ([`RenderState::done`]).
//! A stop request ([`Control::stop`], e.g. Ctrl-C) lets the units in flight
//! finish and starts no more, so the state always holds whole samples and
//! says which; a [`Control::checkpoint`] callback receives a consistent copy
//! of the state at most once per interval.

use crate::film::exact::{self, Sums};
use crate::film::{Rect, Tile};
use crate::image::Image;
use crate::sampler::{AnySampler, Sampler, SamplerKind};
use crate::scene::Scene;
use glam::Vec2;
use rayon::prelude::*;
use std::ops::Range;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Tile edge in pixels.
pub const TILE_SIZE: u32 = 16;

/// Sample indices per pixel rendered by one work unit (one tile, one round).
pub const ROUND_SPP: u32 = 8;

/// What to render: a share of the samples of a region of pixels.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Job {
    /// The sampler.
    pub kind: SamplerKind,
    /// Samples per pixel of the whole render, already rounded as `kind`
    /// requires ([`SamplerKind::sample_count`]).
    pub spp: u32,
    /// Sampler seed.
    pub seed: u64,
    /// The sample indices rendered in every pixel of the region, within `0..spp`.
    pub samples: Range<u32>,
    /// The pixels whose samples are rendered, crop-relative.
    pub region: Rect,
}

impl Job {
    /// Every sample of every pixel of `scene`'s crop window: `spp` is rounded for `kind`.
    pub fn full(scene: &Scene, kind: SamplerKind, spp: u32, seed: u64) -> Self {
        let spp = kind.sample_count(spp);
        Self {
            kind,
            spp,
            seed,
            samples: 0..spp,
            region: scene.film.crop_rect(),
        }
    }

    /// Samples per pixel of this job's share.
    pub fn share(&self) -> u32 {
        self.samples.end - self.samples.start
    }

    /// Why this job does not fit `scene` (region outside the crop window,
    /// samples outside `0..spp`, a count the sampler would round), or `None`.
    pub fn check(&self, scene: &Scene) -> Option<String> {
        if self.kind.sample_count(self.spp) != self.spp {
            return Some(format!(
                "{} samples per pixel is not a count the {} sampler renders",
                self.spp,
                self.kind.name()
            ));
        }
        if self.samples.start >= self.samples.end || self.samples.end > self.spp {
            return Some(format!(
                "the samples {}..{} are not a non-empty share of 0..{}",
                self.samples.start, self.samples.end, self.spp
            ));
        }
        if self.region.is_empty() || !scene.film.crop_rect().contains(&self.region) {
            return Some(format!(
                "the region {:?} is not inside the {}×{} crop window",
                self.region, scene.film.crop_size.0, scene.film.crop_size.1
            ));
        }
        None
    }
}

/// How far a job has come: the exact sums over its window and the samples
/// done in each pixel of its region.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderState {
    /// The pixels the region's samples splat into ([`crate::film::Film::window`]).
    pub window: Rect,
    /// The region whose samples are rendered.
    pub region: Rect,
    /// Row-major sums of the window.
    pub sums: Vec<Sums>,
    /// Row-major over the region: pixel `p` has its samples
    /// `samples.start .. samples.start + done[p]` in the sums.
    pub done: Vec<u32>,
}

impl RenderState {
    /// Nothing rendered yet.
    pub fn new(scene: &Scene, job: &Job) -> Self {
        let window = scene.film.window(&job.region);
        Self {
            window,
            region: job.region,
            sums: vec![[0; 4]; window.area() as usize],
            done: vec![0; job.region.area() as usize],
        }
    }

    /// Samples done over all pixels.
    pub fn samples_done(&self) -> u64 {
        self.done.iter().map(|&d| d as u64).sum()
    }

    /// The fewest and the most samples done in a pixel.
    pub fn done_range(&self) -> (u32, u32) {
        let min = self.done.iter().copied().min().unwrap_or(0);
        let max = self.done.iter().copied().max().unwrap_or(0);
        (min, max)
    }

    /// Whether every pixel has all of `job`'s samples.
    pub fn is_complete(&self, job: &Job) -> bool {
        self.done.iter().all(|&d| d == job.share())
    }

    /// Why this state cannot continue `job` on `scene` (another window,
    /// region or size, or more samples done than the job has), or `None`.
    pub fn check(&self, scene: &Scene, job: &Job) -> Option<String> {
        let window = scene.film.window(&job.region);
        if self.region != job.region || self.window != window {
            return Some(format!(
                "it renders the region {:?} (window {:?}), this command the region {:?} (window {:?})",
                self.region, self.window, job.region, window
            ));
        }
        if self.sums.len() as u64 != window.area() || self.done.len() as u64 != job.region.area() {
            return Some("its buffers do not match its window".into());
        }
        if let Some(&d) = self.done.iter().find(|&&d| d > job.share()) {
            return Some(format!(
                "a pixel has {d} samples done, more than the {} of this share",
                job.share()
            ));
        }
        None
    }

    /// The developed image of the window: `Σ w·L / Σ w` per pixel.
    pub fn develop(&self) -> Image {
        crate::film::develop(&self.sums, &self.window)
    }

    /// Pixels whose sums came near the exact range ([`exact::is_saturated`]).
    pub fn saturated_pixels(&self) -> usize {
        self.sums.iter().filter(|s| exact::is_saturated(s)).count()
    }
}

/// A checkpoint callback and its interval.
pub struct Checkpoint<'a> {
    /// At most one call per interval.
    pub every: Duration,
    /// Receives a consistent copy of the state.
    pub write: &'a (dyn Fn(&RenderState) + Sync),
}

/// How the caller steers a render.
#[derive(Default)]
pub struct Control<'a> {
    /// When set, the units in flight finish and no other starts.
    pub stop: Option<&'a AtomicBool>,
    /// Called with the number of samples finished since the last call.
    pub progress: Option<&'a (dyn Fn(u64) + Sync)>,
    /// Periodic checkpoints.
    pub checkpoint: Option<Checkpoint<'a>>,
    /// Counts the radiance channels clamped to the exact range
    /// ([`crate::film::exact::radiance`]).
    pub clamped: Option<&'a std::sync::atomic::AtomicU64>,
}

/// Renders `scene` with its own sampler kind at `spp` samples per pixel
/// (rounded as that sampler requires, see [`SamplerKind::sample_count`])
/// with `seed`; `progress` is called with the number of samples finished
/// since the last call.
pub fn render(scene: &Scene, spp: u32, seed: u64, progress: &(dyn Fn(u64) + Sync)) -> Image {
    render_with(scene, scene.sampler.kind, spp, seed, progress)
}

/// [`render`] with the sampler `kind` instead of the scene's.
pub fn render_with(
    scene: &Scene,
    kind: SamplerKind,
    spp: u32,
    seed: u64,
    progress: &(dyn Fn(u64) + Sync),
) -> Image {
    let job = Job::full(scene, kind, spp, seed);
    let control = Control {
        progress: Some(progress),
        ..Control::default()
    };
    run(scene, &job, RenderState::new(scene, &job), &control).develop()
}

/// Continues `state` of `job` until every pixel has its share of samples
/// or a stop is requested; returns the state reached.
///
/// # Panics
/// If `job` or `state` does not fit `scene` ([`Job::check`],
/// [`RenderState::check`]): callers check them first.
pub fn run(scene: &Scene, job: &Job, state: RenderState, control: &Control) -> RenderState {
    if let Some(e) = job.check(scene).or_else(|| state.check(scene, job)) {
        panic!("render::run: {e}");
    }
    let film = &scene.film;
    let prototype = AnySampler::new(job.kind, job.spp, job.seed, (film.width, film.height));
    let needs_lens = scene.camera.needs_lens_sample();
    let tiles = job.region.tiles(TILE_SIZE);
    let (lowest, _) = state.done_range();
    let state = Mutex::new(state);
    let stopped = || control.stop.is_some_and(|s| s.load(Ordering::Relaxed));
    let next_checkpoint = Mutex::new(
        control
            .checkpoint
            .as_ref()
            .map(|c| Instant::now() + c.every),
    );
    let mut round_start = job.samples.start + lowest / ROUND_SPP * ROUND_SPP;
    while round_start < job.samples.end && !stopped() {
        let round_end = (round_start + ROUND_SPP).min(job.samples.end);
        tiles.par_iter().for_each(|&rect| {
            if stopped() {
                return;
            }
            // each pixel continues from its own count (a resumed state may be uneven)
            let from: Vec<u32> = {
                let s = state.lock().unwrap_or_else(|e| e.into_inner());
                (rect.y..rect.y + rect.h)
                    .flat_map(|y| (rect.x..rect.x + rect.w).map(move |x| (x, y)))
                    .map(|(x, y)| job.samples.start + s.done[job.region.index(x, y)])
                    .collect()
            };
            if from.iter().all(|&f| f >= round_end) {
                return;
            }
            let mut tile = Tile::new(rect, film.filter);
            let mut sampler = prototype.clone();
            let mut count = 0u64;
            let mut k = 0;
            for py in rect.y..rect.y + rect.h {
                for px in rect.x..rect.x + rect.w {
                    let fx = px + film.crop_offset.0;
                    let fy = py + film.crop_offset.1;
                    let pixel = fy as u64 * film.width as u64 + fx as u64;
                    let first = from[k];
                    k += 1;
                    for s in first..round_end.max(first) {
                        sampler.start(pixel, s);
                        let jitter = sampler.next_2d();
                        let film_pos = Vec2::new(fx as f32, fy as f32) + jitter;
                        // Mitsuba draws the aperture sample only for cameras with a lens
                        let lens = if needs_lens {
                            sampler.next_2d()
                        } else {
                            Vec2::splat(0.5)
                        };
                        let ray = scene.camera.generate_ray(film_pos, lens);
                        let l = scene.integrator.li(scene, ray, &mut sampler);
                        tile.put(px as f32 + jitter.x, py as f32 + jitter.y, l);
                        count += 1;
                    }
                }
            }
            let snapshot = {
                let mut s = state.lock().unwrap_or_else(|e| e.into_inner());
                let window = s.window;
                tile.merge_into(&mut s.sums, &window);
                for py in rect.y..rect.y + rect.h {
                    for px in rect.x..rect.x + rect.w {
                        let d = &mut s.done[job.region.index(px, py)];
                        *d = (*d).max(round_end - job.samples.start);
                    }
                }
                let mut next = next_checkpoint.lock().unwrap_or_else(|e| e.into_inner());
                match (*next, &control.checkpoint) {
                    (Some(t), Some(c)) if Instant::now() >= t => {
                        // the next deadline counts from now, so a slow write cannot queue up
                        *next = Some(Instant::now() + c.every);
                        Some(s.clone())
                    }
                    _ => None,
                }
            };
            if let (Some(snap), Some(c)) = (snapshot, &control.checkpoint) {
                (c.write)(&snap);
            }
            if let Some(p) = control.progress {
                p(count);
            }
            if let Some(c) = control.clamped {
                c.fetch_add(tile.rounding.clamped, Ordering::Relaxed);
            }
        });
        round_start = round_end;
    }
    state.into_inner().unwrap_or_else(|e| e.into_inner())
}

#[cfg(test)]
mod tests;
