//! Sampler tests: Mitsuba's sample-count rounding, stratification of each
//! pixel's point set (every stratum hit once; (0, 2)-nets for `ldsampler`
//! and `zsobol`), chi-square uniformity over many pixels, also of pairs of
//! dimensions (no correlation between dimensions), and determinism.

use super::*;

const KINDS: [SamplerKind; 6] = [
    SamplerKind::Independent,
    SamplerKind::Stratified { jitter: true },
    SamplerKind::Stratified { jitter: false },
    SamplerKind::Multijitter { jitter: true },
    SamplerKind::LdSampler,
    SamplerKind::ZSobol,
];

const FILM: (u32, u32) = (37, 23);

/// One call of the sampler: a 1-D or a 2-D dimension.
#[derive(Clone, Copy)]
enum Call {
    One,
    Two,
}

/// The values of `calls` for samples `0..spp` of `pixel`.
fn draw(s: &mut AnySampler, pixel: u64, spp: u32, calls: &[Call]) -> Vec<Vec<Vec2>> {
    (0..spp)
        .map(|i| {
            s.start(pixel, i);
            calls
                .iter()
                .map(|c| match c {
                    Call::One => Vec2::new(s.next_1d(), 0.0),
                    Call::Two => s.next_2d(),
                })
                .collect()
        })
        .collect()
}

const CALLS: [Call; 7] = [
    Call::Two,
    Call::Two,
    Call::One,
    Call::Two,
    Call::One,
    Call::One,
    Call::Two,
];

#[test]
fn sample_counts_round_as_mitsuba() {
    // Printed by Mitsuba 3.9.1: mi.load_dict({'type': t, 'sample_count': n}).sample_count().
    let n = [1u32, 2, 3, 5, 8, 10, 12, 16, 17, 32, 50, 100, 257];
    let mitsuba: [(SamplerKind, [u32; 13]); 3] = [
        (
            SamplerKind::Stratified { jitter: true },
            [1, 4, 4, 9, 9, 16, 16, 16, 25, 36, 64, 100, 289],
        ),
        (
            SamplerKind::Multijitter { jitter: true },
            [1, 2, 3, 6, 8, 12, 12, 16, 20, 35, 56, 100, 272],
        ),
        (
            SamplerKind::LdSampler,
            [4, 4, 4, 16, 16, 16, 16, 16, 64, 64, 64, 256, 1024],
        ),
    ];
    for (kind, want) in mitsuba {
        let got: Vec<u32> = n.iter().map(|&n| kind.sample_count(n)).collect();
        assert_eq!(got, want, "{}", kind.name());
    }
    let z: Vec<u32> = n
        .iter()
        .map(|&n| SamplerKind::ZSobol.sample_count(n))
        .collect();
    assert_eq!(z, [1, 2, 4, 8, 8, 16, 16, 16, 32, 32, 64, 128, 512]);
    assert_eq!(SamplerKind::Independent.sample_count(7), 7);
    for name in SamplerKind::NAMES {
        assert_eq!(SamplerKind::from_name(name).map(|k| k.name()), Some(*name));
    }
    assert_eq!(SamplerKind::from_name("sobol"), None);
}

#[test]
fn values_lie_in_the_unit_interval() {
    for kind in KINDS {
        let mut s = AnySampler::new(kind, 16, 3, FILM);
        for pixel in 0..50 {
            for v in draw(&mut s, pixel, kind.sample_count(16), &CALLS)
                .into_iter()
                .flatten()
            {
                assert!(
                    (0.0..1.0).contains(&v.x) && (0.0..1.0).contains(&v.y),
                    "{}: {v}",
                    kind.name()
                );
            }
        }
    }
}

/// Counts of the 1-D stratum of each sample: `strata` bins of `[0, 1)`.
fn strata_1d(values: impl Iterator<Item = f32>, strata: u32) -> Vec<u32> {
    let mut c = vec![0; strata as usize];
    for v in values {
        c[((v * strata as f32) as usize).min(strata as usize - 1)] += 1;
    }
    c
}

/// Counts per cell of an `nx × ny` grid.
fn cells(values: impl Iterator<Item = Vec2>, nx: u32, ny: u32) -> Vec<u32> {
    let mut c = vec![0; (nx * ny) as usize];
    for v in values {
        let (i, j) = (
            ((v.x * nx as f32) as u32).min(nx - 1),
            ((v.y * ny as f32) as u32).min(ny - 1),
        );
        c[(j * nx + i) as usize] += 1;
    }
    c
}

