//! Property values and the parsing of their text, following Mitsuba 3.9.1
//! (`src/core/parser.cpp`, `src/core/string.cpp`).
//!
//! * Floats: what `fast_float` takes: `1e-3`, `.5`, `5.`, `-0`; no leading `+`
//!   and no leading space; trailing spaces and tabs are allowed. NaN and
//!   infinities parse in Mitsuba but are rejected here ([`SceneError::NonFinite`]).
//! * Integers: 64-bit decimal, leading and trailing white space allowed, no
//!   `+`, no fraction or exponent (`1.5` and `1e3` are errors).
//! * Booleans: `true` or `false`, any case.
//! * Lists (`rgb`, `matrix`, `lookat`, a `value` of `point`...): tokens
//!   separated by commas and/or spaces; empty tokens are skipped, so `1,,2` is
//!   two numbers.

use super::Location;
use crate::error::SceneError;
use glam::{Mat4, Vec3};

/// A typed property value.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// `<boolean>`.
    Bool(bool),
    /// `<integer>`.
    Int(i64),
    /// `<float>`.
    Float(f64),
    /// `<string>`.
    String(String),
    /// `<rgb>` (one number is replicated), or `<spectrum value="v">` as grey.
    Rgb(Vec3),
    /// `<point>`.
    Point(Vec3),
    /// `<vector>`.
    Vector(Vec3),
    /// `<transform>`: the product of its operations, last one leftmost.
    Transform(Mat4),
    /// `<spectrum value="400:0.1, 500:0.2, ...">` or `<spectrum filename=
    /// "x.spd">`: (wavelength nm, value) pairs, converted to RGB when read
    /// (see [`crate::math::spectrum`]: reflectances and emitters differ).
    Spectrum(Vec<(f64, f64)>),
    /// `<spectrum value="v">`: a constant spectrum, grey `v` as a
    /// reflectance but not as an emitter's radiance (see [`crate::math::spectrum`]).
    UniformSpectrum(f64),
}

impl Value {
    /// The type as written in XML (`float`, `rgb`...), for messages.
    pub fn type_name(&self) -> &'static str {
        match self {
            Value::Bool(_) => "a boolean",
            Value::Int(_) => "an integer",
            Value::Float(_) => "a float",
            Value::String(_) => "a string",
            Value::Rgb(_) => "an rgb colour",
            Value::Point(_) => "a point",
            Value::Vector(_) => "a vector",
            Value::Transform(_) => "a transform",
            Value::Spectrum(_) => "a wavelength:value spectrum",
            Value::UniformSpectrum(_) => "a single-valued spectrum",
        }
    }
}

/// Splits a list at commas and spaces (and the other white space XML
/// attribute normalisation would have turned into spaces), skipping empty tokens.
pub(crate) fn tokenize(text: &str) -> Vec<&str> {
    text.split(|c: char| c == ',' || c.is_ascii_whitespace())
        .filter(|t| !t.is_empty())
        .collect()
}

/// Parses a float as Mitsuba 3.9.1 does (measured with its parser): white
/// space around the number is skipped, then one optional `+`, then what
/// `from_chars` reads (so `+-1` is −1, as in Mitsuba, while `+ 1`, `++1`,
/// `-+1` and a lone `+` are errors); `name` and `loc` are for the error.
pub(crate) fn parse_float(text: &str, name: &str, loc: &Location) -> Result<f64, SceneError> {
    let bad = || SceneError::bad_value(loc.clone(), name, text, "a floating-point number");
    let trimmed = text.trim_matches([' ', '\t', '\n', '\r']);
    let trimmed = trimmed.strip_prefix('+').unwrap_or(trimmed);
    let starts_ok = trimmed.starts_with(|c: char| c.is_ascii_digit() || c == '-' || c == '.')
        || trimmed.starts_with(['i', 'I', 'n', 'N']);
    if !starts_ok {
        return Err(bad());
    }
    let v: f64 = trimmed.parse().map_err(|_| bad())?;
    if !v.is_finite() {
        return Err(SceneError::NonFinite {
            loc: loc.clone(),
            name: name.to_string(),
        });
    }
    Ok(v)
}

/// Parses a 64-bit integer as Mitsuba does (`std::from_chars` after leading
/// white space, then only white space).
pub(crate) fn parse_int(text: &str, name: &str, loc: &Location) -> Result<i64, SceneError> {
    let t = text.trim();
    let digits = t.strip_prefix('-').unwrap_or(t);
    if digits.is_empty() || !digits.bytes().all(|b| b.is_ascii_digit()) {
        return Err(SceneError::bad_value(loc.clone(), name, text, "an integer"));
    }
    t.parse()
        .map_err(|_| SceneError::bad_value(loc.clone(), name, text, "a 64-bit integer"))
}

/// Parses `true`/`false`, any case.
pub(crate) fn parse_bool(text: &str, name: &str, loc: &Location) -> Result<bool, SceneError> {
    if text.eq_ignore_ascii_case("true") {
        Ok(true)
    } else if text.eq_ignore_ascii_case("false") {
        Ok(false)
    } else {
        Err(SceneError::bad_value(
            loc.clone(),
            name,
            text,
            "\"true\" or \"false\"",
        ))
    }
}

