//! # The procedural woven model: yarn microstructure queried at any point
//!
//! A point `(U, V)` on the cloth maps to fabric coordinates `X = U·R_U·E`,
//! `Y = V·R_V·P` (cells), to the float of the draft cell it falls in
//! ([`floats`]), and from there analytically to the geometry of the yarn, ply
//! and fibre under it: the curved cylinder ([`cylinder`], Irawan & Marschner
//! 2012) for one ply or the curved helix ([`helix`], FabricGen eqs. 1-5) for
//! several, with fibre twist ([`twist`]), yarn sliding ([`sliding`], FabricGen
//! eqs. 6-7) and flyaway fibres ([`flyaway`]). Nothing is baked: a close-up
//! at any magnification stays sharp and costs no memory
//! (`docs/woven-model.md`, FabricGen CVPR 2026 sections 4.1-4.2).
//!
//! ## Frames and outputs
//! All vectors are in the **local shading frame**: `x̂ = normalize(∂P/∂U)`
//! (+X, along the weft), `ŷ = N × x̂` (+Y, along the warp), `z = N` the macro
//! normal. A yarn-local vector `(l_a, l_b, l_z)` maps to `(l_a, l_b, l_z)`
//! for a weft and `(−l_b, l_a, l_z)` for a warp (spec section 1): both are
//! proper rotations, so ψ has the same handedness for warp and weft.
//!
//! [`WovenModel::query`] returns a [`YarnSample`]: the face layer (the upper
//! surface of the face yarn), the back layer (the complement draft with
//! `u → −u`, spec section 2.2; the **underside** of the back yarn, what is
//! seen from below: the lowest ply, the fibres of the lower surface, whose
//! twist leans the other way in the plane, [`cylinder::eval_under`],
//! [`Helix::eval_under`]) and the flyaway fibre, each `None` where absent. `front == None` is a gap between
//! yarns (or between plies); front and back both `None` is a hole.
//!
//! ## Heights \[I\]
//! Heights are in cells above the fabric mid-plane, where the spines of face and
//! back yarns cross at the interlacings: a face yarn has
//! `h = r cos φ + cos u (R + r_ply cos v) − R cos u_max` (eq. 4 shifted), a back
//! yarn's spine is the mirror image below the plane, and its layer is the
//! underside, `h = r cos φ − cos u·r_ply cos v − (R cos u − R cos u_max)`. The
//! height-field scaling `s_h` (spec section 3.2) multiplies h and tilts n, t.
//!
//! ## Ply phase \[I, improves on spec section 4.2 item 3\]
//! The phase advances along the yarn at `ν = α_p R u_max/(L/2)` per cell in each
//! segment (face or back), accumulated along the yarn through every float and
//! under-pass, so the plies are continuous along the whole yarn even where
//! floats of different length alternate. To keep the texture seamless over the
//! UV tile the per-yarn turn over one repeat, `Φ`, is rescaled so that
//! `R·Φ = 2π m` (m the nearest non-zero integer); over many repeats the
//! change to `α_p` is negligible.
//!
//! ## Periodicity
//! Geometry repeats with the draft (`X → X + E`, `Y → Y + P`). Sliding and
//! flyaway noise repeat over the whole UV tile (`R_U·E × R_V·P` cells), so
//! `query(uv) == query(uv + k)` for integer k and any tiling is seamless.
//!
//! ## Parameters
//! See [`params`] for the table (name, type, default, meaning) of
//! [`YarnParams`] / [`SystemParams`] / [`FlyawayParams`]; [`presets`] holds
//! Irawan & Marschner's six fabrics and the figure-5 yarns.
//!
//! ## What is ours rather than the paper's
//! Items the spec marks \[I\] and how they are resolved here: the ply layout
//! (touching plies) and visible-ply rule, the ply phase accumulated along the
//! yarn with tile closure (above), heights above the mid-plane and the back
//! layer's mirrored spine (above), the sliding noise (periodic over the UV tile,
//! [`sliding`]), the whole flyaway construction ([`flyaway`]), the coverage
//! rule `|b| ≤ W/2` (so W = 1 leaves no gap), never-interlacing yarns (an
//! error, or straight yarns with `allow_endless_floats`), and κ ignored.
//!
//! ## References
//! - Tang, Luo, Wang, Ling, Yang, Wang, "FabricGen: Microstructure-Aware Woven
//!   Fabric Generation", CVPR 2026: section 4.1 eqs. 1-5 (curved helix),
//!   section 4.2 eqs. 6-7 (sliding) and flyaways; figure 5 (maps).
//! - Irawan & Marschner, "Specular Reflection from Woven Cloth", ACM TOG 31(1), 2012
//!   (curved cylinder, u/v mapping, presets).
//! - Jin, Wang, Hašan, Guo, Marschner, Yan, "Woven Fabric Capture from a Single
//!   Photo", SIGGRAPH Asia 2022 (the cylinder model with SpongeCake).
//! - `docs/woven-model.md` (this crate's implementation spec), sections 1-9, checks in 11.
//!
//! ## Cost
//! A query is a few hundred floating-point operations and no memory beyond
//! the per-cell table of the draft (`cargo bench -p fabric --bench
//! yarn_query`: about 40 ns for the cylinder and 120 ns for the 3-ply helix
//! with sliding, face and back layer together, on one core of the
//! development machine). What keeps it there: the plies of a helix are
//! evaluated four at a time in SIMD lanes ([`helix`]); floors use the
//! `1.5·2⁵²` rounding trick instead of libm or saturating conversions and
//! the elementary functions are short polynomials ([`fastmath`]); the face
//! and back across-positions (noise, then the inverse sliding map) are
//! computed before either layer so the two dependency chains overlap; the
//! warp/weft choice is arithmetic, not a branch.
//!
//! ## Command line
//! `fabricgen maps "basket 2" --plies 3 --size 512 -o out/` writes the maps of
//! one tile (see `src/cmd/maps.rs`).
//!
//! ## Usage
//! ```
//! use fabric::{Draft, woven::{WovenModel, YarnParams}};
//! let plain = Draft::from_rows(&[vec![true, false], vec![false, true]]).unwrap();
//! let model = WovenModel::new(&plain, &YarnParams::new()).unwrap();
//! let s = model.query(glam::Vec2::new(0.3, 0.7));
//! let top = s.front.expect("W = 1 covers the face");
//! assert!((top.normal.length() - 1.0).abs() < 1e-5);
//! ```

