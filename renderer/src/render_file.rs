//! The OpenEXR files a render writes: what they hold, byte-deterministic.
//!
//! # Finished images
//! Channels `R`, `G`, `B` (float32, linear), data window = display window =
//! the crop window, ZIP compression in blocks of 16 scan lines written in
//! increasing order, and one text attribute `fabricgen` ([`RenderInfo`]):
//!
//! ```text
//! format: fabricgen-render 1
//! identity: sha256:…          (crate::identity: scene, includes, assets, options)
//! sampler: stratified jitter=false
//! spp: 64
//! seed: 0
//! ```
//!
//! A single render and the `merge` of its parts write this same file, byte
//! for byte: the pixels are the same bits ([`crate::render`]), the header
//! holds nothing about how the work was split, and the writer's output does
//! not depend on the thread count (chunks are written in increasing order,
//! the only custom attribute is one text, so no map order leaks in).
//!
//! # Parts and interrupted renders
//! `render --pass/--tile/--crop`, a checkpoint and an interrupted render
//! write a *part*: its data window is the part's window (its region grown
//! by the filter border, [`crate::film::Film::window`]) placed inside the
//! display window of the crop window, and it holds
//! - `R`, `G`, `B`: the developed window, a viewable preview;
//! - `fabricgen.sum.{R,G,B,W}.{0,1,2,3}` (uint32): the exact sums `Σ w·L`
//!   and `Σ w` ([`crate::film::exact`]), each `i128` as four words, least
//!   significant first;
//! - `fabricgen.done` (uint32): per pixel of the region, how many of its own
//!   samples are in the sums (0 outside the region);
//!
//! and three more lines in `fabricgen`:
//!
//! ```text
//! samples: 16..32             (the share of each pixel's sample indices)
//! region: 0 0 320 120         (x y width height, crop-relative)
//! done: 460800 of 614400 samples
//! ```

use crate::film::exact::{from_words, to_words, Sums};
use crate::film::Rect;
use crate::image::{write_exr, ExrLayer, Image};
use crate::render::RenderState;
use crate::sampler::SamplerKind;
use exr::prelude as x;
use exr::prelude::traits::{ReadChannels, ReadLayers};
use std::ops::Range;
use std::path::{Path, PathBuf};

/// Name of the header attribute.
pub const ATTRIBUTE: &str = "fabricgen";

/// First line of the attribute; another version is refused.
pub const FORMAT: &str = "fabricgen-render 1";

/// What a render is: the same for all parts of one render.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct RenderInfo {
    /// [`crate::identity::Identity::hash`].
    pub identity: String,
    /// The sampler.
    pub sampler: SamplerKind,
    /// Samples per pixel of the whole render.
    pub spp: u32,
    /// Sampler seed.
    pub seed: u64,
}

/// Which share of the work a part holds.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct PartInfo {
    /// The sample indices of each pixel of the region.
    pub samples: Range<u32>,
    /// The pixels whose samples were rendered, crop-relative.
    pub region: Rect,
}

/// A render file read back.
#[derive(Clone, Debug)]
pub struct RenderFile {
    /// What render it belongs to.
    pub info: RenderInfo,
    /// Size of the crop window (the display window).
    pub crop: (u32, u32),
    /// A finished image, or a part.
    pub contents: Contents,
}

/// The pixels of a render file.
#[derive(Clone, Debug)]
pub enum Contents {
    /// A finished image of the crop window.
    Image(Image),
    /// A part: its share and its exact state.
    Part(PartInfo, RenderState),
}

/// Why a render file could not be read or written.
#[derive(Debug, thiserror::Error)]
#[error("{path}: {message}")]
pub struct RenderFileError {
    /// The file.
    pub path: PathBuf,
    /// What is wrong.
    pub message: String,
}

fn err(path: &Path, message: impl std::fmt::Display) -> RenderFileError {
    RenderFileError {
        path: path.to_path_buf(),
        message: message.to_string(),
    }
}

/// `stratified jitter=false` and back.
pub fn sampler_text(kind: SamplerKind) -> String {
    match kind {
        SamplerKind::Stratified { jitter } | SamplerKind::Multijitter { jitter } => {
            format!("{} jitter={jitter}", kind.name())
        }
        _ => kind.name().to_string(),
    }
}

