//! A four-wide BVH and its traversal: the tree the accelerator walks.
//!
//! The binary tree that `obvhs` builds (PLOC with reinsertion, or the
//! median build of heavily overlapping boxes) is collapsed into nodes of up
//! to four children: each node takes its binary children and opens the one
//! of largest surface area until it holds four. A node keeps its children's
//! boxes as structure of arrays (`lo[axis][child]`, `hi[axis][child]`), so
//! one slab test covers the four children in four-lane arithmetic that the
//! compiler maps to SSE on x86-64 (part of the baseline target, no run-time
//! dispatch and no `unsafe` needed) and to NEON on aarch64.
//!
//! # Slab test
//! With `inv = 1 / d` per axis, a child's interval is the intersection over
//! the axes of `[min(t0, t1), max(t0, t1)]`, `t0 = (lo - o)·inv`,
//! `t1 = (hi - o)·inv`, clipped to `[0, tmax]`. Taking `min`/`max` rather
//! than choosing the near plane by the sign of `d` makes `-0.0` and `+0.0`
//! the same. Along an axis where `d` is zero (or denormal) the slab is
//! decided exactly: every `t` when `lo ≤ o ≤ hi`, none otherwise (so a ray
//! lying in a box face still enters the box); elsewhere `t0` and `t1` are
//! never NaN (finite, or `±∞` for the empty slots, whose boxes are `+∞`
//! and always miss: the far end starts at most at `f32::MAX / 2`). The far end is widened by `1 + 2γ₃` (pbrt-v4,
//! section 6.8.2: the rounding of `(hi - o)·inv`), so a box is never culled
//! by rounding when its primitive is hit.
//!
//! # Traversal
//! Closest hit: a stack of `(child, near t)`; of the children a node's ray
//! meets, the nearest is visited next and the others are pushed far to
//! near, so they are taken nearest first, and an
//! entry whose near `t` lies beyond the closest hit so far is dropped when
//! popped. Any hit (shadow rays) stops at the first primitive hit. The
//! stack lives inline (64 entries) and spills to the heap only for trees
//! deeper than that allows. Primitives are tested through a callback that
//! receives the record slot and the current `tmax` and returns the hit
//! distance or `+∞`; the order of visits is fixed by the tree and the ray,
//! so results are deterministic.

use glam::Vec3;
use smallvec::SmallVec;

/// A node of the binary tree the four-wide tree is collapsed from.
#[derive(Clone, Copy, Debug)]
pub struct BinaryNode {
    /// Box corner of least coordinates.
    pub lo: Vec3,
    /// Box corner of greatest coordinates.
    pub hi: Vec3,
    /// Records `first..first + count` for a leaf (`count > 0`); for an inner
    /// node (`count == 0`) its children are the nodes `first` and `first + 1`.
    pub first: u32,
    /// Records in the leaf, 0 for an inner node.
    pub count: u32,
}

impl BinaryNode {
    fn half_area(&self) -> f32 {
        let d = (self.hi - self.lo).max(Vec3::ZERO);
        d.x * d.y + d.y * d.z + d.z * d.x
    }
}

/// A child slot: an inner node (`count == 0`, `first` its index in
/// [`Bvh4::nodes`]) or a leaf of records `first..first + count`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
struct ChildRef {
    first: u32,
    count: u32,
}

/// Four children's boxes, structure of arrays; an empty slot has the box
/// `lo = hi = +∞` (it never hits) and `count == 0`, `first == u32::MAX`.
#[derive(Clone, Copy, Debug)]
#[repr(C, align(64))]
struct Node4 {
    lo: [[f32; 4]; 3],
    hi: [[f32; 4]; 3],
    first: [u32; 4],
    count: [u32; 4],
}

/// `1 + 2γ₃` with `γₙ = nε/(1 - nε)`, `ε = 2⁻²⁴` (pbrt-v4, eq. 6.30).
const FAR_SCALE: f32 = 1.0 + 2.0 * (3.0 * 5.960_464_5e-8 / (1.0 - 3.0 * 5.960_464_5e-8));

