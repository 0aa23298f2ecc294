//! `<transform>` operations, as Mitsuba 3.9.1 builds them (`parse_transform_node`).
//!
//! Each operation multiplies the accumulated matrix **from the left**, so
//! `M = op_n ··· op_1`: the first operation written is applied first. All
//! arithmetic is in f64, as in Mitsuba, and converted to f32 at the end.
//!
//! | element | attributes |
//! |---|---|
//! | `translate` | `x y z` (missing: 0) or `value` with 1 (replicated) or 3 numbers |
//! | `scale` | `x y z` (missing: 1) or `value` with 1 (uniform) or 3 numbers |
//! | `rotate` | axis `x y z` (missing: 0) or `value`; `angle` in degrees, required. The axis is **not normalised** (Rodrigues on the raw axis); a zero axis is an error |
//! | `matrix` | `value`: 16 numbers row-major, or 9 (a 3×3 block) |
//! | `lookat` | `origin`, `target` (3 numbers each, required), `up` (optional; absent or zero: any vector orthogonal to the view direction) |

use super::element::Elem;
use super::value::{parse_float, parse_floats};
use crate::error::SceneError;
use glam::{DMat4, DVec3, DVec4};

/// Applies one operation element to `m`; `name` is the transform property (for messages).
pub(crate) fn apply_op(elem: &Elem, m: DMat4) -> Result<DMat4, SceneError> {
    let op = match elem.tag.as_str() {
        "translate" => DMat4::from_translation(xyz(elem, 0.0, &[])?),
        "scale" => DMat4::from_scale(xyz(elem, 1.0, &[])?),
        "rotate" => {
            let axis = xyz(elem, 0.0, &["angle"])?;
            let angle_text = elem.require("angle")?;
            let angle = parse_float(angle_text, "angle", &elem.loc)?;
            if axis == DVec3::ZERO {
                return Err(SceneError::bad_value(
                    elem.loc.clone(),
                    "rotate axis",
                    "0 0 0",
                    "a non-zero rotation axis",
                ));
            }
            rotate(axis, angle)
        }
        "matrix" => {
            elem.check_attrs(&["value"], &["value"])?;
            let text = elem.require("value")?;
            let v = parse_floats(text, &[9, 16], "matrix", &elem.loc, "9 or 16 numbers")?;
            matrix_row_major(&v)
        }
        "lookat" => {
            elem.check_attrs(&["origin", "target", "up"], &["origin", "target"])?;
            let origin = vec3_attr(elem, "origin")?;
            let target = vec3_attr(elem, "target")?;
            let up = match elem.attr("up") {
                Some(text) if !text.is_empty() => vec3_attr(elem, "up")?,
                _ => DVec3::ZERO,
            };
            let m = look_at(origin, target, up);
            if !m.is_finite() {
                return Err(SceneError::invalid(
                    elem.loc.clone(),
                    "invalid lookat: origin and target must differ and up must not be parallel to the view direction",
                ));
            }
            m
        }
        other => {
            return Err(SceneError::UnknownTag {
                loc: elem.loc.clone(),
                tag: other.to_string(),
                expected: "a transform operation: translate, rotate, scale, matrix or lookat"
                    .into(),
            })
        }
    };
    let out = op * m;
    if !out.is_finite() {
        return Err(SceneError::NonFinite {
            loc: elem.loc.clone(),
            name: elem.tag.clone(),
        });
    }
    Ok(out)
}

/// `x y z` attributes (each defaulting to `default`) or a `value` of 1 or 3
/// numbers; `extra` are further allowed attributes.
fn xyz(elem: &Elem, default: f64, extra: &[&str]) -> Result<DVec3, SceneError> {
    let mut allowed = vec!["x", "y", "z", "value"];
    allowed.extend_from_slice(extra);
    elem.check_attrs(&allowed, &[])?;
    if let Some(text) = elem.attr("value") {
        if ["x", "y", "z"].iter().any(|a| elem.attr(a).is_some()) {
            return Err(SceneError::invalid(
                elem.loc.clone(),
                format!("<{}> cannot mix \"value\" with \"x\"/\"y\"/\"z\"", elem.tag),
            ));
        }
        let v = parse_floats(text, &[1, 3], &elem.tag, &elem.loc, "1 or 3 numbers")?;
        return Ok(if v.len() == 1 {
            DVec3::splat(v[0])
        } else {
            DVec3::new(v[0], v[1], v[2])
        });
    }
    let mut c = [default; 3];
    for (i, a) in ["x", "y", "z"].iter().enumerate() {
        if let Some(text) = elem.attr(a) {
            c[i] = parse_float(text, a, &elem.loc)?;
        }
    }
    Ok(DVec3::from_array(c))
}

/// An attribute holding exactly 3 numbers.
fn vec3_attr(elem: &Elem, name: &str) -> Result<DVec3, SceneError> {
    let text = elem.require(name)?;
    let v = parse_floats(text, &[3], name, &elem.loc, "3 numbers")?;
    Ok(DVec3::new(v[0], v[1], v[2]))
}

