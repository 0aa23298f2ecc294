//! Typed reading of WIF sections into a [`Wif`]: header, weaving, threading,
//! tie-up, treadling, liftplan, colours and per-thread thickness/spacing
//! (`docs/wif.md` sections 2, 3 and 6). The policy on messy files is in the
//! module docs of [`crate::wif`].
//!
//! Value rules: numeric, list and boolean values are cut at the first `;`
//! (a trailing comment); text values are not. Lists tolerate blanks, a
//! trailing comma, an empty value and a lone `0` (all "none").

use super::layout::Layout;
use super::lexer::{self, Entry, Section};
use super::WifWarning;
use crate::color::srgb8_to_linear3;
use crate::error::WifError;
use crate::threads::Threads;
use std::path::Path;

/// Fallback warp colour (sRGB 8-bit) where a file gives colours for some
/// threads but not this one: light, so the structure shows.
pub const FALLBACK_WARP_SRGB8: [u8; 3] = [230, 230, 230];
/// Fallback weft colour (sRGB 8-bit): dark.
pub const FALLBACK_WEFT_SRGB8: [u8; 3] = [40, 40, 48];

/// Lines of the sections the drawdown may complain about (0 = absent).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct SectionLines {
    /// `[THREADING]` header.
    pub threading: usize,
    /// `[TIEUP]` header.
    pub tieup: usize,
    /// `[TREADLING]` header.
    pub treadling: usize,
    /// `[LIFTPLAN]` header.
    pub liftplan: usize,
    /// The `LIFTPLAN=true` key in `[CONTENTS]`, if any.
    pub contents_liftplan: usize,
    /// `[WARP]` `Threads=` key (or header).
    pub warp_threads: usize,
    /// `[WEFT]` `Threads=` key (or header).
    pub weft_threads: usize,
}

/// A parsed WIF file. Shaft and treadle numbers are 1-based as in the file;
/// vectors are indexed 0-based (entry 0 = end, pick or treadle 1, except
/// the ends of a mirrored layout, see [`Wif::layout`]).
#[derive(Clone, Debug)]
pub struct Wif {
    /// `[WIF] Source Program`.
    pub source_program: Option<String>,
    /// `[TEXT] Title`.
    pub title: Option<String>,
    /// `[WEAVING] Shafts` (or the largest shaft threaded when absent).
    pub shafts: usize,
    /// `[WEAVING] Treadles`, extended to the largest treadle used.
    pub treadles: usize,
    /// Rising shed (true when the key is absent).
    pub rising_shed: bool,
    /// Number of ends (warp threads).
    pub ends: usize,
    /// Number of picks (weft threads).
    pub picks: usize,
    /// Shafts of each end (empty = unthreaded), numbers within `1..=shafts`.
    pub threading: Vec<Vec<u32>>,
    /// Shafts tied to each treadle, when the file has a tie-up.
    pub tieup: Option<Vec<Vec<u32>>>,
    /// Treadles pressed on each pick, when the file has a treadling.
    pub treadling: Option<Vec<Vec<u32>>>,
    /// Shafts lifted on each pick, when the file has a non-empty liftplan.
    pub liftplan: Option<Vec<Vec<u32>>>,
    /// Per-end colours (linear), thickness and spacing (mm), where given.
    pub warp: Threads,
    /// Per-pick yarn data, where given.
    pub weft: Threads,
    /// Names of `[PRIVATE ...]` sections (only the layout keys of
    /// [`Layout`] are read from them).
    pub private_sections: Vec<String>,
    /// The picture layout the file declares. When it is a mirror of ours
    /// ([`Layout::mirrored`]), `threading` and `warp` are stored in reverse
    /// file order (entry 0 = the file's last end), so the drawdown shows the
    /// face the writer drew.
    pub layout: Layout,
    /// Recoverable problems found while reading.
    pub warnings: Vec<WifWarning>,
    /// Where the weaving sections are, for error messages.
    pub lines: SectionLines,
}

/// Reads a WIF file.
pub fn read_file(path: &Path) -> Result<Wif, WifError> {
    let bytes = crate::limits::read_regular(path).map_err(|e| WifError::Io {
        path: path.to_path_buf(),
        source: e.into(),
    })?;
    read_bytes(&bytes)
}

/// Reads WIF from bytes (UTF-8 or Latin-1).
pub fn read_bytes(bytes: &[u8]) -> Result<Wif, WifError> {
    read_str(&lexer::decode(bytes))
}