/// Parses a list of exactly `counts` (one of) numbers.
pub(crate) fn parse_floats(
    text: &str,
    counts: &[usize],
    name: &str,
    loc: &Location,
    expected: &str,
) -> Result<Vec<f64>, SceneError> {
    let tokens = tokenize(text);
    if !counts.contains(&tokens.len()) {
        return Err(SceneError::bad_value(
            loc.clone(),
            name,
            text,
            format!("{expected} (got {} numbers)", tokens.len()),
        ));
    }
    tokens.iter().map(|t| parse_float(t, name, loc)).collect()
}

/// Three numbers as a `Vec3` (f32), rejecting values that overflow f32.
pub(crate) fn vec3_checked(v: [f64; 3], name: &str, loc: &Location) -> Result<Vec3, SceneError> {
    let out = Vec3::new(v[0] as f32, v[1] as f32, v[2] as f32);
    if !out.is_finite() {
        return Err(SceneError::NonFinite {
            loc: loc.clone(),
            name: name.to_string(),
        });
    }
    Ok(out)
}

/// Parses a `<spectrum value>`: one number (a uniform spectrum) or
/// increasing `wavelength:value` pairs, at least two.
pub(crate) fn parse_spectrum(text: &str, name: &str, loc: &Location) -> Result<Value, SceneError> {
    let tokens = tokenize(text);
    if tokens.len() == 1 && !tokens[0].contains(':') {
        let v = parse_float(tokens[0], name, loc)?;
        vec3_checked([v; 3], name, loc)?;
        return Ok(Value::UniformSpectrum(v));
    }
    let expected = "one number or increasing \"wavelength:value\" pairs (at least two)";
    let mut pairs = Vec::with_capacity(tokens.len());
    for token in &tokens {
        let mut parts = token.split(':').filter(|p| !p.is_empty());
        let (Some(w), Some(v), None) = (parts.next(), parts.next(), parts.next()) else {
            return Err(SceneError::bad_value(loc.clone(), name, text, expected));
        };
        pairs.push((parse_float(w, name, loc)?, parse_float(v, name, loc)?));
    }
    if pairs.len() < 2 || pairs.windows(2).any(|w| w[1].0 <= w[0].0) {
        return Err(SceneError::bad_value(loc.clone(), name, text, expected));
    }
    Ok(Value::Spectrum(pairs))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn loc() -> Location {
        Location::start_of("t.xml")
    }

    #[test]
    fn floats_like_fast_float() {
        for (s, v) in [
            ("1e-3", 1e-3),
            (".5", 0.5),
            ("-0", 0.0),
            ("5.", 5.0),
            ("2 ", 2.0),
            ("-.25", -0.25),
            // Accepted by Mitsuba 3.9.1 (measured: a sphere radius written
            // so loads with that radius, a `+` also in translate and rgb lists).
            ("+0.3", 0.3),
            (" +0.5 ", 0.5),
            (" 1", 1.0),
            ("\t1", 1.0),
            ("+1e+1", 10.0),
            ("+.5", 0.5),
            ("+-1", -1.0),
        ] {
            assert_eq!(parse_float(s, "x", &loc()).unwrap(), v, "{s}");
        }
        // Refused by Mitsuba 3.9.1 too ("could not parse floating point value").
        for s in [
            "abc", "", "1x", "1,5", "0x10", "+ 1", "++1", "-+1", "+", "+.", "+0x10",
        ] {
            let e = parse_float(s, "x", &loc()).unwrap_err();
            assert!(matches!(e, SceneError::BadValue { .. }), "{s}: {e}");
            assert!(
                e.to_string().contains("expected a floating-point number"),
                "{e}"
            );
        }
        for s in ["nan", "inf", "-inf", "1e400", "NaN", "infinity"] {
            assert!(
                matches!(
                    parse_float(s, "x", &loc()),
                    Err(SceneError::NonFinite { .. })
                ),
                "{s}"
            );
        }
    }

    #[test]
    fn integers_must_be_integral() {
        assert_eq!(parse_int(" 42 ", "n", &loc()).unwrap(), 42);
        assert_eq!(parse_int("-7", "n", &loc()).unwrap(), -7);
        for s in ["1.5", "1e3", "abc", "", "+1", "-", "99999999999999999999"] {
            let e = parse_int(s, "n", &loc()).unwrap_err();
            assert!(e.to_string().contains("expected a"), "{s}: {e}");
        }
    }

    #[test]
    fn booleans_any_case() {
        assert!(parse_bool("TRUE", "b", &loc()).unwrap());
        assert!(!parse_bool("False", "b", &loc()).unwrap());
        assert!(parse_bool("1", "b", &loc()).is_err());
    }

    #[test]
    fn lists_split_at_commas_and_spaces() {
        assert_eq!(tokenize("1, 2 ,3"), ["1", "2", "3"]);
        assert_eq!(tokenize("1,,2"), ["1", "2"]);
        assert!(parse_floats("1 2", &[1, 3], "c", &loc(), "1 or 3 numbers").is_err());
    }

    #[test]
    fn spectra() {
        assert_eq!(
            parse_spectrum("0.5", "s", &loc()).unwrap(),
            Value::UniformSpectrum(0.5)
        );
        assert_eq!(
            parse_spectrum("400:0.1, 500:0.2", "s", &loc()).unwrap(),
            Value::Spectrum(vec![(400.0, 0.1), (500.0, 0.2)])
        );
        assert!(parse_spectrum("500:0.1, 400:0.2", "s", &loc()).is_err());
        assert!(parse_spectrum("400:0.1", "s", &loc()).is_err());
        assert!(parse_spectrum("400:0.1:3, 500:1", "s", &loc()).is_err());
    }
}