pub mod cylinder;
pub mod error;
pub mod fastmath;
pub mod floats;
pub mod flyaway;
pub mod helix;
pub mod maps;
pub mod noise;
pub mod param_set;
pub mod params;
mod phase;
pub mod presets;
pub mod sliding;
pub mod twist;

pub use error::WovenError;
pub use floats::{FloatCell, FloatTable, Side};
pub use flyaway::FlyawaySample;
pub use param_set::YarnSettings;
pub use params::{FlyawayParams, SystemParams, YarnParams};

use crate::Draft;
use glam::{DVec2, Vec2, Vec3};
use helix::Helix;
use sliding::SlidingNoise;
use twist::Twist;

/// A yarn system.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum System {
    /// Warp ends, running along +Y.
    Warp,
    /// Weft picks, running along +X.
    Weft,
}

impl std::fmt::Display for System {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            System::Warp => "warp end",
            System::Weft => "weft pick",
        })
    }
}

/// Which yarn (and ply) lies under a point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct YarnRef {
    /// Warp or weft.
    pub system: System,
    /// End index (warp) or pick index (weft) within the draft repeat, for
    /// per-yarn colour look-ups.
    pub index: u32,
    /// Visible ply, `0..plies` (0 for a single-ply yarn).
    pub ply: u32,
}

/// One yarn layer at a point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LayerSample {
    /// Unit shading normal (n_z ≥ 0), shading frame. The face layer gives
    /// its yarn's upper surface; the back layer its yarn's **underside**
    /// (the surface seen from below: lowest ply, its fibres), whose outward
    /// normal is `−normal`.
    pub normal: Vec3,
    /// Unit fibre direction, shading frame (sign arbitrary: fibre SGGX is even).
    pub tangent: Vec3,
    /// Height above the mid-plane, cells.
    pub height: f32,
    /// The yarn.
    pub yarn: YarnRef,
}

/// Everything the model knows at a point; plain data.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct YarnSample {
    /// The face yarn, `None` in a gap.
    pub front: Option<LayerSample>,
    /// The back yarn seen through the face, `None` in a gap.
    pub back: Option<LayerSample>,
    /// The flyaway fibre on top, if any.
    pub flyaway: Option<FlyawaySample>,
}