#[test]
fn stratified_hits_every_stratum_once() {
    for (spp, jitter) in [(16u32, true), (9, true), (16, false), (1, true)] {
        let kind = SamplerKind::Stratified { jitter };
        let r = (spp as f32).sqrt() as u32;
        let mut s = AnySampler::new(kind, spp, 11, FILM);
        for pixel in [0u64, 1, 500, 850] {
            let v = draw(&mut s, pixel, spp, &CALLS);
            for (d, call) in CALLS.iter().enumerate() {
                let counts = match call {
                    Call::One => strata_1d(v.iter().map(|x| x[d].x), spp),
                    Call::Two => cells(v.iter().map(|x| x[d]), r, r),
                };
                assert!(
                    counts.iter().all(|&c| c == 1),
                    "spp {spp} pixel {pixel} dim {d}: {counts:?}"
                );
            }
            if !jitter {
                // Every sample at its stratum's centre.
                assert!(v
                    .iter()
                    .all(|x| ((x[0].x * r as f32) - 0.5).fract().abs() < 1e-5));
            }
        }
    }
}

#[test]
fn multijitter_stratifies_cells_and_both_projections() {
    for spp in [16u32, 12, 6] {
        let kind = SamplerKind::Multijitter { jitter: true };
        let (rx, ry) = multijitter::resolution(spp);
        assert_eq!(rx * ry, spp);
        let mut s = AnySampler::new(kind, spp, 5, FILM);
        for pixel in [3u64, 77, 600] {
            let v = draw(&mut s, pixel, spp, &CALLS);
            for (d, call) in CALLS.iter().enumerate() {
                let col = v.iter().map(|x| x[d]);
                let ok = match call {
                    Call::One => strata_1d(col.map(|p| p.x), spp).iter().all(|&c| c == 1),
                    Call::Two => {
                        cells(col.clone(), rx, ry).iter().all(|&c| c == 1)
                            && strata_1d(col.clone().map(|p| p.x), spp)
                                .iter()
                                .all(|&c| c == 1)
                            && strata_1d(col.map(|p| p.y), spp).iter().all(|&c| c == 1)
                    }
                };
                assert!(ok, "spp {spp} pixel {pixel} dim {d}");
            }
        }
    }
}

/// Whether `points` (`2^m` of them) form a (0, m, 2)-net in base 2: every
/// elementary interval `2^-a × 2^-(m-a)` holds exactly one point.
fn is_02_net(points: &[Vec2]) -> bool {
    let m = points.len().trailing_zeros();
    assert!(points.len().is_power_of_two());
    (0..=m).all(|a| {
        cells(points.iter().copied(), 1 << a, 1 << (m - a))
            .iter()
            .all(|&c| c == 1)
    })
}

#[test]
fn net_test_rejects_a_non_net() {
    // Stratified 4×4 jittered points are not a (0, 4, 2)-net (16 × 1 strips fail),
    // and the test must notice.
    let mut s = AnySampler::new(SamplerKind::Stratified { jitter: true }, 16, 1, FILM);
    let rejected = (0..20)
        .filter(|&p| {
            !is_02_net(
                &draw(&mut s, p, 16, &[Call::Two])
                    .iter()
                    .map(|x| x[0])
                    .collect::<Vec<_>>(),
            )
        })
        .count();
    assert!(rejected >= 18, "only {rejected} of 20 rejected");
}

#[test]
fn ldsampler_and_zsobol_give_02_nets_per_pixel() {
    for (kind, counts) in [
        (SamplerKind::LdSampler, &[4u32, 16, 64, 256][..]),
        (SamplerKind::ZSobol, &[2, 4, 8, 16, 32, 64, 128][..]),
    ] {
        for &spp in counts {
            let mut s = AnySampler::new(kind, spp, 9, FILM);
            for pixel in [0u64, 1, 38, 400, 850] {
                let v = draw(&mut s, pixel, spp, &CALLS);
                for (d, call) in CALLS.iter().enumerate() {
                    let ok = match call {
                        Call::One => strata_1d(v.iter().map(|x| x[d].x), spp)
                            .iter()
                            .all(|&c| c == 1),
                        Call::Two => is_02_net(&v.iter().map(|x| x[d]).collect::<Vec<_>>()),
                    };
                    assert!(ok, "{} spp {spp} pixel {pixel} dim {d}", kind.name());
                }
            }
        }
    }
}

#[test]
fn zsobol_pixels_are_disjoint_blocks_of_one_sequence() {
    // Without scrambling differences between pixels, distinct pixels must
    // still get distinct points (their sequence indices differ).
    let mut s = AnySampler::new(SamplerKind::ZSobol, 4, 0, (8, 8));
    let mut all = Vec::new();
    for pixel in 0..64 {
        all.extend(
            draw(&mut s, pixel, 4, &[Call::Two])
                .into_iter()
                .map(|x| (x[0].x.to_bits(), x[0].y.to_bits())),
        );
    }
    let n = all.len();
    all.sort_unstable();
    all.dedup();
    assert_eq!(all.len(), n);
    assert_eq!(zsobol::morton2(0b11, 0b01), 0b0111);
    assert_eq!(zsobol::morton2(0, 0b10), 0b1000);
}

