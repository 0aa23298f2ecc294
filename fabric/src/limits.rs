//! Input limits: how much a file from a stranger may make the program
//! allocate or compute, and reading files that must be regular files.
//!
//! Scene files, meshes, textures and drafts are often downloaded. Every
//! reader checks what a file *declares* (a width, a count, a nesting depth,
//! an expansion) against these limits **before** it allocates, so a small
//! hostile file gets a clear error instead of exhausting memory or time.
//! Each limit is a bound on something the user asked for (pixels of an
//! image, cells of a draft), so the memory a read can take follows from it.
//!
//! | name (`--limit NAME=N`) | default | what it bounds | enforced in |
//! |---|---|---|---|
//! | `xml-depth` | 256 | element nesting depth of a scene file | `renderer::xml` |
//! | `xml-expansion` | 64 MiB | bytes produced by `<!ENTITY>` and `$name` expansion in one load | `renderer::xml` |
//! | `includes` | 1024 | `<include>` elements read in one load (all files) | `renderer::xml` |
//! | `file-bytes` | 2 GiB | size of any one input file read into memory | [`read_regular`] |
//! | `texture-pixels` | 2²⁶ (8192²) | pixels of a texture or image read | `renderer::image` |
//! | `film-pixels` | 2²⁶ (8192²) | pixels of a rendered image (`<film>`) | `renderer::loader` |
//! | `mesh-elements` | 2²⁸ | vertices or faces a mesh file declares; and the vertices, and the triangles, that all `instance`s of a scene copy together | `renderer::meshio`, `renderer::loader` |
//! | `draft-cells` | 2²⁴ (4096²) | ends × picks of a WIF draft | [`crate::wif`] |
//! | `draft-pixels` | 2²⁶ (8192²) | pixels of `fabricgen draft --png` | `fabricgen draft` |
//!
//! Not raisable: `sample_count` / `--spp` at most 2²⁴ (Mitsuba's own cap).
//!
//! The limits are process-wide ([`set`] once at start-up, [`get`] where a
//! reader checks): a resource bound, like `ulimit`, belongs to the run, not
//! to one call. `fabricgen --limit texture-pixels=1e9 render ...` raises one.
//!
//! ```
//! use fabric::limits::{self, Limits};
//! let mut l = Limits::default();
//! l.set_named("draft-cells", "1e6").unwrap();
//! assert_eq!(l.draft_cells, 1_000_000);
//! assert!(l.set_named("no-such", "1").is_err());
//! assert!(l.set_named("draft-cells", "-1").is_err());
//! assert_eq!(limits::get().xml_depth, 256);
//! ```

use std::io::Read;
use std::path::Path;
use std::sync::RwLock;

/// The largest sample count per pixel (Mitsuba 3's cap on `sample_count`).
pub const MAX_SPP: u64 = 1 << 24;

/// The input limits (see the table in the module docs).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Limits {
    /// Element nesting depth of a scene file.
    pub xml_depth: usize,
    /// Bytes produced by entity and `$name` expansion in one load.
    pub xml_expansion: u64,
    /// `<include>` elements read in one load.
    pub includes: usize,
    /// Size of any one input file read into memory.
    pub file_bytes: u64,
    /// Pixels of a texture or image read.
    pub texture_pixels: u64,
    /// Pixels of a rendered image.
    pub film_pixels: u64,
    /// Vertices or faces a mesh file declares; also the vertices (and,
    /// separately, the triangles) all instances of a scene copy together.
    pub mesh_elements: u64,
    /// Ends × picks of a WIF draft.
    pub draft_cells: u64,
    /// Pixels of a draft image.
    pub draft_pixels: u64,
}

impl Default for Limits {
    fn default() -> Self {
        DEFAULT
    }
}

const DEFAULT: Limits = Limits {
    xml_depth: 256,
    xml_expansion: 64 << 20,
    includes: 1024,
    file_bytes: 2 << 30,
    texture_pixels: 1 << 26,
    film_pixels: 1 << 26,
    mesh_elements: 1 << 28,
    draft_cells: 1 << 24,
    draft_pixels: 1 << 26,
};

/// The limit names [`Limits::set_named`] accepts.
pub const NAMES: &[&str] = &[
    "xml-depth",
    "xml-expansion",
    "includes",
    "file-bytes",
    "texture-pixels",
    "film-pixels",
    "mesh-elements",
    "draft-cells",
    "draft-pixels",
];

impl Limits {
    /// Sets the limit `name` (one of [`NAMES`]) to `value`: a positive
    /// integer, written plainly or as `1e9`.
    pub fn set_named(&mut self, name: &str, value: &str) -> Result<(), String> {
        let v: f64 = value
            .trim()
            .parse()
            .map_err(|_| format!("limit {name}: expected a positive integer, found {value:?}"))?;
        if !(v >= 1.0) || v.fract() != 0.0 || v > u64::MAX as f64 {
            return Err(format!(
                "limit {name}: expected a positive integer, found {value:?}"
            ));
        }
        let v = v as u64;
        let small = |v: u64| usize::try_from(v).unwrap_or(usize::MAX);
        match name {
            "xml-depth" => self.xml_depth = small(v),
            "xml-expansion" => self.xml_expansion = v,
            "includes" => self.includes = small(v),
            "file-bytes" => self.file_bytes = v,
            "texture-pixels" => self.texture_pixels = v,
            "film-pixels" => self.film_pixels = v,
            "mesh-elements" => self.mesh_elements = v,
            "draft-cells" => self.draft_cells = v,
            "draft-pixels" => self.draft_pixels = v,
            _ => {
                return Err(format!(
                    "unknown limit {name:?}; expected one of {}",
                    NAMES.join(", ")
                ))
            }
        }
        Ok(())
    }
}