fn parse_sampler(s: &str) -> Option<SamplerKind> {
    let mut words = s.split_whitespace();
    let kind = SamplerKind::from_name(words.next()?)?;
    let jitter = match words.next() {
        None => None,
        Some("jitter=true") => Some(true),
        Some("jitter=false") => Some(false),
        Some(_) => return None,
    };
    if words.next().is_some() {
        return None;
    }
    Some(match (kind, jitter) {
        (SamplerKind::Stratified { .. }, Some(jitter)) => SamplerKind::Stratified { jitter },
        (SamplerKind::Multijitter { .. }, Some(jitter)) => SamplerKind::Multijitter { jitter },
        (k, None)
            if !matches!(
                k,
                SamplerKind::Stratified { .. } | SamplerKind::Multijitter { .. }
            ) =>
        {
            k
        }
        _ => return None,
    })
}

fn info_text(info: &RenderInfo) -> String {
    format!(
        "format: {FORMAT}\nidentity: {}\nsampler: {}\nspp: {}\nseed: {}\n",
        info.identity,
        sampler_text(info.sampler),
        info.spp,
        info.seed
    )
}

fn part_text(part: &PartInfo, state: &RenderState) -> String {
    let r = part.region;
    format!(
        "samples: {}..{}\nregion: {} {} {} {}\ndone: {} of {} samples\n",
        part.samples.start,
        part.samples.end,
        r.x,
        r.y,
        r.w,
        r.h,
        state.samples_done(),
        r.area() * (part.samples.end - part.samples.start) as u64
    )
}

/// Writes `layer` with the attribute `text` (through a temporary sibling
/// and a rename: [`write_exr`], the one EXR writer).
fn write_layer(path: &Path, mut layer: ExrLayer, text: &str) -> Result<(), RenderFileError> {
    layer.text.push((ATTRIBUTE.to_string(), text.to_string()));
    write_exr(path, &layer).map_err(|e| match e {
        crate::image::ImageError::File { message, .. } => err(path, message),
    })
}

/// Writes the finished image of a render.
pub fn write_image(path: &Path, img: &Image, info: &RenderInfo) -> Result<(), RenderFileError> {
    write_layer(path, ExrLayer::rgb(img), &info_text(info))
}

const SUM_CHANNELS: [&str; 4] = ["R", "G", "B", "W"];

/// Writes a part (or the state of an interrupted render) of a render
/// whose crop window is `crop` pixels.
pub fn write_part(
    path: &Path,
    info: &RenderInfo,
    crop: (u32, u32),
    part: &PartInfo,
    state: &RenderState,
) -> Result<(), RenderFileError> {
    let w = state.window;
    let mut layer = ExrLayer::rgb(&state.develop());
    layer.position = (w.x, w.y);
    layer.display = crop;
    let channels = &mut layer.channels;
    for (c, name) in SUM_CHANNELS.iter().enumerate() {
        for word in 0..4 {
            let data: Vec<u32> = state.sums.iter().map(|s| to_words(s[c])[word]).collect();
            channels.push(x::AnyChannel::new(
                format!("fabricgen.sum.{name}.{word}").as_str(),
                x::FlatSamples::U32(data),
            ));
        }
    }
    let mut done = vec![0u32; w.area() as usize];
    for y in state.region.y..state.region.y + state.region.h {
        for x in state.region.x..state.region.x + state.region.w {
            done[w.index(x, y)] = state.done[state.region.index(x, y)];
        }
    }
    channels.push(x::AnyChannel::new(
        "fabricgen.done",
        x::FlatSamples::U32(done),
    ));
    let text = info_text(info) + &part_text(part, state);
    write_layer(path, layer, &text)
}

fn fields(text: &str) -> Vec<(&str, &str)> {
    text.lines()
        .filter_map(|l| l.split_once(':'))
        .map(|(k, v)| (k.trim(), v.trim()))
        .collect()
}

