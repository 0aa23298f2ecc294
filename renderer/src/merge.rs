//! Merging the parts of a split render (`fabricgen merge`).
//!
//! Parts are accepted only when they belong to one render (the same
//! [`RenderInfo`]: identity, sampler, sample count and seed, and the same
//! crop window), each is complete, and together they cover every pixel's
//! sample indices `0..spp` exactly once: cut the crop window along every
//! region edge; in each cell the parts whose region holds it, sorted by
//! their first sample, must chain `0..a, a..b, …, ..spp` with no gap and no
//! overlap. Then their exact sums are added where their windows overlap
//! ([`crate::film::exact`]) — the same integers, in another order, that a
//! single render adds — and developed. Parts may split samples
//! (`--pass`), pixels (`--tile`, `--crop`) or both at once.

use crate::film::exact::{self, Sums};
use crate::film::Rect;
use crate::image::Image;
use crate::render::RenderState;
use crate::render_file::{sampler_text, PartInfo, RenderInfo};

/// One part, named for messages.
pub struct Part<'a> {
    /// The file it came from.
    pub name: String,
    /// Its share.
    pub part: &'a PartInfo,
    /// Its sums.
    pub state: &'a RenderState,
}

/// Why parts cannot be merged.
#[derive(Debug, thiserror::Error)]
#[error("{0}")]
pub struct MergeError(pub String);

/// Checks that `infos` (one per part, with its crop window) describe one
/// render; returns the first part's.
pub fn same_render<'a>(
    parts: &[(&str, &'a RenderInfo, (u32, u32))],
) -> Result<(&'a RenderInfo, (u32, u32)), MergeError> {
    let Some(&(first_name, first, crop)) = parts.first() else {
        return Err(MergeError("no parts to merge".into()));
    };
    for &(name, info, c) in &parts[1..] {
        let differ = |what: &str, a: String, b: String| {
            MergeError(format!(
                "{name} is not a part of the render {first_name} belongs to: its {what} is {b}, {first_name}'s is {a}"
            ))
        };
        if c != crop {
            return Err(differ(
                "crop window",
                format!("{}×{}", crop.0, crop.1),
                format!("{}×{}", c.0, c.1),
            ));
        }
        if info.sampler != first.sampler {
            return Err(differ(
                "sampler",
                sampler_text(first.sampler),
                sampler_text(info.sampler),
            ));
        }
        if info.spp != first.spp {
            return Err(differ(
                "sample count",
                first.spp.to_string(),
                info.spp.to_string(),
            ));
        }
        if info.seed != first.seed {
            return Err(differ(
                "seed",
                first.seed.to_string(),
                info.seed.to_string(),
            ));
        }
        if info.identity != first.identity {
            return Err(differ(
                "scene identity (the scene, its includes or assets, the -D defines or the program version differ)",
                first.identity.clone(),
                info.identity.clone(),
            ));
        }
    }
    Ok((first, crop))
}

/// Adds the parts' sums over the crop window `crop` after checking that
/// they cover each pixel's `0..spp` exactly once; returns the sums.
pub fn merge(crop: (u32, u32), spp: u32, parts: &[Part]) -> Result<Vec<Sums>, MergeError> {
    let full = Rect::new(0, 0, crop.0, crop.1);
    for p in parts {
        if !full.contains(&p.state.window) || !p.state.window.contains(&p.part.region) {
            return Err(MergeError(format!(
                "{}: its window does not fit the {}×{} crop window",
                p.name, crop.0, crop.1
            )));
        }
        let share = p.part.samples.end - p.part.samples.start;
        if let Some(i) = p.state.done.iter().position(|&d| d != share) {
            let r = p.part.region;
            let (x, y) = (r.x + i as u32 % r.w, r.y + i as u32 / r.w);
            return Err(MergeError(format!(
                "{} is incomplete: pixel ({x}, {y}) has {} of its {share} samples ({} of {} in all); \
                 finish it with `fabricgen render … --resume {}` first",
                p.name,
                p.state.done[i],
                p.state.samples_done(),
                r.area() * share as u64,
                p.name
            )));
        }
    }
    check_cover(full, spp, parts)?;
    let mut acc = vec![[0i128; 4]; full.area() as usize];
    for p in parts {
        let w = p.state.window;
        for y in w.y..w.y + w.h {
            for x in w.x..w.x + w.w {
                exact::add(&mut acc[full.index(x, y)], &p.state.sums[w.index(x, y)]);
            }
        }
    }
    Ok(acc)
}

/// The developed crop window of merged sums.
pub fn develop(crop: (u32, u32), sums: &[Sums]) -> Image {
    crate::film::develop(sums, &Rect::new(0, 0, crop.0, crop.1))
}

fn check_cover(full: Rect, spp: u32, parts: &[Part]) -> Result<(), MergeError> {
    let mut xs = vec![full.x, full.x + full.w];
    let mut ys = vec![full.y, full.y + full.h];
    for p in parts {
        let r = p.part.region;
        xs.extend([r.x, r.x + r.w]);
        ys.extend([r.y, r.y + r.h]);
    }
    xs.sort_unstable();
    xs.dedup();
    ys.sort_unstable();
    ys.dedup();
    for yy in ys.windows(2) {
        for xx in xs.windows(2) {
            let cell = Rect::new(xx[0], yy[0], xx[1] - xx[0], yy[1] - yy[0]);
            let mut here: Vec<&Part> = parts
                .iter()
                .filter(|p| p.part.region.contains(&cell))
                .collect();
            here.sort_by_key(|p| (p.part.samples.start, p.part.samples.end));
            let at = format!(
                "pixels {}..{} × {}..{}",
                cell.x,
                cell.x + cell.w,
                cell.y,
                cell.y + cell.h
            );
            let mut next = 0u32;
            let mut last: Option<&Part> = None;
            for p in here {
                let s = &p.part.samples;
                if s.start < next {
                    return Err(MergeError(format!(
                        "{} and {} both hold samples {}..{} of {at}: a part given twice, or parts of different splits",
                        last.map(|l| l.name.as_str()).unwrap_or("?"),
                        p.name,
                        s.start,
                        next.min(s.end)
                    )));
                }
                if s.start > next {
                    return Err(MergeError(format!(
                        "no part holds samples {next}..{} of {at}",
                        s.start
                    )));
                }
                next = s.end;
                last = Some(p);
            }
            if next < spp {
                return Err(MergeError(format!(
                    "no part holds samples {next}..{spp} of {at}"
                )));
            }
        }
    }
    Ok(())
}
