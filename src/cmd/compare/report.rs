//! The report folder of `fabricgen compare -o DIR`: both images as EXR
//! (linear, the mean of each side's renders) and PNG (sRGB, the same
//! exposure for both), `significance.png` (the false-colour map of the
//! significant differences), `difference.png` (|A − B| per pixel),
//! `report.json` (every figure) and `index.html`, a self-contained page
//! (relative links, no script from elsewhere) that shows them side by side
//! with the verdict, the figures, the regions and the times. A small script
//! at its end records whether every image loaded (`#load-status`, read by
//! the browser test).

use crate::cmd::outputs::{refuse_overwrite, Named};
use anyhow::{Context, Result};
use renderer::compare::{error_image, significance_map, Consistency};
use renderer::image::Image;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// Timings of one renderer.
#[derive(Clone, Debug)]
pub struct Timing {
    /// What rendered (e.g. "ours", "Mitsuba 3.9.1 llvm_ad_rgb").
    pub label: String,
    /// Scene load time, seconds.
    pub load_s: f64,
    /// Render time per seed, seconds.
    pub render_s: Vec<f64>,
    /// A note (e.g. that the first render includes JIT compilation).
    pub note: String,
}

/// Everything the report shows.
pub struct Report<'a> {
    /// The command line, for the page's title.
    pub title: String,
    /// Labels of the test and reference side (file stems too).
    pub labels: [&'a str; 2],
    /// Each side's mean image.
    pub images: [&'a Image; 2],
    /// The test's outcome.
    pub result: &'a Consistency,
    /// Renderer timings, if the command rendered.
    pub timings: Vec<Timing>,
    /// Samples per pixel of each render, if known.
    pub spp: Option<u32>,
}

fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The figures as JSON (`report.json`).
pub fn figures(r: &Report) -> Value {
    let c = r.result;
    let chan = |t: &renderer::compare::ChannelTest| {
        json!({"diff": t.diff, "reference": t.reference, "relative": t.relative(),
               "sigma": t.sigma, "z": t.z, "dof": t.dof, "p": t.p, "p_adjusted": t.p_adjusted})
    };
    json!({
        "verdict": if c.consistent() { "consistent" } else { "differs" },
        "reasons": c.reasons(),
        "width": c.width, "height": c.height, "spp": r.spp,
        "test": r.labels[0], "reference": r.labels[1],
        "criterion": {"alpha": c.criterion.alpha, "tolerance": c.criterion.tolerance,
                      "max_error_ratio": c.criterion.max_error_ratio, "min_block": c.criterion.min_block},
        "p_family": c.p_family,
        "tests": c.tests,
        "scales": c.levels.iter().map(|l| json!({"block": l.scale, "blocks": l.blocks,
                  "alpha_per_test": l.alpha_per_test})).collect::<Vec<_>>(),
        "bias": c.bias.channels.iter().map(chan).collect::<Vec<_>>(),
        "error_ratio": c.error_ratio.map(|e| json!({"ratio": e.ratio, "log_sigma": e.log_sigma})),
        "correlation_inflation": c.correlation_inflation,
        "rmse": c.metrics.rmse, "relmse": c.metrics.relmse, "mae": c.metrics.mae,
        "regions": c.significant.iter().map(|b| json!({
            "x": b.x, "y": b.y, "w": b.w, "h": b.h, "scale": b.scale,
            "significant": b.significant,
            "channels": b.channels.iter().map(chan).collect::<Vec<_>>()})).collect::<Vec<_>>(),
        "timings": r.timings.iter().map(|t| json!({"renderer": t.label, "load_s": t.load_s,
                   "render_s": t.render_s, "note": t.note})).collect::<Vec<_>>(),
    })
}

/// The files a report with `labels` writes into `dir`.
pub fn paths(dir: &Path, labels: [&str; 2]) -> Vec<PathBuf> {
    let [a, b] = labels;
    [
        format!("{a}.exr"),
        format!("{a}.png"),
        format!("{b}.exr"),
        format!("{b}.png"),
        "significance.png".into(),
        "difference.png".into(),
        "report.json".into(),
        "index.html".into(),
    ]
    .iter()
    .map(|n: &String| dir.join(n))
    .collect()
}

/// Fails when a report file in `dir` would replace one of `inputs`.
pub fn refuse(dir: &Path, labels: [&str; 2], inputs: &[Named]) -> Result<()> {
    let paths = paths(dir, labels);
    let outputs: Vec<Named> = paths
        .iter()
        .map(|p| ("a report file", p.as_path()))
        .collect();
    refuse_overwrite(inputs, &outputs)
}

/// Writes the report into `dir`, refusing (before anything is written) to
/// replace any of `inputs`.
pub fn write(dir: &Path, r: &Report, inputs: &[Named]) -> Result<PathBuf> {
    refuse(dir, r.labels, inputs)?;
    std::fs::create_dir_all(dir).with_context(|| format!("creating {}", dir.display()))?;
    let path = |n: &str| dir.join(n);
    for (img, label) in r.images.iter().zip(r.labels) {
        for ext in ["exr", "png"] {
            let p = path(&format!("{label}.{ext}"));
            img.write(&p)
                .with_context(|| format!("writing {}", p.display()))?;
        }
    }
    let c = r.result;
    significance_map(c, r.images[1])
        .write(&path("significance.png"))
        .context("writing significance.png")?;
    let scale = (4.0 * c.metrics.mae).max(1e-12) as f32;
    error_image(r.images[0], r.images[1], scale)
        .write(&path("difference.png"))
        .context("writing difference.png")?;
    let fig = figures(r);
    write_atomic(
        &path("report.json"),
        &serde_json::to_string_pretty(&fig).expect("json"),
    )?;
    write_atomic(&path("index.html"), &html(r, scale))?;
    Ok(path("index.html"))
}

fn write_atomic(path: &Path, text: &str) -> Result<()> {
    crate::cmd::atomic::write_bytes(path, text.as_bytes())
}

fn html(r: &Report, diff_scale: f32) -> String {
    let c = r.result;
    let [a, b] = r.labels;
    let consistent = c.consistent();
    let verdict = if consistent { "consistent" } else { "differs" };
    let pct = |v: f64| format!("{:+.3}%", v * 100.0);
    let mut rows = String::new();
    let names = ["r", "g", "b"];
    for (i, t) in c.bias.channels.iter().enumerate() {
        rows += &format!(
            "<tr><td>bias {}</td><td>{} ± {:.3}%</td><td>z {:.2}, adjusted p {:.2e}{}</td></tr>\n",
            names[i],
            pct(t.relative()),
            t.relative_sigma() * 100.0,
            t.z,
            t.p_adjusted,
            if c.bias.significant[i] {
                " <b>significant</b>"
            } else {
                ""
            }
        );
    }
    if let Some(e) = c.error_ratio {
        rows += &format!(
            "<tr><td>error ratio at equal spp</td><td>{:.3} ± {:.1}%</td><td>bound {:.2}{}</td></tr>\n",
            e.ratio,
            e.log_sigma * 100.0,
            c.criterion.max_error_ratio,
            if c.error_ratio_exceeds() { " <b>exceeded</b>" } else { "" }
        );
    }
    rows += &format!(
        "<tr><td>family p-value</td><td>{:.3e}</td><td>α {:.0e}, {} tests over {} scales (blocks of {})</td></tr>\n",
        c.p_family,
        c.criterion.alpha,
        c.tests,
        c.levels.len(),
        c.levels
            .iter()
            .map(|l| format!("{} px", l.scale))
            .collect::<Vec<_>>()
            .join(", ")
    );
    rows += &format!(
        "<tr><td>RMSE / relMSE / MAE</td><td>{:.4e} / {:.4e} / {:.4e}</td><td>of the means</td></tr>\n",
        c.metrics.rmse, c.metrics.relmse, c.metrics.mae
    );
    let mut regions = String::new();
    for blk in c.significant.iter().take(40) {
        let k = blk.strongest();
        let t = &blk.channels[k];
        regions += &format!(
            "<tr><td>({}, {})</td><td>{}×{}</td><td>{}</td><td>{}</td><td>{:.1}</td><td>{:.1e}</td></tr>\n",
            blk.x, blk.y, blk.w, blk.h, names[k], pct(t.relative()), t.z, t.p_adjusted
        );
    }
    let regions = if regions.is_empty() {
        "<p>No region differs significantly.</p>".to_string()
    } else {
        format!(
            "<table><tr><th>at</th><th>size</th><th>channel</th><th>difference</th><th>z</th><th>adjusted p</th></tr>\n{regions}</table>{}",
            if c.significant.len() > 40 {
                format!("<p>… {} more in report.json</p>", c.significant.len() - 40)
            } else {
                String::new()
            }
        )
    };
    let mut times = String::new();
    for t in &r.timings {
        times += &format!(
            "<tr><td>{}</td><td>{:.3} s</td><td>{}</td><td>{}</td></tr>\n",
            esc(&t.label),
            t.load_s,
            t.render_s
                .iter()
                .map(|s| format!("{s:.3} s"))
                .collect::<Vec<_>>()
                .join(", "),
            esc(&t.note)
        );
    }
    let times = if times.is_empty() {
        String::new()
    } else {
        format!(
            "<h2>Time</h2><table><tr><th>renderer</th><th>load</th><th>render per seed</th><th></th></tr>\n{times}</table>"
        )
    };
    let reasons = c
        .reasons()
        .iter()
        .map(|s| format!("<li>{}</li>", esc(s)))
        .collect::<String>();
    let spp = r
        .spp
        .map(|s| format!(", {s} spp per render"))
        .unwrap_or_default();
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8">
<title>fabricgen compare: {verdict}</title>
<style>
body {{ font-family: system-ui, sans-serif; margin: 1.5em; background: #fafafa; color: #222; }}
.verdict {{ font-size: 1.6em; font-weight: bold; padding: 0.3em 0.6em; display: inline-block; border-radius: 0.3em; }}
.consistent {{ background: #d8f5d8; color: #125c12; }} .differs {{ background: #fbdada; color: #8a1212; }}
.images {{ display: flex; flex-wrap: wrap; gap: 1em; }}
figure {{ margin: 0; }} figcaption {{ font-size: 0.9em; text-align: center; }}
img {{ width: 320px; image-rendering: pixelated; border: 1px solid #888; background: #000; }}
table {{ border-collapse: collapse; margin: 0.5em 0; }} td, th {{ border: 1px solid #ccc; padding: 0.2em 0.6em; text-align: left; }}
code {{ background: #eee; padding: 0 0.2em; }}
</style></head><body>
<h1>fabricgen compare</h1>
<p><code>{title}</code></p>
<p><span class="verdict {verdict}">{verdict}</span> &nbsp; {w}×{h}{spp}</p>
<ul>{reasons}</ul>
<div class="images">
<figure><img src="{a}.png" alt="{a}"><figcaption>{a} (<a href="{a}.exr">EXR</a>)</figcaption></figure>
<figure><img src="{b}.png" alt="{b}"><figcaption>{b} (<a href="{b}.exr">EXR</a>)</figcaption></figure>
<figure><img src="significance.png" alt="significant differences"><figcaption>significant differences: red {a} brighter, blue darker</figcaption></figure>
<figure><img src="difference.png" alt="difference"><figcaption>|{a} − {b}|, top of the ramp {diff_scale:.3e}</figcaption></figure>
</div>
<h2>Figures</h2>
<table>{rows}</table>
<h2>Regions</h2>
{regions}
{times}
<p>How the verdict is reached: <code>renderer/src/compare/consistency.rs</code>. All figures: <a href="report.json">report.json</a>.</p>
<p id="load-status">images not checked</p>
<script>
window.addEventListener("load", function () {{
  var imgs = document.images, ok = 0;
  for (var i = 0; i < imgs.length; i++) if (imgs[i].complete && imgs[i].naturalWidth > 0) ok++;
  var s = document.getElementById("load-status");
  s.setAttribute("data-loaded", ok); s.setAttribute("data-total", imgs.length);
  s.textContent = ok + " of " + imgs.length + " images loaded";
}});
</script>
</body></html>
"#,
        title = esc(&r.title),
        w = c.width,
        h = c.height,
    )
}