impl YarnSample {
    /// The point falls in a gap between face yarns (or plies).
    pub fn is_gap(&self) -> bool {
        self.front.is_none()
    }

    /// No yarn at all: light passes (spongecake.md section 7).
    pub fn is_hole(&self) -> bool {
        self.front.is_none() && self.back.is_none()
    }

    /// The topmost yarn layer: the face, else the back.
    pub fn visible(&self) -> Option<&LayerSample> {
        self.front.as_ref().or(self.back.as_ref())
    }
}

/// Constants of one yarn system.
#[derive(Clone, Copy, Debug)]
struct SystemConst {
    r_y: f32,
    pi_over_w: f32,
    twist: Twist,
    helix: Helix,
    cylinder: bool,
    ply_phase: f32,
    sliding: f32,
    noise: SlidingNoise,
    height_scale: f32,
}

/// Precomputed float of one cell on one side, with the system's arc constants.
#[derive(Clone, Copy, Debug)]
struct CellLayer {
    system: System,
    /// 0 for a warp, 1 for a weft (index into `systems`).
    sys: usize,
    /// 1.0 for a warp, 0.0 for a weft.
    warp: f32,
    yarn: u32,
    a0: f32,
    /// `±u_max/(L/2)`, negative on the back (`u → −u`); 0 for a straight yarn.
    u_scale: f32,
    r_spine: f32,
    /// `R cos u_max`, the spine height of the float ends above the arc centre.
    spine_end: f32,
    /// 1.0 on the back, 0.0 on the face.
    back: f32,
    /// Ply phase at the float centre (this tile's instance), before `ply_phase`.
    phase: f32,
    /// Phase advance per cell along the yarn.
    nu: f32,
    /// Phase turn per repeat of this yarn.
    turn: f32,
}

/// The procedural woven microstructure of one draft.
#[derive(Clone, Debug)]
pub struct WovenModel {
    ends: u32,
    picks: u32,
    repeats: (u32, u32),
    tile: DVec2,
    /// The tile in cells, `(R_U·E, R_V·P)`.
    tile_cells: (u32, u32),
    /// `(1/E, 1/P)`.
    inv: DVec2,
    face: Vec<CellLayer>,
    back: Vec<CellLayer>,
    face_floats: FloatTable,
    back_floats: FloatTable,
    /// Warp, weft.
    systems: [SystemConst; 2],
    flyaway: Option<flyaway::Flyaway>,
}

impl SystemConst {
    fn new(p: &SystemParams, orthogonalize: bool, noise: SlidingNoise) -> Self {
        let w = p.relative_width();
        Self {
            r_y: 0.5 * w,
            pi_over_w: std::f32::consts::PI / w,
            twist: Twist::new(p.psi),
            helix: Helix::new(
                p.plies,
                p.ply_offset(),
                p.resolved_ply_radius(),
                p.helix_speed,
                orthogonalize,
            ),
            cylinder: p.plies == 1,
            ply_phase: p.ply_phase,
            sliding: p.sliding,
            noise,
            height_scale: p.height_scale,
        }
    }
}

