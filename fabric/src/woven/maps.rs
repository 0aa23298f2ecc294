//! Microstructure maps of one UV tile: normal, tangent, height and yarn id,
//! as FabricGen's figure 5 shows them (CVPR 2026, section 4.1), so the
//! microstructure can be inspected or taken to another renderer.
//!
//! Pixel `(i, j)` (row 0 at the top) samples `uv = ((i + ½)/n, 1 − (j + ½)/n)`
//! and shows the layer visible from above ([`WovenModel::query_above`]): the
//! face yarn, else the upper surface of the back yarn seen through a gap. In a hole the normal is `(0, 0, 1)`, the tangent 0, the height the
//! tile minimum and the id 0.
//!
//! | map | float (EXR) | 8-bit (PNG) |
//! |---|---|---|
//! | normal | shading-frame n | `255·(n/2 + ½)` |
//! | tangent | shading-frame t | `255·(t/2 + ½)` |
//! | height | cells above the mid-plane | normalised to the tile's range |
//! | yarn id | `(system, index, ply)`, system 0 hole, 1 warp, 2 weft | a colour per yarn: warps red-yellow, wefts blue-cyan, plies by brightness |
//! | flyaway | `(t, mask)` of the flyaway layer, 0 where absent | the mask |

use super::{System, WovenModel};
use glam::{Vec2, Vec3, Vec4};

/// The four maps of one tile, row-major, row 0 at the top.
#[derive(Clone, Debug, PartialEq)]
pub struct MicroMaps {
    /// Side length in pixels.
    pub size: usize,
    /// Shading normals.
    pub normal: Vec<Vec3>,
    /// Fibre directions (zero in holes).
    pub tangent: Vec<Vec3>,
    /// Heights, cells above the mid-plane.
    pub height: Vec<f32>,
    /// `(system, index, ply)` as floats; system 0 = hole, 1 = warp, 2 = weft.
    pub yarn_id: Vec<Vec3>,
    /// Flyaway fibre `(tangent, mask)`, zero where there is none.
    pub flyaway: Vec<Vec4>,
}

impl MicroMaps {
    /// Samples `model` over UV [0, 1]² at `size × size` pixels.
    pub fn render(model: &WovenModel, size: usize) -> Self {
        let n = size * size;
        let mut m = Self {
            size,
            normal: Vec::with_capacity(n),
            tangent: Vec::with_capacity(n),
            height: Vec::with_capacity(n),
            yarn_id: Vec::with_capacity(n),
            flyaway: Vec::with_capacity(n),
        };
        let mut holes = Vec::new();
        for j in 0..size {
            for i in 0..size {
                let uv = Vec2::new(
                    (i as f32 + 0.5) / size as f32,
                    1.0 - (j as f32 + 0.5) / size as f32,
                );
                let s = model.query_above(uv);
                m.flyaway
                    .push(s.flyaway.map_or(Vec4::ZERO, |f| f.tangent.extend(f.mask)));
                match s.visible() {
                    Some(l) => {
                        m.normal.push(l.normal);
                        m.tangent.push(l.tangent);
                        m.height.push(l.height);
                        let sys = match l.yarn.system {
                            System::Warp => 1.0,
                            System::Weft => 2.0,
                        };
                        m.yarn_id
                            .push(Vec3::new(sys, l.yarn.index as f32, l.yarn.ply as f32));
                    }
                    None => {
                        holes.push(m.height.len());
                        m.normal.push(Vec3::Z);
                        m.tangent.push(Vec3::ZERO);
                        m.height.push(0.0);
                        m.yarn_id.push(Vec3::ZERO);
                    }
                }
            }
        }
        let lo = m.height.iter().copied().fold(f32::INFINITY, f32::min);
        for h in holes {
            m.height[h] = lo;
        }
        m
    }

    /// 8-bit RGB of the normal map.
    pub fn normal_rgb8(&self) -> Vec<u8> {
        vectors_rgb8(&self.normal)
    }

    /// 8-bit RGB of the tangent map.
    pub fn tangent_rgb8(&self) -> Vec<u8> {
        vectors_rgb8(&self.tangent)
    }

    /// 8-bit grey of the height map, normalised to the tile's range.
    pub fn height_gray8(&self) -> Vec<u8> {
        let lo = self.height.iter().copied().fold(f32::INFINITY, f32::min);
        let hi = self
            .height
            .iter()
            .copied()
            .fold(f32::NEG_INFINITY, f32::max);
        let span = (hi - lo).max(1e-6);
        self.height
            .iter()
            .map(|h| quantise((h - lo) / span))
            .collect()
    }

    /// 8-bit grey of the flyaway mask.
    pub fn flyaway_gray8(&self) -> Vec<u8> {
        self.flyaway.iter().map(|f| quantise(f.w)).collect()
    }

    /// 8-bit RGB of the yarn id map.
    pub fn yarn_id_rgb8(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(3 * self.yarn_id.len());
        for id in &self.yarn_id {
            let (sys, index, ply) = (id.x as u32, id.y as u32, id.z);
            let hue = (index as f32 * 0.618_034).fract();
            let shade = 1.0 - 0.25 * ply;
            let c = match sys {
                1 => Vec3::new(1.0, 0.25 + 0.6 * hue, 0.1) * shade,
                2 => Vec3::new(0.1, 0.35 + 0.6 * hue, 1.0) * shade,
                _ => Vec3::ZERO,
            };
            out.extend([quantise(c.x), quantise(c.y), quantise(c.z)]);
        }
        out
    }
}

fn quantise(x: f32) -> u8 {
    (x.clamp(0.0, 1.0) * 255.0).round() as u8
}

fn vectors_rgb8(v: &[Vec3]) -> Vec<u8> {
    v.iter()
        .flat_map(|n| {
            let c = *n * 0.5 + Vec3::splat(0.5);
            [quantise(c.x), quantise(c.y), quantise(c.z)]
        })
        .collect()
}
