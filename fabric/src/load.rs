//! One entry point from a user's argument to a draft: a weave spec or a WIF
//! file.
//!
//! Rule: an argument ending in `.wif` (any case), or naming an existing file,
//! is read as WIF and its drawdown returned; anything else is parsed as the
//! compact text form ([`Draft::parse_spec`]).

use crate::error::FabricError;
use crate::{wif, Draft};
use std::path::Path;

/// A draft from a weave spec (`twill 2/2 Z`) or a WIF file path.
pub fn load_draft(spec_or_path: &str) -> Result<Draft, FabricError> {
    let path = Path::new(spec_or_path);
    let is_wif = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("wif"));
    if is_wif || path.is_file() {
        let err = |source| FabricError::Wif {
            path: path.to_path_buf(),
            source,
        };
        let w = wif::read_file(path).map_err(err)?;
        return w.drawdown().map_err(err);
    }
    Draft::parse_spec(spec_or_path).map_err(|source| FabricError::Spec {
        spec: spec_or_path.to_string(),
        source,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn spec_or_file() {
        assert_eq!(load_draft("plain").unwrap().width, 2);
        let e = load_draft("nonsense").unwrap_err();
        assert!(matches!(e, FabricError::Spec { .. }));
        let e = load_draft("/no/such/file.WIF").unwrap_err();
        assert!(e.to_string().contains("file.WIF"), "{e}");
        let path = crate::wif::test_data_dir().join("fw-two-color-liftplan_rowen.wif");
        let d = load_draft(path.to_str().unwrap()).unwrap();
        assert_eq!((d.width, d.height), (4, 6));
    }
}