/// A ray prepared for slab tests.
#[derive(Clone, Copy, Debug)]
pub struct SlabRay {
    o: [f32; 3],
    /// `1 / d`, or 0 along an axis of zero direction.
    inv: [f32; 3],
    /// Whether `d` is zero (or denormal) along the axis.
    flat: [bool; 3],
}

impl SlabRay {
    /// The ray from `o` along `d` (not necessarily normalised).
    #[inline(always)]
    pub fn new(o: Vec3, d: Vec3) -> Self {
        let flat = d.to_array().map(|x| !(x.abs() >= f32::MIN_POSITIVE));
        let inv = d.to_array().map(|x| {
            if x.abs() >= f32::MIN_POSITIVE {
                1.0 / x
            } else {
                0.0
            }
        });
        Self {
            o: o.to_array(),
            inv,
            flat,
        }
    }
}

/// Near distances of the four children and which of them the ray meets
/// within `[0, tmax]`. Written lane by lane (`i` indexes the four
/// children in every array), which the compiler vectorises.
#[inline(always)]
#[allow(clippy::needless_range_loop)]
fn slab4(node: &Node4, ray: &SlabRay, tmax: f32) -> ([f32; 4], [bool; 4]) {
    let mut near = [0.0f32; 4];
    // finite, so an empty slot's near distance of +∞ never passes
    let mut far = [tmax.min(f32::MAX / 2.0); 4];
    for a in 0..3 {
        let (o, inv) = (ray.o[a], ray.inv[a]);
        if ray.flat[a] {
            for i in 0..4 {
                if !(node.lo[a][i] <= o && o <= node.hi[a][i]) {
                    far[i] = f32::NEG_INFINITY;
                }
            }
            continue;
        }
        for i in 0..4 {
            let t0 = (node.lo[a][i] - o) * inv;
            let t1 = (node.hi[a][i] - o) * inv;
            let (mn, mx) = if t0 < t1 { (t0, t1) } else { (t1, t0) };
            near[i] = if mn > near[i] { mn } else { near[i] };
            far[i] = if mx < far[i] { mx } else { far[i] };
        }
    }
    let mut hit = [false; 4];
    for i in 0..4 {
        hit[i] = near[i] <= far[i] * FAR_SCALE;
    }
    (near, hit)
}

/// A stack entry: a child and the ray's near distance to its box.
#[derive(Clone, Copy, Debug)]
struct Entry {
    child: ChildRef,
    near: f32,
}

/// The four-wide BVH over record slots `0..n`.
#[derive(Clone, Debug, Default)]
pub struct Bvh4 {
    nodes: Vec<Node4>,
    /// The root: a node, a single leaf, or `None` for an empty tree.
    root: Option<ChildRef>,
}

const EMPTY: ChildRef = ChildRef {
    first: u32::MAX,
    count: 0,
};