/// The chi-square critical value for `dof` degrees of freedom at upper-tail
/// probability `alpha` (Wilson–Hilferty; `z` the normal quantile).
fn chi2_critical(dof: f64, z: f64) -> f64 {
    let h = 2.0 / (9.0 * dof);
    dof * (1.0 - h + z * h.sqrt()).powi(3)
}

/// Pearson's statistic of `counts` against equal expected counts.
fn chi2(counts: &[u32]) -> f64 {
    let total: u32 = counts.iter().sum();
    let e = total as f64 / counts.len() as f64;
    counts.iter().map(|&c| (c as f64 - e).powi(2) / e).sum()
}

/// Normal quantile for a 1e-6 upper tail: with about 30 statistics asserted
/// below, a correct sampler fails with probability < 3e-5 (Šidák).
const Z: f64 = 4.753;

/// The uniformity statistics of one sampler over `pixels` pixels: the 2-D
/// values of dimensions 0, 1 and 6, then pairs of dimensions (joint
/// uniformity, i.e. no correlation between dimensions): the 1-D values of
/// dimensions 2 and 4, and the x of dimensions 0 and 3.
fn uniformity(
    kind: SamplerKind,
    pixels: u64,
    transform: impl Fn(Vec2) -> Vec2,
) -> Vec<(String, f64)> {
    let spp = kind.sample_count(16);
    let mut s = AnySampler::new(kind, spp, 21, (64, 64));
    let mut pairs: Vec<Vec<Vec2>> = vec![Vec::new(); 5];
    for pixel in 0..pixels {
        // A sparse subset of each pixel's samples, as a render uses them.
        for x in draw(&mut s, pixel, spp, &CALLS).into_iter().step_by(3) {
            pairs[0].push(transform(x[0]));
            pairs[1].push(x[1]);
            pairs[2].push(x[6]);
            pairs[3].push(Vec2::new(x[2].x, x[4].x));
            pairs[4].push(Vec2::new(x[0].x, x[3].x));
        }
    }
    let names = [
        "dim 0",
        "dim 1",
        "dim 6",
        "1-D dims 2 x 4",
        "x of dims 0 x 3",
    ];
    pairs
        .iter()
        .zip(names)
        .map(|(p, n)| (n.to_string(), chi2(&cells(p.iter().copied(), 16, 16))))
        .collect()
}

#[test]
fn chi_square_uniformity_of_every_dimension() {
    // Stratified without jitter is a lattice of stratum centres by design
    // (checked in `stratified_hits_every_stratum_once`).
    let limit = chi2_critical(255.0, Z);
    for kind in KINDS
        .into_iter()
        .filter(|k| *k != SamplerKind::Stratified { jitter: false })
    {
        for (what, stat) in uniformity(kind, 4096, |v| v).into_iter().take(3) {
            assert!(
                stat < limit,
                "{} {what}: chi2 {stat:.1} ≥ {limit:.1}",
                kind.name()
            );
        }
    }
}

#[test]
fn independent_and_zsobol_dimensions_are_uncorrelated() {
    let limit = chi2_critical(255.0, Z);
    for kind in [SamplerKind::Independent, SamplerKind::ZSobol] {
        for (what, stat) in uniformity(kind, 4096, |v| v).into_iter().skip(3) {
            assert!(
                stat < limit,
                "{} {what}: chi2 {stat:.1} ≥ {limit:.1}",
                kind.name()
            );
        }
    }
}