/// Rotation by `angle_deg` around the raw (not normalised) `axis`,
/// right-handed: Mitsuba's `Transform::rotate`.
pub fn rotate(axis: DVec3, angle_deg: f64) -> DMat4 {
    let (s, c) = angle_deg.to_radians().sin_cos();
    let a = axis;
    let k = 1.0 - c;
    // Rows of the Rodrigues matrix; glam is column-major, hence the transpose.
    DMat4::from_cols(
        DVec4::new(
            a.x * a.x * k + c,
            a.x * a.y * k - a.z * s,
            a.x * a.z * k + a.y * s,
            0.0,
        ),
        DVec4::new(
            a.y * a.x * k + a.z * s,
            a.y * a.y * k + c,
            a.y * a.z * k - a.x * s,
            0.0,
        ),
        DVec4::new(
            a.z * a.x * k - a.y * s,
            a.z * a.y * k + a.x * s,
            a.z * a.z * k + c,
            0.0,
        ),
        DVec4::W,
    )
    .transpose()
}

/// 16 numbers row-major, or 9 for the upper-left 3×3 block (other lengths:
/// the first 9 are used).
pub fn matrix_row_major(v: &[f64]) -> DMat4 {
    let n = if v.len() == 16 { 4 } else { 3 };
    let mut rows = DMat4::IDENTITY.to_cols_array_2d();
    for (i, row) in rows.iter_mut().enumerate().take(n) {
        for (j, x) in row.iter_mut().enumerate().take(n) {
            *x = v[i * n + j];
        }
    }
    DMat4::from_cols_array_2d(&rows).transpose()
}

/// Mitsuba's `look_at`: columns (left, up', dir, origin) with
/// dir = normalize(target − origin), left = normalize(up × dir), up' = dir × left.
/// A zero `up` is replaced by a vector orthogonal to dir.
pub fn look_at(origin: DVec3, target: DVec3, up: DVec3) -> DMat4 {
    let dir = (target - origin).normalize();
    let up = if up == DVec3::ZERO {
        coordinate_system(dir).0
    } else {
        up
    };
    let left = up.cross(dir).normalize();
    let new_up = dir.cross(left);
    DMat4::from_cols(
        left.extend(0.0),
        new_up.extend(0.0),
        dir.extend(0.0),
        origin.extend(1.0),
    )
}

/// Duff et al. 2017 orthonormal basis, as Mitsuba's `coordinate_system`.
fn coordinate_system(n: DVec3) -> (DVec3, DVec3) {
    let sign = 1.0f64.copysign(n.z);
    let a = -1.0 / (sign + n.z);
    let b = n.x * n.y * a;
    (
        DVec3::new(n.x * n.x * a * sign + 1.0, b * sign, -n.x * sign),
        DVec3::new(b, sign + n.y * n.y * a, -n.y),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: DVec3, b: DVec3) -> bool {
        (a - b).length() < 1e-12
    }

    #[test]
    fn rotate_y_90_maps_x_to_minus_z() {
        let m = rotate(DVec3::Y, 90.0);
        assert!(close(m.transform_vector3(DVec3::X), -DVec3::Z));
        let m = rotate(DVec3::X, -90.0);
        assert!(close(m.transform_vector3(DVec3::Z), DVec3::Y));
    }

    #[test]
    fn rotate_axis_is_not_normalised() {
        let m = rotate(DVec3::new(0.0, 2.0, 0.0), 90.0);
        assert!(close(
            m.transform_vector3(DVec3::X),
            DVec3::new(0.0, 0.0, -2.0)
        ));
    }

    #[test]
    fn matrix_is_row_major() {
        let v: Vec<f64> = (0..16).map(|i| i as f64).collect();
        let m = matrix_row_major(&v);
        // Row 0 is (0 1 2 3): the translation is the last column.
        assert_eq!(m.row(0), DVec4::new(0.0, 1.0, 2.0, 3.0));
        assert_eq!(m.w_axis, DVec4::new(3.0, 7.0, 11.0, 15.0));
        let m3 = matrix_row_major(&[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0]);
        assert_eq!(m3.row(1), DVec4::new(4.0, 5.0, 6.0, 0.0));
        assert_eq!(m3.row(3), DVec4::W);
    }

    #[test]
    fn lookat_columns() {
        let m = look_at(DVec3::new(0.0, 0.0, 4.0), DVec3::ZERO, DVec3::Y);
        // dir = -z, left = normalize(y × -z) = -x, up' = dir × left = +y.
        assert!(close(m.z_axis.truncate(), -DVec3::Z));
        assert!(close(m.x_axis.truncate(), -DVec3::X));
        assert!(close(m.y_axis.truncate(), DVec3::Y));
        assert_eq!(m.w_axis, DVec4::new(0.0, 0.0, 4.0, 1.0));
    }

    #[test]
    fn lookat_zero_up_is_orthonormal() {
        let m = look_at(DVec3::ZERO, DVec3::new(1.0, 2.0, 3.0), DVec3::ZERO);
        let (l, u, d) = (
            m.x_axis.truncate(),
            m.y_axis.truncate(),
            m.z_axis.truncate(),
        );
        assert!(
            l.dot(d).abs() < 1e-12 && u.dot(d).abs() < 1e-12 && (l.length() - 1.0).abs() < 1e-12
        );
    }

    #[test]
    fn lookat_parallel_up_is_nan() {
        assert!(!look_at(DVec3::ZERO, DVec3::Y, DVec3::Y).is_finite());
    }
}