impl Bvh4 {
    /// Collapses the binary tree `nodes` (root at index 0; empty for no
    /// primitives) into a four-wide tree.
    pub fn from_binary(nodes: &[BinaryNode]) -> Self {
        let Some(root) = nodes.first() else {
            return Self::default();
        };
        if root.count > 0 {
            return Self {
                nodes: Vec::new(),
                root: Some(ChildRef {
                    first: root.first,
                    count: root.count,
                }),
            };
        }
        let mut out: Vec<Node4> = Vec::with_capacity(nodes.len() / 2 + 1);
        // (slot in `out`, binary inner node)
        let mut todo = vec![(0usize, 0usize)];
        out.push(empty_node());
        while let Some((slot, b)) = todo.pop() {
            let first = nodes[b].first as usize;
            let mut kids: SmallVec<[usize; 4]> = SmallVec::from_slice(&[first, first + 1]);
            // open the inner child of largest area until four are held
            while kids.len() < 4 {
                let widest = kids
                    .iter()
                    .enumerate()
                    .filter(|(_, &k)| nodes[k].count == 0)
                    .max_by(|a, b| nodes[*a.1].half_area().total_cmp(&nodes[*b.1].half_area()));
                let Some((i, &k)) = widest else { break };
                let f = nodes[k].first as usize;
                kids[i] = f;
                kids.insert(i + 1, f + 1);
            }
            let mut node = empty_node();
            for (i, &k) in kids.iter().enumerate() {
                let n = &nodes[k];
                for a in 0..3 {
                    node.lo[a][i] = n.lo[a];
                    node.hi[a][i] = n.hi[a];
                }
                if n.count > 0 {
                    node.first[i] = n.first;
                    node.count[i] = n.count;
                } else {
                    node.first[i] = out.len() as u32;
                    node.count[i] = 0;
                    todo.push((out.len(), k));
                    out.push(empty_node());
                }
            }
            out[slot] = node;
        }
        Self {
            nodes: out,
            root: Some(ChildRef { first: 0, count: 0 }),
        }
    }

    /// The closest primitive hit: `test(first, count, tmax)` tests the
    /// leaf of slots `first..first + count` and gives the slot and distance
    /// of its closest hit nearer than `tmax` (the first slot of least
    /// distance), if any. Returns the slot and distance.
    #[inline]
    pub fn closest(
        &self,
        ray: &SlabRay,
        tmax: f32,
        mut test: impl FnMut(usize, usize, f32) -> Option<(usize, f32)>,
    ) -> Option<(usize, f32)> {
        let root = self.root?;
        let mut best = tmax;
        let mut found = None;
        let mut stack: SmallVec<[Entry; 64]> = SmallVec::new();
        // the entry visited next: the nearest child just found, else the stack's top
        let mut next = Some(Entry {
            child: root,
            near: 0.0,
        });
        while let Some(e) = next.take().or_else(|| stack.pop()) {
            if e.near > best * FAR_SCALE {
                continue;
            }
            let c = e.child;
            if c.count > 0 {
                if let Some((slot, t)) = test(c.first as usize, c.count as usize, best) {
                    if t < best {
                        best = t;
                        found = Some(slot);
                    }
                }
                continue;
            }
            let node = &self.nodes[c.first as usize];
            let (near, hit) = slab4(node, ray, best);
            let entry = |i: usize| Entry {
                child: ChildRef {
                    first: node.first[i],
                    count: node.count[i],
                },
                near: near[i],
            };
            let mask = (hit[0] as u32)
                | (hit[1] as u32) << 1
                | (hit[2] as u32) << 2
                | (hit[3] as u32) << 3;
            if mask == 0 {
                continue;
            }
            if mask & (mask - 1) == 0 {
                next = Some(entry(mask.trailing_zeros() as usize));
                continue;
            }
            // the hit children, sorted far to near; the nearest is next
            let mut order = [0usize; 4];
            let mut n = 0;
            for i in 0..4 {
                if hit[i] {
                    let mut j = n;
                    while j > 0 && near[order[j - 1]] < near[i] {
                        order[j] = order[j - 1];
                        j -= 1;
                    }
                    order[j] = i;
                    n += 1;
                }
            }
            for &i in &order[..n - 1] {
                stack.push(entry(i));
            }
            next = Some(entry(order[n - 1]));
        }
        found.map(|s| (s, best))
    }

    /// Whether any primitive is hit before `tmax`: `test(first, count)`
    /// says whether one of the leaf's slots `first..first + count` is.
    #[inline]
    pub fn any(
        &self,
        ray: &SlabRay,
        tmax: f32,
        mut test: impl FnMut(usize, usize) -> bool,
    ) -> bool {
        let Some(root) = self.root else {
            return false;
        };
        let mut stack: SmallVec<[ChildRef; 64]> = SmallVec::new();
        stack.push(root);
        while let Some(c) = stack.pop() {
            if c.count > 0 {
                if test(c.first as usize, c.count as usize) {
                    return true;
                }
                continue;
            }
            let node = &self.nodes[c.first as usize];
            let (_, hit) = slab4(node, ray, tmax);
            for (i, _) in hit.iter().enumerate().filter(|h| *h.1) {
                stack.push(ChildRef {
                    first: node.first[i],
                    count: node.count[i],
                });
            }
        }
        false
    }
}

