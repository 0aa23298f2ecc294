//! The render loop: tiles of the crop window rendered in parallel (rayon),
//! each pixel with its own sampler stream, tiles merged in a fixed order.
//! The same seed therefore gives the same image, bit for bit, for any
//! number of threads. The sampler is an [`AnySampler`] of the scene's
//! [`SamplerKind`] ([`render`]) or of one the caller picks
//! ([`render_with`], e.g. `fabricgen render --sampler zsobol`).

use crate::film::Tile;
use crate::image::Image;
use crate::sampler::{AnySampler, Sampler, SamplerKind};
use crate::scene::Scene;
use glam::Vec2;
use rayon::prelude::*;

/// Tile edge in pixels.
pub const TILE_SIZE: u32 = 16;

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
    let film = &scene.film;
    let spp = kind.sample_count(spp);
    let prototype = AnySampler::new(kind, spp, seed, (film.width, film.height));
    let needs_lens = scene.camera.needs_lens_sample();
    let tiles: Vec<Tile> = film
        .tiles(TILE_SIZE)
        .into_par_iter()
        .map(|(x, y, w, h)| {
            let mut tile = Tile::new(x, y, w, h, film.filter);
            let mut sampler = prototype.clone();
            for py in y..y + h {
                for px in x..x + w {
                    let fx = px + film.crop_offset.0;
                    let fy = py + film.crop_offset.1;
                    let pixel = fy as u64 * film.width as u64 + fx as u64;
                    for s in 0..spp {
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
                    }
                }
            }
            progress(w as u64 * h as u64 * spp as u64);
            tile
        })
        .collect();
    film.develop(&tiles)
}