impl WovenModel {
    /// Builds the model; validates `params` and rejects drafts with a yarn that
    /// never interlaces.
    pub fn new(draft: &Draft, params: &YarnParams) -> Result<Self, WovenError> {
        params.validate()?;
        let build = if params.allow_endless_floats {
            FloatTable::build_lenient
        } else {
            FloatTable::build
        };
        for (system, list, yarns) in [
            (System::Warp, &params.yarn_u_max[0], draft.width),
            (System::Weft, &params.yarn_u_max[1], draft.height),
        ] {
            if !list.is_empty() && yarns % list.len() != 0 {
                return Err(WovenError::YarnListLength {
                    system,
                    len: list.len(),
                    yarns,
                });
            }
        }
        let face_floats = build(draft, Side::Face)?;
        let back_floats = build(draft, Side::Back)?;
        let (e, p) = (draft.width as u32, draft.height as u32);
        let (ru, rv) = (params.repeats_u, params.repeats_v);
        let tile_x = e.checked_mul(ru).ok_or(WovenError::InvalidParameter {
            name: "repeats_u",
            value: f64::from(ru),
            reason: "repeats x draft width overflows",
        })?;
        let tile_y = p.checked_mul(rv).ok_or(WovenError::InvalidParameter {
            name: "repeats_v",
            value: f64::from(rv),
            reason: "repeats x draft height overflows",
        })?;
        let seed = params.seed;
        // warp: along Y, tile_x yarns in the tile; weft: along X, tile_y yarns
        let warp_noise = SlidingNoise::new(
            tile_y,
            tile_x,
            params.warp.sliding_wavelength,
            noise::hash3(seed, 1, 77),
        );
        let weft_noise = SlidingNoise::new(
            tile_x,
            tile_y,
            params.weft.sliding_wavelength,
            noise::hash3(seed, 2, 77),
        );
        let warp = SystemConst::new(&params.warp, params.orthogonalize_ply, warp_noise);
        let weft = SystemConst::new(&params.weft, params.orthogonalize_ply, weft_noise);
        let layer = |fc: &FloatCell, back: bool| {
            let sp = match fc.system {
                System::Warp => &params.warp,
                System::Weft => &params.weft,
            };
            let len = fc.len as f32;
            // the yarn's own spine inclination (per-yarn take-up)
            let u_max = params.u_max_of(fc.system, fc.yarn);
            let arc = if fc.endless {
                None
            } else {
                cylinder::spine_radius(len, u_max, sp.relative_width())
            };
            let (u_scale, r_spine, spine_end) = match arc {
                Some(r) => (u_max / (0.5 * len), r, r * u_max.cos()),
                None => (0.0, 0.0, 0.0),
            };
            CellLayer {
                system: fc.system,
                sys: if fc.system == System::Warp { 0 } else { 1 },
                warp: if fc.system == System::Warp { 1.0 } else { 0.0 },
                yarn: fc.yarn,
                a0: fc.a0,
                u_scale: if back { -u_scale } else { u_scale },
                r_spine,
                spine_end,
                back: if back { 1.0 } else { 0.0 },
                phase: 0.0,
                nu: 0.0,
                turn: 0.0,
            }
        };
        let mut face: Vec<CellLayer> = face_floats.cells.iter().map(|c| layer(c, false)).collect();
        let mut back: Vec<CellLayer> = back_floats.cells.iter().map(|c| layer(c, true)).collect();
        phase::accumulate(draft, params, &mut face, &mut back);
        let flyaway =
            flyaway::Flyaway::new(&params.flyaway, (tile_x, tile_y), noise::hash3(seed, 3, 77));
        Ok(Self {
            ends: e,
            picks: p,
            repeats: (ru, rv),
            tile: DVec2::new(f64::from(tile_x), f64::from(tile_y)),
            tile_cells: (tile_x, tile_y),
            inv: DVec2::new(1.0 / f64::from(e), 1.0 / f64::from(p)),
            face,
            back,
            face_floats,
            back_floats,
            systems: [warp, weft],
            flyaway,
        })
    }

    /// Ends E and picks P of the draft repeat.
    pub fn repeat(&self) -> (u32, u32) {
        (self.ends, self.picks)
    }

    /// Pattern repeats `(R_U, R_V)` across UV [0, 1].
    pub fn repeats(&self) -> (u32, u32) {
        self.repeats
    }

    /// The float table of one side (what the model sees of the draft).
    pub fn floats(&self, side: Side) -> &FloatTable {
        match side {
            Side::Face => &self.face_floats,
            Side::Back => &self.back_floats,
        }
    }

    /// Ply phase advance per cell of the float at cell `(e, p)` on `side`.
    pub fn ply_phase_rate(&self, e: usize, p: usize, side: Side) -> f32 {
        let i = (p % self.picks as usize) * self.ends as usize + e % self.ends as usize;
        match side {
            Side::Face => self.face[i].nu,
            Side::Back => self.back[i].nu,
        }
    }

    /// Everything at surface coordinates `uv`; periodic with period 1 in u and v.
    #[inline]
    pub fn query(&self, uv: Vec2) -> YarnSample {
        // exact in f64 (24-bit u times a tile below 2³²), so uv + k lands in
        // the same cell at the same fraction
        self.query_xy(f64::from(uv.x) * self.tile.x, f64::from(uv.y) * self.tile.y)
    }

    /// The face layer only (cheaper), at `uv`.
    #[inline]
    pub fn query_front(&self, uv: Vec2) -> Option<LayerSample> {
        let c = self.locate(f64::from(uv.x) * self.tile.x, f64::from(uv.y) * self.tile.y);
        let cl = &self.face[c.idx];
        self.layer::<false>(cl, &c, self.across(cl, &c))
    }