static CURRENT: RwLock<Limits> = RwLock::new(DEFAULT);

/// The limits in force.
pub fn get() -> Limits {
    CURRENT.read().map(|l| l.clone()).unwrap_or_default()
}

/// Replaces the limits in force (the command line does this once).
pub fn set(limits: Limits) {
    if let Ok(mut l) = CURRENT.write() {
        *l = limits;
    }
}

/// Why [`read_regular`] refused or failed.
#[derive(Debug, thiserror::Error)]
pub enum InputError {
    /// The path could not be opened or read.
    #[error("{0}")]
    Io(#[from] std::io::Error),
    /// The path exists but is a folder, device, FIFO or socket.
    #[error("not a regular file (it is {0})")]
    NotRegular(&'static str),
    /// The file is larger than the `file-bytes` limit.
    #[error(
        "{size} bytes, more than the limit of {limit} bytes (raise it with --limit file-bytes=N)"
    )]
    TooLarge {
        /// The file's size.
        size: u64,
        /// The limit.
        limit: u64,
    },
}

impl From<InputError> for std::io::Error {
    fn from(e: InputError) -> Self {
        match e {
            InputError::Io(e) => e,
            other => std::io::Error::new(std::io::ErrorKind::InvalidInput, other.to_string()),
        }
    }
}

/// What kind of non-regular file `m` describes, for messages.
fn kind(m: &std::fs::Metadata) -> &'static str {
    let t = m.file_type();
    if t.is_dir() {
        return "a folder";
    }
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO";
        }
        if t.is_char_device() || t.is_block_device() {
            return "a device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    "not a regular file"
}

/// Checks that `path` (after symbolic links) is a regular file no larger
/// than the `file-bytes` limit, without opening it; returns its size.
pub fn check_regular(path: &Path) -> Result<u64, InputError> {
    let m = std::fs::metadata(path)?;
    if !m.is_file() {
        return Err(InputError::NotRegular(kind(&m)));
    }
    let limit = get().file_bytes;
    if m.len() > limit {
        return Err(InputError::TooLarge {
            size: m.len(),
            limit,
        });
    }
    Ok(m.len())
}

/// Reads a whole file that must be a regular file within the `file-bytes`
/// limit: checked before it is opened (a FIFO would block the open, a
/// device would never end), and read no further than the limit even if it
/// grows meanwhile.
pub fn read_regular(path: &Path) -> Result<Vec<u8>, InputError> {
    let size = check_regular(path)?;
    let limit = get().file_bytes;
    let file = std::fs::File::open(path)?;
    let mut out = Vec::with_capacity(size as usize);
    file.take(limit + 1).read_to_end(&mut out)?;
    if out.len() as u64 > limit {
        return Err(InputError::TooLarge {
            size: out.len() as u64,
            limit,
        });
    }
    Ok(out)
}

/// [`read_regular`] as UTF-8 text.
pub fn read_regular_string(path: &Path) -> Result<String, InputError> {
    String::from_utf8(read_regular(path)?).map_err(|_| {
        InputError::Io(std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            "not UTF-8 text",
        ))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn devices_folders_and_fifos_are_refused_before_opening() {
        let e = read_regular(Path::new("/dev/zero")).unwrap_err();
        assert!(e.to_string().contains("a device"), "{e}");
        let e = read_regular(Path::new("/")).unwrap_err();
        assert!(e.to_string().contains("a folder"), "{e}");
        let e = read_regular(Path::new("/no/such/file")).unwrap_err();
        assert!(matches!(e, InputError::Io(_)), "{e}");
        let dir = std::env::temp_dir().join(format!("fabric-limits-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let fifo = dir.join("fifo");
        let _ = std::fs::remove_file(&fifo);
        let made = std::process::Command::new("mkfifo").arg(&fifo).status();
        assert!(made.unwrap().success(), "mkfifo (coreutils) failed");
        // Opening a FIFO without a writer blocks forever: this returns at once.
        let e = read_regular(&fifo).unwrap_err();
        assert!(e.to_string().contains("FIFO"), "{e}");
        let f = dir.join("plain");
        std::fs::write(&f, b"abc").unwrap();
        assert_eq!(read_regular(&f).unwrap(), b"abc");
    }

    #[test]
    fn named_limits_parse_and_reject() {
        let mut l = Limits::default();
        for name in NAMES {
            l.set_named(name, "12345").unwrap();
        }
        assert_eq!(l.film_pixels, 12345);
        assert_eq!(l.xml_depth, 12345);
        for bad in ["0", "1.5", "x", "-3", "nan", "inf", "1e30"] {
            assert!(l.set_named("film-pixels", bad).is_err(), "{bad}");
        }
    }
}