fn bad(sec: &str, e: &Entry<'_>, message: impl Into<String>) -> WifError {
    WifError::BadValue {
        section: sec.to_string(),
        key: e.key.to_string(),
        line: e.line,
        message: message.into(),
    }
}

/// The value without a trailing comment: `;` (the spec's), or `[` (PixeLoom
/// writes `[<length>]<section name>` after data values, `docs/wif.md`
/// section 1).
fn numeric(v: &str) -> &str {
    v.split([';', '[']).next().unwrap_or("").trim()
}

fn int(sec: &str, e: &Entry<'_>) -> Result<i64, WifError> {
    let v = numeric(e.value);
    v.parse::<i64>()
        .or_else(|_| {
            v.parse::<f64>()
                .ok()
                .filter(|x| x.fract() == 0.0)
                .map(|x| x as i64)
                .ok_or(())
        })
        .map_err(|_| bad(sec, e, format!("expected an integer, found {v:?}")))
}

fn real(sec: &str, e: &Entry<'_>) -> Result<f64, WifError> {
    let v = numeric(e.value);
    v.parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .ok_or_else(|| bad(sec, e, format!("expected a number, found {v:?}")))
}

fn boolean(sec: &str, e: &Entry<'_>) -> Result<bool, WifError> {
    match numeric(e.value).to_ascii_lowercase().as_str() {
        "true" | "on" | "yes" | "1" => Ok(true),
        "false" | "off" | "no" | "0" => Ok(false),
        v => Err(bad(
            sec,
            e,
            format!("expected a boolean (true/false, yes/no, on/off, 1/0), found {v:?}"),
        )),
    }
}

/// A comma-separated list of non-negative integers; zeros are dropped.
fn list(sec: &str, e: &Entry<'_>) -> Result<Vec<u32>, WifError> {
    let mut out = Vec::new();
    for part in numeric(e.value).split(',') {
        let p = part.trim();
        if p.is_empty() {
            continue;
        }
        let n: u32 = p.parse().map_err(|_| {
            bad(
                sec,
                e,
                format!("expected a list of non-negative integers, found {p:?} in it"),
            )
        })?;
        if n > MAX_SHAFTS {
            return Err(bad(
                sec,
                e,
                format!("{n} is above the supported {MAX_SHAFTS} shafts or treadles"),
            ));
        }
        if n != 0 && !out.contains(&n) {
            out.push(n);
        }
    }
    Ok(out)
}

/// The first integer of a value such as `3` or `3,255,0,0` (a colour index);
/// `None` for an empty value (the default applies).
fn first_int(sec: &str, e: &Entry<'_>) -> Result<Option<i64>, WifError> {
    let v = numeric(e.value);
    let first = v.split(',').next().unwrap_or("").trim();
    if first.is_empty() {
        return Ok(None);
    }
    first
        .parse::<i64>()
        .map(Some)
        .map_err(|_| bad(sec, e, format!("expected an index, found {first:?}")))
}

/// Largest shaft or treadle number accepted (real looms have at most a few
/// dozen; the cap keeps a corrupt number from allocating gigabytes).
pub const MAX_SHAFTS: u32 = 1024;
/// Largest thread count, data key or colour index accepted.
pub const MAX_THREADS: usize = 100_000;

fn find<'s, 'a>(sections: &'s [Section<'a>], name: &str) -> Option<&'s Section<'a>> {
    sections.iter().find(|s| s.name == name)
}

/// The entry for `key` in a key-value section; the last duplicate wins.
fn get<'s, 'a>(sections: &'s [Section<'a>], sec: &str, key: &str) -> Option<&'s Entry<'a>> {
    find(sections, sec)?
        .entries
        .iter()
        .rev()
        .find(|e| e.key == key)
}

/// The length of a data section and its `(0-based index, entry)` pairs.
type Keyed<'s, 'a> = (usize, Vec<(usize, &'s Entry<'a>)>);