    /// Everything at fabric coordinates `(x, y)` in cells (`X = U·R_U·E`),
    /// the back layer as the back yarn's underside (what the BSDF stacks).
    #[inline]
    pub fn query_xy(&self, x: f64, y: f64) -> YarnSample {
        self.query_xy_side::<true>(x, y)
    }

    /// The cloth as seen from above at `uv`: as [`Self::query`], but the back
    /// layer is the back yarn's upper surface, the one seen through a gap
    /// from above (the maps show this view).
    #[inline]
    pub fn query_above(&self, uv: Vec2) -> YarnSample {
        self.query_xy_side::<false>(f64::from(uv.x) * self.tile.x, f64::from(uv.y) * self.tile.y)
    }

    #[inline(always)]
    fn query_xy_side<const BACK_UNDER: bool>(&self, x: f64, y: f64) -> YarnSample {
        let c = self.locate(x, y);
        let (face, back) = (&self.face[c.idx], &self.back[c.idx]);
        // both across positions first: the two sliding chains (noise, then
        // the inverse map) are independent and overlap in the pipeline
        let (bf, bb) = (self.across(face, &c), self.across(back, &c));
        YarnSample {
            front: self.layer::<false>(face, &c, bf),
            back: self.layer::<BACK_UNDER>(back, &c, bb),
            flyaway: self.flyaway.as_ref().and_then(|f| f.eval(c.x, c.y)),
        }
    }

    /// The cell under fabric coordinates `(x, y)` (any value; reduced to the
    /// tile), the fractions within it and the draft cell.
    #[inline(always)]
    fn locate(&self, x: f64, y: f64) -> Located {
        let (ci, fx) = fastmath::floor_mod(x, self.tile_cells.0);
        let (cj, fy) = fastmath::floor_mod(y, self.tile_cells.1);
        // ci / E and ci % E without integer division (slow on the hot path)
        let (tile_u, e) = div_rem(ci, self.ends, self.inv.x);
        let (tile_v, p) = div_rem(cj, self.picks, self.inv.y);
        Located {
            x: f64::from(ci) + fx,
            y: f64::from(cj) + fy,
            fx: fx as f32,
            fy: fy as f32,
            ci,
            cj,
            idx: (p * self.ends + e) as usize,
            tile_u,
            tile_v,
        }
    }

    /// The across coordinate `b` (cells, 0 on the yarn axis) of the point in
    /// the yarn of `cl`, after the inverse sliding map (section 5.2).
    #[inline(always)]
    fn across(&self, cl: &CellLayer, c: &Located) -> f32 {
        // warp/weft selection by arithmetic, not branches: the system changes
        // from cell to cell at random, and mispredictions dominated the cost
        let w = cl.warp; // 1 for a warp, 0 for a weft
        let sc = &self.systems[cl.sys];
        let b = (c.fy - 0.5) + w * ((0.5 - c.fx) - (c.fy - 0.5));
        if sc.sliding > 0.0 {
            let m = 0u64.wrapping_sub(u64::from(cl.sys == 0));
            let g = f64::from_bits((c.y.to_bits() & m) | (c.x.to_bits() & !m));
            let yarn_global = select(cl.sys == 0, c.ci, c.cj);
            let pn = sc.noise.eval(yarn_global, g);
            // y ∉ [0, 1] (off this yarn) is caught by the gap test, as W/2 ≤ 1/2
            sliding::inverse_centred(b + 0.5, sc.sliding, pn)
        } else {
            b
        }
    }