impl Bvh4 {
    /// The leaves, as `(first, count)` slot ranges, in no particular order.
    pub fn leaves(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        let root = self.root.filter(|r| r.count > 0);
        root.into_iter()
            .chain(self.nodes.iter().flat_map(|n| {
                (0..4).filter(|&i| n.count[i] > 0).map(|i| ChildRef {
                    first: n.first[i],
                    count: n.count[i],
                })
            }))
            .map(|c| (c.first as usize, c.count as usize))
    }
}

fn empty_node() -> Node4 {
    Node4 {
        lo: [[f32::INFINITY; 4]; 3],
        hi: [[f32::INFINITY; 4]; 3],
        first: [EMPTY.first; 4],
        count: [EMPTY.count; 4],
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Pcg32;

    /// A binary tree over unit-spaced boxes on a line, built by halving.
    fn line_tree(boxes: &[(Vec3, Vec3)]) -> Vec<BinaryNode> {
        fn build(
            boxes: &[(Vec3, Vec3)],
            lo: usize,
            hi: usize,
            slot: usize,
            nodes: &mut Vec<BinaryNode>,
        ) {
            let (a, b) = boxes[lo..hi]
                .iter()
                .fold((Vec3::INFINITY, Vec3::NEG_INFINITY), |(a, b), (l, h)| {
                    (a.min(*l), b.max(*h))
                });
            if hi - lo == 1 {
                nodes[slot] = BinaryNode {
                    lo: a,
                    hi: b,
                    first: lo as u32,
                    count: 1,
                };
                return;
            }
            let first = nodes.len();
            nodes.push(nodes[slot]);
            nodes.push(nodes[slot]);
            nodes[slot] = BinaryNode {
                lo: a,
                hi: b,
                first: first as u32,
                count: 0,
            };
            let mid = (lo + hi) / 2;
            build(boxes, lo, mid, first, nodes);
            build(boxes, mid, hi, first + 1, nodes);
        }
        let dummy = BinaryNode {
            lo: Vec3::ZERO,
            hi: Vec3::ZERO,
            first: 0,
            count: 0,
        };
        let mut nodes = vec![dummy];
        build(boxes, 0, boxes.len(), 0, &mut nodes);
        nodes
    }

    /// Slab distance of a box, computed plainly, for the brute force.
    fn box_hit(lo: Vec3, hi: Vec3, o: Vec3, d: Vec3) -> Option<f32> {
        let (mut t0, mut t1) = (0.0f32, f32::INFINITY);
        for a in 0..3 {
            if d[a] == 0.0 {
                if o[a] < lo[a] || o[a] > hi[a] {
                    return None;
                }
                continue;
            }
            let (mut u, mut v) = ((lo[a] - o[a]) / d[a], (hi[a] - o[a]) / d[a]);
            if u > v {
                std::mem::swap(&mut u, &mut v);
            }
            t0 = t0.max(u);
            t1 = t1.min(v);
        }
        (t0 <= t1).then_some(t0)
    }

    /// Boxes as primitives (hit at their entry distance): the closest and
    /// any-hit answers equal testing every box, for random rays and for
    /// axis-aligned ones with signed zeros, rays starting inside boxes and
    /// rays along box faces.
    #[test]
    fn traversal_agrees_with_testing_every_primitive() {
        let mut rng = Pcg32::new(11, 3);
        let mut u = || rng.next_f32();
        // 200 boxes, some thin (zero extent along one axis, as a flat triangle's)
        let boxes: Vec<(Vec3, Vec3)> = (0..200)
            .map(|i| {
                let c = Vec3::new(u(), u(), u()) * 10.0;
                let mut e = Vec3::new(u(), u(), u()) * 0.6;
                e[i % 3] *= (i % 4 != 0) as u32 as f32;
                (c - e, c + e)
            })
            .collect();
        let tree = Bvh4::from_binary(&line_tree(&boxes));
        let mut rays = Vec::new();
        for _ in 0..2000 {
            let o = Vec3::new(u(), u(), u()) * 14.0 - 2.0;
            let d = (Vec3::new(u(), u(), u()) * 2.0 - 1.0).normalize();
            rays.push((o, d));
        }
        for k in 0..600 {
            let o = Vec3::new(u(), u(), u()) * 10.0;
            let mut d = Vec3::splat(-0.0);
            d[k % 3] = if k % 2 == 0 { 1.0 } else { -1.0 };
            rays.push((o, d));
            // along a box face
            let (lo, _) = boxes[k % boxes.len()];
            let mut o2 = o;
            o2[(k + 1) % 3] = lo[(k + 1) % 3];
            rays.push((o2, d));
        }
        let mut hits = 0;
        for &(o, d) in &rays {
            for tmax in [f32::INFINITY, 3.0] {
                let test = |s: usize, tm: f32| {
                    box_hit(boxes[s].0, boxes[s].1, o, d)
                        .filter(|&t| t < tm)
                        .unwrap_or(f32::INFINITY)
                };
                let leaf = |first: usize, count: usize, tm: f32| {
                    (first..first + count)
                        .map(|s| (s, test(s, tm)))
                        .filter(|h| h.1 < tm)
                        .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))
                };
                let brute = (0..boxes.len())
                    .map(|s| (test(s, tmax), s))
                    .filter(|h| h.0 < tmax)
                    .min_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
                let r = SlabRay::new(o, d);
                let got = tree.closest(&r, tmax, leaf);
                assert_eq!(
                    got.map(|g| g.1),
                    brute.map(|b| b.0),
                    "ray {o} {d} tmax {tmax}"
                );
                let any = |first: usize, count: usize| leaf(first, count, tmax).is_some();
                assert_eq!(tree.any(&r, tmax, any), brute.is_some(), "ray {o} {d}");
                hits += brute.is_some() as u32;
            }
        }
        // the rays exercise both outcomes
        assert!(hits > 500 && hits < 2 * rays.len() as u32 - 500, "{hits}");
    }

    /// Collapsing keeps every leaf once, and nodes hold up to four children.
    #[test]
    fn collapse_keeps_every_leaf_once() {
        let boxes: Vec<(Vec3, Vec3)> = (0..37)
            .map(|i| (Vec3::splat(i as f32), Vec3::splat(i as f32 + 0.5)))
            .collect();
        let tree = Bvh4::from_binary(&line_tree(&boxes));
        let mut seen = vec![0; boxes.len()];
        for n in &tree.nodes {
            for i in 0..4 {
                if n.count[i] > 0 {
                    for s in n.first[i]..n.first[i] + n.count[i] {
                        seen[s as usize] += 1;
                    }
                }
            }
        }
        assert!(seen.iter().all(|&c| c == 1), "{seen:?}");
        let mut listed: Vec<usize> = tree.leaves().flat_map(|(f, c)| f..f + c).collect();
        listed.sort_unstable();
        assert_eq!(listed, (0..boxes.len()).collect::<Vec<_>>());
        // 37 leaves in nodes of at most four children: at least 12 nodes
        let slots: usize = tree
            .nodes
            .iter()
            .map(|n| n.first.iter().filter(|&&f| f != u32::MAX).count())
            .sum();
        assert_eq!(slots, 37 + tree.nodes.len() - 1);
        // a single leaf is a root of its own; no leaves, no tree
        let one = Bvh4::from_binary(&line_tree(&boxes[..1]));
        assert!(one.nodes.is_empty());
        assert!(Bvh4::from_binary(&[]).root.is_none());
    }
}
