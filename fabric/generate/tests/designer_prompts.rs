//! A textile designer's prompt suite: what a designer writes (numbers,
//! negations, misspellings, named patterns, seeds) and what the cloth must
//! then be, by the weaving facts of `docs/fabric-knowledge.md`, never by the
//! generator's own output:
//! - a straight twill a/b is an (a+b) x (a+b) repeat with warp floats of a
//!   and weft floats of b on the face; an n-end satin is n x n with one
//!   interlacing per end and per pick (section 2);
//! - a number that cannot be woven within 16 x 16 is repaired and the repair
//!   is written in the notes, naming the number;
//! - a negated word does the opposite of (or nothing of) what it names;
//! - a glen check is a 2/2 twill with 4-and-4 and 2-and-2 colour blocks,
//!   madras a plain weave, a pinstripe single contrasting ends, a windowpane
//!   single contrasting threads both ways, a buffalo check equal large
//!   blocks of two colours (section 2 and 3).
//!
//! Each check is named; the test prints a table of all of them and fails
//! listing the ones that do not hold.

use fabric::Draft;
use fabric_generate::albedo::Pattern;
use fabric_generate::colors::{delta_e_rgb, Vocabulary};
use fabric_generate::priors::Fibre;
use fabric_generate::{generate, ColorMode, Family, Generated, Options};

fn gen_seed(p: &str, seed: u64) -> Generated {
    generate(
        p,
        &Options {
            albedo_size: 32,
            seed,
            ..Options::default()
        },
    )
}

fn gen(p: &str) -> Generated {
    gen_seed(p, 0)
}

/// Longest cyclic run of `v` in the sequence `cells`.
fn cyclic_run(cells: &[bool], v: bool) -> usize {
    let n = cells.len();
    if cells.iter().all(|&c| c == v) {
        return n;
    }
    let (mut best, mut run) = (0, 0);
    for i in 0..2 * n {
        if cells[i % n] == v {
            run += 1;
            best = best.max(run);
        } else {
            run = 0;
        }
    }
    best
}

/// (longest face warp float, longest face weft float).
fn face_floats(d: &Draft) -> (usize, usize) {
    let warp = (0..d.width)
        .map(|e| cyclic_run(&d.column(e), true))
        .max()
        .unwrap_or(0);
    let weft = (0..d.height)
        .map(|p| cyclic_run(d.row(p), false))
        .max()
        .unwrap_or(0);
    (warp, weft)
}

/// Whether `d` is a regular n-end satin: n x n, one interlacing of the
/// minority kind per end and per pick.
fn is_satin(d: &Draft, n: usize) -> bool {
    if d.width != n || d.height != n {
        return false;
    }
    let ups = |p: usize| d.row(p).iter().filter(|&&c| c).count();
    (0..n).all(|p| ups(p) == 1 || ups(p) == n - 1)
        && (0..n).all(|e| {
            let c = d.column(e).iter().filter(|&&c| c).count();
            c == 1 || c == n - 1
        })
}

/// The runs of equal colours in a thread order (cyclic start ignored).
fn colour_runs(order: &[[f32; 3]]) -> Vec<usize> {
    let mut runs = Vec::new();
    let mut i = 0;
    while i < order.len() {
        let mut j = i;
        while j < order.len() && order[j] == order[i] {
            j += 1;
        }
        runs.push(j - i);
        i = j;
    }
    runs
}

fn distinct(order: &[[f32; 3]]) -> usize {
    let mut seen: Vec<[f32; 3]> = Vec::new();
    for c in order {
        if !seen.contains(c) {
            seen.push(*c);
        }
    }
    seen.len()
}

fn notes(g: &Generated) -> String {
    g.notes.join(" | ").to_lowercase()
}

fn unused(g: &Generated) -> Vec<String> {
    g.not_understood
        .iter()
        .map(|u| u.text.to_lowercase())
        .collect()
}

fn named(n: &str) -> [f32; 3] {
    Vocabulary::embedded().lookup(n).unwrap().rgb
}

type Check = (
    &'static str,
    &'static str,
    Box<dyn Fn() -> Result<(), String>>,
);