#[test]
fn mitsuba_samplers_correlate_neighbouring_dimensions_as_mitsuba_does() {
    // Mitsuba seeds dimension d's permutation with `s + d`, and Kensler's hash
    // (stratified, multijitter) and the 2-round TEA network (ldsampler) give
    // related permutations for related seeds: the joint distribution of two
    // dimensions is not uniform, though each marginal is. Measured on Mitsuba
    // 3.9.1 itself (scalar_rgb, seed 21, sampler.seed(pixel) for 2048 pixels,
    // 16 spp, the calls of CALLS, every third sample, 16 × 16 cells):
    // chi2 of (dim 2, dim 4) and of (x of dim 0, x of dim 3).
    let mitsuba = [
        (SamplerKind::Stratified { jitter: true }, 2227.9, 630.1),
        (SamplerKind::Multijitter { jitter: true }, 788.5, 197.8),
        (SamplerKind::LdSampler, 1551.5, 273.2),
    ];
    let limit = chi2_critical(255.0, Z);
    for (kind, mi_24, mi_03) in mitsuba {
        let stats = uniformity(kind, 2048, |v| v);
        let ours = stats[3].1;
        println!(
            "{}: chi2 (dim 2, dim 4) ours {ours:.1}, Mitsuba {mi_24:.1}; (x0, x3) ours {:.1}",
            kind.name(),
            stats[4].1
        );
        assert!(
            ours > limit,
            "{}: the correlation Mitsuba has is missing ({ours:.1})",
            kind.name()
        );
        assert!(
            (ours / mi_24 - 1.0).abs() < 0.25,
            "{}: chi2 {ours:.1}, Mitsuba's {mi_24:.1}",
            kind.name()
        );
        if mi_03 > limit {
            assert!(
                (stats[4].1 / mi_03 - 1.0).abs() < 0.25,
                "{}: chi2 {:.1}, Mitsuba's {mi_03:.1}",
                kind.name(),
                stats[4].1
            );
        }
    }
}

#[test]
fn chi_square_rejects_a_wrong_sampler() {
    // A slightly non-uniform warp of the first dimension must be rejected.
    let limit = chi2_critical(255.0, Z);
    for kind in [SamplerKind::Independent, SamplerKind::ZSobol] {
        let stats = uniformity(kind, 4096, |v| Vec2::new(v.x * (0.8 + 0.2 * v.x), v.y));
        assert!(
            stats[0].1 > limit,
            "{}: chi2 {:.1} not above {limit:.1}",
            kind.name(),
            stats[0].1
        );
    }
    // Correlated dimensions must be rejected too.
    let mut fixed = vec![0u32; 256];
    let mut s = AnySampler::new(SamplerKind::Independent, 1, 0, FILM);
    for pixel in 0..20_000 {
        s.start(pixel, 0);
        let x = s.next_1d();
        let y = (x + 0.3 * s.next_1d()).fract();
        fixed[((y * 16.0) as usize) * 16 + (x * 16.0) as usize] += 1;
    }
    assert!(chi2(&fixed) > limit);
}

#[test]
fn deterministic_for_a_seed_and_any_order() {
    for kind in KINDS {
        let spp = kind.sample_count(16);
        let mut a = AnySampler::new(kind, spp, 42, FILM);
        let mut b = AnySampler::new(kind, spp, 42, FILM);
        let mut c = AnySampler::new(kind, spp, 43, FILM);
        let forward = draw(&mut a, 123, spp, &CALLS);
        // Another order of pixels and samples gives the same values.
        let _ = draw(&mut b, 7, spp, &CALLS);
        let mut backward: Vec<Vec<Vec2>> = (0..spp)
            .rev()
            .map(|i| {
                b.start(123, i);
                CALLS
                    .iter()
                    .map(|call| match call {
                        Call::One => Vec2::new(b.next_1d(), 0.0),
                        Call::Two => b.next_2d(),
                    })
                    .collect()
            })
            .collect();
        backward.reverse();
        assert_eq!(forward, backward, "{}", kind.name());
        let _ = draw(&mut a, 124, spp, &CALLS);
        assert_eq!(forward, draw(&mut a, 123, spp, &CALLS), "{}", kind.name());
        if kind != (SamplerKind::Stratified { jitter: false }) {
            assert_ne!(
                forward,
                draw(&mut c, 123, spp, &CALLS),
                "{}: another seed",
                kind.name()
            );
        }
    }
}

#[test]
fn owen_scramble_keeps_prefixes_and_is_a_bijection() {
    // Digit b depends only on the digits above it: values sharing their top k
    // digits still share them after scrambling, and the map is one-to-one.
    let seed = 0x1234_5678;
    let mut rng = crate::math::Pcg32::new(3, 0);
    for _ in 0..10_000 {
        let a = rng.next_u32();
        let k = rng.next_u32() % 32;
        let b = if k == 0 {
            rng.next_u32()
        } else {
            (a & (u32::MAX << (32 - k))) | (rng.next_u32() >> k)
        };
        let (sa, sb) = (
            zsobol::owen_scramble(a, seed),
            zsobol::owen_scramble(b, seed),
        );
        assert!((sa ^ sb).leading_zeros() >= k, "{a:08x} {b:08x} k {k}");
        assert_eq!(
            (sa ^ sb).leading_zeros(),
            (a ^ b).leading_zeros(),
            "the first differing digit stays first"
        );
    }
    let mut seen = vec![false; 1 << 16];
    for v in 0..1u32 << 16 {
        let s = zsobol::owen_scramble(v << 16, seed) >> 16;
        assert!(!std::mem::replace(&mut seen[s as usize], true));
    }
}