/// Reads a render file written by [`write_image`] or [`write_part`].
pub fn read(path: &Path) -> Result<RenderFile, RenderFileError> {
    let image = x::read()
        .no_deep_data()
        .largest_resolution_level()
        .all_channels()
        .first_valid_layer()
        .all_attributes()
        .from_file(path)
        .map_err(|e| err(path, format!("not a readable OpenEXR file: {e}")))?;
    let layer = &image.layer_data;
    let text = layer
        .attributes
        .other
        .get(&x::Text::from(ATTRIBUTE))
        .or_else(|| image.attributes.other.get(&x::Text::from(ATTRIBUTE)));
    let Some(x::AttributeValue::Text(text)) = text else {
        return Err(err(
            path,
            "no `fabricgen` header: not an image written by fabricgen render or merge",
        ));
    };
    let text = text.to_string();
    let f = fields(&text);
    let get = |key: &str| -> Result<&str, RenderFileError> {
        f.iter()
            .find(|(k, _)| *k == key)
            .map(|(_, v)| *v)
            .ok_or_else(|| err(path, format!("the `fabricgen` header has no `{key}:` line")))
    };
    let bad = |key: &str, v: &str| {
        err(
            path,
            format!("the `fabricgen` header's `{key}: {v}` is not valid"),
        )
    };
    let format = get("format")?;
    if format != FORMAT {
        return Err(err(
            path,
            format!("written as `{format}`; this fabricgen reads `{FORMAT}`"),
        ));
    }
    let num = |key: &str| -> Result<u64, RenderFileError> {
        let v = get(key)?;
        v.parse().map_err(|_| bad(key, v))
    };
    let sampler = get("sampler")?;
    let info = RenderInfo {
        identity: get("identity")?.to_string(),
        sampler: parse_sampler(sampler).ok_or_else(|| bad("sampler", sampler))?,
        spp: u32::try_from(num("spp")?).map_err(|_| bad("spp", get("spp").unwrap_or("")))?,
        seed: num("seed")?,
    };
    let display = image.attributes.display_window;
    if display.position != x::Vec2(0, 0) {
        return Err(err(path, "the display window does not start at (0, 0)"));
    }
    let crop = (display.size.0 as u32, display.size.1 as u32);
    let pos = layer.attributes.layer_position;
    if pos.0 < 0 || pos.1 < 0 {
        return Err(err(
            path,
            "the data window starts outside the display window",
        ));
    }
    let window = Rect::new(
        pos.0 as u32,
        pos.1 as u32,
        layer.size.0 as u32,
        layer.size.1 as u32,
    );
    if !Rect::new(0, 0, crop.0, crop.1).contains(&window) {
        return Err(err(path, "the data window lies outside the display window"));
    }
    let n = window.area() as usize;
    let channel = |name: &str| layer.channel_data.list.iter().find(|c| c.name == *name);
    let f32s = |name: &str| -> Result<&Vec<f32>, RenderFileError> {
        match channel(name).map(|c| &c.sample_data) {
            Some(x::FlatSamples::F32(v)) if v.len() == n => Ok(v),
            Some(_) => Err(err(path, format!("channel {name} is not float32"))),
            None => Err(err(path, format!("channel {name} is missing"))),
        }
    };
    let u32s = |name: &str| -> Result<&Vec<u32>, RenderFileError> {
        match channel(name).map(|c| &c.sample_data) {
            Some(x::FlatSamples::U32(v)) if v.len() == n => Ok(v),
            Some(_) => Err(err(path, format!("channel {name} is not uint32"))),
            None => Err(err(
                path,
                format!("channel {name} is missing: a finished image holds no sums"),
            )),
        }
    };
    let Ok(samples) = get("samples") else {
        // a finished image
        let (r, g, b) = (f32s("R")?, f32s("G")?, f32s("B")?);
        if window != Rect::new(0, 0, crop.0, crop.1) {
            return Err(err(path, "a finished image must fill its display window"));
        }
        let pixels = (0..n).map(|i| glam::Vec3::new(r[i], g[i], b[i])).collect();
        return Ok(RenderFile {
            info,
            crop,
            contents: Contents::Image(Image {
                width: window.w,
                height: window.h,
                pixels,
            }),
        });
    };
    let range = samples
        .split_once("..")
        .and_then(|(a, b)| Some(a.trim().parse::<u32>().ok()?..b.trim().parse::<u32>().ok()?))
        .filter(|r| r.start < r.end && r.end <= info.spp)
        .ok_or_else(|| bad("samples", samples))?;
    let region_text = get("region")?;
    let nums: Vec<u32> = region_text
        .split_whitespace()
        .map(|v| v.parse().map_err(|_| bad("region", region_text)))
        .collect::<Result<_, _>>()?;
    let [rx, ry, rw, rh] = nums[..] else {
        return Err(bad("region", region_text));
    };
    let region = Rect::new(rx, ry, rw, rh);
    if region.is_empty() || !window.contains(&region) {
        return Err(err(
            path,
            format!("the region {region_text} does not lie inside the data window"),
        ));
    }
    let mut words: Vec<[&Vec<u32>; 4]> = Vec::new();
    for name in SUM_CHANNELS {
        let w = |k: usize| u32s(&format!("fabricgen.sum.{name}.{k}"));
        words.push([w(0)?, w(1)?, w(2)?, w(3)?]);
    }
    let sums: Vec<Sums> = (0..n)
        .map(|i| [0, 1, 2, 3].map(|c| from_words([0, 1, 2, 3].map(|k| words[c][k][i]))))
        .collect();
    let done_all = u32s("fabricgen.done")?;
    let share = range.end - range.start;
    let mut done = Vec::with_capacity(region.area() as usize);
    for y in region.y..region.y + region.h {
        for x in region.x..region.x + region.w {
            let d = done_all[window.index(x, y)];
            if d > share {
                return Err(err(
                    path,
                    format!(
                        "pixel ({x}, {y}) has {d} samples done, more than its share of {share}"
                    ),
                ));
            }
            done.push(d);
        }
    }
    Ok(RenderFile {
        info,
        crop,
        contents: Contents::Part(
            PartInfo {
                samples: range,
                region,
            },
            RenderState {
                window,
                region,
                sums,
                done,
            },
        ),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("fabricgen-render-file-{}", std::process::id()));
        std::fs::create_dir_all(&d).unwrap();
        d.join(name)
    }

    fn info() -> RenderInfo {
        RenderInfo {
            identity: "sha256:00ff".into(),
            sampler: SamplerKind::Stratified { jitter: false },
            spp: 16,
            seed: 3,
        }
    }

    #[test]
    fn parts_round_trip_exactly() {
        let window = Rect::new(2, 1, 5, 4);
        let region = Rect::new(3, 2, 3, 2);
        let sums: Vec<Sums> = (0..window.area() as i128)
            .map(|i| [i << 70, -i, i128::MAX - i, (i << 23) * 3])
            .collect();
        let state = RenderState {
            window,
            region,
            sums,
            done: vec![4, 4, 3, 4, 4, 0],
        };
        let part = PartInfo {
            samples: 4..8,
            region,
        };
        let p = tmp("part.exr");
        write_part(&p, &info(), (9, 7), &part, &state).unwrap();
        let back = read(&p).unwrap();
        assert_eq!(back.info, info());
        assert_eq!(back.crop, (9, 7));
        let Contents::Part(bp, bs) = back.contents else {
            panic!("a part")
        };
        assert_eq!(bp, part);
        assert_eq!(bs, state);
        // the same state written again gives the same bytes
        let q = tmp("part2.exr");
        write_part(&q, &info(), (9, 7), &part, &state).unwrap();
        assert_eq!(std::fs::read(&p).unwrap(), std::fs::read(&q).unwrap());
        // the preview is the developed window, readable as any EXR
        let preview = Image::read(&p, false).unwrap();
        assert_eq!((preview.width, preview.height), (5, 4));
    }

    #[test]
    fn images_round_trip_and_bad_files_are_named() {
        let mut img = Image::new(70, 40);
        for (i, p) in img.pixels.iter_mut().enumerate() {
            *p = glam::Vec3::new(i as f32, 0.5, (i as f32).sin());
        }
        let p = tmp("final.exr");
        write_image(&p, &img, &info()).unwrap();
        let back = read(&p).unwrap();
        assert_eq!(back.info, info());
        let Contents::Image(b) = back.contents else {
            panic!("an image")
        };
        assert_eq!(b, img);
        assert_eq!(Image::read(&p, false).unwrap(), img);

        let plain = tmp("plain.exr");
        img.write(&plain).unwrap();
        let e = read(&plain).unwrap_err().to_string();
        assert!(
            e.contains("plain.exr") && e.contains("no `fabricgen` header"),
            "{e}"
        );
        let junk = tmp("junk.exr");
        std::fs::write(&junk, b"not an exr").unwrap();
        let e = read(&junk).unwrap_err().to_string();
        assert!(e.contains("junk.exr") && e.contains("OpenEXR"), "{e}");
    }

    #[test]
    fn sampler_names_round_trip() {
        for name in SamplerKind::NAMES {
            let k = SamplerKind::from_name(name).unwrap();
            assert_eq!(parse_sampler(&sampler_text(k)), Some(k));
        }
        for k in [
            SamplerKind::Stratified { jitter: false },
            SamplerKind::Multijitter { jitter: false },
        ] {
            assert_eq!(parse_sampler(&sampler_text(k)), Some(k));
        }
        assert_eq!(parse_sampler("zsobol jitter=true"), None);
        assert_eq!(parse_sampler("sobol"), None);
    }
}