/// Whether `d` is a straight twill: square, each pick the one before moved
/// by one end, always the same way.
fn is_straight_twill(d: &Draft) -> bool {
    let n = d.width;
    d.height == n
        && n >= 3
        && [1, n - 1].iter().any(|&s| {
            (0..n).all(|p| (0..n).all(|e| d.cell(e, p) == d.cell((e + s) % n, (p + 1) % n)))
        })
}

/// Whether `d` is a block damask: 2n x 2n, four n x n satin blocks (one
/// interlacing per end and per pick in each), warp-faced and weft-faced
/// alternating as on a chessboard.
fn is_block_damask(d: &Draft) -> bool {
    let n = d.width / 2;
    if d.width != d.height || !d.width.is_multiple_of(2) || n < 5 {
        return false;
    }
    let block = |bx: usize, by: usize| -> Option<bool> {
        let up = |e: usize, p: usize| d.cell(bx * n + e, by * n + p);
        let warp_faced = (0..n)
            .map(|e| (0..n).filter(|&p| up(e, p)).count())
            .sum::<usize>()
            > n * n / 2;
        let once = (0..n).all(|i| {
            (0..n).filter(|&j| up(i, j) != warp_faced).count() == 1
                && (0..n).filter(|&j| up(j, i) != warp_faced).count() == 1
        });
        once.then_some(warp_faced)
    };
    let b = [block(0, 0), block(1, 0), block(0, 1), block(1, 1)];
    b.iter().all(Option::is_some) && b[0] == b[3] && b[1] == b[2] && b[0] != b[1]
}

/// A printed cotton photographed off-centre on a grey-green table (linear
/// RGB, 320 x 240; the cloth 170 px square at (130, 30)): ecru ground, navy
/// stripes, under a light gradient.
fn cloth_on_table() -> fabric_generate::albedo::Photo {
    let (w, h) = (320, 240);
    let mut pixels = Vec::with_capacity(w * h);
    for y in 0..h {
        for x in 0..w {
            let light = 0.7 + 0.5 * x as f32 / w as f32;
            let cloth = (130..300).contains(&x) && (30..200).contains(&y);
            let c = if !cloth {
                TABLE
            } else if ((x - 130) as f32 / 170.0 * 6.0).fract() < 0.3 {
                [0.05, 0.07, 0.20]
            } else {
                [0.70, 0.60, 0.45]
            };
            pixels.push(c.map(|v| v * light));
        }
    }
    fabric_generate::albedo::Photo {
        width: w,
        height: h,
        pixels,
    }
}

/// The table of [`cloth_on_table`].
const TABLE: [f32; 3] = [0.16, 0.22, 0.18];

fn ok(cond: bool, why: impl FnOnce() -> String) -> Result<(), String> {
    if cond {
        Ok(())
    } else {
        Err(why())
    }
}

