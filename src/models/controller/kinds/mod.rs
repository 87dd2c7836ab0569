//! One [`super::kind::ControllerKind`] per kind of controller: the paper's cluster-space PI
//! ([`Pi`]), the gridded LPV controller of the paper's heading window ([`WindowLpv`]), the
//! any-heading LPV controller designed in the rotating frame ([`AnyHeadingLpv`]) and the
//! three-rover cluster-space PI ([`Pi3`]); what the two LPV kinds share is in `lpv`. A new kind is one more file here and one arm in
//! [`super::kind::kind_of`].

mod any_heading;
mod lpv;
mod pi;
mod pi3;
mod window;

pub(crate) use any_heading::AnyHeadingLpv;
pub(crate) use pi::Pi;
pub(crate) use pi3::Pi3;
pub(crate) use window::WindowLpv;

/// HTML-escapes a text of the artifact for the documentation page.
pub(super) fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}
