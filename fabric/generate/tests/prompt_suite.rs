//! The prompt suite: prompts with the expected weave family, repeat size,
//! face float structure and dominant albedo colour (CIEDE2000 bound); every
//! generated draft obeys the weaving rules and every albedo is seamless.
//!
//! Expectations come from `docs/fabric-knowledge.md` (the fabric table, the
//! construction rules and the colour table), not from the generator's output.
//! Face floats: the longest warp float on the face (a run of warp-up cells
//! down an end) and the longest weft float on the face (a run of weft-up
//! cells along a pick), both cyclic.

use fabric::rules::check_with;
use fabric::Draft;
use fabric_generate::albedo::{dominant_color, seam_energy};
use fabric_generate::colors::{delta_e_rgb, Vocabulary};
use fabric_generate::{generate, Family, Options};

/// Expected dominant colour of the albedo.
enum Col {
    /// A vocabulary name.
    N(&'static str),
    /// The face mix of warp `a` and weft `b` at warp fraction `t` (linear).
    Mix(&'static str, &'static str, f32),
}

use Col::{Mix, N};
use Family::*;

/// (prompt, family, (ends, picks), (face warp float, face weft float), colour, Delta E bound)
type Case = (
    &'static str,
    Family,
    (usize, usize),
    (usize, usize),
    Col,
    f32,
);

fn cases() -> Vec<Case> {
    vec![
        (
            "navy wool herringbone, slightly worn",
            Herringbone,
            (16, 4),
            (2, 2),
            N("navy"),
            8.0,
        ),
        ("plain white cotton", Plain, (2, 2), (1, 1), N("white"), 5.0),
        ("tabby weave in red", Plain, (2, 2), (1, 1), N("red"), 5.0),
        (
            "white cotton poplin",
            Plain,
            (2, 2),
            (1, 1),
            N("white"),
            5.0,
        ),
        ("cotton broadcloth", Plain, (2, 2), (1, 1), N("white"), 5.0),
        ("natural canvas", Plain, (2, 2), (1, 1), N("ecru"), 5.0),
        (
            "burgundy silk taffeta",
            Plain,
            (2, 2),
            (1, 1),
            N("burgundy"),
            5.0,
        ),
        (
            "ivory silk organza, sheer",
            Plain,
            (2, 2),
            (1, 1),
            N("ivory"),
            5.0,
        ),
        ("black chiffon", Plain, (2, 2), (1, 1), N("black"), 5.0),
        (
            "silk shantung in champagne",
            Plain,
            (2, 2),
            (1, 1),
            N("champagne"),
            8.0,
        ),
        (
            "blue chambray shirt",
            Plain,
            (2, 2),
            (1, 1),
            Mix("blue", "white", 0.5),
            6.0,
        ),
        (
            "chambray",
            Plain,
            (2, 2),
            (1, 1),
            Mix("light blue", "white", 0.5),
            6.0,
        ),
        (
            "red and white gingham cotton",
            Plain,
            (2, 2),
            (1, 1),
            Mix("red", "white", 0.5),
            8.0,
        ),
        ("teal linen", Plain, (2, 2), (1, 1), N("teal"), 8.0),
        // undyed linen is flax (fabric-knowledge section 7: natural linen / flax #C9B99A)
        ("undyed linen", Plain, (2, 2), (1, 1), N("flax"), 8.0),
        ("zxqv blorp", Plain, (2, 2), (1, 1), N("ecru"), 5.0),
        ("", Plain, (2, 2), (1, 1), N("ecru"), 5.0),
        (
            "light blue oxford shirting",
            Oxford,
            (4, 2),
            (1, 2),
            Mix("light blue", "white", 0.5),
            6.0,
        ),
        (
            "pink oxford cloth",
            Oxford,
            (4, 2),
            (1, 2),
            Mix("pink", "white", 0.5),
            6.0,
        ),
        ("grey wool hopsack", Basket, (4, 4), (2, 2), N("grey"), 8.0),
        (
            "3/3 basket weave in olive",
            Basket,
            (6, 6),
            (3, 3),
            N("olive"),
            6.0,
        ),
        (
            "4x4 basketweave cotton, cream",
            Basket,
            (8, 8),
            (4, 4),
            N("cream"),
            5.0,
        ),
        (
            "black silk grosgrain ribbon",
            Rib,
            (2, 4),
            (2, 1),
            N("black"),
            5.0,
        ),
        ("warp rib 3 in rust", Rib, (2, 6), (3, 1), N("rust"), 6.0),
        (
            "weft rib 2 cotton, mustard",
            Rib,
            (4, 2),
            (1, 2),
            N("mustard"),
            6.0,
        ),
        ("navy 2/2 twill", Twill, (4, 4), (2, 2), N("navy"), 5.0),
        (
            "3/1 twill in charcoal wool",
            Twill,
            (4, 4),
            (3, 1),
            N("charcoal"),
            8.0,
        ),
        (
            "1/3 twill, forest green",
            Twill,
            (4, 4),
            (1, 3),
            N("forest green"),
            6.0,
        ),
        ("2/1 left-hand twill", Twill, (3, 3), (2, 1), N("ecru"), 5.0),
        ("khaki cotton drill", Twill, (3, 3), (2, 1), N("khaki"), 5.0),
        ("stone chinos", Twill, (3, 3), (2, 1), N("stone"), 5.0),
        ("khaki gabardine", Twill, (4, 4), (2, 2), N("khaki"), 5.0),
        ("navy serge suiting", Twill, (4, 4), (2, 2), N("navy"), 5.0),
        (
            "raw indigo denim",
            Twill,
            (4, 4),
            (3, 1),
            Mix("indigo", "ecru", 0.75),
            6.0,
        ),
        (
            "black denim",
            Twill,
            (4, 4),
            (3, 1),
            Mix("black", "ecru", 0.75),
            6.0,
        ),
        (
            "denim",
            Twill,
            (4, 4),
            (3, 1),
            Mix("indigo", "ecru", 0.75),
            6.0,
        ),
        (
            "brown harris tweed",
            Twill,
            (4, 4),
            (2, 2),
            N("brown"),
            12.0,
        ),
        (
            "heather grey wool flannel",
            Twill,
            (4, 4),
            (2, 2),
            N("heather grey"),
            12.0,
        ),
        (
            "4/4 twill in royal blue",
            Twill,
            (8, 8),
            (4, 4),
            N("royal blue"),
            5.0,
        ),
        (
            "herringbone tweed in charcoal",
            Herringbone,
            (16, 4),
            (2, 2),
            N("charcoal"),
            12.0,
        ),
        (
            "3/1 herringbone cotton, tan",
            Herringbone,
            (16, 4),
            (3, 1),
            N("tan"),
            6.0,
        ),
        (
            "6-end herringbone linen",
            Herringbone,
            (12, 4),
            (2, 2),
            N("flax"),
            8.0,
        ),
        // a 2/2 point twill has 3-pick weft floats at its points
        (
            "chevron twill in madder red",
            PointTwill,
            (6, 4),
            (2, 3),
            N("madder red"),
            6.0,
        ),
        (
            "broken twill denim",
            BrokenTwill,
            (4, 4),
            (3, 1),
            Mix("indigo", "ecru", 0.75),
            6.0,
        ),
        (
            "birdseye cotton towel, white",
            Diamond,
            (6, 6),
            (3, 3),
            N("white"),
            5.0,
        ),
        (
            "goose-eye wool blanket in oatmeal",
            Diamond,
            (14, 14),
            (3, 3),
            N("oatmeal"),
            8.0,
        ),
        ("ivory silk satin", Satin, (8, 8), (7, 1), N("ivory"), 5.0),
        (
            "5-harness satin in black",
            Satin,
            (5, 5),
            (4, 1),
            N("black"),
            5.0,
        ),
        (
            "12-shaft satin move 5, emerald",
            Satin,
            (12, 12),
            (11, 1),
            N("emerald"),
            6.0,
        ),
        (
            "silk charmeuse, blush pink",
            Satin,
            (8, 8),
            (7, 1),
            N("blush pink"),
            6.0,
        ),
        (
            "champagne polyester satin, shiny",
            Satin,
            (8, 8),
            (7, 1),
            N("champagne"),
            5.0,
        ),
        (
            "white cotton sateen sheets",
            Sateen,
            (5, 5),
            (1, 4),
            N("white"),
            5.0,
        ),
        (
            "warp-faced sateen in powder blue",
            Satin,
            (5, 5),
            (4, 1),
            N("powder blue"),
            6.0,
        ),
        // block damask on the 8-end satin: two blocks a way; the satin's
        // 7-pick warp float gains one pick where the figure meets the
        // ground's single up cell (end 0: down on pick 0 only, up on pick 8
        // of the sateen block), so 8 both ways
        (
            "damask tablecloth",
            Damask,
            (16, 16),
            (8, 8),
            N("champagne"),
            5.0,
        ),
        (
            "white cotton waffle towel",
            Waffle,
            (6, 6),
            (5, 5),
            N("white"),
            5.0,
        ),
        (
            "5-shaft honeycomb in natural",
            Waffle,
            (8, 8),
            (7, 7),
            N("ecru"),
            5.0,
        ),
        (
            "linen huck lace towel",
            Huck,
            (10, 10),
            (5, 5),
            N("flax"),
            8.0,
        ),
        (
            "black and white houndstooth",
            Houndstooth,
            (8, 8),
            (2, 2),
            Mix("black", "white", 0.5),
            8.0,
        ),
        (
            "puppytooth in navy and cream",
            Houndstooth,
            (4, 4),
            (2, 2),
            Mix("navy", "cream", 0.5),
            8.0,
        ),
        ("black wool crepe", Crepe, (8, 8), (3, 3), N("black"), 5.0),
        (
            "silk crepe de chine in ivory",
            Plain,
            (2, 2),
            (1, 1),
            N("ivory"),
            5.0,
        ),
        (
            // a pinstripe is one white end in 16 over the 2/2 twill (16 x 16
            // colour repeat); it shows on half its cells: 1/32 of the face
            "navy pinstripe wool suiting",
            Twill,
            (16, 16),
            (2, 2),
            Mix("navy", "white", 31.0 / 32.0),
            5.0,
        ),
        (
            "striped cotton poplin, blue and white",
            Plain,
            (2, 2),
            (1, 1),
            N("blue"),
            5.0,
        ),
        (
            "red tartan wool",
            Twill,
            (4, 4),
            (2, 2),
            Mix("red", "red", 1.0),
            8.0,
        ),
        (
            "yellow polka dots on navy cotton",
            Plain,
            (2, 2),
            (1, 1),
            N("navy"),
            5.0,
        ),
        (
            "pale pink floral cotton lawn",
            Plain,
            (2, 2),
            (1, 1),
            N("pale pink"),
            6.0,
        ),
        (
            "green and white checked cotton",
            Plain,
            (2, 2),
            (1, 1),
            N("green"),
            8.0,
        ),
        (
            "dark green velvet",
            Plain,
            (2, 2),
            (1, 1),
            N("dark green"),
            8.0,
        ),
        ("tan corduroy", Twill, (3, 3), (2, 1), N("tan"), 5.0),
        // overshot blocks 4,2,4,2: the pattern weft floats over a 4-end block
        (
            "overshot coverlet in indigo",
            Overshot,
            (12, 12),
            (3, 4),
            N("indigo"),
            8.0,
        ),
        // two blocks of 2 shaft pairs: 4-end blocks
        (
            "monk's belt runner in natural",
            MonksBelt,
            (8, 8),
            (3, 4),
            N("ecru"),
            5.0,
        ),
        (
            "traditional plain cotton",
            Plain,
            (2, 2),
            (1, 1),
            N("ecru"),
            5.0,
        ),
    ]
}

/// Longest cyclic run of `v` in `get(0..n)`.
fn run_of(n: usize, get: impl Fn(usize) -> bool, v: bool) -> usize {
    if (0..n).all(|i| get(i) == v) {
        return n;
    }
    let mut best = 0;
    for s in 0..n {
        let mut k = 0;
        while k < n && get((s + k) % n) == v {
            k += 1;
        }
        best = best.max(k);
    }
    best
}

fn face_floats(d: &Draft) -> (usize, usize) {
    let warp = (0..d.width)
        .map(|e| run_of(d.height, |p| d.cell(e, p), true))
        .max()
        .unwrap_or(0);
    let weft = (0..d.height)
        .map(|p| run_of(d.width, |e| d.cell(e, p), false))
        .max()
        .unwrap_or(0);
    (warp, weft)
}

#[test]
fn prompt_suite() {
    let vocab = Vocabulary::embedded();
    let named = |n: &str| {
        vocab
            .lookup(n)
            .unwrap_or_else(|| panic!("no colour `{n}`"))
            .rgb
    };
    let cases = cases();
    assert!(cases.len() >= 60, "{} prompts", cases.len());
    let mut failures = Vec::new();
    for (prompt, family, repeat, floats, col, bound) in cases.iter() {
        // seed 0: the textbook choice where the prompt leaves freedom
        // (other seeds draw twill runs and direction, stripes, scale)
        let g = generate(
            prompt,
            &Options {
                seed: 0,
                albedo_size: 96,
                ..Options::default()
            },
        );
        let got_floats = face_floats(&g.draft);
        let want = match col {
            N(n) => named(n),
            Mix(a, b, t) => {
                let (a, b) = (named(a), named(b));
                [
                    a[0] * t + b[0] * (1.0 - t),
                    a[1] * t + b[1] * (1.0 - t),
                    a[2] * t + b[2] * (1.0 - t),
                ]
            }
        };
        let dom = dominant_color(&g.albedo);
        let de = delta_e_rgb(dom, want);
        let rules = check_with(&g.draft, &g.family.limits());
        let seam = seam_energy(&g.albedo);
        let mut why = Vec::new();
        if g.family != *family {
            why.push(format!("family {:?} != {family:?}", g.family));
        }
        if (g.draft.width, g.draft.height) != *repeat {
            why.push(format!(
                "repeat {}x{} != {repeat:?}",
                g.draft.width, g.draft.height
            ));
        }
        if got_floats != *floats {
            why.push(format!("face floats {got_floats:?} != {floats:?}"));
        }
        if de > *bound {
            why.push(format!("dominant colour Delta E {de:.1} > {bound}"));
        }
        if !rules.is_ok() || g.draft.width > 16 || g.draft.height > 16 {
            why.push(format!("rules: {:?}", rules.violations));
        }
        if !seam.seamless() {
            why.push(format!("seam: {seam:?}"));
        }
        println!(
            "{:<42} {:<12} {:>2}x{:<2} floats {:?} dE {:>5.2} {}",
            format!("{prompt:?}"),
            g.family.name(),
            g.draft.width,
            g.draft.height,
            got_floats,
            de,
            if why.is_empty() { "ok" } else { "FAIL" }
        );
        if !why.is_empty() {
            failures.push(format!("{prompt:?}: {}", why.join("; ")));
        }
    }
    assert!(
        failures.is_empty(),
        "{} failures:\n{}",
        failures.len(),
        failures.join("\n")
    );
}

#[test]
fn unparsed_words_are_reported_with_spans() {
    let g = generate(
        "navy wool twill with glorbic sparkles",
        &Options {
            albedo_size: 16,
            ..Options::default()
        },
    );
    assert_eq!(g.family, Family::Twill);
    assert_eq!(g.not_understood.len(), 1, "{:?}", g.not_understood);
    let u = &g.not_understood[0];
    assert_eq!(u.text, "glorbic sparkles");
    assert_eq!(&g.prompt[u.span.clone()], "glorbic sparkles");
}
