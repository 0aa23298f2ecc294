//! The HTTP exchange of the LLM backend (`ureq`, blocking, plain `http://`
//! only, no TLS stack), compiled with the crate's `llm` feature.

use super::MAX_BODY;
use std::time::Duration;

/// `POST body` (JSON) to `url` within `timeout` for the whole exchange: the
/// status and the reply body, read up to [`MAX_BODY`] bytes.
pub(super) fn post(url: &str, body: &str, timeout: Duration) -> Result<(u16, String), String> {
    let agent: ureq::Agent = ureq::Agent::config_builder()
        .timeout_global(Some(timeout))
        .http_status_as_error(false)
        .build()
        .into();
    let mut resp = agent
        .post(url)
        .header("Content-Type", "application/json")
        .send(body.as_bytes())
        .map_err(|e| format!("request to {url} failed: {e}"))?;
    let status = resp.status().as_u16();
    let text = resp
        .body_mut()
        .with_config()
        .limit(MAX_BODY)
        .read_to_string()
        .map_err(|e| format!("reading the reply failed: {e}"))?;
    Ok((status, text))
}