fn checks() -> Vec<Check> {
    vec![
        // 1. numbers
        (
            "numbers",
            "charcoal twill 4/4",
            Box::new(|| {
                let g = gen("charcoal twill 4/4");
                ok(
                    (g.draft.width, g.draft.height) == (8, 8) && face_floats(&g.draft) == (4, 4),
                    || {
                        format!(
                            "{}x{} floats {:?}",
                            g.draft.width,
                            g.draft.height,
                            face_floats(&g.draft)
                        )
                    },
                )
            }),
        ),
        (
            "numbers",
            "a 6/1 twill in olive",
            Box::new(|| {
                let g = gen("a 6/1 twill in olive");
                ok(
                    (g.draft.width, g.draft.height) == (7, 7) && face_floats(&g.draft) == (6, 1),
                    || {
                        format!(
                            "{}x{} floats {:?}",
                            g.draft.width,
                            g.draft.height,
                            face_floats(&g.draft)
                        )
                    },
                )
            }),
        ),
        (
            "numbers",
            "twill 3/4 (weft-faced, as written)",
            Box::new(|| {
                let g = gen("grey twill 3/4");
                ok(face_floats(&g.draft) == (3, 4), || {
                    format!("floats {:?}", face_floats(&g.draft))
                })
            }),
        ),
        (
            "numbers",
            "satin 11/4 is an 11-end satin",
            Box::new(|| {
                let g = gen("ivory satin 11/4");
                ok(is_satin(&g.draft, 11), || {
                    format!("{}x{}", g.draft.width, g.draft.height)
                })
            }),
        ),
        (
            "numbers",
            "satin 40/9 repaired, the note names 40",
            Box::new(|| {
                let g = gen("satin 40/9");
                ok(
                    g.draft.width <= 16 && g.rules.is_ok() && notes(&g).contains("40"),
                    || format!("{}x{} notes {:?}", g.draft.width, g.draft.height, g.notes),
                )
            }),
        ),
        (
            "numbers",
            "twill 50/2 repaired, the note names 50/2",
            Box::new(|| {
                let g = gen("twill 50/2 in navy");
                ok(
                    g.draft.width <= 16 && g.rules.is_ok() && notes(&g).contains("50/2"),
                    || format!("{}x{} notes {:?}", g.draft.width, g.draft.height, g.notes),
                )
            }),
        ),
        (
            "numbers",
            "generate's twill 4/4 is the draft command's",
            Box::new(|| {
                let g = gen("twill 4/4");
                let d = fabric::spec::parse_weave("twill 4/4")
                    .unwrap()
                    .draft()
                    .unwrap();
                ok(g.draft.cells == d.cells, || {
                    "differs from `fabricgen draft \"twill 4/4\"`".into()
                })
            }),
        ),
        (
            "numbers",
            "basket 12x12 repaired with a note naming 12",
            Box::new(|| {
                let g = gen("basket 12x12");
                ok(g.draft.width <= 16 && notes(&g).contains("12"), || {
                    format!("notes {:?}", g.notes)
                })
            }),
        ),
        // 2. negation
        (
            "negation",
            "not hairy wool has less fuzz than wool",
            Box::new(|| {
                let (a, b) = (gen("not hairy wool"), gen("wool"));
                ok(
                    a.yarn.flyaway_density.value < b.yarn.flyaway_density.value,
                    || {
                        format!(
                            "{} vs {}",
                            a.yarn.flyaway_density.value, b.yarn.flyaway_density.value
                        )
                    },
                )
            }),
        ),
        (
            "negation",
            "cotton, not glossy: no lower roughness",
            Box::new(|| {
                let (a, b) = (gen("cotton, not glossy"), gen("cotton"));
                ok(
                    a.yarn.alpha.value >= b.yarn.alpha.value
                        && !unused(&a).iter().any(|u| u.contains("glossy")),
                    || {
                        format!(
                            "{} vs {}, unused {:?}",
                            a.yarn.alpha.value,
                            b.yarn.alpha.value,
                            unused(&a)
                        )
                    },
                )
            }),
        ),
        (
            "negation",
            "navy cotton without checks is solid",
            Box::new(|| {
                let g = gen("navy cotton without checks");
                ok(g.pattern == Pattern::Solid, || format!("{:?}", g.pattern))
            }),
        ),
        (
            "negation",
            "non-lustrous silk is rougher than silk",
            Box::new(|| {
                let (a, b) = (gen("non-lustrous silk"), gen("silk"));
                ok(
                    a.yarn.alpha.value > b.yarn.alpha.value
                        && !unused(&a).iter().any(|u| u.contains("lustrous")),
                    || {
                        format!(
                            "{} vs {}, unused {:?}",
                            a.yarn.alpha.value,
                            b.yarn.alpha.value,
                            unused(&a)
                        )
                    },
                )
            }),
        ),
        (
            "negation",
            "no dots on the linen",
            Box::new(|| {
                let g = gen("green linen, no dots");
                ok(g.pattern == Pattern::Solid, || format!("{:?}", g.pattern))
            }),
        ),
        // 3. misspellings
        (
            "spelling",
            "herringbonne",
            Box::new(|| {
                let g = gen("grey herringbonne");
                ok(
                    g.family == Family::Herringbone && notes(&g).contains("herringbonne"),
                    || format!("{:?} {:?}", g.family, g.notes),
                )
            }),
        ),
        (
            "spelling",
            "houndtooth",
            Box::new(|| {
                let g = gen("houndtooth jacket");
                ok(
                    g.family == Family::Houndstooth && notes(&g).contains("houndtooth"),
                    || format!("{:?} {:?}", g.family, g.notes),
                )
            }),
        ),
        (
            "spelling",
            "sattin",
            Box::new(|| {
                let g = gen("red sattin");
                ok(g.family.satin_like(), || format!("{:?}", g.family))
            }),
        ),
        (
            "spelling",
            "chambrey",
            Box::new(|| {
                let g = gen("chambrey shirt");
                ok(g.fabric == Some("chambray"), || format!("{:?}", g.fabric))
            }),
        ),
        (
            "spelling",
            "corduory",
            Box::new(|| {
                let g = gen("brown corduory");
                ok(g.fabric == Some("corduroy"), || format!("{:?}", g.fabric))
            }),
        ),
        (
            "spelling",
            "ordinary words are not corrected",
            Box::new(|| {
                let g = gen("grey wool for a blazer");
                ok(!notes(&g).contains("read as"), || format!("{:?}", g.notes))
            }),
        ),
        // 4. params.json agrees with itself
        (
            "consistency",
            "worsted suiting is fine worsted",
            Box::new(|| {
                let (a, b) = (gen("grey wool flannel suiting"), gen("grey wool"));
                ok(
                    a.yarn.fibre.value == Fibre::Worsted && a.yarn.tex.value < b.yarn.tex.value,
                    || format!("{:?} {} tex", a.yarn.fibre.value, a.yarn.tex.value),
                )
            }),
        ),
        (
            "consistency",
            "natural linen is flax-coloured",
            Box::new(|| {
                let g = gen("natural linen tablecloth");
                let c = g.colors.first().map(|c| c.1).unwrap_or([0.0; 3]);
                let de = delta_e_rgb(c, named("flax"));
                ok(de < 5.0, || {
                    format!("Delta E {de} from flax, {:?}", g.colors)
                })
            }),
        ),
        (
            "consistency",
            "a repeat stated in a reason is the draft's",
            Box::new(|| {
                let mut bad = Vec::new();
                for p in [
                    "navy pinstripe suiting",
                    "black and white glen check",
                    "buffalo check",
                    "twill 5/5",
                ] {
                    let g = gen(p);
                    let size = format!("{} x {}", g.draft.width, g.draft.height);
                    for r in g.reasons.iter().filter(|r| r.contains(" repeat")) {
                        if !r.contains(&size) {
                            bad.push(format!("{p}: `{r}` but the draft is {size}"));
                        }
                    }
                }
                ok(bad.is_empty(), || format!("{bad:?}"))
            }),
        ),
        (
            "consistency",
            "natural wool is oatmeal, not cotton's ecru",
            Box::new(|| {
                let g = gen("a throw in natural wool");
                let c = g.colors.first().map(|c| c.1).unwrap_or([0.0; 3]);
                let de = delta_e_rgb(c, named("oatmeal"));
                ok(de < 5.0, || {
                    format!("Delta E {de} from oatmeal, {:?}", g.colors)
                })
            }),
        ),
        (
            "consistency",
            "plain satin is filament (silk) by the fabric table",
            Box::new(|| {
                let g = gen("emerald satin");
                ok(g.yarn.fibre.value.filament(), || {
                    format!("{:?}", g.yarn.fibre.value)
                })
            }),
        ),
        (
            "consistency",
            "crepe de chine is silk",
            Box::new(|| {
                let g = gen("crepe de chine blouse");
                ok(g.yarn.fibre.value == Fibre::Silk, || {
                    format!("{:?}", g.yarn.fibre.value)
                })
            }),
        ),
        (
            "consistency",
            "no word both used and not understood",
            Box::new(|| {
                let mut bad = Vec::new();
                for p in [
                    "waffle dish towel",
                    "gold damask",
                    "blue plaid shirt",
                    "glen plaid suit",
                    "fine cotton lawn",
                    "shot silk taffeta",
                ] {
                    let g = gen(p);
                    for u in unused(&g) {
                        for w in u.split(' ') {
                            if g.reasons
                                .iter()
                                .any(|r| r.to_lowercase().contains(&format!("`{w}`")))
                            {
                                bad.push(format!("{p}: `{w}`"));
                            }
                        }
                        for w in ["waffle", "damask", "plaid", "glen", "fine", "shot"] {
                            if u.split(' ').any(|x| x == w) {
                                bad.push(format!("{p}: `{w}` not understood"));
                            }
                        }
                    }
                }
                ok(bad.is_empty(), || format!("{bad:?}"))
            }),
        ),
        (
            "consistency",
            "a reason saying warp-faced goes with a warp-faced draft",
            Box::new(|| {
                let mut bad = Vec::new();
                for p in [
                    "gabardine",
                    "navy serge",
                    "chino",
                    "khaki drill",
                    "white cotton poplin",
                    "tweed",
                ] {
                    let g = gen(p);
                    let says = g.reasons.iter().any(|r| r.contains("warp-faced"));
                    if says && g.draft.warp_fraction() <= 0.5 {
                        bad.push(format!("{p}: warp fraction {}", g.draft.warp_fraction()));
                    }
                }
                ok(bad.is_empty(), || format!("{bad:?}"))
            }),
        ),
        // 5. seeds
        (
            "seed",
            "seeds vary an unspecified twill",
            Box::new(|| {
                let drafts: Vec<Draft> = (0..6)
                    .map(|s| gen_seed("brown wool twill", s).draft)
                    .collect();
                ok(drafts.iter().any(|d| d.cells != drafts[0].cells), || {
                    "all seeds give one draft".into()
                })
            }),
        ),
        (
            "seed",
            "a written direction is kept for every seed",
            Box::new(|| {
                let all_s = (0..6).all(|s| {
                    let d = gen_seed("3/1 left-hand twill", s).draft;
                    d.cells
                        == fabric::spec::parse_weave("twill 3/1 S")
                            .unwrap()
                            .draft()
                            .unwrap()
                            .cells
                });
                ok(all_s, || "a seed overrode the written direction".into())
            }),
        ),
        (
            "seed",
            "seeds vary a stripe's scale or placement",
            Box::new(|| {
                let a: Vec<_> = (0..4)
                    .map(|s| gen_seed("blue and white stripes", s).albedo)
                    .collect();
                ok(a.iter().any(|x| x.pixels != a[0].pixels), || {
                    "one albedo".into()
                })
            }),
        ),
        (
            "seed",
            "same seed, same result",
            Box::new(|| {
                let (a, b) = (
                    gen_seed("brown wool twill stripes", 7),
                    gen_seed("brown wool twill stripes", 7),
                );
                ok(
                    a.draft == b.draft && a.albedo == b.albedo && a.notes == b.notes,
                    || "differs".into(),
                )
            }),
        ),
        (
            "seed",
            "every seed's tile is seamless and obeys the rules",
            Box::new(|| {
                let bad: Vec<u64> = (1..8)
                    .filter(|&s| {
                        let g = generate(
                            "brown and cream striped herringbone",
                            &Options {
                                albedo_size: 96,
                                seed: s,
                                ..Options::default()
                            },
                        );
                        !fabric_generate::albedo::seam_energy(&g.albedo).seamless()
                            || !g.rules.is_ok()
                    })
                    .collect();
                ok(bad.is_empty(), || format!("seeds {bad:?}"))
            }),
        ),
        // 6. named patterns
        (
            "pattern",
            "glen check: 2/2 twill, 4-and-4 and 2-and-2 blocks",
            Box::new(|| {
                let g = gen("black and white glen check");
                let twill = fabric::spec::parse_weave("twill 2/2 Z")
                    .unwrap()
                    .draft()
                    .unwrap();
                let (rw, rh) = fabric::rules::minimal_repeat(&g.draft);
                let structure = g.draft.crop(rw, rh).unwrap();
                let runs = g
                    .draft
                    .warp
                    .colors
                    .as_deref()
                    .map(colour_runs)
                    .unwrap_or_default();
                ok(
                    structure.width == 4
                        && structure.height == 4
                        && face_floats(&structure) == face_floats(&twill)
                        && runs.contains(&4)
                        && runs.contains(&2)
                        && g.color_mode == ColorMode::Threads,
                    || {
                        format!(
                            "repeat {}x{}, runs {runs:?}, {:?}",
                            structure.width, structure.height, g.color_mode
                        )
                    },
                )
            }),
        ),
        (
            "pattern",
            "Prince of Wales: glen check with an overcheck colour",
            Box::new(|| {
                let g = gen("prince of wales check in grey and white with a blue overcheck");
                let c = g.draft.warp.colors.clone().unwrap_or_default();
                ok(distinct(&c) >= 3 && g.family == Family::Twill, || {
                    format!("{} colours, {:?}", distinct(&c), g.family)
                })
            }),
        ),
        (
            "pattern",
            "windowpane: single threads of the line colour both ways",
            Box::new(|| {
                let g = gen("navy windowpane on grey");
                let (w, f) = (
                    g.draft.warp.colors.clone().unwrap_or_default(),
                    g.draft.weft.colors.clone().unwrap_or_default(),
                );
                let line = |o: &[[f32; 3]]| distinct(o) == 2 && colour_runs(o).contains(&1);
                ok(line(&w) && line(&f), || {
                    format!("warp runs {:?}", colour_runs(&w))
                })
            }),
        ),
        (
            "pattern",
            "buffalo check: equal blocks of two colours",
            Box::new(|| {
                let g = gen("red and black buffalo check flannel");
                let w = g.draft.warp.colors.clone().unwrap_or_default();
                let r = colour_runs(&w);
                ok(
                    distinct(&w) == 2 && r.len() >= 2 && r.iter().all(|&x| x == r[0] && x >= 4),
                    || format!("runs {r:?}"),
                )
            }),
        ),
        (
            "pattern",
            "madras is a plain weave",
            Box::new(|| {
                let g = gen("cotton madras");
                ok(g.family == Family::Plain, || format!("{:?}", g.family))
            }),
        ),
        (
            "pattern",
            "puppytooth is the small houndstooth",
            Box::new(|| {
                let (a, b) = (gen("puppytooth"), gen("dogstooth"));
                ok(
                    a.family == Family::Houndstooth
                        && b.family == Family::Houndstooth
                        && a.draft.width < b.draft.width,
                    || {
                        format!(
                            "{:?} {} / {:?} {}",
                            a.family, a.draft.width, b.family, b.draft.width
                        )
                    },
                )
            }),
        ),
        (
            "pattern",
            "seersucker: plain weave, the second colour's stripe of ends woven with more take-up, the pucker noted as geometry",
            Box::new(|| {
                let g = gen("blue and white seersucker");
                // the slack ends are exactly those of the second colour
                let colours = g.draft.warp.colors.clone().unwrap_or_default();
                let take_up = g.yarn.warp_u_max.as_ref().map(|c| c.value.clone());
                let stripe_ok = take_up.as_ref().is_some_and(|u| {
                    u.len() == colours.len()
                        && u.iter()
                            .zip(&colours)
                            .all(|(u, c)| (*u > 30.0) == (*c != colours[0]))
                        && u.iter().filter(|&&u| u > 30.0).count() == colours.len() / 2
                });
                ok(
                    g.family == Family::Plain && notes(&g).contains("pucker") && stripe_ok,
                    || format!("{:?} {:?} {take_up:?} {colours:?}", g.family, g.notes),
                )
            }),
        ),
        (
            "pattern",
            "pinstripe: single contrasting ends, solid weft",
            Box::new(|| {
                let g = gen("charcoal pinstripe worsted");
                let w = g.draft.warp.colors.clone().unwrap_or_default();
                let f = g.draft.weft.colors.clone().unwrap_or_default();
                ok(
                    distinct(&w) == 2 && colour_runs(&w).contains(&1) && distinct(&f) == 1,
                    || {
                        format!(
                            "warp runs {:?}, weft colours {}",
                            colour_runs(&w),
                            distinct(&f)
                        )
                    },
                )
            }),
        ),
        (
            "pattern",
            "chalk stripe: lighter ends on a dark ground",
            Box::new(|| {
                let g = gen("navy chalk stripe flannel");
                let w = g.draft.warp.colors.clone().unwrap_or_default();
                ok(distinct(&w) == 2, || {
                    format!("warp colours {}", distinct(&w))
                })
            }),
        ),
        (
            "pattern",
            "flecks are threads, the ground stays",
            Box::new(|| {
                let g = gen("grey donegal tweed with yellow flecks");
                let w: Vec<[f32; 3]> = [g.draft.warp.colors.clone(), g.draft.weft.colors.clone()]
                    .into_iter()
                    .flatten()
                    .flatten()
                    .collect();
                let yellow = w
                    .iter()
                    .filter(|c| delta_e_rgb(**c, named("yellow")) < 10.0)
                    .count();
                ok(yellow > 0 && 4 * yellow < w.len(), || {
                    format!("{yellow} yellow threads of {}", w.len())
                })
            }),
        ),
        (
            "pattern",
            "flecks named after the cloth keep the cloth's ground",
            Box::new(|| {
                let g = gen("brown tweed with flecks of green");
                let w: Vec<[f32; 3]> = [g.draft.warp.colors.clone(), g.draft.weft.colors.clone()]
                    .into_iter()
                    .flatten()
                    .flatten()
                    .collect();
                let green = w
                    .iter()
                    .filter(|c| delta_e_rgb(**c, named("green")) < 10.0)
                    .count();
                ok(green > 0 && 4 * green < w.len(), || {
                    format!("{green} green threads of {}", w.len())
                })
            }),
        ),
        (
            "pattern",
            "damask: a figured satin, warp-faced figure blocks on a weft-faced ground",
            Box::new(|| {
                let g = gen("ivory linen damask");
                let honest = g.reasons.iter().any(|r| r.contains("jacquard"));
                ok(
                    g.family.name() == "damask" && is_block_damask(&g.draft) && honest,
                    || format!("{:?}\n{}", g.family, g.draft.to_text()),
                )
            }),
        ),
        // second wave (gen3): prompts of their own for each point
        (
            "pattern",
            "a 5-end damask napkin is the 10 x 10 block damask",
            Box::new(|| {
                let g = gen("cream cotton 5-end damask napkin");
                ok(g.draft.width == 10 && is_block_damask(&g.draft), || {
                    format!("{:?}\n{}", g.family, g.draft.to_text())
                })
            }),
        ),
        (
            "seed",
            "seeds give a bare twill straight and broken forms",
            Box::new(|| {
                let d: Vec<Draft> = (0..20)
                    .map(|s| gen_seed("oatmeal wool twill", s).draft)
                    .collect();
                let broken = d
                    .iter()
                    .filter(|d| d.width == 4 && d.height == 4 && !is_straight_twill(d))
                    .count();
                let straight = d.iter().filter(|d| is_straight_twill(d)).count();
                ok(broken > 0 && straight > 0, || {
                    format!("{broken} broken, {straight} straight of 20")
                })
            }),
        ),
        (
            "seed",
            "`straight 2/2 twill` stays a straight 2/2 twill for every seed",
            Box::new(|| {
                let bad: Vec<u64> = (0..20)
                    .filter(|&s| {
                        let d = gen_seed("straight 2/2 twill in oatmeal wool", s).draft;
                        !(is_straight_twill(&d) && d.width == 4 && face_floats(&d) == (2, 2))
                    })
                    .collect();
                ok(bad.is_empty(), || format!("seeds {bad:?}"))
            }),
        ),
        (
            "seed",
            "a tartan keeps its 2/2 twill for every seed",
            Box::new(|| {
                let bad: Vec<u64> = (0..20)
                    .filter(|&s| {
                        let d = gen_seed("green and navy tartan rug", s).draft;
                        !(is_straight_twill(&d) && d.width == 4 && face_floats(&d) == (2, 2))
                    })
                    .collect();
                ok(bad.is_empty(), || format!("seeds {bad:?}"))
            }),
        ),
        (
            "seed",
            "seeds vary the yarn irregularity; `even` and `slubby` fix it",
            Box::new(|| {
                let sl = |p: &str, s: u64| gen_seed(p, s).yarn.sliding.value;
                let free: Vec<f32> = (0..10).map(|s| sl("linen tea towel", s)).collect();
                let varies = free.iter().any(|&v| v != free[0]);
                let even_fixed =
                    (0..10).all(|s| sl("even linen tea towel", s) == sl("even linen tea towel", 0));
                let slub_more = (0..10)
                    .all(|s| sl("slubby linen tea towel", s) > sl("even linen tea towel", s));
                ok(varies && even_fixed && slub_more, || {
                    format!("free {free:?}, even fixed {even_fixed}, slubby above even {slub_more}")
                })
            }),
        ),
        (
            "image",
            "a photo on a table: the table is left out of the albedo",
            Box::new(|| {
                let g = generate(
                    "printed cotton",
                    &Options {
                        albedo_size: 64,
                        image: Some(cloth_on_table()),
                        ..Options::default()
                    },
                );
                // chromaticity is shading-free: the table's green-grey
                // (g share 0.393) against the ecru (0.343) and navy (0.219)
                let g_share = |c: [f32; 3]| c[1] / (c[0] + c[1] + c[2]).max(1e-6);
                let t = g_share(TABLE);
                let table_px = g
                    .albedo
                    .pixels
                    .iter()
                    .filter(|&&c| (g_share(c) - t).abs() < 0.02)
                    .count() as f32
                    / g.albedo.pixels.len() as f32;
                let said = notes(&g).contains("background");
                ok(table_px < 0.01 && said, || {
                    format!("{:.1} % table-coloured, noted {said}", 100.0 * table_px)
                })
            }),
        ),
        (
            "look",
            "a charmeuse satin's floats lie straight: u_max = 22 degrees / its longest float, counted on the draft; filament organzine plied at a few degrees",
            Box::new(|| {
                let g = gen("champagne silk charmeuse satin");
                // the longest cyclic run of equal cells along any end or pick
                let d = &g.draft;
                let runs = (0..d.width)
                    .map(|e| (0..d.height).map(|p| d.cell(e, p)).collect::<Vec<_>>())
                    .chain((0..d.height).map(|p| (0..d.width).map(|e| d.cell(e, p)).collect()))
                    .flat_map(|c| [cyclic_run(&c, true), cyclic_run(&c, false)])
                    .max()
                    .unwrap_or(1);
                let u = g.yarn.u_max.as_ref().map(|c| c.value);
                let helix = g.yarn.helix_angle.value;
                ok(
                    u.is_some_and(|u| (u - 22.0 / runs as f32).abs() < 1e-3)
                        && helix > 0.0
                        && helix < 10.0,
                    || format!("u_max {u:?}, longest float {runs}, helix {helix}"),
                )
            }),
        ),
        (
            "look",
            "the close-up's light shows the fabric: a satin lit from the far side of the warp floats, a waffle by a raking light, a twill as before",
            Box::new(|| {
                use fabric_generate::scene_xml::{scene_xml, SceneFiles};
                let light = |p: &str| {
                    let text = scene_xml(&gen(p), &SceneFiles::default());
                    let at = text.find("<emitter type=\"area\">").unwrap_or(0);
                    text[..at].rsplit("<shape").next().unwrap_or("").to_string()
                };
                let (satin, waffle, twill) = (
                    light("black duchess satin"),
                    light("natural linen waffle weave"),
                    light("grey wool twill"),
                );
                ok(
                    satin.contains("z=\"-28.")
                        && waffle.contains("lookat origin=\"89.")
                        && twill.contains("<translate x=\"10\" y=\"70\" z=\"25\"/>"),
                    || format!("{satin}\n{waffle}\n{twill}"),
                )
            }),
        ),
        (
            "look",
            "a herringbone is sett closer than a plain weave of the same yarn",
            Box::new(|| {
                let w = |p: &str| gen(p).yarn.width.value;
                let (h, p) = (
                    w("charcoal wool herringbone"),
                    w("charcoal wool plain weave"),
                );
                ok(h > p, || format!("cover herringbone {h}, plain {p}"))
            }),
        ),
    ]
}

#[test]
fn designer_prompts() {
    let mut failed = Vec::new();
    let all = checks();
    for (item, name, f) in &all {
        let r = f();
        println!(
            "{:<5} {item:<12} {name}{}",
            if r.is_ok() { "ok" } else { "FAIL" },
            r.as_ref()
                .err()
                .map(|e| format!(": {e}"))
                .unwrap_or_default()
        );
        if let Err(e) = r {
            failed.push(format!("{item}: {name}: {e}"));
        }
    }
    println!("{} of {} checks hold", all.len() - failed.len(), all.len());
    assert!(failed.is_empty(), "{}", failed.join("\n"));
}