/// A data section as `(0-based index, entry)` pairs, plus the length (largest
/// index + 1). 0-based writers are detected (a key `0`) and shifted; duplicate
/// keys are warned (later entries override earlier ones when applied in order).
fn keyed<'s, 'a>(
    sec: &'s Section<'a>,
    warnings: &mut Vec<WifWarning>,
) -> Result<Keyed<'s, 'a>, WifError> {
    let mut out = Vec::with_capacity(sec.entries.len());
    let mut zero_based = false;
    for e in &sec.entries {
        let key: usize = e.key.parse().map_err(|_| {
            bad(
                &sec.name,
                e,
                format!("expected a numeric key, found {:?}", e.key),
            )
        })?;
        if key > MAX_THREADS {
            return Err(bad(
                &sec.name,
                e,
                format!("key above the supported {MAX_THREADS}"),
            ));
        }
        zero_based |= key == 0;
        out.push((key, e));
    }
    if zero_based {
        warnings.push(WifWarning::new(
            &sec.name,
            "0",
            sec.line,
            "key 0 found: section read as 0-based",
        ));
    } else {
        out.iter_mut().for_each(|(k, _)| *k -= 1);
    }
    let len = out.iter().map(|(k, _)| k + 1).max().unwrap_or(0);
    let mut seen = vec![false; len];
    let mut dups = 0;
    for (k, _) in &out {
        dups += usize::from(std::mem::replace(&mut seen[*k], true));
    }
    if dups > 0 {
        warnings.push(WifWarning::new(
            &sec.name,
            "",
            sec.line,
            format!("{dups} duplicate keys; the last of each wins"),
        ));
    }
    Ok((len, out))
}