    /// The layer of `cl` at `c`, given its across coordinate `b`.
    #[inline(always)]
    /// `UNDER`: the lower surface of the yarn (the back layer, seen from below).
    fn layer<const UNDER: bool>(&self, cl: &CellLayer, c: &Located, b: f32) -> Option<LayerSample> {
        let w = cl.warp; // 1 for a warp, 0 for a weft
        let sc = &self.systems[cl.sys];
        let along = c.fx + w * (c.fy - c.fx);
        let a = cl.a0 + along;
        // gap test (section 2.3); |b| = W/2 counts as covered so W = 1 has no gaps
        if b.abs() > sc.r_y {
            return None;
        }
        let u = cl.u_scale * a;
        let (pt, ply) = if sc.cylinder {
            let v = sc.pi_over_w * b;
            let pt = if UNDER {
                cylinder::eval_under(u, v, cl.r_spine, sc.r_y, sc.twist)
            } else {
                cylinder::eval(u, v, cl.r_spine, sc.r_y, sc.twist)
            };
            (pt, 0)
        } else {
            let tile_j = select(cl.sys == 0, c.tile_v, c.tile_u);
            let phase = sc.ply_phase + cl.phase + cl.nu * a + tile_j as f32 * cl.turn;
            if UNDER {
                sc.helix.eval_under(u, b, phase, cl.r_spine, sc.twist)?
            } else {
                sc.helix.eval(u, b, phase, cl.r_spine, sc.twist)?
            }
        };
        // heights above the mid-plane: face h − R cos u_max; back h − 2R cos u + R cos u_max
        let mut height =
            pt.height - cl.spine_end + cl.back * 2.0 * (cl.spine_end - cl.r_spine * pt.cos_u);
        // yarn-local to shading frame: weft (l_a, l_b, l_z), warp (−l_b, l_a, l_z)
        let frame = |l: Vec3| Vec3::new(l.x + w * (-l.y - l.x), l.y + w * (l.x - l.y), l.z);
        let (mut normal, mut tangent) = (frame(pt.normal), frame(pt.tangent));
        if UNDER {
            // reported toward +z, as the face's (the underside faces −normal)
            normal = -normal;
        }
        if sc.height_scale != 1.0 {
            (normal, tangent) = scale_height(normal, tangent, sc.height_scale);
            height *= sc.height_scale;
        }
        debug_assert!(normal.is_finite() && tangent.is_finite());
        Some(LayerSample {
            normal,
            tangent,
            height,
            yarn: YarnRef {
                system: cl.system,
                index: cl.yarn,
                ply,
            },
        })
    }
}

/// `if c { a } else { b }` for integers, as a mask (no branch).
#[inline(always)]
fn select(c: bool, a: u32, b: u32) -> u32 {
    let m = 0u32.wrapping_sub(u32::from(c));
    (a & m) | (b & !m)
}

/// `(i / n, i % n)` through a float reciprocal, corrected to be exact.
#[inline(always)]
fn div_rem(i: u32, n: u32, inv: f64) -> (u32, u32) {
    let mut q = (f64::from(i) * inv) as u32;
    let mut r = i.wrapping_sub(q.wrapping_mul(n));
    if r >= n {
        // the reciprocal was a hair too small or too large
        if (r as i32) < 0 {
            q -= 1;
            r = r.wrapping_add(n);
        } else {
            q += 1;
            r -= n;
        }
    }
    (q, r)
}

/// Height-field scaling (spec section 3.2): `n ← normalize(s n_x, s n_y, n_z)`,
/// `t_xy ← k t_xy` with `k = −n_z t_z/(n_xy·t_xy)` (new n; k = 1 if the
/// denominator vanishes), `t ← normalize(t)`. For `t ⟂ n` this is `k = 1/s`.
pub fn scale_height(n: Vec3, t: Vec3, s: f32) -> (Vec3, Vec3) {
    let n2 = Vec3::new(s * n.x, s * n.y, n.z).normalize();
    let den = n2.x * t.x + n2.y * t.y;
    let k = if den.abs() > 1e-12 {
        -n2.z * t.z / den
    } else {
        1.0
    };
    let k = if k.is_finite() { k } else { 1.0 };
    let t2 = Vec3::new(k * t.x, k * t.y, t.z).normalize_or(t);
    (n2, t2)
}

/// Where a point falls: fabric coordinates reduced to the tile, cell fractions.
struct Located {
    x: f64,
    y: f64,
    fx: f32,
    fy: f32,
    ci: u32,
    cj: u32,
    idx: usize,
    tile_u: u32,
    tile_v: u32,
}

#[cfg(test)]
mod masking_tests;
#[cfg(test)]
mod take_up_tests;
#[cfg(test)]
mod tests;
#[cfg(test)]
mod underside_tests;

#[cfg(test)]
mod div_tests {
    #[test]
    fn div_rem_is_exact() {
        for n in 1..40u32 {
            let inv = 1.0 / f64::from(n);
            for i in (0..200_000u32).chain([u32::MAX / 2, 16_777_215, 16_777_216, 99_999_999]) {
                assert_eq!(super::div_rem(i, n, inv), (i / n, i % n), "{i} / {n}");
            }
        }
    }
}