/// A per-thread list section (`THREADING`, `TREADLING`, ...) as lists.
fn list_section(
    sections: &[Section<'_>],
    name: &str,
    warnings: &mut Vec<WifWarning>,
) -> Result<Option<Vec<Vec<u32>>>, WifError> {
    let Some(sec) = find(sections, name) else {
        return Ok(None);
    };
    let (len, entries) = keyed(sec, warnings)?;
    let mut out = vec![Vec::new(); len];
    for (k, e) in entries {
        out[k] = list(name, e)?;
    }
    Ok(Some(out))
}

/// A per-thread scalar section read with `f`.
fn scalar_section<T: Clone>(
    sections: &[Section<'_>],
    name: &str,
    warnings: &mut Vec<WifWarning>,
    f: impl Fn(&str, &Entry<'_>) -> Result<T, WifError>,
) -> Result<Option<Vec<Option<T>>>, WifError> {
    let Some(sec) = find(sections, name) else {
        return Ok(None);
    };
    let (len, entries) = keyed(sec, warnings)?;
    let mut out = vec![None; len];
    for (k, e) in entries {
        // an empty value is a missing keyline: the default applies
        out[k] = if numeric(e.value).is_empty() {
            None
        } else {
            Some(f(name, e)?)
        };
    }
    Ok(Some(out))
}

/// The colour palette: 8-bit sRGB per 1-based index (entry 0 unused).
fn palette(
    sections: &[Section<'_>],
    warnings: &mut Vec<WifWarning>,
) -> Result<Option<Vec<Option<[u8; 3]>>>, WifError> {
    let Some(sec) = find(sections, "COLOR TABLE") else {
        return Ok(None);
    };
    let (len, entries) = keyed(sec, warnings)?;
    let mut raw: Vec<Option<[f64; 3]>> = vec![None; len];
    for (k, e) in entries {
        let parts: Vec<&str> = numeric(e.value).split(',').map(str::trim).collect();
        let rgb: Option<Vec<f64>> = parts.iter().map(|p| p.parse::<f64>().ok()).collect();
        match rgb {
            Some(v) if v.len() == 3 && v.iter().all(|x| x.is_finite()) => {
                raw[k] = Some([v[0], v[1], v[2]])
            }
            _ => {
                return Err(bad(
                    "COLOR TABLE",
                    e,
                    format!("expected an r,g,b triplet, found {:?}", e.value),
                ))
            }
        }
    }
    // range: given, single number (0..max), or inferred from the values
    let (lo, hi) = match get(sections, "COLOR PALETTE", "range") {
        Some(e) => {
            let v: Vec<&str> = numeric(e.value)
                .split(',')
                .map(str::trim)
                .filter(|s| !s.is_empty())
                .collect();
            let num = |s: &str| {
                s.parse::<f64>().map_err(|_| {
                    bad(
                        "COLOR PALETTE",
                        e,
                        format!("expected min,max, found {:?}", e.value),
                    )
                })
            };
            match v.as_slice() {
                [max] => (0.0, num(max)?),
                [min, max] => (num(min)?, num(max)?),
                _ => {
                    return Err(bad(
                        "COLOR PALETTE",
                        e,
                        format!("expected min,max, found {:?}", e.value),
                    ))
                }
            }
        }
        None => {
            let max = raw
                .iter()
                .flatten()
                .flatten()
                .fold(0.0f64, |a, &b| a.max(b));
            let hi = if max <= 255.0 {
                255.0
            } else if max <= 999.0 {
                999.0
            } else {
                65535.0
            };
            warnings.push(WifWarning::new(
                "COLOR PALETTE",
                "range",
                0,
                format!("no Range; inferred 0,{hi}"),
            ));
            (0.0, hi)
        }
    };
    if hi <= lo {
        let line = get(sections, "COLOR PALETTE", "range").map_or(0, |e| e.line);
        return Err(WifError::BadValue {
            section: "COLOR PALETTE".into(),
            key: "range".into(),
            line,
            message: format!("empty range {lo},{hi}"),
        });
    }
    let scale = |v: f64| ((v - lo) * 255.0 / (hi - lo)).round().clamp(0.0, 255.0) as u8;
    let mut out = vec![None];
    out.extend(raw.into_iter().map(|c| c.map(|c| c.map(scale))));
    Ok(Some(out))
}

/// Millimetres per unit of a WIF `Units=` word.
fn unit_mm(word: &str) -> Option<f64> {
    match word.trim().to_ascii_lowercase().as_str() {
        "decipoints" => Some(0.035_277_8),
        "inches" => Some(25.4),
        "centimeters" | "centimetres" => Some(10.0),
        _ => None,
    }
}

/// Everything about the threads of one direction (`WARP` or `WEFT`).
struct Side {
    /// `WARP` or `WEFT`.
    name: &'static str,
    /// `Threads=` (0 when absent).
    threads: usize,
    /// Line of `Threads=` (or of the header).
    threads_line: usize,
    /// `Color=` index and its line.
    default_color: Option<(i64, usize)>,
    /// `[.. COLORS]` per thread: absent key, empty value, or an index.
    colors: Option<Vec<Option<Option<i64>>>>,
    /// Thickness in mm per thread listed in the per-thread sections, then one
    /// more entry: the value for every later thread (base x zoom).
    thickness: Option<Vec<f64>>,
    /// Spacing, laid out as `thickness`.
    spacing: Option<Vec<f64>>,
}

fn side(
    sections: &[Section<'_>],
    name: &'static str,
    warnings: &mut Vec<WifWarning>,
) -> Result<Side, WifError> {
    let threads_e = get(sections, name, "threads");
    let threads = match threads_e {
        Some(e) => usize::try_from(int(name, e)?)
            .ok()
            .filter(|&n| n <= MAX_THREADS)
            .ok_or_else(|| {
                bad(
                    name,
                    e,
                    format!("thread count must lie in 0..={MAX_THREADS}"),
                )
            })?,
        None => 0,
    };
    let threads_line = threads_e.map_or(find(sections, name).map_or(0, |s| s.line), |e| e.line);
    let default_color = match get(sections, name, "color") {
        Some(e) => first_int(name, e)?.map(|i| (i, e.line)),
        None => None,
    };
    let colors = scalar_section(sections, &format!("{name} COLORS"), warnings, first_int)?;
    let mm = get(sections, name, "units").map(|e| (unit_mm(e.value), e));
    let zoom_all = |key: &str| -> Result<f64, WifError> {
        get(sections, name, key).map_or(Ok(1.0), |e| int(name, e).map(|z| z as f64))
    };
    let mut per_thread = |what: &str, key: &str| -> Result<Option<Vec<f64>>, WifError> {
        let base = get(sections, name, key)
            .map(|e| real(name, e))
            .transpose()?;
        let each = scalar_section(sections, &format!("{name} {what}"), warnings, real)?;
        let zoom = scalar_section(sections, &format!("{name} {what} ZOOM"), warnings, int)?;
        if base.is_none() && each.as_ref().is_none_or(|v| v.iter().all(Option::is_none)) {
            return Ok(None);
        }
        let factor = match mm {
            Some((Some(f), _)) => f,
            Some((None, e)) => {
                warnings.push(WifWarning::new(
                    name,
                    "units",
                    e.line,
                    format!("unknown units {:?}; {key} ignored", e.value),
                ));
                return Ok(None);
            }
            None => {
                warnings.push(WifWarning::new(
                    name,
                    "units",
                    0,
                    format!("{key} given without Units; ignored"),
                ));
                return Ok(None);
            }
        };
        let zoom_base = zoom_all(&format!("{key} zoom"))?;
        let each = each.unwrap_or_default();
        let first = each.iter().flatten().next().copied();
        let fallback = base.or(first).unwrap_or(0.0);
        let zoom = zoom.unwrap_or_default();
        let n = each.len().max(zoom.len());
        let mut v = Vec::with_capacity(n);
        for i in 0..n {
            let x = each.get(i).copied().flatten().unwrap_or(fallback);
            let z = zoom
                .get(i)
                .copied()
                .flatten()
                .map_or(zoom_base, |z| z as f64);
            v.push(x * z * factor);
        }
        // threads past the per-thread sections take the base value
        v.push(fallback * zoom_base * factor);
        Ok(Some(v))
    };
    let thickness = per_thread("THICKNESS", "thickness")?;
    let spacing = per_thread("SPACING", "spacing")?;
    Ok(Side {
        name,
        threads,
        threads_line,
        default_color,
        colors,
        thickness,
        spacing,
    })
}

impl Side {
    /// Largest thread count implied by this side's own sections.
    fn len(&self) -> usize {
        let c = self.colors.as_ref().map_or(0, Vec::len);
        let t = self.thickness.as_ref().map_or(0, |v| v.len() - 1);
        let s = self.spacing.as_ref().map_or(0, |v| v.len() - 1);
        self.threads.max(c).max(t).max(s)
    }

    /// Resolves colours, thickness and spacing for `n` threads.
    fn threads(
        &self,
        n: usize,
        pal: Option<&[Option<[u8; 3]>]>,
        fallback: [u8; 3],
        warnings: &mut Vec<WifWarning>,
    ) -> Threads {
        let lookup = |i: i64| -> Option<[u8; 3]> {
            let pal = pal?;
            usize::try_from(i)
                .ok()
                .filter(|&i| i >= 1)
                .and_then(|i| pal.get(i).copied().flatten())
        };
        let mut default = None;
        if let Some((i, line)) = self.default_color {
            default = lookup(i);
            if default.is_none() {
                let why = if pal.is_none() {
                    "there is no [COLOR TABLE]"
                } else {
                    "it is not in the colour table"
                };
                warnings.push(WifWarning::new(
                    self.name,
                    "color",
                    line,
                    format!("default colour {i}: {why}; using a fallback"),
                ));
            }
        }
        let mut colors = Vec::with_capacity(n);
        let mut any = default.is_some();
        let mut bad_count = 0;
        let mut first_bad = None;
        for t in 0..n {
            let idx = self
                .colors
                .as_ref()
                .and_then(|c| c.get(t).copied().flatten().flatten());
            let c = match idx {
                Some(i) => {
                    let c = lookup(i);
                    if c.is_none() {
                        bad_count += 1;
                        first_bad.get_or_insert((t + 1, i));
                    }
                    c.or(default)
                }
                None => default,
            };
            any |= c.is_some();
            colors.push(c);
        }
        if let Some((t, i)) = first_bad {
            let why = if pal.is_none() {
                "there is no [COLOR TABLE]"
            } else {
                "not in the colour table"
            };
            let sec = format!("{} COLORS", self.name);
            let line = 0;
            warnings.push(WifWarning::new(
                &sec,
                &t.to_string(),
                line,
                format!("colour {i} ({bad_count} such threads): {why}; using the default colour"),
            ));
        }
        let colors = any.then(|| {
            colors
                .into_iter()
                .map(|c| srgb8_to_linear3(c.unwrap_or(fallback)))
                .collect()
        });
        let expand = |v: &Option<Vec<f64>>| {
            v.as_ref().map(|v| {
                let last = v[v.len() - 1];
                (0..n)
                    .map(|i| if i + 1 < v.len() { v[i] } else { last } as f32)
                    .collect()
            })
        };
        Threads {
            colors,
            thickness_mm: expand(&self.thickness),
            spacing_mm: expand(&self.spacing),
        }
    }
}

/// Reads WIF from decoded text.
pub fn read_str(text: &str) -> Result<Wif, WifError> {
    let mut warnings = Vec::new();
    let sections = lexer::sections(text, &mut warnings)?;
    let text_of = |sec: &str, key: &str| get(&sections, sec, key).map(|e| e.value.to_string());

    // CONTENTS is only a cross-check
    let mut lines = SectionLines::default();
    if let Some(c) = find(&sections, "CONTENTS") {
        for e in &c.entries {
            let listed = boolean("CONTENTS", e).unwrap_or(true);
            let name = e.key.to_uppercase();
            if listed && find(&sections, &name).is_none() {
                warnings.push(WifWarning::new(
                    "CONTENTS",
                    &e.key,
                    e.line,
                    format!("lists [{name}], which the file lacks"),
                ));
                if name == "LIFTPLAN" {
                    lines.contents_liftplan = e.line;
                }
            }
        }
    }

    // WEAVING
    let weaving_int = |key: &str| -> Result<Option<usize>, WifError> {
        get(&sections, "WEAVING", key)
            .map(|e| {
                int("WEAVING", e).and_then(|v| {
                    usize::try_from(v)
                        .ok()
                        .filter(|&n| n <= MAX_SHAFTS as usize)
                        .ok_or_else(|| {
                            bad("WEAVING", e, format!("count must lie in 0..={MAX_SHAFTS}"))
                        })
                })
            })
            .transpose()
    };
    let shafts_given = weaving_int("shafts")?;
    let treadles_given = weaving_int("treadles")?.unwrap_or(0);
    let rising_shed = match get(&sections, "WEAVING", "rising shed") {
        Some(e) => boolean("WEAVING", e)?,
        None => {
            let line = find(&sections, "WEAVING").map_or(0, |s| s.line);
            warnings.push(WifWarning::new(
                "WEAVING",
                "rising shed",
                line,
                "absent; assuming a rising shed",
            ));
            true
        }
    };

    // data sections
    let threading = list_section(&sections, "THREADING", &mut warnings)?;
    let mut tieup = list_section(&sections, "TIEUP", &mut warnings)?;
    let mut treadling = list_section(&sections, "TREADLING", &mut warnings)?;
    let mut liftplan = list_section(&sections, "LIFTPLAN", &mut warnings)?
        .filter(|l| l.iter().any(|p| !p.is_empty()));
    let line_of = |n: &str| find(&sections, n).map_or(0, |s| s.line);
    lines.threading = line_of("THREADING");
    lines.tieup = line_of("TIEUP");
    lines.treadling = line_of("TREADLING");
    lines.liftplan = line_of("LIFTPLAN");

    // shafts: given, extended to the largest used (SOURCES.md: the "-b"
    // liftplan file threads shaft 18 with Shafts=4 and must give the same
    // drawdown as its twin, so numbers above Shafts are kept, not dropped)
    let max_used = |v: &Option<Vec<Vec<u32>>>| {
        v.iter().flatten().flatten().copied().max().unwrap_or(0) as usize
    };
    let used_shafts = max_used(&threading)
        .max(max_used(&liftplan))
        .max(max_used(&tieup));
    let shafts = match shafts_given {
        Some(s) if s >= used_shafts && s > 0 => s,
        Some(s) if s > 0 => {
            warnings.push(WifWarning::new(
                "WEAVING",
                "shafts",
                get(&sections, "WEAVING", "shafts").map_or(0, |e| e.line),
                format!("Shafts={s} but shaft {used_shafts} is used; using {used_shafts} shafts"),
            ));
            used_shafts
        }
        _ => {
            let s = used_shafts.max(1);
            warnings.push(WifWarning::new(
                "WEAVING",
                "shafts",
                0,
                format!("missing or 0; using {s}"),
            ));
            s
        }
    };
    let mut treadles = treadles_given;
    let used = max_used(&treadling);
    if used > treadles {
        warnings.push(WifWarning::new(
            "TREADLING",
            "",
            lines.treadling,
            format!("uses treadle {used} but Treadles={treadles}; the tie-up is extended with empty treadles"),
        ));
        treadles = used;
    }
    if let Some(t) = tieup.as_mut() {
        treadles = treadles.max(t.len());
        t.resize(treadles, Vec::new());
    }

    // colours and threads
    let pal = palette(&sections, &mut warnings)?;
    let warp = side(&sections, "WARP", &mut warnings)?;
    let weft = side(&sections, "WEFT", &mut warnings)?;
    lines.warp_threads = warp.threads_line;
    lines.weft_threads = weft.threads_line;
    let len = |v: &Option<Vec<Vec<u32>>>| v.as_ref().map_or(0, Vec::len);
    let ends = warp.len().max(len(&threading));
    let picks = weft.len().max(len(&treadling)).max(len(&liftplan));
    if warp.threads != ends && warp.threads != 0 {
        warnings.push(WifWarning::new(
            "WARP",
            "threads",
            warp.threads_line,
            format!("Threads={} but data for {ends} ends", warp.threads),
        ));
    }
    if weft.threads != picks && weft.threads != 0 {
        warnings.push(WifWarning::new(
            "WEFT",
            "threads",
            weft.threads_line,
            format!("Threads={} but data for {picks} picks", weft.threads),
        ));
    }
    let mut threading = threading.unwrap_or_default();
    threading.resize(ends, Vec::new());
    for v in [&mut treadling, &mut liftplan].into_iter().flatten() {
        v.resize(picks, Vec::new());
    }
    let mut warp_threads = warp.threads(ends, pal.as_deref(), FALLBACK_WARP_SRGB8, &mut warnings);
    let weft_threads = weft.threads(picks, pal.as_deref(), FALLBACK_WEFT_SRGB8, &mut warnings);
    let layout = Layout::read(&sections, &mut warnings);
    if layout.mirrored() {
        threading.reverse();
        warp_threads.reverse();
    }

    let mut wif = Wif {
        source_program: text_of("WIF", "source program"),
        title: text_of("TEXT", "title"),
        shafts,
        treadles,
        rising_shed,
        ends,
        picks,
        threading,
        tieup,
        treadling,
        liftplan,
        warp: warp_threads,
        weft: weft_threads,
        private_sections: sections
            .iter()
            .filter(|s| s.name.starts_with("PRIVATE"))
            .map(|s| s.name.clone())
            .collect(),
        layout,
        warnings,
        lines,
    };
    if let Some(p) = wif.lift_sources_disagree() {
        wif.warnings.push(WifWarning::new(
            "LIFTPLAN",
            &(p + 1).to_string(),
            wif.lines.liftplan,
            "LIFTPLAN and TREADLING with TIEUP disagree from this pick on; using the LIFTPLAN",
        ));
    }
    Ok(wif)
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINI: &str = "[WIF]\nVersion=1.1\n[WEAVING]\nShafts=2\nTreadles=2\nRising Shed=yes\n[WARP]\nThreads=2\n[WEFT]\nThreads=2\n[THREADING]\n1=1\n2=2\n[LIFTPLAN]\n1=1\n2=2\n";

    #[test]
    fn values_and_errors_carry_locations() {
        let w = read_str(MINI).unwrap();
        assert_eq!((w.ends, w.picks, w.shafts), (2, 2, 2));
        assert!(w.warp.colors.is_none());
        let e = read_str(&MINI.replace("2=2\n[LIFTPLAN]", "2=x\n[LIFTPLAN]")).unwrap_err();
        match e {
            WifError::BadValue {
                section, key, line, ..
            } => assert_eq!(
                (section.as_str(), key.as_str(), line),
                ("THREADING", "2", 13)
            ),
            e => panic!("{e}"),
        }
        let e = read_str(&MINI.replace("Rising Shed=yes", "Rising Shed=perhaps")).unwrap_err();
        assert!(
            e.to_string().contains("[WEAVING] rising shed= at line 6"),
            "{e}"
        );
        // trailing comments on numbers, blanks, trailing commas, lone 0
        let w = read_str(&MINI.replace(
            "1=1\n2=2\n[LIFTPLAN]",
            "1 = 1 ; first\n2=2,\n3=0\n[LIFTPLAN]",
        ))
        .unwrap();
        assert_eq!(w.threading, vec![vec![1], vec![2], vec![]]);
        let w =
            read_str(&MINI.replace("2=2\n[LIFTPLAN]", "2=2 [12]THREADING\n[LIFTPLAN]")).unwrap();
        assert_eq!(w.threading, vec![vec![1], vec![2]]);
    }

    #[test]
    fn zero_based_and_duplicates_warn() {
        let w =
            read_str(&MINI.replace("[THREADING]\n1=1\n2=2", "[THREADING]\n0=1\n1=2\n1=1")).unwrap();
        assert_eq!(w.threading, vec![vec![1], vec![1]]);
        assert!(w.warnings.iter().any(|x| x.message.contains("0-based")));
        assert!(w.warnings.iter().any(|x| x.message.contains("duplicate")));
    }

    #[test]
    fn colours_rescale_with_range() {
        let text = format!("{MINI}[COLOR PALETTE]\nRange=20,1200\nEntries=2\n[COLOR TABLE]\n1=20,20,1200\n2=610,610,610\n[WARP COLORS]\n1=1\n2=2\n");
        let w = read_str(&text).unwrap();
        let c = w.warp.colors.unwrap();
        assert_eq!(crate::color::linear_to_srgb8_3(c[0]), [0, 0, 255]);
        assert_eq!(crate::color::linear_to_srgb8_3(c[1]), [128, 128, 128]);
        // single-number range, then missing range inferred from values
        let w = read_str(&text.replace("Range=20,1200", "Range=1200")).unwrap();
        assert_eq!(
            crate::color::linear_to_srgb8_3(w.warp.colors.unwrap()[0]),
            [4, 4, 255]
        );
        let w = read_str(&text.replace("Range=20,1200\n", "")).unwrap();
        assert!(w.warnings.iter().any(|x| x.message.contains("0,65535")));
    }

    #[test]
    fn thickness_in_mm_with_zoom() {
        let text =
            format!("{MINI}[WARP]\nUnits=Inches\nThickness=0.1\n[WARP THICKNESS ZOOM]\n2=2\n");
        let w = read_str(&text.replace("[WARP]\nThreads=2\n", "")).unwrap();
        let t = w.warp.thickness_mm.unwrap();
        assert!(
            (t[0] - 2.54).abs() < 1e-5 && (t[1] - 5.08).abs() < 1e-5,
            "{t:?}"
        );
        assert!(w.warp.spacing_mm.is_none());
    }
}

#[cfg(test)]
mod messy_tests {
    use super::*;

    /// CRLF, Latin-1 bytes in the title, junk before `[WIF]`, lower-case
    /// names, blanks around `=`, comment lines inside sections, WEAVING
    /// before CONTENTS, CONTENTS listing an absent section, obsolete keys.
    #[test]
    fn real_world_mess() {
        let mut bytes: Vec<u8> = b"garbage line\r\n; another\r\n[wif]\r\nversion=1.2\r\n".to_vec();
        bytes.extend_from_slice(b"[weaving]\r\nshafts = 2\r\nTREADLES=0\r\nProfile=no\r\n");
        bytes.extend_from_slice(b"[Contents]\r\nNOTES=yes\r\nLiftplan=true\r\n");
        bytes.extend_from_slice(b"[TEXT]\r\nTitle=Caf\xe9; not a comment\r\n");
        bytes.extend_from_slice(b"[threading]\r\n; a comment line\r\n1=1\r\n2 = 2 ;trailing\r\n");
        bytes.extend_from_slice(b"[LIFTPLAN]\r\n1=1,\r\n2=2\r\n[warp]\r\nthreads=2\r\nColors=3\r\n[WEFT]\r\nThreads=2\r\n");
        let w = read_bytes(&bytes).unwrap();
        assert_eq!(w.title.as_deref(), Some("Caf\u{e9}; not a comment"));
        assert_eq!(w.drawdown().unwrap().to_text(), ".#\n#.\n");
        assert!(w.rising_shed);
        let msgs: Vec<&str> = w.warnings.iter().map(|x| x.message.as_str()).collect();
        assert!(msgs.iter().any(|m| m.contains("[NOTES]")), "{msgs:?}");
        assert!(msgs.iter().any(|m| m.contains("rising shed")), "{msgs:?}");
    }

    #[test]
    fn sinking_shed_with_multi_shaft_threading() {
        // end 1 on shafts 1 and 3: up whenever shaft 1 or 3 is not lowered
        let text = "[WIF]\n[WEAVING]\nShafts=3\nRising Shed=false\n[THREADING]\n1=1,3\n2=2\n[LIFTPLAN]\n1=1\n2=1,3\n3=2\n";
        let d = read_str(text).unwrap().drawdown().unwrap();
        assert_eq!(d.row(0), &[true, true]); // 1 lowered: 3 and 2 stay up
        assert_eq!(d.row(1), &[false, true]); // 1 and 3 lowered
        assert_eq!(d.row(2), &[true, false]);
    }

    #[test]
    fn broken_values_name_section_key_and_line() {
        let e = read_str("[WIF]\n[COLOR TABLE]\n1=1,2\n").unwrap_err();
        assert!(
            e.to_string().starts_with("[COLOR TABLE] 1= at line 3"),
            "{e}"
        );
        let e = read_str("[WIF]\n[THREADING]\nx=1\n").unwrap_err();
        assert!(e.to_string().starts_with("[THREADING] x= at line 3"), "{e}");
        let e = read_str("[WIF]\n[THREADING]\n1=1\n")
            .unwrap()
            .drawdown()
            .unwrap_err();
        assert!(e.to_string().contains("threading at line 2"), "{e}");
        assert!(matches!(
            read_str("[TEXT]\nTitle=x\n"),
            Err(WifError::NotWif)
        ));
        let e =
            read_str("[WIF]\n[THREADING]\n1=1\n[LIFTPLAN]\n1=1\n[WARP]\nThreads=-3\n").unwrap_err();
        assert!(e.to_string().contains("[WARP] threads= at line 7"), "{e}");
        // absurd numbers are errors, not allocations
        let e = read_str("[WIF]\n[THREADING]\n1=4000000000\n").unwrap_err();
        assert!(e.to_string().contains("[THREADING] 1= at line 3"), "{e}");
        let e = read_str("[WIF]\n[THREADING]\n99999999999=1\n").unwrap_err();
        assert!(e.to_string().contains("key above"), "{e}");
        let e = read_str("[WIF]\n[WEAVING]\nShafts=99999999\n").unwrap_err();
        assert!(e.to_string().contains("[WEAVING] shafts= at line 3"), "{e}");
    }
}
